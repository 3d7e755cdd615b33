// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ExactPredicates.h"

#include <cmath>
#include <mutex>

// libtet exports Shewchuk's predicates with C++ linkage; tetgen.h declares exactinit() but not
// the adaptive stage, so we declare it ourselves (REAL is double in Debian's build).
void exactinit(int verbose, int noexact, int nofilter, double maxx, double maxy, double maxz);
double orient3dadapt(double* pa, double* pb, double* pc, double* pd, double permanent);

namespace crossvol
{
std::shared_mutex& libtetGlobalsLock()
{
  static std::shared_mutex lock;
  return lock;
}

namespace
{
// Shewchuk's error bound A for orient3d with epsilon = 2^-53 (half an ulp of 1.0): if |det| exceeds
// o3dErrBoundA * permanent, the floating-point sign is certain. Unlike TetGen's static filter this
// bound scales with the input, so it is right whatever bounding box tetrahedralize() last set.
// The bound assumes one rounding per operation: we build with -std=c++17 (not gnu++17), where GCC
// does not contract a * b + c into FMAs.
constexpr double Epsilon = 0x1p-53;
constexpr double O3dErrBoundA = (7.0 + 56.0 * Epsilon) * Epsilon;

// exactinit() sets the constants (splitter, error bounds B and C) that orient3dadapt() reads. They
// do not depend on its arguments; tetrahedralize() calls it again with the same constants, so one
// call is enough. The bounding-box arguments only affect the static filter, which we do not use.
void ensureExactInit()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      const std::unique_lock<std::shared_mutex> writing(libtetGlobalsLock());
      exactinit(0, 0, 0, 1.0, 1.0, 1.0);
    });
}

int sign(double x)
{
  return (x > 0.0) - (x < 0.0);
}
} // namespace

int orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  // Shewchuk's orient3d(a, b, c, d) computes det[a - d; b - d; c - d], which is minus VTK's
  // (b - a) x (c - a) . (d - a). Same expression order as predicates.cxx, so that the permanent
  // handed to orient3dadapt() is the one its error bounds B and C were derived for.
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];

  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;

  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  const double errBound = O3dErrBoundA * permanent;
  if (det > errBound || -det > errBound)
  {
    return -sign(det);
  }

  ensureExactInit();
  // orient3dadapt() takes non-const pointers but only reads them.
  Vec3 pa = a, pb = b, pc = c, pd = d;
  const std::shared_lock<std::shared_mutex> noTetGenNow(libtetGlobalsLock());
  return -sign(orient3dadapt(pa.data(), pb.data(), pc.data(), pd.data(), permanent));
}

double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return dot(cross(b - a, c - a), d - a) / 6.0;
}
} // namespace crossvol
