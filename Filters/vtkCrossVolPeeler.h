// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolPeeler
 * @brief Decomposes a model's interior into the template's C-polys (paper sections 2.2, 3.2,
 * 3.3): the advancing front from the boundary patches inward.
 *
 * Input port 0: a model grid whose boundary is decomposed: the output of
 * vtkCrossVolPatchDecomposition, or of vtkCrossVolCurveTracer after it (curves that exist are
 * kept; only the missing ones are traced).
 * Input port 1: the template.
 * Output: the model grid with the interior curves (VTK_LINE, `DomainId` = template edge id) and
 * interior patches (VTK_TRIANGLE, `DomainId` = template face id) appended, and every tet's
 * `DomainId` set to its C-poly (template cell id). Each missing curve is traced as by
 * vtkCrossVolCurveTracer, but cell by cell just before the cell's patches (so it cannot pass
 * through patches built before); each missing patch is a least-area cut or span, or is grown
 * around its loop and peeled (LMF); the
 * pieces between the patches become the C-polys. Refinements append points, so the input's
 * point ids stay valid. Field data: `NumberOfSplits` (points added), `NumberOfCurves`
 * (interior curves traced), `NumberOfPatches` (interior patches built), `CurveSeconds`,
 * `PatchSeconds`, `LabelSeconds` (wall-clock time of the three steps), `CurvesTracedFirst` (0
 * when the missing curves were traced cell by cell before each cell's patches, the paper's
 * order; 1 when that failed and the construction was redone with every curve traced first, see
 * Filters/Core/VolumeDecomposition.h), `FailedOrderSeconds` (the time of the failed tries: where
 * both orders fail, the cell order is tried once more with another coarsening schedule),
 * `CoarseningGrowthUsed` (that of the construction that gave the output), the coarsening's
 * `TetsBeforeCoarsening`, `NumberOfCollapses`, `CoarsenSeconds` and `CoarseningsBetweenPatches`,
 * `PatchesRebuiltForAnchors` (last patches of a cell rebuilt so that the cell encloses no
 * anchor but its corners: the paper's non-blocking, section 3.3), `CurvesMoved` (curves taken
 * out of a patch's way and traced again around it) and `PatchesTakenOut` (built patches taken out
 * of a later patch's way and built again after it, in a last attempt after every other failed).
 *
 * Errors (a model whose boundary is not decomposed, a curve or patch that cannot be built, a
 * C-poly that encloses a foreign anchor) are reported with the core's message, which names the
 * template edge, face or cell at fault; the output is then empty. The construction is work in
 * progress: Filters/Core/README.md says which templates decompose today.
 */
#pragma once

#include "CrossVolFiltersModule.h"
#include "vtkCrossVolStageAlgorithm.h"

class CROSSVOLFILTERS_EXPORT vtkCrossVolPeeler : public vtkCrossVolStageAlgorithm
{
public:
  static vtkCrossVolPeeler* New();
  vtkTypeMacro(vtkCrossVolPeeler, vtkCrossVolStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Figures of the last update: interior curves traced, interior patches built, and the
  /// seconds spent on curves, patches and C-poly labelling.
  vtkGetMacro(NumberOfCurves, vtkIdType);
  vtkGetMacro(NumberOfPatches, vtkIdType);
  vtkGetMacro(PatchesRebuiltForAnchors, vtkIdType);
  vtkGetMacro(CurvesMoved, vtkIdType);
  vtkGetMacro(PatchesTakenOut, vtkIdType);
  vtkGetMacro(CurveSeconds, double);
  vtkGetMacro(PatchSeconds, double);
  vtkGetMacro(LabelSeconds, double);
  vtkGetMacro(CurvesTracedFirst, bool);
  vtkGetMacro(FailedOrderSeconds, double);
  vtkGetMacro(CoarseningGrowthUsed, double);
  ///@}

  ///@{
  /// Collapse the short edges at free and patch-interior points the construction added (never an
  /// input point, a curve point or an anchor), once every C-poly is
  /// labelled (Filters/Core/FreeVertexCoarsening.h): fewer and fatter tets next to the patches,
  /// which the MVC warp folds less. Input points are never removed. Default on.
  vtkSetMacro(CoarsenFreeVertices, bool);
  vtkGetMacro(CoarsenFreeVertices, bool);
  vtkBooleanMacro(CoarsenFreeVertices, bool);
  ///@}

  ///@{
  /// With CoarsenFreeVertices, coarsen between patches too, whenever the construction's
  /// refinements have taken the mesh over this many times the tets it had at the last coarsening
  /// (Filters/Core/VolumeDecomposition.h: later patches are built on the smaller mesh). 0: only
  /// once every C-poly is labelled. Default 1.25.
  vtkSetClampMacro(CoarseningGrowth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoarseningGrowth, double);
  ///@}

  ///@{
  /// Figures of the last update's coarsening once every C-poly is labelled: tets before it,
  /// points it removed, seconds (those between patches are in PatchSeconds); and how many times
  /// the construction coarsened between patches.
  vtkGetMacro(TetsBeforeCoarsening, vtkIdType);
  vtkGetMacro(NumberOfCollapses, vtkIdType);
  vtkGetMacro(CoarsenSeconds, double);
  vtkGetMacro(CoarseningsBetweenPatches, int);
  ///@}

protected:
  vtkCrossVolPeeler();
  ~vtkCrossVolPeeler() override = default;
  std::string RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi) override;
  const char* StageDescription() const override;
  void AddFieldData(vtkFieldData* fieldData) const override;

  vtkIdType NumberOfCurves = 0;
  vtkIdType NumberOfPatches = 0;
  vtkIdType PatchesRebuiltForAnchors = 0;
  vtkIdType CurvesMoved = 0;
  vtkIdType PatchesTakenOut = 0;
  double CurveSeconds = 0;
  double PatchSeconds = 0;
  double LabelSeconds = 0;
  bool CurvesTracedFirst = false;
  double FailedOrderSeconds = 0;
  double CoarseningGrowthUsed = 0;
  bool CoarsenFreeVertices = true;
  double CoarseningGrowth; ///< from crossvol::VolumeDecompositionOptions (constructor)
  int CoarseningsBetweenPatches = 0;
  vtkIdType TetsBeforeCoarsening = 0;
  vtkIdType NumberOfCollapses = 0;
  double CoarsenSeconds = 0;

private:
  vtkCrossVolPeeler(const vtkCrossVolPeeler&) = delete;
  void operator=(const vtkCrossVolPeeler&) = delete;
};
