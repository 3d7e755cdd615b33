// SPDX-License-Identifier: AGPL-3.0-or-later
// Local shape improvement of a foldover-free tet map (issue 5): sweeps over the movable vertices
// of the map's worst tets, each moved to the minimum of its star's untangling energy in the
// barrier regime (UntanglingEnergy.h's f with eps = 0: tr(J^T J) / D^(2/3) + lambda (D^2 + 1) / D)
// with the rest of the star held. What the local untangling sweeps (LocalUntangling.h) leave is
// valid but has slivers (their steps only maximize the smallest volume); this takes them out
// at the cost of a few Newton steps per vertex.
//
// Decisions:
// - Local, not global: measured on cube -> larger sphere (106,787 warped tets, valid after the
//   local untangling sweeps, L2 stretch 1.175 mean / 78.0 max), a global L-BFGS run on the same
//   energy over the 16,385 free points within 4 rings of the folds lowered the energy from 9.57
//   to 6.92 in 1,000 iterations (29.6 s) and the L2 stretch not at all (1.174 / 77.9): its steps
//   are throttled by the few slivers whose terms dominate the energy and its gradient. Per
//   vertex, a sliver's barrier is a 3-unknown problem that Newton solves in a few steps.
// - Worst tets: f > `poorEnergy` (default 10, twice f of an isometry, 3 + 2 lambda = 5). Each
//   sweep visits the movable vertices of those tets, in id order (Gauss-Seidel); a sweep's
//   worst tets are found again after the previous one (moving a vertex changes its neighbours'
//   tets).
// - Reference shapes: each tet's own in `reference`, scaled as Untangling.h does (the reference
//   solid at the current solid's volume), weighted by reference volume within a star.
// - Newton on the vertex's 3 coordinates with the exact Hessian (barrierEnergyOfVertex,
//   UntanglingEnergy.h: one vertex moves J by a rank-one term, so det J is affine in it and the
//   Hessian has a short closed form), made positive definite by adding a multiple of the
//   identity when it is not; Armijo backtracking with every star tet kept positive (floating
//   point) on the way. Each trial point's gradient and Hessian come with its energy. The
//   Hessian was first taken by forward differences of the gradient (three more star
//   evaluations per Newton step): measured on the eight's warp below (two threads) 20.6 s,
//   L2 1.1573 / 450; with the closed form 8.5 s, L2 1.1555 / 845 (the maximum is one source
//   sliver's, and it moves by chance between such variants).
// - Never worse, never invalid: a vertex's move is taken only when its star's energy falls and
//   every star tet is positive by the exact orientation (ExactPredicates.h); the map starts
//   foldover-free (a map with inverted tets is returned unchanged, with its count in the report).
// - 30 sweeps at most by default. Measured on the cube's warp above: the worst tet energy goes
//   164,833 -> 338 and the poor tets 25,631 -> 7,121 in 30 sweeps (5.0 s, L2 1.1420 / 30.2); 10
//   sweeps leave 9,400 poor tets (2.3 s, L2 1.1422 / 39.8). The mean hardly moves: the shape
//   sweeps take out slivers, the bulk of the warp stays the composed MVC maps'.
// - Parallel: a sweep's points fall into colour classes (greedy in id order) whose points share
//   no tet, and a class's points move at the same time on `threads` threads; each reads only its
//   own star, so the result is the same for any thread count (tested). The order is no longer
//   plain id order, which changes the result a little. Measured on the eight with 48 anchors
//   into its copy bent by 0.6 rad (the untangled warp, 273,848 tets, 193,049 poor): 39.2 s on
//   one thread, 20.6 s on this machine's two, L2 stretch 1.1573 / 450 (1.1585 / 734 in id order).
//   Also measured there: 10 sweeps 15.1 s for 1.193 mean; 2 Newton steps 20.7 s for 1.178;
//   poorEnergy 20 or 50: 1.196 / 1.249 (all in id order, on one thread, under load).
// - Settled points are skipped (2026-12-24): a point whose last visit lowered its star's energy
//   by less than `tolerance` (relative), or not at all, is not visited again until a point of
//   its star moves by more. Its visit would start from nearly the same star and find nearly
//   nothing. Measured on the hand with 21 anchors into its bent copy (the untangled warp,
//   426,122 tets, 164,537 poor): 30 sweeps 8.8 -> 7.2 s, poor tets after 70,071 -> 69,813, L2
//   stretch 1.05326 / 15,112 -> 1.05326 / 15,078.
// - A visit's star as functions of the point's offset delta (2026-12-24): each star tet's
//   J = J0 + delta n^T, so det J is affine in delta (a rank-one update) and |J|^2 quadratic;
//   their coefficients are computed once per visit and every evaluation of the Newton steps and
//   line search reads them (barrierEnergyOfInvariants, UntanglingEnergy.h), instead of
//   rebuilding each J from the positions. And each tet's f is kept, so that a sweep's worst
//   tets are found again from the tets of the points it moved instead of from all (on one
//   thread). Measured on the MVC warp of the hand with 21 anchors into its bent copy (503k
//   tets, 164,310 poor, two threads): 30 sweeps 7.09 -> 6.40 s with the kept values (the same
//   warp bit for bit), -> 3.72 s with the affine star as well (poor tets after 69,040 -> 69,012,
//   L2 stretch mean 1.053344 -> 1.053343: rounding); the eight with 48 anchors into its copy
//   bent by 0.6 rad (213k tets) 4.55 -> 2.68 s, L2 mean 1.16332 -> 1.16356.
// - Bounded: `maxSweeps` sweeps, `newtonSteps` steps per visit, `lineSearchSteps` halvings per
// step;
//   a sweep that lowers no star's energy by more than `tolerance` (relative) ends the sweeps.
#pragma once

#include "Untangling.h"

#include <string>
#include <vector>

namespace crossvol
{
struct LocalShapeOptions
{
  double lambda = 1.0;
  double poorEnergy = 10.0; ///< tets with f above this are improved (f = 5 for an isometry)
  int maxSweeps = 30;
  int newtonSteps = 4;
  int lineSearchSteps = 30;
  double tolerance =
    1e-3; ///< a move that lowers its star's energy by less (relative) does not count
  int threads = 0; ///< threads per colour class (0: the machine's, at most 8; see above)
};

struct LocalShapeReport
{
  std::string error; ///< non-empty: bad input or an inverted input tet (nothing moved)
  Id poorBefore = 0; ///< tets with f > poorEnergy in the input
  Id poorAfter = 0;
  double worstBefore = 0; ///< largest f over the tets
  double worstAfter = 0;
  int sweeps = 0;
  Id moves = 0;         ///< vertex moves taken
  Id skipped = 0;       ///< visits skipped because the point was settled (see above)
  bool aborted = false; ///< the progress callback asked to stop (the moves so far are kept)
  double seconds = 0;
};

/// Improves the worst tets of the foldover-free map `positions` on `tets` (reference shapes from
/// `reference`) by moving its free points (fixed[v] == 0) one at a time; fixed points never move.
/// `progress` receives the fraction of maxSweeps done.
LocalShapeReport improveShapeLocally(const std::vector<Tet>& tets,
  const std::vector<Vec3>& reference,
  std::vector<Vec3>& positions,
  const std::vector<char>& fixed,
  const LocalShapeOptions& options = {},
  const ProgressCallback& progress = {});
} // namespace crossvol
