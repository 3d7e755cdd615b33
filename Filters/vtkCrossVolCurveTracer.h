// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolCurveTracer
 * @brief Traces the template's interior edges as curves through the solid (paper section 3.1).
 *
 * Input port 0: a model grid whose boundary is decomposed (vtkCrossVolPatchDecomposition).
 * Input port 1: the template.
 * Output: the model grid with a curve (VTK_LINE cells, `DomainId` = template edge id) for every
 * interior template edge that had none. Each curve is a shortest path of mesh edges between its
 * two anchors whose inner vertices lie strictly inside the solid and on no other curve or patch.
 * Where no such path exists over mesh edges, faces are split at their centroids (virtual edges):
 * new points are appended, so the input's point ids stay valid. Field data: `NumberOfSplits`.
 *
 * When a curve cannot be traced, the error names the template edge and its anchors and the
 * output is empty. This filter exposes the core operator the volumetric construction (Peeler)
 * also uses for each C-poly's missing curves.
 */
#pragma once

#include "CrossVolFiltersModule.h"
#include "vtkCrossVolStageAlgorithm.h"

class CROSSVOLFILTERS_EXPORT vtkCrossVolCurveTracer : public vtkCrossVolStageAlgorithm
{
public:
  static vtkCrossVolCurveTracer* New();
  vtkTypeMacro(vtkCrossVolCurveTracer, vtkCrossVolStageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Curves traced by the last update.
  vtkGetMacro(NumberOfCurves, vtkIdType);

protected:
  vtkCrossVolCurveTracer() = default;
  ~vtkCrossVolCurveTracer() override = default;
  std::string RunStage(crossvol::ModelComplex& model, const crossvol::TemplateComplex& psi) override;
  const char* StageDescription() const override;

  vtkIdType NumberOfCurves = 0;

private:
  vtkCrossVolCurveTracer(const vtkCrossVolCurveTracer&) = delete;
  void operator=(const vtkCrossVolCurveTracer&) = delete;
};
