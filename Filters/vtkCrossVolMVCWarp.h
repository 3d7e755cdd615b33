// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolMVCWarp
 * @brief The cross-parameterization map (paper section 2.3; issue 5): warps a decomposed source
 * model into a decomposed target model through their common template.
 *
 * Input port 0: the source model, fully decomposed (output of vtkCrossVolPeeler).
 * Input port 1: the target model, fully decomposed against the same template.
 * Input port 2: the template (output of vtkCrossVolTemplateBuilder).
 *
 * Each model is mapped onto the template's geometry (CrossVolDomainImage.h): its skeleton
 * (anchors, curves, patches) by crossvol::parameterizeSkeleton, every other point of C-poly c by
 * the 3D mean value coordinates (crossvol::MeanValueInterpolator,
 * Filters/Core/MeanValueInterpolation.h: VTK's vtkMeanValueCoordinatesInterpolator up to a bounded
 * tree error, at O(log n) instead of O(n) triangles per point) of c's boundary mesh - the patch
 * faces of c's template faces, in the model's own coordinates, oriented outward from c - applied to
 * those boundary points' template positions. The model's tets with these template positions are its
 * "domain image". MVC is not injective on curved C-polys, so with Untangle on (the default) a
 * domain image with inverted or degenerate tets is untangled (crossvol::untangle,
 * Filters/Core/Untangling.h): local max-min-volume sweeps (Freitag and Plassmann 2000;
 * LocalUntangling.h) in which curve and patch points slide along their template edge or in their
 * template face's plane and anchors stay fixed - every C-poly's boundary stays on the template -
 * and, with GlobalUntangling on, then Garanzha et al. 2021 on what they leave, with the model's
 * own tets as reference shapes (CrossVolDomainImage.h).
 * Each source point's template position is located in the target's domain image among the tets
 * of the same C-poly (CrossVolDomainLocation.h: a vtkStaticCellLocator; the candidate with the
 * largest smallest barycentric coordinate wins, accepted down to -LocationTolerance), and mapped
 * back with the located tet's barycentric coordinates applied to the target's own positions.
 * Source surface points (other than anchors) go through the target's boundary patch of the same
 * template face, or its boundary curve of the same template edge, instead
 * (Filters/Core/BoundarySkeletonLocation.h), so that they land on the target surface even where
 * the target's domain image keeps folds next to it.
 *
 * The composed warp can still fold where both domain images are valid (a source tet whose
 * points land in different target tets), mostly next to the skeleton. So with UntangleWarp on
 * (the default) the last step untangles the warp itself (crossvol::untangleWarp,
 * Filters/Core/WarpUntangling.h): by default local sweeps, Garanzha et al.'s regions for what they
 * leave, then local shape improvement of the worst tets (LocalShapeImprovement.h); with
 * GlobalUntangling, Garanzha et al.'s optimization around every fold (lower stretch, much
 * slower: WarpUntangling.h has the measurements). The source tets are the reference shapes and
 * every anchor stays fixed, so anchors stay exact. The other source boundary points (already on
 * the target surface) slide on the target surface in the local sweeps (SlideSurface, default
 * on: each step is projected back onto it, so the boundary fit stays at rounding level) and are
 * held by Garanzha's regions. When the sweeps stall they are kicked (random shifts of the folded
 * tets' points, LocalUntangling.h): on the hand with 21 anchors all 50,100 composed folds go in
 * 7.1 s, and no region runs. Interior skeleton points (curves, patches) are free by default:
 * measured (before the local method, so with what GlobalUntangling does) on the centred sphere
 * (sphere-4+centre, 26735 source tets into 12373, four C-polys),
 * the composed warp has 251 inverted tets; untangling with the skeleton free takes them to 0 in
 * 1.7 s (L2 stretch mean 1.107 -> 1.004, max 696 -> 3.4), with the skeleton fixed (FixSkeleton
 * on) also to 0 but in 13 s with max 13.0 (mean 1.060): the folds sit against the skeleton, and
 * fixing it leaves only slivers as a way out. Freeing it means the warped interior curves and
 * patches are no longer exactly on the target's near the folds (there: 457 skeleton points
 * moved, at most 8% of the diagonal, field data SkeletonDrift); FixSkeleton keeps the C-poly
 * correspondence exact. The untangling's first region is 4 vertex rings around
 * the inverted tets (Untangling.h): on the centred sphere 2 rings took 15.8 s (the region's held
 * rim leaves too little room), 4 rings reach the same result as the whole interior (1.7 s).
 * On the sphere into its bent copy (one C-poly) the composed warp has 1 inverted tet with the
 * default local untangling of the domain images (none when they were untangled globally); the
 * sweeps take it in one step (0.1 s for the whole untangling).
 *
 * Output: the source grid (same points in the same order, same cells, point and cell data) with
 * the warped positions as points; point data `SourcePosition` (the input positions); cell data
 * `Inverted` (1 for a warped tet whose exact orientation is not positive, 0 otherwise); field
 * data `InvertedTets`, `AnchorError` (largest distance of a warped source anchor to the target
 * anchor with the same AnchorId, over the target's bounding-box diagonal), `UnlocatedPoints`
 * (source points found in no tet of their C-poly; they keep their source position),
 * `ClampedPoints` and `LargestClampedMiss` (points no tet took within LocationTolerance, mapped
 * from their nearest tet when it misses them by at most 1 %, with a warning),
 * `BoundaryFit` (largest distance of a warped source boundary point to the target's boundary
 * surface, over the diagonal), `SourceDomainInvertedBefore` and `TargetDomainInvertedBefore`
 * (tets of each MVC domain image whose exact orientation is not positive),
 * `SourceDomainInverted` and `TargetDomainInverted` (the same counts after untangling, equal to
 * the Before counts with Untangle off: a non-zero target count makes locations ambiguous),
 * `UntangleSeconds` (both domain images), `InvertedTetsBefore` (the composed warp's inverted
 * tets; `InvertedTets` is the final count, equal to it with UntangleWarp off),
 * `WarpUntangleSeconds`, `SkeletonDrift` (how far that moved skeleton points: the largest
 * distance over the diagonal), `L2StretchMean`, `L2StretchMax` (cell data `L2Stretch`:
 * crossvol::measureMap, both solids at equal volume; like AnchorError and BoundaryFit, of the
 * final warp) and `MapSeconds` (all of it).
 *
 * Unlocated points raise one vtkErrorMacro (the output is still written, so that the failure
 * can be inspected); a target domain image still inverted after untangling raises a warning with
 * both counts (never silently). Bad input (a missing or
 * empty port, a model that is not decomposed, a template that does not belong to a model) raises
 * one vtkErrorMacro naming the problem and leaves the output empty.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class CROSSVOLFILTERS_EXPORT vtkCrossVolMVCWarp : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolMVCWarp* New();
  vtkTypeMacro(vtkCrossVolMVCWarp, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetSourceData(vtkDataObject* source) { this->SetInputData(0, source); }
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTargetData(vtkDataObject* target) { this->SetInputData(1, target); }
  void SetTemplateConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetTemplateData(vtkDataObject* psi) { this->SetInputData(2, psi); }

  ///@{
  /// How far outside a domain-image tet (in barycentric coordinates) a point may lie and still
  /// be located in it (default 1e-9); the coordinates are then clamped to the tet.
  vtkSetClampMacro(LocationTolerance, double, 0.0, 0.1);
  vtkGetMacro(LocationTolerance, double);
  ///@}

  ///@{
  /// Untangle each domain image with inverted tets before locating (default on); off keeps the
  /// plain MVC images (for comparison).
  vtkSetMacro(Untangle, bool);
  vtkGetMacro(Untangle, bool);
  vtkBooleanMacro(Untangle, bool);
  ///@}

  ///@{
  /// Untangle the composed warp when it has inverted tets (default on): the last step, with the
  /// anchors fixed and the source boundary on the target surface (see above); off keeps the
  /// composed warp.
  vtkSetMacro(UntangleWarp, bool);
  vtkGetMacro(UntangleWarp, bool);
  vtkBooleanMacro(UntangleWarp, bool);
  ///@}

  ///@{
  /// While untangling the warp, also keep every interior skeleton point (curves, patches) where
  /// the composed warp put it (default off: see above).
  vtkSetMacro(FixSkeleton, bool);
  vtkGetMacro(FixSkeleton, bool);
  vtkBooleanMacro(FixSkeleton, bool);
  ///@}

  ///@{
  /// While untangling the warp, let the local sweeps slide the source's boundary points (other
  /// than anchors) on the target surface, each step in the tangent plane and then onto the
  /// surface (default on; crossvol::WarpUntanglingOptions::targetSurface). The boundary fit
  /// stays (a projected point is on the surface), but the boundary patches' correspondence is no
  /// longer exact where they moved (SkeletonDrift). Off, or with FixSkeleton, the boundary
  /// stays where the composed warp put it. See WarpUntangling.h for the measurements.
  vtkSetMacro(SlideSurface, bool);
  vtkGetMacro(SlideSurface, bool);
  vtkBooleanMacro(SlideSurface, bool);
  ///@}

  ///@{
  /// Untangle with Garanzha et al.'s optimization around every fold of the composed warp (and up
  /// to three of its regions for what the local sweeps leave in each domain image) instead of the
  /// default local method (see above). Default off: it gives the lower stretch (cube -> larger
  /// sphere: L2 1.078 / 5.5 against 1.137 / 45.4) but took 48 s there against 5.6 s, and on the
  /// 125k-tet hand it did not finish in 39 minutes.
  vtkSetMacro(GlobalUntangling, bool);
  vtkGetMacro(GlobalUntangling, bool);
  vtkBooleanMacro(GlobalUntangling, bool);
  ///@}

  ///@{
  /// At most this many of Garanzha's regions (4, 8, 16 rings around the folds) while untangling
  /// the composed warp (default 3; 0: none, so the local method stops after its sweeps, and with
  /// GlobalUntangling, which has no sweeps, the composed warp stays as it is). Each region costs
  /// more than the one before: on the hand with 21 anchors (557k tets after the Peeler's
  /// coarsening, the surface sliding, before the kicks) the sweeps left 186 of 50,058 folds in
  /// 9.4 s and three regions 174 after 368 s; with the kicks the sweeps take all of them, as on
  /// the cube, and no region runs (crossvol::WarpUntanglingOptions).
  vtkSetClampMacro(MaximumUntanglingRegions, int, 0, 8);
  vtkGetMacro(MaximumUntanglingRegions, int);
  ///@}

  ///@{
  /// At most this many sweeps of the local shape pass once the warp's folds are gone (default 30;
  /// 0: none). It lowers the stretch the untangling left (genus-2 eight with 48 anchors: L2 mean
  /// 1.1915 after 10 sweeps, 1.1555 after 30) and is the largest part of the map stage on large
  /// meshes (about 15 of the hand's 34 s; crossvol::WarpUntanglingOptions::shapeSweeps).
  vtkSetClampMacro(ShapeSweeps, int, 0, 1000);
  vtkGetMacro(ShapeSweeps, int);
  ///@}

  ///@{
  /// Figures of the last update (also in the output's field data).
  vtkGetMacro(InvertedTets, vtkIdType);
  vtkGetMacro(InvertedTetsBefore, vtkIdType);
  vtkGetMacro(WarpUntangleSeconds, double);
  /// How far untangling the warp moved the skeleton (largest distance, over the target's
  /// diagonal; 0 with FixSkeleton or UntangleWarp off, or nothing to untangle).
  vtkGetMacro(SkeletonDrift, double);
  vtkGetMacro(UnlocatedPoints, vtkIdType);
  /// Source points that no tet took within LocationTolerance, mapped from their nearest tet
  /// (CrossVolDomainLocation.h), and the largest such miss (barycentric).
  vtkGetMacro(ClampedPoints, vtkIdType);
  vtkGetMacro(LargestClampedMiss, double);
  vtkGetMacro(SourceDomainInverted, vtkIdType);
  vtkGetMacro(TargetDomainInverted, vtkIdType);
  vtkGetMacro(SourceDomainInvertedBefore, vtkIdType);
  vtkGetMacro(TargetDomainInvertedBefore, vtkIdType);
  vtkGetMacro(UntangleSeconds, double);
  vtkGetMacro(AnchorError, double);
  vtkGetMacro(BoundaryFit, double);
  vtkGetMacro(MapSeconds, double);
  /// L2 stretch of the warp (DESIGN.md section 6), volume-weighted mean and maximum over the
  /// non-inverted tets; per tet in cell data `L2Stretch`.
  vtkGetMacro(L2StretchMean, double);
  vtkGetMacro(L2StretchMax, double);
  ///@}

protected:
  vtkCrossVolMVCWarp();
  ~vtkCrossVolMVCWarp() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LocationTolerance = 1e-9;
  bool Untangle = true;
  bool UntangleWarp = true;
  bool FixSkeleton = false;
  bool SlideSurface = true;
  bool GlobalUntangling = false;
  int MaximumUntanglingRegions; ///< from crossvol::WarpUntanglingRegionsDefault (constructor)
  int ShapeSweeps;              ///< from crossvol::WarpUntanglingOptions (constructor)
  vtkIdType InvertedTets = 0;
  vtkIdType InvertedTetsBefore = 0;
  double WarpUntangleSeconds = 0;
  double SkeletonDrift = 0;
  vtkIdType UnlocatedPoints = 0;
  vtkIdType ClampedPoints = 0;
  double LargestClampedMiss = 0;
  vtkIdType SourceDomainInverted = 0;
  vtkIdType TargetDomainInverted = 0;
  vtkIdType SourceDomainInvertedBefore = 0;
  vtkIdType TargetDomainInvertedBefore = 0;
  double UntangleSeconds = 0;
  double AnchorError = 0;
  double BoundaryFit = 0;
  double MapSeconds = 0;
  double L2StretchMean = 0;
  double L2StretchMax = 0;

private:
  vtkCrossVolMVCWarp(const vtkCrossVolMVCWarp&) = delete;
  void operator=(const vtkCrossVolMVCWarp&) = delete;
};
