// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolTetGenMesher
 * @brief Tetrahedralizes a closed surface with TetGen so that every anchor is a mesh vertex.
 *
 * Input port 0: a closed 2-manifold surface (vtkPolyData; polygons are triangulated).
 * Input port 1 (optional): anchors, any point set; ids from point data `AnchorId` (else 0..n-1).
 * Output: a model grid (DESIGN.md section 2): tetrahedra, point data `AnchorId`, a VTK_VERTEX cell
 * per anchor, cell data `DomainId` (-1: nothing decomposed yet). The input surface's points are
 * the first output points, in order. Field data: `MinimumDihedralAngle`, `MaximumDihedralAngle`
 * (degrees), `Volume`, `TetGenPasses`.
 *
 * Surface anchors (within SurfaceTolerance of the surface, relative to the bounding-box diagonal)
 * become surface vertices at exactly their given position; anchors inside the solid become
 * interior vertices. The surface is checked first (closed, manifold, no self-intersection): a bad
 * surface or an anchor outside the solid gives an error naming the problem and an empty output.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class CROSSVOLFILTERS_EXPORT vtkCrossVolTetGenMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolTetGenMesher* New();
  vtkTypeMacro(vtkCrossVolTetGenMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connects the anchors (port 1).
  void SetAnchorsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetAnchorsData(vtkDataObject* anchors) { this->SetInputData(1, anchors); }

  ///@{
  /// Aim at about this many tets (calibrated over at most a few TetGen runs). 0 (default): use
  /// MaximumVolume instead.
  vtkSetClampMacro(TargetNumberOfTets, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfTets, vtkIdType);
  ///@}

  ///@{
  /// Largest tet volume (TetGen `a`); 0 (default) = no volume bound.
  vtkSetClampMacro(MaximumVolume, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumVolume, double);
  ///@}

  ///@{
  /// Radius-edge ratio bound (TetGen `q`), default 1.5; 0 disables quality refinement.
  vtkSetClampMacro(RadiusEdgeRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

  ///@{
  /// Keep the boundary triangles as they are (TetGen `Y`, no Steiner points on the surface).
  vtkSetMacro(PreserveSurface, bool);
  vtkGetMacro(PreserveSurface, bool);
  vtkBooleanMacro(PreserveSurface, bool);
  ///@}

  ///@{
  /// Distance (relative to the bounding-box diagonal) within which an anchor counts as on the
  /// surface. Default 1e-6.
  vtkSetClampMacro(SurfaceTolerance, double, 0.0, 1.0);
  vtkGetMacro(SurfaceTolerance, double);
  ///@}

protected:
  vtkCrossVolTetGenMesher();
  ~vtkCrossVolTetGenMesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType TargetNumberOfTets = 0;
  double MaximumVolume = 0.0;
  double RadiusEdgeRatio = 1.5;
  bool PreserveSurface = false;
  double SurfaceTolerance = 1e-6;

private:
  vtkCrossVolTetGenMesher(const vtkCrossVolTetGenMesher&) = delete;
  void operator=(const vtkCrossVolTetGenMesher&) = delete;
};
