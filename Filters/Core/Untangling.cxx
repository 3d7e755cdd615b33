// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Untangling.h"

#include "ExactPredicates.h"
#include "Lbfgs.h"
#include "Stopwatch.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol
{
namespace
{
double chi(double d, double eps)
{
  return 0.5 * (d + std::sqrt(eps * eps + d * d));
}

Id countInverted(const std::vector<Tet>& tets, const std::vector<Vec3>& positions)
{
  Id inverted = 0;
  for (const Tet& t : tets)
  {
    inverted += orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0 ? 1 : 0;
  }
  return inverted;
}

std::string checkInput(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed)
{
  const std::size_t n = positions.size();
  if (reference.size() != n || fixed.size() != n)
  {
    return "the reference positions (" + std::to_string(reference.size()) + "), current positions (" +
           std::to_string(n) + ") and fixed flags (" + std::to_string(fixed.size()) + ") differ in size";
  }
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    const Tet& t = tets[k];
    for (Id v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        return "tet " + std::to_string(k) + " has point " + std::to_string(v) + ", out of range";
      }
    }
    if (orientation(reference[t[0]], reference[t[1]], reference[t[2]], reference[t[3]]) <= 0)
    {
      return "reference tet " + std::to_string(k) + " is not positive: it defines no shape";
    }
    for (Id v : t)
    {
      if (!std::isfinite(positions[v][0] + positions[v][1] + positions[v][2]))
      {
        return "point " + std::to_string(v) + " has a non-finite position";
      }
    }
  }
  return {};
}

/// The untangling energy of the tets with a free vertex, as a function of the free vertices'
/// coordinates (x = 3 per free vertex, in the order of their ids).
class UntanglingEnergy
{
public:
  UntanglingEnergy(const std::vector<Tet>& tets,
    const std::vector<Vec3>& reference,
    const std::vector<Vec3>& positions,
    const std::vector<char>& fixed,
    double lambda)
    : Positions(positions)
    , Lambda(lambda)
  {
    this->FreeIndex.assign(positions.size(), -1);
    for (std::size_t v = 0; v < positions.size(); ++v)
    {
      if (!fixed[v])
      {
        this->FreeIndex[v] = static_cast<Id>(this->FreeVertices.size());
        this->FreeVertices.push_back(static_cast<Id>(v));
      }
    }
    double referenceVolume = 0, currentVolume = 0;
    for (const Tet& t : tets)
    {
      referenceVolume += signedVolume(reference[t[0]], reference[t[1]], reference[t[2]], reference[t[3]]);
      currentVolume += signedVolume(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]);
    }
    // The reference solid at the current solid's volume (see the header).
    double scale = std::cbrt(std::abs(currentVolume) / referenceVolume);
    if (!(scale > 0) || !std::isfinite(scale))
    {
      scale = 1.0;
    }
    double weightSum = 0;
    for (const Tet& t : tets)
    {
      if (fixed[t[0]] && fixed[t[1]] && fixed[t[2]] && fixed[t[3]])
      {
        continue; // nothing to move: its energy is a constant
      }
      Eigen::Matrix3d edges;
      for (int i = 0; i < 3; ++i)
      {
        const Vec3 e = scale * (reference[t[i + 1]] - reference[t[0]]);
        edges.col(i) = Eigen::Vector3d(e[0], e[1], e[2]);
      }
      // J = sum_k p_k N_k^T: rows 1..3 of N are the rows of edges^-1, row 0 minus their sum.
      const Eigen::Matrix3d inverse = edges.inverse();
      Eigen::Matrix<double, 4, 3> shape;
      shape.row(0) = -inverse.colwise().sum();
      shape.bottomRows<3>() = inverse;
      this->Tets.push_back(t);
      this->Shapes.push_back(shape);
      this->Weights.push_back(edges.determinant() / 6.0);
      weightSum += this->Weights.back();
    }
    for (double& w : this->Weights)
    {
      w /= weightSum;
    }
  }

  bool hasFreeVertices() const { return !this->FreeVertices.empty() && !this->Tets.empty(); }

  Eigen::VectorXd coordinates() const
  {
    Eigen::VectorXd x(3 * this->FreeVertices.size());
    for (std::size_t i = 0; i < this->FreeVertices.size(); ++i)
    {
      const Vec3& p = this->Positions[this->FreeVertices[i]];
      x.segment<3>(3 * i) = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    return x;
  }

  void scatter(const Eigen::VectorXd& x, std::vector<Vec3>& positions) const
  {
    for (std::size_t i = 0; i < this->FreeVertices.size(); ++i)
    {
      positions[this->FreeVertices[i]] = { x[3 * i], x[3 * i + 1], x[3 * i + 2] };
    }
  }

  /// Smallest det J at x over the tets with a free vertex.
  double minDeterminant(const Eigen::VectorXd& x) const
  {
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < this->Tets.size(); ++k)
    {
      smallest = std::min(smallest, this->jacobian(k, x).determinant());
    }
    return smallest;
  }

  /// The energy at x for eps, its gradient into `gradient`.
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const
  {
    gradient.setZero();
    double energy = 0;
    for (std::size_t k = 0; k < this->Tets.size(); ++k)
    {
      const Eigen::Matrix3d j = this->jacobian(k, x);
      const double d = j.determinant();
      // Cofactor matrix = d(det J)/dJ, column i = J.col(i+1) x J.col(i+2); valid at d = 0 too.
      Eigen::Matrix3d cofactor;
      for (int i = 0; i < 3; ++i)
      {
        cofactor.col(i) = j.col((i + 1) % 3).cross(j.col((i + 2) % 3));
      }
      const double c = chi(d, this->Eps);
      const double dc = c / std::sqrt(this->Eps * this->Eps + d * d); // chi'(d)
      const double frobenius = j.squaredNorm();
      const double c23 = std::cbrt(c * c);
      const double shape = frobenius / c23;
      const double volume = (d * d + 1.0) / c;
      energy += this->Weights[k] * (shape + this->Lambda * volume);
      const Eigen::Matrix3d dj = (2.0 / c23) * j +
        (-(2.0 / 3.0) * shape * dc / c + this->Lambda * (2.0 * d - volume * dc) / c) * cofactor;
      // dE/dp_v = dj N_v for each vertex v of the tet.
      const Eigen::Matrix<double, 3, 4> perVertex = this->Weights[k] * dj * this->Shapes[k].transpose();
      const Tet& t = this->Tets[k];
      for (int v = 0; v < 4; ++v)
      {
        const Id i = this->FreeIndex[t[v]];
        if (i >= 0)
        {
          gradient.segment<3>(3 * i) += perVertex.col(v);
        }
      }
    }
    return energy;
  }

  double Eps = 0;

private:
  Eigen::Matrix3d jacobian(std::size_t k, const Eigen::VectorXd& x) const
  {
    Eigen::Matrix<double, 3, 4> points;
    const Tet& t = this->Tets[k];
    for (int v = 0; v < 4; ++v)
    {
      const Id i = this->FreeIndex[t[v]];
      if (i >= 0)
      {
        points.col(v) = x.segment<3>(3 * i);
      }
      else
      {
        const Vec3& p = this->Positions[t[v]];
        points.col(v) = Eigen::Vector3d(p[0], p[1], p[2]);
      }
    }
    return points * this->Shapes[k];
  }

  const std::vector<Vec3>& Positions; ///< the fixed vertices' positions are read from here
  const double Lambda;
  std::vector<Id> FreeIndex; ///< per point: its index among the free vertices, -1 when fixed
  std::vector<Id> FreeVertices;
  std::vector<Tet> Tets;     ///< the tets with a free vertex
  std::vector<Eigen::Matrix<double, 4, 3>> Shapes;
  std::vector<double> Weights; ///< reference volumes, summing to 1
};

/// The tets around each vertex (CSR), for growing regions.
struct VertexTets
{
  VertexTets(const std::vector<Tet>& tets, std::size_t points)
    : Offsets(points + 1, 0)
  {
    for (const Tet& t : tets)
    {
      for (Id v : t)
      {
        ++this->Offsets[v + 1];
      }
    }
    for (std::size_t v = 0; v < points; ++v)
    {
      this->Offsets[v + 1] += this->Offsets[v];
    }
    this->Tets.resize(this->Offsets.back());
    std::vector<Id> next(this->Offsets.begin(), this->Offsets.end() - 1);
    for (std::size_t k = 0; k < tets.size(); ++k)
    {
      for (Id v : tets[k])
      {
        this->Tets[next[v]++] = static_cast<Id>(k);
      }
    }
  }
  std::vector<Id> Offsets;
  std::vector<Id> Tets;
};

struct Region
{
  Id free = 0;        ///< free vertices in it
  bool whole = false; ///< it holds everything connected to the inverted tets: no larger region
};

/// Marks in `still` (a copy of `fixed`) every free vertex farther than `rings` rings from the
/// inverted tets as fixed too.
Region freeRegion(const std::vector<Tet>& tets,
  const VertexTets& star,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  int rings,
  std::vector<char>& still)
{
  std::vector<int> depth(positions.size(), -1);
  std::vector<Id> front;
  for (const Tet& t : tets)
  {
    if (orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0)
    {
      for (Id v : t)
      {
        if (depth[v] < 0)
        {
          depth[v] = 0;
          front.push_back(v);
        }
      }
    }
  }
  int ring = 1;
  for (; ring <= rings && !front.empty(); ++ring)
  {
    std::vector<Id> next;
    for (Id v : front)
    {
      for (Id k = star.Offsets[v]; k < star.Offsets[v + 1]; ++k)
      {
        for (Id u : tets[star.Tets[k]])
        {
          if (depth[u] < 0)
          {
            depth[u] = ring;
            next.push_back(u);
          }
        }
      }
    }
    front.swap(next);
  }
  Region region;
  region.whole = front.empty();
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    still[v] = fixed[v] || depth[v] < 0;
    region.free += still[v] ? 0 : 1;
  }
  return region;
}

struct Schedule
{
  int iterations = 0;
  int innerIterations = 0;
  double eps = 0;
  double minDeterminant = 0;
  bool aborted = false;
};

/// The paper's algorithm on `energy` from x: L-BFGS runs under the eps schedule (see the header).
Schedule runSchedule(UntanglingEnergy& energy, Eigen::VectorXd& x, const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  Schedule run;
  run.minDeterminant = energy.minDeterminant(x);
  energy.Eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(run.minDeterminant, 0.0), 2));
  Eigen::VectorXd gradient(x.size());
  const EnergyAndGradient evaluate = [&energy](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return energy(y, g); };
  LbfgsOptions lbfgs;
  lbfgs.maxIterations = options.maxInnerIterations;
  while (run.iterations < options.maxOuterIterations)
  {
    ++run.iterations;
    // E_prev: the energy before this run at this eps, so that sigma is this run's decrease.
    const double previous = energy(x, gradient);
    run.innerIterations += minimizeLbfgs(evaluate, x, lbfgs).iterations;
    run.minDeterminant = energy.minDeterminant(x);
    const double e = energy(x, gradient);
    // Shrink eps in step with the energy's relative decrease.
    const double sigma = std::max(1.0 - e / previous, 0.1);
    const double mu = (1.0 - sigma) * chi(run.minDeterminant, energy.Eps);
    energy.Eps = run.minDeterminant < mu ? 2.0 * std::sqrt(mu * (mu - run.minDeterminant)) : 1e-10;
    if (!progress(static_cast<double>(run.iterations) / options.maxOuterIterations))
    {
      run.aborted = true;
      break;
    }
    const bool converged = std::abs(previous - e) / e < options.energyTolerance;
    // Without polishing, a foldover-free map in the barrier regime (eps at its floor) is done.
    if (run.minDeterminant > 0 && (converged || (!options.polish && energy.Eps <= 1e-10)))
    {
      break;
    }
  }
  run.eps = energy.Eps;
  return run;
}
} // namespace

UntanglingReport untangle(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  const Stopwatch watch;
  UntanglingReport report;
  report.error = checkInput(tets, reference, positions, fixed);
  if (!report.error.empty())
  {
    return report;
  }
  for (const Tet& t : tets)
  {
    const bool isInverted = orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0;
    report.invertedBefore += isInverted ? 1 : 0;
    report.invertedFixed += (isInverted && fixed[t[0]] && fixed[t[1]] && fixed[t[2]] && fixed[t[3]]) ? 1 : 0;
  }
  report.invertedAfter = report.invertedBefore;
  const VertexTets star(tets, positions.size());
  // Regions of `rings`, 2 `rings`, 4 `rings`, ... rings around the inverted tets, up to the whole
  // map (rings <= 0: the whole map at once). Bounded: the rings double until the region holds
  // everything connected to the inverted tets, at most log2(number of points) + 1 stages.
  int rings = options.rings;
  for (int stage = 0; report.invertedAfter > report.invertedFixed; ++stage)
  {
    std::vector<char> still = fixed;
    Region region;
    if (rings > 0 && rings < static_cast<int>(positions.size()))
    {
      region = freeRegion(tets, star, positions, fixed, rings, still);
    }
    else
    {
      region.free = static_cast<Id>(std::count(fixed.begin(), fixed.end(), 0));
      region.whole = true;
    }
    UntanglingEnergy energy(tets, reference, positions, still, options.lambda);
    if (!energy.hasFreeVertices())
    {
      break;
    }
    // Stage s reports over [1 - 2^-s, 1 - 2^-(s+1)]: monotone whatever the number of stages.
    const ProgressCallback stageProgress = [&](double fraction) {
      return !progress || progress(1.0 - std::ldexp(1.0, -stage) + std::ldexp(fraction, -(stage + 1)));
    };
    Eigen::VectorXd x = energy.coordinates();
    const Schedule run = runSchedule(energy, x, options, stageProgress);
    ++report.regions;
    report.iterations += run.iterations;
    report.innerIterations += run.innerIterations;
    report.finalEps = run.eps;
    report.minDeterminant = run.minDeterminant;
    report.movedVertices = region.free;
    report.rings = region.whole ? 0 : rings;
    if (run.aborted)
    {
      report.error = "aborted";
      break;
    }
    // Keep the stage's result only when it has fewer inverted tets (never worse than the input).
    std::vector<Vec3> result = positions;
    energy.scatter(x, result);
    const Id after = countInverted(tets, result);
    if (after < report.invertedAfter)
    {
      positions.swap(result);
      report.invertedAfter = after;
    }
    if (region.whole)
    {
      break;
    }
    rings *= 2;
  }
  report.seconds = watch.seconds();
  return report;
}

double untanglingEnergy(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  double eps,
  double lambda,
  std::vector<Vec3>* gradient)
{
  UntanglingEnergy energy(tets, reference, positions, fixed, lambda);
  energy.Eps = eps;
  const Eigen::VectorXd x = energy.coordinates();
  Eigen::VectorXd g(x.size());
  const double value = energy(x, g);
  if (gradient)
  {
    gradient->assign(positions.size(), { 0, 0, 0 });
    energy.scatter(g, *gradient);
  }
  return value;
}

UntanglingReport untangle(const TetMesh& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const UntanglingOptions& options,
  const ProgressCallback& progress)
{
  return untangle(reference.tets(), reference.points(), positions, fixed, options, progress);
}
} // namespace crossvol
