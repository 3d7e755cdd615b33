// SPDX-License-Identifier: AGPL-3.0-or-later
// The energy that crossvol::untangle minimizes (Untangling.h): Garanzha et al.'s f_eps per tet,
// averaged with reference-volume weights, as a function of the free vertices' coordinates, with
// its gradient. On its own so that the energy can be checked against its derivative.
#pragma once

#include "Types.h"
#include "Untangling.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace crossvol
{
/// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2: positive for every D once eps > 0.
double chi(double d, double eps);

/// N of a tet whose reference edges from its first vertex are the columns of `edges`: its
/// Jacobian is J = sum_k p_k N.row(k) over its current vertex positions p_k.
Eigen::Matrix<double, 4, 3> jacobianShape(const Eigen::Matrix3d& edges);

/// f_eps(J) of Untangling.h for one tet (unweighted), and its derivative dF/dJ into `dj`.
double tetEnergy(const Eigen::Matrix3d& j, double eps, double lambda, Eigen::Matrix3d& dj);

/// f_0 (eps = 0, the barrier regime) of one positive tet as a function of the position x of one
/// of its vertices, J = J0 + x n^T (n: that vertex's row of the tet's shape): its value, and its
/// gradient and Hessian in x in closed form. s = |J|^2 has gradient 2 J n and Hessian 2 |n|^2 I;
/// D = det J is affine in x with gradient cof(J) n. For f = s D^(-2/3) + lambda (D + 1 / D):
///   grad f = D^(-2/3) grad s - 2/3 s D^(-5/3) grad D + lambda (1 - D^-2) grad D,
///   Hess f = 2 |n|^2 D^(-2/3) I - 2/3 D^(-5/3) (grad s grad D^T + grad D grad s^T)
///            + (10/9 s D^(-8/3) + 2 lambda D^-3) grad D grad D^T.
/// The local shape sweeps' Newton steps use it (LocalShapeImprovement.h) through
/// barrierEnergyOfInvariants. +inf when det J is not positive (gradient and Hessian then unset).
double barrierEnergyOfVertex(const Eigen::Matrix3d& j,
  const Eigen::Vector3d& n,
  double lambda,
  Eigen::Vector3d& gradient,
  Eigen::Matrix3d& hessian);

/// What f_0 of a vertex's tet depends on at x: D = det J, s = |J|^2, their gradients in x and
/// |n|^2 (a caller that keeps D and s as affine and quadratic functions of x evaluates these;
/// barrierEnergyOfVertex computes them from J).
struct BarrierInvariants
{
  double d, s, nn;
  Eigen::Vector3d gradS, gradD;
};

/// The invariants of one tet at its current J, for the vertex whose row of the shape is n.
BarrierInvariants barrierInvariantsOf(const Eigen::Matrix3d& j, const Eigen::Vector3d& n);

/// barrierEnergyOfVertex from the invariants; +inf when d is not positive (gradient and Hessian
/// then unset).
double barrierEnergyOfInvariants(const BarrierInvariants& at,
  double lambda,
  Eigen::Vector3d& gradient,
  Eigen::Matrix3d& hessian);

/// The factor that scales the reference solid `tets` on `reference` to the volume of the current
/// one on `positions` (Untangling.h); 1 when that is no positive finite number.
double referenceScale(const std::vector<Tet>& tets, const std::vector<Vec3>& reference, const std::vector<Vec3>& positions);

/// Each tet's reference shape: its own in the reference positions (scaled by `scale`, weighted by
/// its volume), or a regular tet of the mean such volume (equal weights), which ignores the
/// reference mesh's slivers (see Untangling.h).
enum class ReferenceShapes
{
  Model,
  Regular
};

/// The untangling energy of the tets with a free vertex, as a function of the free vertices'
/// coordinates (x = 3 per free vertex, in the order of their ids). Reference tets are scaled by
/// `scale`, by default referenceScale of these tets (see Untangling.h); a part of a map passes its
/// whole map's.
class UntanglingEnergy
{
public:
  UntanglingEnergy(const std::vector<Tet>& tets,
    const std::vector<Vec3>& reference,
    const std::vector<Vec3>& positions,
    const std::vector<char>& fixed,
    double lambda,
    double scale = 0,
    ReferenceShapes shapes = ReferenceShapes::Model);
  /// The same with each point's freedom (Untangling.h): sliding points are free vertices whose
  /// gradient is projected onto their line or plane.
  UntanglingEnergy(const std::vector<Tet>& tets,
    const std::vector<Vec3>& reference,
    const std::vector<Vec3>& positions,
    const std::vector<PointFreedom>& freedom,
    double lambda,
    double scale = 0,
    ReferenceShapes shapes = ReferenceShapes::Model);

  bool hasFreeVertices() const { return !this->FreeVertices.empty() && !this->Tets.empty(); }
  /// The free vertices' current coordinates.
  Eigen::VectorXd coordinates() const;
  /// Writes x into the free vertices of `positions`, each sliding one projected onto its line or
  /// plane through its position at construction.
  void scatter(const Eigen::VectorXd& x, std::vector<Vec3>& positions) const;
  /// Smallest det J at x over the tets with a free vertex.
  /// With `nonPositive`, also the count of those tets whose det J is <= 0 (floating point).
  double minDeterminant(const Eigen::VectorXd& x, Id* nonPositive = nullptr) const;
  /// The energy at x for Eps, its gradient into `gradient` (sized like x).
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const;

  double Eps = 0;
  /// Threads for operator() (0: the machine's, at most 8). The result is the same for any count.
  int Threads = 0;

private:
  static constexpr std::size_t EnergyBlock = 4096; ///< tets per block of operator()
  Eigen::Matrix3d jacobian(std::size_t k, const Eigen::VectorXd& x) const;
  /// Tet k's weighted energy, and its gradient per vertex into perVertex.
  double tetTerm(std::size_t k, const Eigen::VectorXd& x, Eigen::Matrix<double, 3, 4>& perVertex) const;
  std::size_t threadCount() const;

  const std::vector<Vec3>& Positions; ///< the fixed vertices' positions are read from here
  const double Lambda;
  std::vector<Id> FreeIndex; ///< per point: its index among the free vertices, -1 when fixed
  std::vector<Id> FreeVertices;
  /// The sliding free vertices: index among the free vertices, and the projector onto their
  /// line or plane.
  std::vector<std::pair<Id, Eigen::Matrix3d>> Projectors;
  std::vector<Tet> Tets;     ///< the tets with a free vertex
  std::vector<Eigen::Matrix<double, 4, 3>> Shapes; ///< J = sum_k p_k Shapes.row(k)
  std::vector<double> Weights; ///< reference volumes, summing to 1
  mutable std::vector<Eigen::Matrix<double, 3, 4>> TetGradients; ///< operator()'s scratch, per tet
};

/// The energy at (eps, lambda) for the map `positions`, and into `gradient` (when given) its
/// gradient per point, zero at fixed points: what untangle minimizes, for checks and diagnostics.
double untanglingEnergy(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  const std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  double eps,
  double lambda,
  std::vector<Vec3>* gradient = nullptr);
} // namespace crossvol
