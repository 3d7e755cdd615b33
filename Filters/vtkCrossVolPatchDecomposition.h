// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolPatchDecomposition
 * @brief Decomposes a model's boundary surface into patches consistent with the template
 * (paper section 2.1): the initial front of the volumetric construction.
 *
 * Input port 0: a model grid with anchors. Input port 1: the template (from
 * vtkCrossVolTemplateBuilder or a user `.vtu`).
 * Output: the model grid with the boundary curves (VTK_LINE, `DomainId` = template edge id) and
 * the boundary patches (VTK_TRIANGLE, `DomainId` = template face id) added. Every boundary edge
 * of the template becomes a path of surface edges between its two anchors; paths do not cross,
 * share no vertex but their anchors and leave every anchor in the template's cyclic order. Where
 * paths need room the mesh is refined: new points are appended, so the input's point ids stay
 * valid. Field data: `NumberOfSplits` (those refinements).
 *
 * The model must match the template: the same anchor ids, its surface anchors on the
 * template's boundary and its interior anchors inside, and a boundary of the same genus.
 * Otherwise, or when a path cannot be traced, an error names the anchors or template entities
 * at fault and the output is empty.
 */
#pragma once

#include "CrossVolFiltersModule.h"
#include "vtkCrossVolStageAlgorithm.h"

class CROSSVOLFILTERS_EXPORT vtkCrossVolPatchDecomposition : public vtkCrossVolStageAlgorithm
{
public:
  static vtkCrossVolPatchDecomposition* New();
  vtkTypeMacro(vtkCrossVolPatchDecomposition, vtkCrossVolStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkCrossVolPatchDecomposition() = default;
  ~vtkCrossVolPatchDecomposition() override = default;
  std::string RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi) override;
  const char* StageDescription() const override;

private:
  vtkCrossVolPatchDecomposition(const vtkCrossVolPatchDecomposition&) = delete;
  void operator=(const vtkCrossVolPatchDecomposition&) = delete;
};
