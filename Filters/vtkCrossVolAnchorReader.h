// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolAnchorReader
 * @brief Reads anchors from a CSV file with the header `id,x,y,z`.
 *
 * Output: vtkPolyData with one point and one VTK_VERTEX cell per anchor and point data `AnchorId`.
 * A missing header, non-numeric fields, a wrong field count or duplicate ids give an error naming
 * the line and an empty output.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class CROSSVOLFILTERS_EXPORT vtkCrossVolAnchorReader : public vtkPolyDataAlgorithm
{
public:
  static vtkCrossVolAnchorReader* New();
  vtkTypeMacro(vtkCrossVolAnchorReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

protected:
  vtkCrossVolAnchorReader();
  ~vtkCrossVolAnchorReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkCrossVolAnchorReader(const vtkCrossVolAnchorReader&) = delete;
  void operator=(const vtkCrossVolAnchorReader&) = delete;
};
