// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolWarpQuality
 * @brief Scores any warp of a tet mesh against its source (DESIGN.md section 6; issue 5).
 *
 * Input: an unstructured grid whose points are the warped positions and whose point data holds
 * the source positions (a 3-component array, by default `SourcePosition`, as vtkCrossVolMVCWarp
 * writes it; any warp can be scored by adding that array).
 * Output: the same grid with cell data `Inverted` (1 where a tet that is positive at the source
 * positions is not positive after the warp, by exact orientation) and `L2Stretch` (both solids
 * scaled to equal volume; 0 for non-tet cells), and field data `InvertedTets`,
 * `InvertedFraction`, `L2StretchMean` (volume-weighted over non-inverted tets), `L2StretchMax`
 * (crossvol::measureMap, Filters/Core/MapQuality.h).
 * Errors: no tets, or no source-position array of 3 components: vtkErrorMacro and an empty
 * output.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <string>

class CROSSVOLFILTERS_EXPORT vtkCrossVolWarpQuality : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCrossVolWarpQuality* New();
  vtkTypeMacro(vtkCrossVolWarpQuality, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Name of the point-data array with the source positions (default "SourcePosition").
  vtkSetStdStringFromCharMacro(SourcePositionArray);
  vtkGetCharFromStdStringMacro(SourcePositionArray);
  ///@}
  ///@{
  /// Figures of the last update (also in the output's field data).
  vtkGetMacro(InvertedTets, vtkIdType);
  vtkGetMacro(L2StretchMean, double);
  vtkGetMacro(L2StretchMax, double);
  ///@}

protected:
  vtkCrossVolWarpQuality() = default;
  ~vtkCrossVolWarpQuality() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string SourcePositionArray = "SourcePosition";
  vtkIdType InvertedTets = 0;
  double L2StretchMean = 0;
  double L2StretchMax = 0;

private:
  vtkCrossVolWarpQuality(const vtkCrossVolWarpQuality&) = delete;
  void operator=(const vtkCrossVolWarpQuality&) = delete;
};
