// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolAnchorAttacher
 * @brief Attaches anchors to an existing tetrahedral mesh, making each one a mesh vertex.
 *
 * Input port 0: a tetrahedral vtkUnstructuredGrid (e.g. a `.vtu` from any mesher).
 * Input port 1: anchors (any point set; ids from point data `AnchorId`, else 0..n-1).
 * Output: a model grid (DESIGN.md section 2). An anchor within SnapTolerance (relative to the
 * bounding-box diagonal) of a vertex takes that vertex; otherwise a vertex is inserted at its exact
 * position by splitting the tet, face or edge that contains it. Inserted points are appended, so
 * the input's point ids stay valid; only the contract's arrays are carried to the output.
 * Anchors outside the mesh are an error (empty output).
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class CROSSVOLFILTERS_EXPORT vtkCrossVolAnchorAttacher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolAnchorAttacher* New();
  vtkTypeMacro(vtkCrossVolAnchorAttacher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetAnchorsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetAnchorsData(vtkDataObject* anchors) { this->SetInputData(1, anchors); }

  ///@{
  /// Snap distance relative to the bounding-box diagonal (default 1e-6).
  vtkSetClampMacro(SnapTolerance, double, 0.0, 1.0);
  vtkGetMacro(SnapTolerance, double);
  ///@}

  ///@{
  /// Figures of the last run.
  vtkGetMacro(NumberOfSnappedAnchors, vtkIdType);
  vtkGetMacro(NumberOfInsertedAnchors, vtkIdType);
  ///@}

protected:
  vtkCrossVolAnchorAttacher();
  ~vtkCrossVolAnchorAttacher() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SnapTolerance = 1e-6;
  vtkIdType NumberOfSnappedAnchors = 0;
  vtkIdType NumberOfInsertedAnchors = 0;

private:
  vtkCrossVolAnchorAttacher(const vtkCrossVolAnchorAttacher&) = delete;
  void operator=(const vtkCrossVolAnchorAttacher&) = delete;
};
