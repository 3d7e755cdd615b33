// SPDX-License-Identifier: AGPL-3.0-or-later
#include "UntanglingEnergy.h"

#include "ExactPredicates.h"
#include "MachineThreads.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossvol
{
double chi(double d, double eps)
{
  return 0.5 * (d + std::sqrt(eps * eps + d * d));
}

Eigen::Matrix<double, 4, 3> jacobianShape(const Eigen::Matrix3d& edges)
{
  // J = sum_k p_k N_k^T: rows 1..3 of N are the rows of edges^-1, row 0 minus their sum.
  const Eigen::Matrix3d inverse = edges.inverse();
  Eigen::Matrix<double, 4, 3> shape;
  shape.row(0) = -inverse.colwise().sum();
  shape.bottomRows<3>() = inverse;
  return shape;
}

double referenceScale(const std::vector<Tet>& tets, const std::vector<Vec3>& reference, const std::vector<Vec3>& positions)
{
  double referenceVolume = 0, currentVolume = 0;
  for (const Tet& t : tets)
  {
    referenceVolume += signedVolume(reference[t[0]], reference[t[1]], reference[t[2]], reference[t[3]]);
    currentVolume += signedVolume(positions[t[0]], positions[t[1]], positions[t[2]], positions[t[3]]);
  }
  // The reference solid at the current solid's volume (see Untangling.h).
  const double scale = std::cbrt(std::abs(currentVolume) / referenceVolume);
  return scale > 0 && std::isfinite(scale) ? scale : 1.0;
}

namespace
{
/// A regular tet's edges from its first vertex (columns), positively oriented, of unit volume.
Eigen::Matrix3d regularEdges()
{
  Eigen::Matrix3d edges;
  edges.col(0) = Eigen::Vector3d(1, 0, 0);
  edges.col(1) = Eigen::Vector3d(0.5, std::sqrt(3.0) / 2, 0);
  edges.col(2) = Eigen::Vector3d(0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0));
  return edges / std::cbrt(edges.determinant() / 6.0);
}

/// The orthogonal projector onto a sliding point's line or plane.
Eigen::Matrix3d projectorOf(const PointFreedom& freedom)
{
  const Eigen::Vector3d a(freedom.axis[0], freedom.axis[1], freedom.axis[2]);
  const Eigen::Matrix3d along = a * a.transpose() / a.squaredNorm();
  return freedom.kind == PointFreedom::Line ? along : Eigen::Matrix3d(Eigen::Matrix3d::Identity() - along);
}
} // namespace

UntanglingEnergy::UntanglingEnergy(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  double lambda,
  double scale,
  ReferenceShapes shapes)
  : UntanglingEnergy(tets, reference, positions, freedomOfFlags(fixed), lambda, scale, shapes)
{
}

UntanglingEnergy::UntanglingEnergy(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom,
  double lambda,
  double scale,
  ReferenceShapes shapes)
  : Positions(positions)
  , Lambda(lambda)
{
  this->FreeIndex.assign(positions.size(), -1);
  std::vector<char> fixed(positions.size(), 0);
  for (std::size_t v = 0; v < positions.size(); ++v)
  {
    fixed[v] = freedom[v].kind == PointFreedom::Fixed;
    if (!fixed[v])
    {
      const Id index = static_cast<Id>(this->FreeVertices.size());
      this->FreeIndex[v] = index;
      this->FreeVertices.push_back(static_cast<Id>(v));
      if (freedom[v].kind != PointFreedom::Free)
      {
        this->Projectors.emplace_back(index, projectorOf(freedom[v]));
      }
    }
  }
  scale = scale > 0 ? scale : referenceScale(tets, reference, positions);
  double weightSum = 0;
  double meanVolume = 0;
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
    const double ownVolume = edges.determinant() / 6.0;
    if (shapes == ReferenceShapes::Regular)
    {
      edges = regularEdges(); // unit volume: scaled to the mean volume below
    }
    this->Tets.push_back(t);
    this->Shapes.push_back(jacobianShape(edges));
    this->Weights.push_back(shapes == ReferenceShapes::Regular ? 1.0 : ownVolume);
    weightSum += this->Weights.back();
    meanVolume += ownVolume;
  }
  if (shapes == ReferenceShapes::Regular && !this->Shapes.empty())
  {
    // Regular tets of the mean (scaled) reference volume: J scales as 1 / edge length.
    meanVolume /= static_cast<double>(this->Shapes.size());
    for (auto& shape : this->Shapes)
    {
      shape /= std::cbrt(meanVolume);
    }
  }
  for (double& w : this->Weights)
  {
    w /= weightSum;
  }
}

Eigen::VectorXd UntanglingEnergy::coordinates() const
{
  Eigen::VectorXd x(3 * this->FreeVertices.size());
  for (std::size_t i = 0; i < this->FreeVertices.size(); ++i)
  {
    const Vec3& p = this->Positions[this->FreeVertices[i]];
    x.segment<3>(3 * i) = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  return x;
}

void UntanglingEnergy::scatter(const Eigen::VectorXd& x, std::vector<Vec3>& positions) const
{
  for (std::size_t i = 0; i < this->FreeVertices.size(); ++i)
  {
    positions[this->FreeVertices[i]] = { x[3 * i], x[3 * i + 1], x[3 * i + 2] };
  }
  // Back onto the line or plane through the start (the optimizer's steps lie in it, up to
  // rounding).
  for (const auto& [i, projector] : this->Projectors)
  {
    const Vec3& start = this->Positions[this->FreeVertices[i]];
    const Eigen::Vector3d p0(start[0], start[1], start[2]);
    const Eigen::Vector3d p = p0 + projector * (x.segment<3>(3 * i) - p0);
    positions[this->FreeVertices[i]] = { p[0], p[1], p[2] };
  }
}

double UntanglingEnergy::minDeterminant(const Eigen::VectorXd& x, Id* nonPositive) const
{
  double smallest = std::numeric_limits<double>::infinity();
  Id count = 0;
  for (std::size_t k = 0; k < this->Tets.size(); ++k)
  {
    const double d = this->jacobian(k, x).determinant();
    smallest = std::min(smallest, d);
    count += d <= 0 ? 1 : 0;
  }
  if (nonPositive)
  {
    *nonPositive = count;
  }
  return smallest;
}

double tetEnergy(const Eigen::Matrix3d& j, double eps, double lambda, Eigen::Matrix3d& dj)
{
  const double d = j.determinant();
  // Cofactor matrix = d(det J)/dJ, column i = J.col(i+1) x J.col(i+2); valid at d = 0 too.
  Eigen::Matrix3d cofactor;
  for (int i = 0; i < 3; ++i)
  {
    cofactor.col(i) = j.col((i + 1) % 3).cross(j.col((i + 2) % 3));
  }
  const double c = chi(d, eps);
  const double dc = c / std::sqrt(eps * eps + d * d); // chi'(d)
  const double frobenius = j.squaredNorm();
  const double c23 = std::cbrt(c * c);
  const double shape = frobenius / c23;
  const double volume = (d * d + 1.0) / c;
  dj = (2.0 / c23) * j +
       (-(2.0 / 3.0) * shape * dc / c + lambda * (2.0 * d - volume * dc) / c) * cofactor;
  return shape + lambda * volume;
}

double barrierEnergyOfVertex(const Eigen::Matrix3d& j,
  const Eigen::Vector3d& n,
  double lambda,
  Eigen::Vector3d& gradient,
  Eigen::Matrix3d& hessian)
{
  return barrierEnergyOfInvariants(barrierInvariantsOf(j, n), lambda, gradient, hessian);
}

BarrierInvariants barrierInvariantsOf(const Eigen::Matrix3d& j, const Eigen::Vector3d& n)
{
  Eigen::Matrix3d cofactor;
  for (int c = 0; c < 3; ++c)
  {
    cofactor.col(c) = j.col((c + 1) % 3).cross(j.col((c + 2) % 3));
  }
  return { j.determinant(), j.squaredNorm(), n.squaredNorm(), 2.0 * j * n, cofactor * n };
}

double barrierEnergyOfInvariants(const BarrierInvariants& at,
  double lambda,
  Eigen::Vector3d& gradient,
  Eigen::Matrix3d& hessian)
{
  const double d = at.d, s = at.s;
  const Eigen::Vector3d& gradS = at.gradS;
  const Eigen::Vector3d& gradD = at.gradD;
  if (!(d > 0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double d23 = std::cbrt(d * d);
  gradient = gradS / d23 + (-(2.0 / 3.0) * s / (d23 * d) + lambda * (1.0 - 1.0 / (d * d))) * gradD;
  const Eigen::Matrix3d mixed = gradS * gradD.transpose();
  hessian =
    (2.0 * at.nn / d23) * Eigen::Matrix3d::Identity() -
    (2.0 / 3.0) / (d23 * d) * (mixed + mixed.transpose()) +
    ((10.0 / 9.0) * s / (d23 * d * d) + 2.0 * lambda / (d * d * d)) * gradD * gradD.transpose();
  return s / d23 + lambda * (d + 1.0 / d);
}

double UntanglingEnergy::tetTerm(std::size_t k,
  const Eigen::VectorXd& x,
  Eigen::Matrix<double, 3, 4>& perVertex) const
{
  Eigen::Matrix3d dj;
  const double f = tetEnergy(this->jacobian(k, x), this->Eps, this->Lambda, dj);
  // dE/dp_v = dj N_v for each vertex v of the tet.
  perVertex = this->Weights[k] * dj * this->Shapes[k].transpose();
  return this->Weights[k] * f;
}

double UntanglingEnergy::operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const
{
  // The tets in fixed blocks: each block's energy and per-tet gradients are computed on any
  // thread, then summed in block and tet order, so the result does not depend on the number of
  // threads (bit for bit). The per-tet terms are where the time goes (a cube root per tet).
  const std::size_t tets = this->Tets.size();
  const std::size_t blocks = (tets + EnergyBlock - 1) / EnergyBlock;
  std::vector<double> blockEnergy(blocks, 0.0);
  this->TetGradients.resize(tets);
  const auto runBlocks = [&](std::size_t first, std::size_t step) {
    for (std::size_t b = first; b < blocks; b += step)
    {
      double sum = 0;
      for (std::size_t k = b * EnergyBlock; k < std::min(tets, (b + 1) * EnergyBlock); ++k)
      {
        sum += this->tetTerm(k, x, this->TetGradients[k]);
      }
      blockEnergy[b] = sum;
    }
  };
  runInParts(std::min(blocks, this->threadCount()), runBlocks);
  double energy = 0;
  for (double e : blockEnergy)
  {
    energy += e;
  }
  gradient.setZero();
  for (std::size_t k = 0; k < tets; ++k)
  {
    const Tet& t = this->Tets[k];
    for (int v = 0; v < 4; ++v)
    {
      const Id i = this->FreeIndex[t[v]];
      if (i >= 0)
      {
        gradient.segment<3>(3 * i) += this->TetGradients[k].col(v);
      }
    }
  }
  // A sliding vertex moves only along its line or plane: L-BFGS directions are combinations of
  // gradients and steps, so they stay there too.
  for (const auto& [i, projector] : this->Projectors)
  {
    gradient.segment<3>(3 * i) = projector * gradient.segment<3>(3 * i);
  }
  return energy;
}

std::size_t UntanglingEnergy::threadCount() const
{
  return threadsToUse(this->Threads);
}

Eigen::Matrix3d UntanglingEnergy::jacobian(std::size_t k, const Eigen::VectorXd& x) const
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
} // namespace crossvol
