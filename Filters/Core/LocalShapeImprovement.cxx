// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LocalShapeImprovement.h"

#include "ExactPredicates.h"
#include "IndependentPoints.h"
#include "MachineThreads.h"
#include "Stopwatch.h"
#include "TetStars.h"
#include "UntanglingEnergy.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol
{
namespace
{
Eigen::Vector3d vectorOf(const Vec3& p)
{
  return { p[0], p[1], p[2] };
}

/// A tet's reference shape: J = sum_k p_k N.row(k), and its weight (reference volume).
struct TetShape
{
  Eigen::Matrix<double, 4, 3> n;
  double weight = 0;
};

std::vector<TetShape> shapesOf(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  double scale)
{
  std::vector<TetShape> shapes(tets.size());
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    const Tet& t = tets[k];
    Eigen::Matrix3d edges;
    for (int i = 0; i < 3; ++i)
    {
      edges.col(i) = scale * (vectorOf(reference[t[i + 1]]) - vectorOf(reference[t[0]]));
    }
    shapes[k].n = jacobianShape(edges);
    shapes[k].weight = edges.determinant() / 6.0;
  }
  return shapes;
}

/// The star energy of one vertex as a function of its position, the rest of the map held.
class StarEnergy
{
public:
  StarEnergy(const std::vector<Tet>& tets,
    const std::vector<TetShape>& shapes,
    const TetStars& star,
    const std::vector<Vec3>& positions,
    double lambda)
    : Tets(tets)
    , Shapes(shapes)
    , Star(star)
    , Positions(positions)
    , Lambda(lambda)
  {
  }

  /// f of tet k in the current positions.
  double tetValue(Id k) const
  {
    Eigen::Matrix3d dj;
    const Eigen::Matrix3d j = this->jacobian(k, -1, Eigen::Vector3d::Zero());
    return j.determinant() > 0 ? tetEnergy(j, 0.0, this->Lambda, dj)
                               : std::numeric_limits<double>::infinity();
  }

  /// One star tet of a visited point v, as a function of v's offset `delta` from where the
  /// visit started (J = J0 + delta n^T): D = d0 + gradD . delta exactly (a rank-one update),
  /// s = s0 + 2 b . delta + nn |delta|^2 with b = J0 n. Why: the visit's Newton steps and line
  /// search evaluate the star five to ten times, and recomputing each J from the positions
  /// (and its determinant twice, and its cofactors) was most of the pass's time (perf).
  struct StarTerm
  {
    double weight, d0, s0, nn;
    Eigen::Vector3d gradD, b;
  };

  /// v's star at its current position, as StarTerms (into `terms`).
  void prepare(Id v, std::vector<StarTerm>& terms) const
  {
    terms.clear();
    const Eigen::Vector3d x = vectorOf(this->Positions[v]);
    for (Id i = this->Star.Offsets[v]; i < this->Star.Offsets[v + 1]; ++i)
    {
      const Id k = this->Star.Tets[i];
      const Eigen::Matrix3d j = this->jacobian(k, v, x);
      const TetShape& shape = this->Shapes[k];
      const int local = static_cast<int>(
        std::find(this->Tets[k].begin(), this->Tets[k].end(), v) - this->Tets[k].begin());
      const BarrierInvariants at = barrierInvariantsOf(j, shape.n.row(local).transpose());
      // b = J0 n is half of grad s (halving is exact in floating point).
      terms.push_back({ shape.weight, at.d, at.s, at.nn, at.gradD, 0.5 * at.gradS });
    }
  }

  /// The weighted energy of the star in `terms` with its point moved by delta, +inf when a star
  /// tet is not positive, with its gradient and Hessian with respect to delta (per tet by
  /// barrierEnergyOfInvariants, UntanglingEnergy.h).
  double operator()(const std::vector<StarTerm>& terms,
    const Eigen::Vector3d& delta,
    Eigen::Vector3d& gradient,
    Eigen::Matrix3d& hessian) const
  {
    double energy = 0;
    gradient.setZero();
    hessian.setZero();
    const double deltaSquared = delta.squaredNorm();
    for (const StarTerm& term : terms)
    {
      const double d = term.d0 + term.gradD.dot(delta);
      if (!(d > 0))
      {
        return std::numeric_limits<double>::infinity();
      }
      const double s = term.s0 + 2.0 * term.b.dot(delta) + term.nn * deltaSquared;
      Eigen::Vector3d g;
      Eigen::Matrix3d h;
      energy +=
        term.weight *
        barrierEnergyOfInvariants(
          { d, s, term.nn, 2.0 * (term.b + term.nn * delta), term.gradD }, this->Lambda, g, h);
      gradient += term.weight * g;
      hessian += term.weight * h;
    }
    return energy;
  }

  Eigen::Vector3d position(Id v) const { return vectorOf(this->Positions[v]); }

  bool starIsPositive(Id v, const Eigen::Vector3d& x) const
  {
    const Vec3 at{ x[0], x[1], x[2] };
    for (Id i = this->Star.Offsets[v]; i < this->Star.Offsets[v + 1]; ++i)
    {
      const Tet& t = this->Tets[this->Star.Tets[i]];
      const auto p = [&](int k) -> const Vec3& { return t[k] == v ? at : this->Positions[t[k]]; };
      if (orientation(p(0), p(1), p(2), p(3)) <= 0)
      {
        return false;
      }
    }
    return true;
  }

private:
  /// J of tet k, with point v (when a vertex of it) at x.
  Eigen::Matrix3d jacobian(Id k, Id v, const Eigen::Vector3d& x) const
  {
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 4; ++i)
    {
      const Id u = this->Tets[k][i];
      j += (u == v ? x : vectorOf(this->Positions[u])) * this->Shapes[k].n.row(i);
    }
    return j;
  }

  const std::vector<Tet>& Tets;
  const std::vector<TetShape>& Shapes;
  const TetStars& Star;
  const std::vector<Vec3>& Positions;
  const double Lambda;
};

/// A descent direction from the Hessian made positive definite (identity added), or the
/// negative gradient when that fails.
Eigen::Vector3d newtonDirection(const Eigen::Matrix3d& hessian, const Eigen::Vector3d& gradient)
{
  const double size = std::max(hessian.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  double shift = 0;
  for (int attempt = 0; attempt < 20; ++attempt)
  {
    const Eigen::LLT<Eigen::Matrix3d> llt(hessian + shift * Eigen::Matrix3d::Identity());
    if (llt.info() == Eigen::Success)
    {
      return -llt.solve(gradient);
    }
    shift = shift == 0 ? 1e-8 * size : 10 * shift;
  }
  return -gradient;
}

struct Visit
{
  Eigen::Vector3d position;
  double before = 0, after = 0;
};

/// Newton steps on v's star energy from its current position (see the header).
Visit visit(const StarEnergy& energy, Id v, const LocalShapeOptions& options)
{
  // Per thread: the star's terms, reused from visit to visit (allocated once per thread, and
  // the worker threads live for one colour class).
  thread_local std::vector<StarEnergy::StarTerm> terms;
  energy.prepare(v, terms);
  Visit result;
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  result.before = energy(terms, delta, gradient, hessian);
  result.after = result.before;
  result.position = energy.position(v);
  if (!std::isfinite(result.before))
  {
    return result;
  }
  for (int step = 0; step < options.newtonSteps; ++step)
  {
    const Eigen::Vector3d direction = newtonDirection(hessian, gradient);
    const double slope = direction.dot(gradient);
    if (!(slope < 0))
    {
      break;
    }
    bool stepped = false;
    double t = 1.0;
    for (int k = 0; k < options.lineSearchSteps && !stepped; ++k, t *= 0.5)
    {
      const Eigen::Vector3d trial = delta + t * direction;
      Eigen::Vector3d trialGradient;
      Eigen::Matrix3d trialHessian;
      const double e = energy(terms, trial, trialGradient, trialHessian);
      if (std::isfinite(e) && e <= result.after + 1e-4 * t * slope)
      {
        delta = trial;
        result.after = e;
        gradient = trialGradient;
        hessian = trialHessian;
        stepped = true;
      }
    }
    if (!stepped)
    {
      break;
    }
  }
  result.position = energy.position(v) + delta;
  return result;
}
} // namespace

LocalShapeReport improveShapeLocally(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const LocalShapeOptions& options,
  const ProgressCallback& progress)
{
  const Stopwatch watch;
  LocalShapeReport report;
  // Sizes, tet points, positive reference tets and finite positions, as untangle checks them.
  report.error = checkUntanglingInput(tets, reference, positions, freedomOfFlags(fixed));
  if (!report.error.empty())
  {
    return report;
  }
  Id inverted = 0;
  for (const Tet& t : tets)
  {
    inverted +=
      orientation(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]) <= 0 ? 1 : 0;
  }
  if (inverted > 0)
  {
    report.error = "the map has " + std::to_string(inverted) + " inverted tets: untangle it first";
    return report;
  }
  const std::vector<TetShape> shapes =
    shapesOf(tets, reference, referenceScale(tets, reference, positions));
  const TetStars star(tets, positions.size());
  const StarEnergy energy(tets, shapes, star, positions, options.lambda);
  // Each tet's f, kept up to date: after a sweep only the tets of the points it moved are
  // evaluated again (evaluating every tet before each sweep was a sixth of the pass's time, on
  // one thread).
  std::vector<double> tetValues(tets.size());
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    tetValues[k] = energy.tetValue(static_cast<Id>(k));
  }
  std::vector<char> movedPoint(positions.size(), 0), changedTet(tets.size(), 0);
  const auto updateValuesAround = [&](const std::vector<Id>& points)
  {
    std::vector<Id> changed;
    for (Id v : points)
    {
      if (!movedPoint[v])
      {
        continue;
      }
      movedPoint[v] = 0;
      for (Id i = star.Offsets[v]; i < star.Offsets[v + 1]; ++i)
      {
        const Id k = star.Tets[i];
        if (!changedTet[k])
        {
          changedTet[k] = 1;
          changed.push_back(k);
        }
      }
    }
    for (Id k : changed)
    {
      changedTet[k] = 0;
      tetValues[k] = energy.tetValue(k);
    }
  };
  // The worst tets and their movable vertices, found again before each sweep.
  std::vector<char> active(positions.size(), 0);
  const auto findPoor = [&](double& worst)
  {
    Id poor = 0;
    worst = 0;
    std::fill(active.begin(), active.end(), 0);
    for (std::size_t k = 0; k < tets.size(); ++k)
    {
      const double f = tetValues[k];
      worst = std::max(worst, f);
      if (f > options.poorEnergy)
      {
        ++poor;
        for (Id v : tets[k])
        {
          active[v] = !fixed[v];
        }
      }
    }
    return poor;
  };
  report.poorBefore = findPoor(report.worstBefore);
  report.poorAfter = report.poorBefore;
  report.worstAfter = report.worstBefore;
  const std::size_t threads = threadsToUse(options.threads);
  std::vector<int> colour(positions.size(), -1);
  // Per point: its last visit moved it by no significant amount, and no point of its star has
  // moved significantly since (see the header).
  std::vector<char> settled(positions.size(), 0);
  while (report.sweeps < options.maxSweeps && report.poorAfter > 0)
  {
    ++report.sweeps;
    std::vector<Id> sweepPoints;
    for (std::size_t v = 0; v < positions.size(); ++v)
    {
      if (active[v])
      {
        sweepPoints.push_back(static_cast<Id>(v));
      }
    }
    // One colour class after the other, its points in parallel (see independentClasses).
    Id significant = 0;
    for (const std::vector<Id>& group : independentClasses(sweepPoints, tets, star, colour))
    {
      const auto visitOne = [&](Id v) -> std::pair<Id, Id>
      {
        if (settled[v])
        {
          return { 0, 1 }; // skipped (see the header)
        }
        const Visit moved = visit(energy, v, options);
        if (!(moved.after < moved.before && energy.starIsPositive(v, moved.position)))
        {
          settled[v] = 1;
          return { 0, 0 };
        }
        positions[v] = { moved.position[0], moved.position[1], moved.position[2] };
        movedPoint[v] = 1; // its own flag: no other thread writes it
        settled[v] = moved.after < (1.0 - options.tolerance) * moved.before ? 0 : 1;
        return { 1, 0 };
      };
      const std::pair<Id, Id> counts = forEachPoint(group, threads, visitOne);
      report.moves += counts.first;
      report.skipped += counts.second;
      // A significant move unsettles the points of its star, after the class (points of one
      // class share such points, so not in parallel; no other point of the class is among them).
      for (Id v : group)
      {
        if (!settled[v])
        {
          ++significant;
          for (Id i = star.Offsets[v]; i < star.Offsets[v + 1]; ++i)
          {
            for (Id u : tets[star.Tets[i]])
            {
              settled[u] = 0;
            }
          }
        }
      }
    }
    updateValuesAround(sweepPoints);
    report.poorAfter = findPoor(report.worstAfter);
    if (progress && !progress(static_cast<double>(report.sweeps) / options.maxSweeps))
    {
      report.aborted = true;
      break;
    }
    if (significant == 0)
    {
      break;
    }
  }
  report.seconds = watch.seconds();
  return report;
}
} // namespace crossvol
