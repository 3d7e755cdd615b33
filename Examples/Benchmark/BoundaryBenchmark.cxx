// SPDX-License-Identifier: AGPL-3.0-or-later
// Benchmark and acceptance table of the boundary stage (issue: template + boundary patches):
// for each case, a base model and an independently meshed deformed copy with the same anchors,
// the template from the base model's layout, and both boundary decompositions judged by the
// oracle's boundary mode. Prints one row per case with times, sizes and the verdict.
//
//   crossvol_boundary_benchmark MESH_DIR [--quick] [--only TEXT]
//
// Not a test: times are only reported. --quick runs fewer random anchor sets; --only runs the
// cases whose name contains TEXT.
#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "MeshQuality.h"
#include "Stopwatch.h"
#include "TetGenMeshing.h"

#include <sys/resource.h>

#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace crossvol;

namespace
{
double seconds(const std::function<void()>& work)
{
  const Stopwatch stopwatch;
  work();
  return stopwatch.seconds();
}

double peakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

struct Case
{
  std::string name;
  std::string surface;
  std::vector<Anchor> anchors;          ///< on the base surface
  std::vector<Anchor> interiorAnchors;  ///< shared by both models (the bend moves them too)
  Id baseTets = 0;                      ///< 0: TetGen's quality-driven size
  double deformedDensity = 2.0;         ///< deformed copy: this many times denser
  bool sphereTarget = false;            ///< cube -> sphere: the target is another surface
};

ModelComplex meshModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, Id targetTets,
  double tolerance, std::string& error)
{
  MeshingOptions options;
  options.targetTets = targetTets;
  options.surfaceTolerance = tolerance;
  MeshingResult meshed = tetrahedralizeSurface(surface, anchors, options);
  error = meshed.error;
  return toModel(std::move(meshed));
}

/// Runs one case; returns whether both decompositions pass the oracle.
bool runCase(const std::string& meshDir, const Case& c)
{
  SurfaceMesh surface;
  std::string error = readOff(meshDir + "/" + c.surface, surface);
  SurfaceMesh target = surface;
  std::vector<Anchor> targetAnchors = c.anchors;
  if (c.sphereTarget)
  {
    error += readOff(meshDir + "/larger_sphere.off", target);
    for (Anchor& a : targetAnchors)
    {
      a.position = (1.0 / norm(a.position)) * a.position; // radial image on the unit sphere
    }
  }
  else
  {
    const Bend bend = bendAcross(surface, 0.6);
    for (Vec3& p : target.points)
    {
      p = bend(p);
    }
    for (Anchor& a : targetAnchors)
    {
      a.position = bend(a.position);
    }
  }
  std::vector<Anchor> baseAnchors = c.anchors;
  baseAnchors.insert(baseAnchors.end(), c.interiorAnchors.begin(), c.interiorAnchors.end());
  targetAnchors.insert(targetAnchors.end(), c.interiorAnchors.begin(), c.interiorAnchors.end());

  ModelComplex base;
  ModelComplex deformed;
  TemplateComplex psi;
  double tMesh = 0, tLayout = 0, tBase = 0, tDeformed = 0;
  std::string verdict;
  tMesh = seconds([&] {
    if (error.empty())
      base = meshModel(surface, baseAnchors, c.baseTets, 1e-6, error);
    if (error.empty())
    {
      const Id denser = static_cast<Id>(c.deformedDensity * static_cast<double>(base.mesh.numberOfTets()));
      // The sphere approximates the radial images only up to its faceting: a looser tolerance.
      deformed = meshModel(target, targetAnchors, denser, c.sphereTarget ? 0.01 : 1e-6, error);
    }
  });
  bool convex = false;
  if (error.empty())
  {
    TemplateBuildResult built;
    tLayout = seconds([&] { built = buildTemplate(base); });
    error = built.error;
    psi = built.psi;
    convex = built.convexRealization;
  }
  Id violations = 0;
  for (auto [model, time] : { std::make_pair(&base, &tBase), std::make_pair(&deformed, &tDeformed) })
  {
    if (!error.empty())
    {
      break;
    }
    BoundaryDecompositionResult result;
    *time = seconds([&] { result = decomposeBoundary(*model, psi); });
    error = result.error;
    if (error.empty())
    {
      const auto found = validateDecomposition(*model, psi, ValidationScope::BoundaryOnly);
      violations += static_cast<Id>(found.size());
      if (!found.empty())
        error = "oracle: " + formatViolations(found).substr(0, 200);
    }
  }
  std::printf("%-28s %4zu %8d %8d %6.2f %6.2f %6s %6.2f %6.2f %7.0f  %s\n", c.name.c_str(), c.anchors.size(),
    base.mesh.numberOfTets(), deformed.mesh.numberOfTets(), tMesh, tLayout, convex ? "convex" : "-", tBase, tDeformed,
    peakMegabytes(), error.empty() ? "PASS" : ("FAIL " + error).c_str());
  std::fflush(stdout);
  return error.empty();
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s MESH_DIR [--quick]\n", argv[0]);
    return 2;
  }
  const std::string meshDir = argv[1];
  bool quick = false;
  std::string only;
  for (int i = 2; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--quick")
      quick = true;
    else if (arg == "--only" && i + 1 < argc)
      only = argv[++i];
  }
  std::vector<Case> cases;
  auto surfaceOf = [&](const std::string& name) {
    SurfaceMesh s;
    readOff(meshDir + "/" + name, s);
    return s;
  };
  const SurfaceMesh hand = surfaceOf("hand.off");
  cases.push_back({ "hand 125k / bent hand", "hand.off", farthestPointAnchors(hand, 21), {}, 125000, 0.6 });
  const SurfaceMesh eight = surfaceOf("eight.off");
  cases.push_back({ "eight (genus 2) / bent", "eight.off", farthestPointAnchors(eight, 36), {}, 0, 2.0 });
  const SurfaceMesh cube = surfaceOf("cube.off");
  std::vector<Anchor> corners;
  for (size_t i = 0; i < cube.points.size(); ++i)
    corners.push_back({ static_cast<Id>(i), cube.points[i] });
  cases.push_back({ "cube / sphere, 8+1 anchors", "cube.off", corners, { { 8, { 0.0, 0.0, 0.0 } } }, 20000, 1.0, true });
  const SurfaceMesh sphere = surfaceOf("sphere.off");
  cases.push_back({ "sphere, 4 anchors / bent", "sphere.off", farthestPointAnchors(sphere, 4), {}, 0, 2.0 });
  const int seeds = quick ? 3 : 10;
  for (const char* name : { "hand.off", "homer.off" })
  {
    const SurfaceMesh s = surfaceOf(name);
    for (int seed = 1; seed <= seeds; ++seed)
    {
      std::mt19937 random(static_cast<unsigned>(seed));
      const size_t count = 12 + random() % 19; // 12..30
      const Id start = static_cast<Id>(random() % s.points.size());
      cases.push_back({ std::string(name) + " seed " + std::to_string(seed), name,
        farthestPointAnchors(s, count, start), {}, 0, 1.5 });
    }
  }
  std::printf("%-28s %4s %8s %8s %6s %6s %6s %6s %6s %7s  %s\n", "case", "anch", "tets", "tets2", "mesh",
    "tmpl", "embed", "dec1", "dec2", "peakMB", "verdict");
  int passed = 0;
  int run = 0;
  for (const Case& c : cases)
  {
    if (c.name.find(only) == std::string::npos)
      continue;
    ++run;
    passed += runCase(meshDir, c) ? 1 : 0;
  }
  std::printf("%d passed, %d failed\n", passed, run - passed);
  return passed == run ? 0 : 1;
}
