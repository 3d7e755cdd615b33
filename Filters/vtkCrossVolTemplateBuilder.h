// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolTemplateBuilder
 * @brief Builds the template Psi (the base domains, paper section 2.4) from a base model.
 *
 * Input port 0: the base model grid (e.g. from vtkCrossVolTetGenMesher) with its anchors.
 * Input port 1 (optional): a user template grid (a `.vtu` on the same anchor ids).
 * Output: the template grid (DESIGN.md section 2): the anchors as points (point data
 * `AnchorId`), the base-domain tets (cell data `DomainId` = cell id), and every edge
 * (VTK_LINE) and face (VTK_TRIANGLE) once with its canonical id.
 *
 * Without a user template, the surface anchors are linked by non-crossing shortest surface
 * paths into a layout of triangular patches (on a copy of the model: the input is not changed),
 * the layout is straightened into a triangle mesh on the anchor positions, and TetGen
 * tetrahedralizes it with the interior anchors and no other vertex (crossvol::buildTemplate;
 * where the straight layout self-intersects on a genus-0 model without interior anchors, the
 * layout is realized as a convex polyhedron instead). With a user template, the filter only verifies it against the model (same
 * anchor ids, surface anchors on its boundary, interior ones inside, a closed manifold boundary
 * of the model's genus that does not self-intersect) and passes it through with canonical edge
 * and face ids.
 *
 * Field data: `ConvexRealization`: 1 when the template's positions come from the convex
 * realization rather than the anchors' positions (0 for a user template). Failures
 * (too few anchors for the genus, a self-intersecting straight layout, a layout that TetGen
 * cannot tetrahedralize without Steiner points, a template that does not match) raise an error
 * naming the anchors or faces at fault and leave the output empty.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class CROSSVOLFILTERS_EXPORT vtkCrossVolTemplateBuilder : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolTemplateBuilder* New();
  vtkTypeMacro(vtkCrossVolTemplateBuilder, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connects a user template (port 1); the filter then verifies and passes it through.
  void SetTemplateConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTemplateData(vtkDataObject* psi) { this->SetInputData(1, psi); }

  /// Whether the last template was realized convexly (see `ConvexRealization` above).
  vtkGetMacro(ConvexRealization, bool);

protected:
  vtkCrossVolTemplateBuilder();
  ~vtkCrossVolTemplateBuilder() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ConvexRealization = false;

private:
  vtkCrossVolTemplateBuilder(const vtkCrossVolTemplateBuilder&) = delete;
  void operator=(const vtkCrossVolTemplateBuilder&) = delete;
};
