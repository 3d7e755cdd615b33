// SPDX-License-Identifier: AGPL-3.0-or-later
// Local untangling (issue 5): sweeps over the movable vertices of inverted tets, each moved to
// the point of a small box around it that maximizes the smallest signed volume of its star
// (Freitag and Plassmann, "Local optimization-based simplicial mesh untangling and
// improvement", IJNME 2000). The other vertices of the star stay where they are, so each step
// is a linear program in the vertex's 1-3 unknowns (MaxMinProgram.h).
//
// It runs before the global untangling (Untangling.h) and hands it what is left.
//
// Decisions:
// - Sliding points (PointFreedom::Line / Plane) move in their line or plane: the step's unknowns
//   are coordinates in an orthonormal basis of it. In a domain image those are the curve and
//   patch points, and without them the sweeps stall. Measured on the eight with 48 anchors
//   (source domain image, 703,475 tets, 26,397 inverted; vertices of inverted tets only): with
//   the skeleton held, 200 sweeps leave 8,200 inverted (its largest C-poly 4,368 -> 4,245); with
//   the curve and patch points sliding they leave 151 in 6 s.
// - Each sweep moves the movable vertices of the inverted tets, in id order (Gauss-Seidel).
//   The sweeps reach a plateau where the remaining folds need several vertices to move together;
//   the global untangling takes those. Measured on the eight (sliding on, box 0.2): 158 left
//   after 300 sweeps (2.7 s), all in tets without a fixed point (mostly patch and free points);
//   stopped by a 30-sweep stall rule instead, 518 after 169 sweeps (so 50 by default).
//   Tried and dropped, each measured on the same image: sweeping one ring around the inverted
//   tets too (458-679 left, one lucky run of the first prototype reached 0), a box of 0.1 or 0.4
//   (106-1,071 left over the variants), Laplacian kicks of a stalled region (10-20 kicks, no new
//   best, 10 times the time).
// - Raw signed volumes, not volumes relative to a reference shape: the step only has to make
//   the star positive, and relative volumes would let the reference mesh's slivers decide.
// - The box: `box` (0.2) times the mean length of the vertex's edges (to the distinct other
//   points of its star), so that one step never jumps across the neighbourhood.
// - A step is taken only when it raises the star's smallest volume (floating point). The exact
//   count of inverted tets (orientation <= 0, ExactPredicates.h) is kept up to date per step; it
//   is not monotone over a sweep (a step may flip a neighbour's tet), so the positions with the
//   fewest inverted tets seen after any sweep are the result (never worse than the input).
// - Surface points (PointFreedom::Surface, a warp's boundary points on the target surface) step
//   like Plane points in the plane of each normal the projection (`surface`) gives at their
//   position, each step then onto the surface, and the best is taken; a step is taken only
//   when the star's smallest volume at the projected point is still higher (else it is
//   halved, at most 10 times). A point on a target edge (a boundary curve usually runs along
//   them) thus steps in either triangle's plane. In the mean tangent plane alone, the
//   projection moved such a point of the eight by 5 % of its step, off the program's optimum,
//   every step was refused, and its flat tets stayed. Measured on the eight
//   with 48 anchors into its copy bent by 0.6 rad (the composed warp, 273,848 tets, 38,675
//   inverted): with the boundary held the sweeps leave 234; see WarpUntangling.h for the
//   figures with it sliding.
// - A step never ends within 1e-3 of the mean distance of another point of the star (it is
//   halved, at most 10 times, then dropped). Without that rule the program's optimum is often
//   a neighbour's position: when v alone cannot undo the folds around an edge, putting v onto
//   its other end makes every tet there exactly flat, which beats negative. Such a point pair
//   is a dead end for the sweeps (every direction out of it folds a tet again) and, with the
//   boundary held, for Garanzha's regions too. Measured on the hand into its bent copy with the
//   surface sliding (crossvol map, three regions): 105 tets stayed inverted, about 90 of them
//   around 15 edges of length exactly 0 (6 of them between two boundary points). With the rule
//   the sweeps alone leave 86 instead of 132 (4 edges of length 0 are left, from before the
//   sweeps), on the eight with 48 anchors 40 instead of 60 (none).
// - Kicks (`kicks`, off by default; the warp's untangling and the domain images turn them on,
//   WarpUntangling.h, CrossVolDomainImage.h): when
//   the sweeps stall, the movable points of the inverted tets of the best positions are shifted
//   at random, each coordinate by up to `kickSize` (0.05) of the point's mean distance to its
//   star (every other kick gentler: see below; sliding points within their line or plane, surface
//   points in their tangent plane and then onto the surface), and the sweeps go on from there with
//   a stall count of their own. A round that ends with fewer inverted tets than the best gives the
//   new best; the next kick starts from the best either way. Why: what the sweeps leave is a dead
//   end of single-point steps, not a hard fold. On the hand with 21 anchors into its bent copy (the
//   composed warp after the sweeps, 556,846 tets, 186 inverted) every leftover tet is exactly flat
//   (volume -1e-24 to 0; 25 of them with two points at the same place), and each of their points
//   alone can at best make its star's smallest volume 0 (a linear program per point, checked with
//   scipy): flat tets are the program's optimum. Garanzha's regions do no better there (186 ->
//   174 in 368 s): their energy holds the flat tets at det J of about -eps / 2 while eps shrinks.
//   A random shift leaves the dead end. Measured on that warp with the boundary held (rings 0 =
//   the points of the inverted tets only, 30 kicks): kick size 0.05 leaves 13 (12 of them with a
//   held boundary point), 0.1 leaves 13-24, 0.3 leaves 20; shifting one or two rings around them
//   too leaves 16-45 (0.05-0.3). The eight with 48 anchors into its copy bent by 0.6 rad: 26 -> 0
//   after two kicks. Re-seating the points within 1-4 rings by mean value interpolation of the
//   ring's map (a larger kick) took the eight to 0 too, but the hand from 186 to 977-3,805.
//   In the whole map (crossvol map, the boundary sliding) the hand's sweeps end with 0 of 50,058
//   composed folds after 2 kicks and the eight's with 0 of 38,654 after 1 (WarpUntangling.h).
//   The seed is fixed, so a run is reproducible.
//   Gentle and plain kicks by turns (2026-12-24): the first, third, ... kick also caps each
//   coordinate's shift at `kickNearestShare` (0.5) of the point's distance to the nearest other
//   point of its star (coincident points left out), so that it stays under that distance; the
//   others are plain. Why: where the hand's warp stalls the tets are graded steeply (edges of
//   1e-6 to 1e-3 in one star), 5 % of the mean distance is many times the shortest edge there,
//   and a plain kick turned the 3 folds left into about 50. Measured with crossvol map's
//   decomposed pair (the hand with 21 anchors into its bent copy, 287,900 tets, about 7,800
//   composed folds), kicks until 0 over the kick seeds 1-15 stretched and 1-5 unstretched:
// clang-format off
//   | kicks | stretched: mean (largest) kicks, mean s | unstretched | failed |
//   |---|---|---|---|
//   | plain (before; seeds 1-9) | 69 (132), 7.1 s | 29 (51), 3.6 s | 0 |
//   | all gentle | 34 (89), 3.5 s | 29 (38) | 2 of 20 (1 flat tet after 600 kicks) |
//   | by turns (kept) | 36 (158), 3.5 s | 23 (58), 2.5 s | 0 |
// clang-format on
//   All gentle with coincident points counted (their kick is then 0): no failure in 15, but
//   a collapsed interior (every point at one place) can never be kicked out. Gentle shares of
//   0.25 and 1.0 needed more kicks (0.25: 48 on average over 5 seeds, 1.0: two of 5 seeds over
//   200). The eight and the cube need 0-3 kicks either way.
//   Tried and dropped: two chains of kicks on the two cores after the first round (seeds s and
//   s + 1000, the one that untangles with fewer kicks kept, the other cut off once it cannot win,
//   so the choice does not depend on timing). Over seeds 1-9 on the stretched hand the second
//   chain won twice, and the untangling took 5.3 s on average against about 5 s with one chain:
//   a chain that wins still waits for the other to reach its number of kicks.
// - Parallel (2026-12-24): a sweep of ParallelSweepPoints (256) points or more runs in colour
//   classes (IndependentPoints.h, greedy in id order) whose points share no tet, the points of a
//   class on `threads` threads at once; Surface points step on the calling thread after the
//   others of their class, because the projection need not be thread-safe (it was VTK's cell
//   locator; the warp's TargetSolid::closestBoundaryPoint still reads VTK's point links). A
//   smaller sweep, as in the kicks' rounds, stays in id order on one thread. Either way the
//   result does not depend on the thread count (tested); the order differs from plain id order,
//   which changes where the sweeps stall. Measured on the hand with 21 anchors into its bent copy
//   (the composed warp, 426,122 tets, stretched): the first round's largest sweeps had 4,357
//   points, and the composed warp's untangling went from 13.5 s (26,569 folds, 28 kicks) to
//   4.7 s (26,437, 9 kicks) on this machine's two cores; the eight with 48 anchors 2.3 -> 0.7 s,
//   the cube 0.40 s.
// - A kick's round also ends after `roundStallSweeps` (50) sweeps in which it has not lowered
//   its own count below the fewest it has had (2026-12-24). Why: a kick shifts points of
//   slivers, and the round starts far above the best; the rounds that beat it went down at once,
//   the others hovered for the whole stall rule. Measured on the hand with 21 anchors into its
//   bent copy (the composed warp, 426,122 tets, 27,086 folds; the stall rule 200, the warp's):
//   18 kicks, 13 of them failed rounds of 200 sweeps each, whose counts never fell below 92-270
//   against a best of 4-6 (they rose to 370-965 first), and 10.7 s of untangling; with the round
//   rule 17 kicks and 6.6 s (30 sweeps: 6.8 s, 100: 8.6 s). Its other stretched copy (26,491
//   folds): 5.4 -> 4.75 s. Every run ends with 0 inverted; the eight with 48 anchors is
//   unchanged. (The domain images' stall rule is 50 sweeps: there it ends a round no later than
//   this rule, which thus changes nothing.) A new best counts as the round's progress too.
// - A step sets up its star's tet volumes as affine functions of its point once and reuses them
//   for the linear program and every trial position, and the program's pivots update only the
//   pivot row's non-zero columns (2026-12-24): the same warp bit for bit, the hand's composed
//   warp's sweeps and kicks (6,897 sweeps, 67 kicks) 6.1 -> 5.1 s. Inserting the star's points
//   in order instead of sorting them was slower (5.5 s).
// - Bounded: `maxSweeps` sweeps per round (the first and each kick's), a round stops after
//   `stallSweeps` sweeps without a new best (a kick's round also after roundStallSweeps without
//   a new least of its own), and at most `kicks` kicks.
#pragma once

#include "Untangling.h"

#include <string>

namespace crossvol
{
/// A sweep of at least this many points runs in colour classes on several threads, a smaller
/// one on the calling thread in id order (see the header).
constexpr Id ParallelSweepPoints = 256;

struct LocalUntanglingOptions
{
  int maxSweeps = 300;
  /// stop after this many sweeps without fewer inverted tets than the best
  int stallSweeps = LocalStallSweepsDefault;
  double box = 0.2;     ///< half width of the box, over the mean distance to the star's points
  /// After the sweeps stall: at most this many kicks, each a random shift of the movable points
  /// of the inverted tets of the best positions and then sweeps again (see above; 0: none).
  int kicks = 0;
  double kickSize = 0.05; ///< a kick's largest shift per coordinate, over the mean distance
  /// The first, third, ... kick: also at most this share of the distance to the star's nearest
  /// other point (see the header; >= 0)
  double kickNearestShare = 0.5;
  unsigned kickSeed = 1;  ///< the kicks' random numbers (the same seed gives the same result)
  /// A kick's round also ends after this many sweeps without fewer inverted tets than it has had
  /// itself (0: only the stall rule above; see the header).
  int roundStallSweeps = 50;
  /// Where a Surface point's step ends (required when there are Surface points).
  SurfaceProjection surface;
  int threads = 0; ///< threads for a sweep of ParallelSweepPoints or more (0: the machine's)
};

struct LocalUntanglingReport
{
  std::string error;     ///< non-empty: bad input (nothing moved)
  Id invertedBefore = 0; ///< exact orientation <= 0
  Id invertedAfter = 0;
  int sweeps = 0;        ///< all rounds together (the first and one per kick)
  int kicks = 0;         ///< kicks made
  int roundsCutShort = 0; ///< kick rounds ended by roundStallSweeps before the stall rule
  int kicksKept = 0;     ///< kicks whose round found fewer inverted tets than the best before it
  Id steps = 0;          ///< vertex moves taken
  bool aborted = false;  ///< the progress callback asked to stop (the best positions are kept)
  double seconds = 0;
};

/// Moves the free and sliding points of `positions` (`freedom` as in untangle) until no tet of
/// `tets` is inverted or the bounds are reached; fixed points never move. Returns the positions
/// with the fewest inverted tets seen. `progress` receives the fraction of the sweeps' bound
/// done ((1 + kicks) maxSweeps).
LocalUntanglingReport untangleLocally(const std::vector<Tet>& tets,
  std::vector<Vec3>& positions,
  const std::vector<PointFreedom>& freedom,
  const LocalUntanglingOptions& options = {},
  const ProgressCallback& progress = {});
} // namespace crossvol
