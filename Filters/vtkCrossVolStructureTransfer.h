// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolStructureTransfer
 * @brief Carries a dataset embedded in the source solid (a surface such as a bone, a curve, any
 * point set) into the target through a warp (issue 5).
 *
 * Input port 0: the structure, any vtkPointSet (vtkPolyData, vtkUnstructuredGrid, ...), in the
 * source model's coordinates.
 * Input port 1: the warp, as vtkCrossVolMVCWarp writes it: an unstructured grid whose points are
 * the warped positions, with point data `SourcePosition` (3 components, the positions before the
 * warp). Only its VTK_TETRA cells are used.
 *
 * The warp is a piecewise-linear map on the source tets. Each structure point is located among
 * the warp's tets at their SourcePosition coordinates (a vtkStaticCellLocator gives the
 * candidates; the candidate with the largest smallest barycentric coordinate wins, accepted down
 * to -LocationTolerance and clamped to the tet), and its barycentric coordinates are applied to
 * the tet's warped positions (vtkTetra::BarycentricCoords). A point at a source vertex lands on
 * that vertex's warped position up to rounding. The search costs about 17 us per point on one
 * thread (the warp of a 2700-tet sphere; the loop runs on vtkSMPTools).
 *
 * Points in no tet (outside the source solid) follow OutsidePolicy:
 * - ErrorOnOutside (default): one vtkErrorMacro counting them; they keep their positions, so the
 *   output can still be inspected (as vtkCrossVolMVCWarp does with its unlocated points).
 * - ClampToNearestTet: each is mapped from the closest point of the nearest source tet (its
 *   barycentric coordinates in that tet, all in [0, 1]), i.e. projected onto the source solid
 *   first; no error.
 *
 * Output: a copy of the structure of the same type (cells, point, cell and field data kept) with
 * the transferred positions as points; point data `SourcePosition` (the input positions) and
 * `Located` (1 where the point lies in a source tet, 0 otherwise); field data `UnlocatedPoints`.
 * With SourcePosition the output of a tet-mesh structure can be scored by
 * vtkCrossVolWarpQuality.
 *
 * Bad input (a missing or empty structure, a missing warp, a warp without a 3-component
 * `SourcePosition` per point or without tets) raises one vtkErrorMacro naming the problem and
 * leaves the output empty.
 *
 * Base class: vtkPointSetAlgorithm, because its output is created with the type of input 0, so a
 * vtkPolyData stays a vtkPolyData with its polygons, lines and attributes (the stage filters are
 * vtkUnstructuredGridAlgorithm because models are grids; a structure is not).
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkPointSetAlgorithm.h>

class CROSSVOLFILTERS_EXPORT vtkCrossVolStructureTransfer : public vtkPointSetAlgorithm
{
public:
  static vtkCrossVolStructureTransfer* New();
  vtkTypeMacro(vtkCrossVolStructureTransfer, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Port 0 (the structure) is set with SetInputConnection / SetInputData.
  void SetWarpConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetWarpData(vtkDataObject* warp) { this->SetInputData(1, warp); }

  enum OutsidePolicies
  {
    ErrorOnOutside = 0,
    ClampToNearestTet = 1
  };

  ///@{
  /// What happens to structure points in no source tet (default ErrorOnOutside).
  vtkSetClampMacro(OutsidePolicy, int, ErrorOnOutside, ClampToNearestTet);
  vtkGetMacro(OutsidePolicy, int);
  void SetOutsidePolicyToErrorOnOutside() { this->SetOutsidePolicy(ErrorOnOutside); }
  void SetOutsidePolicyToClampToNearestTet() { this->SetOutsidePolicy(ClampToNearestTet); }
  ///@}

  ///@{
  /// How far outside a source tet (in barycentric coordinates) a point may lie and still be
  /// located in it (default 1e-9, as vtkCrossVolMVCWarp); the coordinates are then clamped to
  /// the tet.
  vtkSetClampMacro(LocationTolerance, double, 0.0, 0.1);
  vtkGetMacro(LocationTolerance, double);
  ///@}

  /// Points of the last update that were in no source tet (also field data `UnlocatedPoints`).
  vtkGetMacro(UnlocatedPoints, vtkIdType);

protected:
  vtkCrossVolStructureTransfer();
  ~vtkCrossVolStructureTransfer() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int OutsidePolicy = ErrorOnOutside;
  double LocationTolerance = 1e-9;
  vtkIdType UnlocatedPoints = 0;

private:
  vtkCrossVolStructureTransfer(const vtkCrossVolStructureTransfer&) = delete;
  void operator=(const vtkCrossVolStructureTransfer&) = delete;
};
