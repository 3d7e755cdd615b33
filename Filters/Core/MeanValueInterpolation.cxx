// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MeanValueInterpolation.h"

#include <cmath>
#include <limits>

namespace crossvol
{
namespace
{
/// Triangles per leaf of the tree: below this the exact sum is as cheap as the moments.
constexpr Id LeafTriangles = 8;

/// The tree depth bound (median splits halve the triangles: 64 is never reached).
constexpr int MaxDepth = 64;

/// Ju et al.'s tolerance for a point on a triangle's plane.
constexpr double PlaneTolerance = 1e-8;

/// Below this |det(u_0, u_1, u_2)| (the unit directions to the corners) a triangle is seen
/// edge-on and contributes nothing (see addExactTriangle).
constexpr double EdgeOnTolerance = 1e-12;

constexpr double Pi = 3.14159265358979323846;

/// How one triangle's exact contribution ended.
enum class Exact
{
  Added,    ///< its weights were added to the sums
  Coplanar, ///< x lies on its plane outside it: no contribution (Ju et al.)
  OnIt      ///< x lies on it (or at a vertex): `value` is the interpolant
};

/// Ju et al. 2005 for one triangle (their pseudo-code, with d_i the distances, u_i the unit
/// directions and theta_i the arc opposite vertex i of the projected spherical triangle).
Exact addExactTriangle(const Vec3& x, const std::array<const Vec3*, 3>& p, const std::array<const Vec3*, 3>& f,
  Vec3& numerator, double& denominator, Vec3& value)
{
  std::array<double, 3> d;
  std::array<Vec3, 3> u;
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 r = *p[i] - x;
    d[i] = norm(r);
    if (d[i] <= std::numeric_limits<double>::min() * 1e10)
    {
      value = *f[i];
      return Exact::OnIt;
    }
    u[i] = (1.0 / d[i]) * r;
  }
  // The sines and cosines from the half-chords, without trigonometric calls (they were half of
  // the time, perf): theta_i = 2 a_i with sin a_i = l_i / 2, and h = a_0 + a_1 + a_2.
  std::array<double, 3> theta, sine, cosine, halfSine, halfCosine;
  double h = 0;
  for (int i = 0; i < 3; ++i)
  {
    halfSine[i] = std::min(1.0, 0.5 * distance(u[(i + 1) % 3], u[(i + 2) % 3]));
    halfCosine[i] = std::sqrt(std::max(0.0, 1.0 - halfSine[i] * halfSine[i]));
    theta[i] = 2.0 * std::asin(halfSine[i]);
    sine[i] = 2.0 * halfSine[i] * halfCosine[i];
    cosine[i] = 1.0 - 2.0 * halfSine[i] * halfSine[i];
    h += 0.5 * theta[i];
  }
  // sin and cos of a_0 + a_1, then of h = (a_0 + a_1) + a_2.
  const double sin01 = halfSine[0] * halfCosine[1] + halfCosine[0] * halfSine[1];
  const double cos01 = halfCosine[0] * halfCosine[1] - halfSine[0] * halfSine[1];
  const double sinH = sin01 * halfCosine[2] + cos01 * halfSine[2];
  const double cosH = cos01 * halfCosine[2] - sin01 * halfSine[2];
  if (Pi - h < PlaneTolerance)
  {
    // x on the triangle: its barycentric coordinates.
    Vec3 sum{ 0, 0, 0 };
    double weights = 0;
    for (int i = 0; i < 3; ++i)
    {
      const double w = sine[i] * d[(i + 2) % 3] * d[(i + 1) % 3];
      sum = sum + w * *f[i];
      weights += w;
    }
    value = (1.0 / weights) * sum;
    return Exact::OnIt;
  }
  const double volume = dot(u[0], cross(u[1], u[2]));
  if (std::abs(volume) < EdgeOnTolerance)
  {
    // Seen edge-on (x on the triangle's plane, outside it): its solid angle, of the order of
    // this volume, is nil, and Ju et al.'s formula divides rounding noise by a vanishing s_i
    // there (measured: a weight sum of -2.8e10 on the genus-2 eight, where VTK's has 1).
    return Exact::Coplanar;
  }
  const double orientation = volume >= 0 ? 1.0 : -1.0;
  std::array<double, 3> c, s;
  for (int i = 0; i < 3; ++i)
  {
    const double sinHMinusTheta = sinH * cosine[i] - cosH * sine[i]; // sin(h - theta_i)
    c[i] = 2.0 * sinH * sinHMinusTheta / (sine[(i + 1) % 3] * sine[(i + 2) % 3]) - 1.0;
    s[i] = orientation * std::sqrt(std::max(0.0, 1.0 - c[i] * c[i]));
    if (std::abs(s[i]) <= PlaneTolerance)
    {
      return Exact::Coplanar;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    const int next = (i + 1) % 3, previous = (i + 2) % 3;
    const double w = (theta[i] - c[next] * theta[previous] - c[previous] * theta[next]) /
      (d[i] * sine[next] * s[previous]);
    numerator = numerator + w * *f[i];
    denominator += w;
  }
  return Exact::Added;
}
} // namespace

MeanValueInterpolator::MeanValueInterpolator(
  std::vector<Vec3> points, std::vector<Triangle> triangles, std::vector<Vec3> values, double openingRatio)
  : Points(std::move(points))
  , Triangles(std::move(triangles))
  , Values(std::move(values))
  , OpeningRatio(openingRatio)
{
  std::vector<Vec3> centroids(this->Triangles.size());
  this->Order.resize(this->Triangles.size());
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    const Triangle& v = this->Triangles[t];
    centroids[t] = (1.0 / 3.0) * (this->Points[v[0]] + this->Points[v[1]] + this->Points[v[2]]);
    this->Order[t] = static_cast<Id>(t);
  }
  if (!this->Triangles.empty())
  {
    this->Nodes.reserve(2 * this->Triangles.size() / LeafTriangles + 2);
    this->build(0, static_cast<Id>(this->Triangles.size()), centroids, 0);
  }
}

Id MeanValueInterpolator::build(Id first, Id count, std::vector<Vec3>& centroids, int depth)
{
  const Id index = static_cast<Id>(this->Nodes.size());
  this->Nodes.emplace_back();
  {
    Node& node = this->Nodes.back();
    node.firstTriangle = first;
    node.triangleCount = count;
    this->computeMoments(node);
  }
  if (count <= LeafTriangles || depth >= MaxDepth)
  {
    return index;
  }
  // Median split of the centroids along the longest side of their box.
  Vec3 low = centroids[this->Order[first]], high = low;
  for (Id k = first; k < first + count; ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], centroids[this->Order[k]][a]);
      high[a] = std::max(high[a], centroids[this->Order[k]][a]);
    }
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    axis = high[a] - low[a] > high[axis] - low[axis] ? a : axis;
  }
  const Id half = count / 2;
  std::nth_element(this->Order.begin() + first, this->Order.begin() + first + half, this->Order.begin() + first + count,
    [&](Id a, Id b) { return centroids[a][axis] < centroids[b][axis]; });
  const Id left = this->build(first, half, centroids, depth + 1);
  const Id right = this->build(first + half, count - half, centroids, depth + 1);
  this->Nodes[index].children[0] = left;
  this->Nodes[index].children[1] = right;
  return index;
}

void MeanValueInterpolator::computeMoments(Node& node) const
{
  // Centre: the area-weighted centroid; radius: the farthest vertex from it.
  Vec3 weighted{ 0, 0, 0 };
  double area = 0;
  for (Id k = node.firstTriangle; k < node.firstTriangle + node.triangleCount; ++k)
  {
    const Triangle& v = this->Triangles[this->Order[k]];
    const Vec3& a = this->Points[v[0]];
    const Vec3& b = this->Points[v[1]];
    const Vec3& c = this->Points[v[2]];
    const double triangleArea = 0.5 * norm(cross(b - a, c - a));
    weighted = weighted + (triangleArea / 3.0) * (a + b + c);
    area += triangleArea;
  }
  const Vec3& anyPoint = this->Points[this->Triangles[this->Order[node.firstTriangle]][0]];
  node.centre = area > 0 ? (1.0 / area) * weighted : anyPoint;
  node.radius = 0;
  Moments& m = node.moments;
  for (auto& channel : m.first)
  {
    channel = { 0, 0, 0 };
  }
  for (auto& channel : m.second)
  {
    channel.fill(0.0);
  }
  // T[channel][i][jk], jk over the symmetric pairs 00 01 02 11 12 22.
  std::array<std::array<std::array<double, 6>, 3>, 4> third{};
  constexpr int PairRow[6] = { 0, 0, 0, 1, 1, 2 };
  constexpr int PairColumn[6] = { 0, 1, 2, 1, 2, 2 };
  for (Id k = node.firstTriangle; k < node.firstTriangle + node.triangleCount; ++k)
  {
    const Triangle& v = this->Triangles[this->Order[k]];
    const std::array<const Vec3*, 3> p = { &this->Points[v[0]], &this->Points[v[1]], &this->Points[v[2]] };
    // n_T A_T: the integrals below are over the triangle's area, times its unit normal.
    const Vec3 areaNormal = 0.5 * cross(*p[1] - *p[0], *p[2] - *p[0]);
    const Vec3 pointSum = *p[0] + *p[1] + *p[2];
    for (int i = 0; i < 3; ++i)
    {
      node.radius = std::max(node.radius, distance(*p[i], node.centre));
    }
    for (int channel = 0; channel < 4; ++channel)
    {
      // The channel's values at the three corners: 1, or one coordinate of the value.
      std::array<double, 3> f;
      for (int i = 0; i < 3; ++i)
      {
        f[i] = channel == 0 ? 1.0 : this->Values[v[i]][channel - 1];
      }
      const double fSum = f[0] + f[1] + f[2];
      // Over T, per unit area: the mean of f is fSum / 3, and the mean of f y (two linear
      // functions) is (sum f_i p_i + fSum pointSum) / 12.
      const Vec3 fy = (1.0 / 12.0) * (f[0] * *p[0] + f[1] * *p[1] + f[2] * *p[2] + fSum * pointSum);
      const Vec3 fOffset = fy - (fSum / 3.0) * node.centre; // mean of f (y - centre)
      m.first[channel] = m.first[channel] + (fSum / 3.0) * areaNormal;
      // Per unit area, the mean of f d_j d_k (three linear functions, d = y - centre) from
      // the integrals of the barycentric monomials, int l_a l_b l_c = A / 60 (1 + [a = b] +
      // [b = c] + [a = c] + 2 [a = b = c]): with D = sum d_a, G = sum f_a d_a it is
      // (fSum D_j D_k + G_j D_k + D_j G_k + fSum sum d_aj d_ak + 2 sum f_a d_aj d_ak) / 60.
      std::array<Vec3, 3> d;
      Vec3 dSum{ 0, 0, 0 }, fd{ 0, 0, 0 };
      for (int i = 0; i < 3; ++i)
      {
        d[i] = *p[i] - node.centre;
        dSum = dSum + d[i];
        fd = fd + f[i] * d[i];
      }
      for (int pair = 0; pair < 6; ++pair)
      {
        const int row = PairRow[pair], column = PairColumn[pair];
        double mean =
          fSum * dSum[row] * dSum[column] + fd[row] * dSum[column] + dSum[row] * fd[column];
        for (int a = 0; a < 3; ++a)
        {
          mean += (fSum + 2.0 * f[a]) * d[a][row] * d[a][column];
        }
        mean /= 60.0;
        for (int i = 0; i < 3; ++i)
        {
          third[channel][i][pair] += areaNormal[i] * mean;
        }
      }
      for (int a = 0; a < 3; ++a)
      {
        for (int b = 0; b < 3; ++b)
        {
          m.second[channel][3 * a + b] += areaNormal[a] * fOffset[b];
        }
      }
    }
  }
  // The reductions the evaluation reads (see the header's Moments).
  constexpr int PairOf[3][3] = { { 0, 1, 2 }, { 1, 3, 4 }, { 2, 4, 5 } };
  for (int channel = 0; channel < 4; ++channel)
  {
    const auto& t = third[channel];
    const auto at = [&](int i, int j, int k) { return t[i][PairOf[j][k]]; };
    for (int k = 0; k < 3; ++k)
    {
      m.thirdTrace[channel][k] =
        2.0 * (at(0, 0, k) + at(1, 1, k) + at(2, 2, k)) + (at(k, 0, 0) + at(k, 1, 1) + at(k, 2, 2));
    }
    m.thirdCubic[channel] = { at(0, 0, 0),
      at(1, 1, 1),
      at(2, 2, 2),
      2.0 * at(0, 0, 1) + at(1, 0, 0),
      2.0 * at(0, 0, 2) + at(2, 0, 0),
      2.0 * at(1, 0, 1) + at(0, 1, 1),
      2.0 * at(1, 1, 2) + at(2, 1, 1),
      2.0 * at(2, 0, 2) + at(0, 2, 2),
      2.0 * at(2, 1, 2) + at(1, 2, 2),
      2.0 * (at(0, 1, 2) + at(1, 0, 2) + at(2, 0, 1)) };
  }
}

bool MeanValueInterpolator::interpolate(const Vec3& x, Vec3& value, double* weightSum) const
{
  Vec3 numerator{ 0, 0, 0 };
  double denominator = 0;
  Id stack[2 * MaxDepth + 2];
  int top = 0;
  if (!this->Nodes.empty())
  {
    stack[top++] = 0;
  }
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    const Vec3 r = node.centre - x;
    const double r2 = dot(r, r);
    if (node.radius * node.radius < this->OpeningRatio * this->OpeningRatio * r2)
    {
      // Far: the kernel g(y) = (y - x) / |y - x|^4 about the centre, g(c) + J (y - c) +
      // (1/2) H (y - c)^2 with J = I / |r|^4 - 4 r r^T / |r|^6 and H below, integrated against
      // n f over the cluster's triangles.
      const double inverse4 = 1.0 / (r2 * r2);
      const Vec3 g = inverse4 * r;
      std::array<double, 4> channels;
      for (int channel = 0; channel < 4; ++channel)
      {
        const std::array<double, 9>& P = node.moments.second[channel];
        const double trace = P[0] + P[4] + P[8];
        double rPr = 0;
        for (int a = 0; a < 3; ++a)
        {
          rPr += r[a] * (P[3 * a] * r[0] + P[3 * a + 1] * r[1] + P[3 * a + 2] * r[2]);
        }
        // Twice the integral: Ju et al.'s closed form gives twice it (measured on a far triangle).
        // The second-order term, (1/2) H_ijk T_ijk with H_ijk the kernel's second derivatives,
        // -4 (d_ij r_k + d_ik r_j + d_jk r_i) / |r|^6 + 24 r_i r_j r_k / |r|^8.
        const std::array<double, 10>& c = node.moments.thirdCubic[channel];
        const double cubic = c[0] * r[0] * r[0] * r[0] + c[1] * r[1] * r[1] * r[1] +
                             c[2] * r[2] * r[2] * r[2] + c[3] * r[0] * r[0] * r[1] +
                             c[4] * r[0] * r[0] * r[2] + c[5] * r[1] * r[1] * r[0] +
                             c[6] * r[1] * r[1] * r[2] + c[7] * r[2] * r[2] * r[0] +
                             c[8] * r[2] * r[2] * r[1] + c[9] * r[0] * r[1] * r[2];
        // One factor 1 / |r|^4 for every term, so that the range of scales stays that of
        // 1 / |r|^4 (about 1e-77 to 1e77 for |r|), not of 1 / |r|^8.
        channels[channel] =
          2.0 * (dot(node.moments.first[channel], g) +
                  inverse4 *
                    (trace - 4.0 * rPr / r2 - 2.0 * dot(node.moments.thirdTrace[channel], r) / r2 +
                      12.0 * cubic / (r2 * r2)));
      }
      denominator += channels[0];
      numerator = numerator + Vec3{ channels[1], channels[2], channels[3] };
      continue;
    }
    if (node.children[0] != InvalidId)
    {
      stack[top++] = node.children[0];
      stack[top++] = node.children[1];
      continue;
    }
    for (Id k = node.firstTriangle; k < node.firstTriangle + node.triangleCount; ++k)
    {
      const Triangle& v = this->Triangles[this->Order[k]];
      const std::array<const Vec3*, 3> p = { &this->Points[v[0]], &this->Points[v[1]], &this->Points[v[2]] };
      const std::array<const Vec3*, 3> f = { &this->Values[v[0]], &this->Values[v[1]], &this->Values[v[2]] };
      if (addExactTriangle(x, p, f, numerator, denominator, value) == Exact::OnIt)
      {
        if (weightSum)
        {
          *weightSum = std::numeric_limits<double>::infinity();
        }
        return true;
      }
    }
  }
  if (weightSum)
  {
    *weightSum = denominator;
  }
  if (!(denominator > 0) || !std::isfinite(denominator) || !std::isfinite(numerator[0] + numerator[1] + numerator[2]))
  {
    return false;
  }
  value = (1.0 / denominator) * numerator;
  return true;
}
} // namespace crossvol
