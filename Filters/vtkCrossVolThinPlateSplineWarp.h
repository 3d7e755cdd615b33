// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolThinPlateSplineWarp
 * @brief The baseline the cross-parameterization is compared with (issue 5): warps a source
 * model into a target model by the thin-plate spline through their corresponding anchors.
 *
 * Input port 0: the source model (a tet grid with point data `AnchorId`, as the models carry
 * their anchors: vtkCrossVolTetGenMesher, vtkCrossVolAnchorAttacher or any later stage).
 * Input port 1: the target model, with anchors of the same ids.
 *
 * vtkThinPlateSplineTransform with the R basis (the biharmonic kernel of 3D) takes each source
 * anchor to the target anchor of the same AnchorId; it interpolates the anchors and reproduces
 * any affine map of them exactly, but knows nothing of the target's boundary, so it neither fits
 * the surface nor keeps tets from inverting. Those are the figures it is there to show.
 *
 * Output: the source grid (same points in the same order, same cells, point and cell data) with
 * the warped positions; point data `SourcePosition`; cell data `Inverted` and `L2Stretch` (as
 * vtkCrossVolMVCWarp's output, Filters/CrossVolMapScores.h); field data `InvertedTets`,
 * `AnchorError` (largest distance of a warped source anchor to its target anchor) and
 * `BoundaryFit` (largest distance of a warped source boundary vertex to the target's boundary
 * surface), both over the target's bounding-box diagonal; `OutsideShare` (fraction of the warped
 * points outside the target solid by more than 1e-9 of that diagonal), `L2StretchMean`,
 * `L2StretchMax`, `Landmarks` (anchor pairs used) and `MapSeconds`.
 *
 * Bad input (a missing or empty port, a grid without tets, anchor ids that do not correspond,
 * fewer than 4 anchor pairs) raises one vtkErrorMacro naming the problem and leaves the output
 * empty.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class CROSSVOLFILTERS_EXPORT vtkCrossVolThinPlateSplineWarp : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolThinPlateSplineWarp* New();
  vtkTypeMacro(vtkCrossVolThinPlateSplineWarp, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetSourceData(vtkDataObject* source) { this->SetInputData(0, source); }
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTargetData(vtkDataObject* target) { this->SetInputData(1, target); }

  ///@{
  /// Figures of the last update (also in the output's field data).
  vtkGetMacro(InvertedTets, vtkIdType);
  vtkGetMacro(Landmarks, vtkIdType);
  vtkGetMacro(AnchorError, double);
  vtkGetMacro(BoundaryFit, double);
  vtkGetMacro(OutsideShare, double);
  vtkGetMacro(L2StretchMean, double);
  vtkGetMacro(L2StretchMax, double);
  vtkGetMacro(MapSeconds, double);
  ///@}

protected:
  vtkCrossVolThinPlateSplineWarp();
  ~vtkCrossVolThinPlateSplineWarp() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType InvertedTets = 0;
  vtkIdType Landmarks = 0;
  double AnchorError = 0;
  double BoundaryFit = 0;
  double OutsideShare = 0;
  double L2StretchMean = 0;
  double L2StretchMax = 0;
  double MapSeconds = 0;

private:
  vtkCrossVolThinPlateSplineWarp(const vtkCrossVolThinPlateSplineWarp&) = delete;
  void operator=(const vtkCrossVolThinPlateSplineWarp&) = delete;
};
