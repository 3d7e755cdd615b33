// SPDX-License-Identifier: AGPL-3.0-or-later
// The patch operator of paper section 3.2: fill a closed loop of mesh edges (the curves of one
// template face) with a disk of mesh faces of near-minimal area.
//
//   1. grow a ball S of allowed tets from the centric tet until every loop edge is an edge of S
//      (restart once from a tet on the loop when that fails);
//   2. solve the Laplacian Movement Field (eq. 1) on S's vertices, loop vertices fixed;
//   3. peel S from a max-heap by LMF, keeping it a ball and keeping a tet on every loop edge;
//   4. the loop cuts the membrane's boundary sphere into two disks: take the smaller one;
//   5. (an addition) tighten it by area-decreasing moves across single tets of S, then verify it
//      is a disk bounded by exactly the loop.
//
// Decisions (why it looks like this):
// - Only the loop vertices are fixed in the LMF solve, as in the paper. Fixing S's boundary too
//   would pin the region's outside where it is, and the field would measure the distance to an
//   interpolation of that boundary, not to the membrane spanning the loop: with the loop alone
//   fixed, every vertex moves to a convex combination of loop vertices (so onto the plane of a
//   planar loop), which is the shrinking of Fig. 5.
// - Eq. 1's weights are row-normalised and so not symmetric, but row i of L(v) = 0 times
//   sum_j |v_j - v_i| is sum_j |v_j - v_i| (v_j - v_i) = 0: the same solution from a symmetric
//   positive definite system (once the fixed vertices move to the right-hand side, and S is
//   connected to the loop). So conjugate gradients (or LDLT) apply; no LU / BiCGSTAB is needed.
// - A loop edge counts as enclosed once it is an edge of some tet of S. That is enough: the
//   interpolation rule keeps a tet on it throughout peeling, and at the end it must lie on the
//   boundary of S (checked; an error otherwise).
// - Patch faces are faces of tets of S, so a forbidden tet never contributes a face.
// - By default a disk containing a mesh-boundary face is not taken (an interior patch must not run
//   along the surface, where the boundary patches are); the other disk is then taken even if larger.
#pragma once

#include "CellComplex.h"

#include <string>
#include <vector>

namespace crossvol
{
class PatchRegion;

struct PatchOptions
{
  enum class Solver
  {
    ConjugateGradient, ///< Jacobi-preconditioned, started from the original positions
    SimplicialLDLT     ///< direct; for comparison (fill-in makes it slow on large regions)
  };
  Solver solver = Solver::ConjugateGradient;
  double solverTolerance = 1e-6;  ///< relative residual; LMF only orders the peeling
  int maxSolverIterations = 1000; ///< CG bound; the result so far is used when reached
  /// Growing gives up beyond this many tets (0: no limit but the mesh).
  Id maxRegionTets = 0;
  /// Accept a disk containing faces on the mesh boundary.
  bool allowMeshBoundaryFaces = false;
  /// When both disks contain mesh-boundary faces, take the one with less of them (by area)
  /// instead of failing; a caller that bans the vertices its patch should not touch uses this.
  bool leastSurfaceWhenBothSides = false;
  /// After peeling, move the patch across single tets of the grown region while that lowers its
  /// area (PatchTightening.h): the peeled membrane is one tet thick, so either of its sides
  /// zigzags where the membrane changes sides of the minimal surface.
  bool tighten = true;
  Id maxTightenMoves = 0; ///< 0: the number of tets of the grown region
};

/// What one construction did, for reports and benchmarks.
struct PatchStats
{
  bool restarted = false;   ///< growing needed more than the paper's growth from the centric tet
  std::string growthStrategy; ///< which growing strategy gave S (PatchGrowth.h)
  Id regionTets = 0;        ///< tets of the grown S
  Id regionVertices = 0;
  Id membraneTets = 0;      ///< tets left after peeling
  int solverIterations = 0; ///< CG iterations (0 for LDLT)
  double solverError = 0;   ///< CG's estimated relative residual
  int tightenMoves = 0;     ///< area-decreasing moves after peeling
  double growSeconds = 0, solveSeconds = 0, peelSeconds = 0, extractSeconds = 0;
};

struct PatchResult
{
  std::vector<Id> faces; ///< mesh face ids of the patch, ascending; empty on error
  std::string error;     ///< empty on success
  /// When growing failed: the loop edges (mesh edge ids) no grown region reached, for refinement.
  std::vector<Id> uncoveredLoopEdges;
  /// Their end vertices (filled by callers that refine the mesh, which renumbers edges).
  std::vector<EdgeVertices> uncoveredEnds;
  /// When a least-area span touched itself (PatchSpan.h): the vertices off the loop where.
  std::vector<Id> pinchVertices;
  /// When a least-area span was no disk (e.g. a surface with a handle): its faces, so that the
  /// caller can look for the curve it wraps (VolumeDecomposition.cxx, spanWithoutACurve).
  std::vector<Id> rejectedFaces;
  PatchStats stats;
  bool ok() const { return error.empty(); }
};

/// Builds the patch spanning `loopVertices` (a closed loop of distinct mesh vertices, consecutive
/// ones, and the last and first, joined by mesh edges) from tets that are not forbidden
/// (`forbiddenTet`: per tet, non-zero = may not be used; empty = none forbidden). On success the
/// faces form a disk whose boundary is exactly the loop's edges.
PatchResult constructPatch(const ModelComplex& model, const std::vector<Id>& loopVertices,
  const std::vector<char>& forbiddenTet, const PatchOptions& options = {});

/// The same, reusing `region`'s buffers (a PatchRegion of model.mesh): a caller that builds many
/// patches on one mesh then pays O(region) per patch instead of O(mesh) for the scratch maps.
PatchResult constructPatch(const ModelComplex& model, const std::vector<Id>& loopVertices,
  const std::vector<char>& forbiddenTet, const PatchOptions& options, PatchRegion& region);
} // namespace crossvol
