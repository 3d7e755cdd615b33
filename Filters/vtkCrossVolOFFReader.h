// SPDX-License-Identifier: AGPL-3.0-or-later
/**
 * @class vtkCrossVolOFFReader
 * @brief Reads an OFF surface (Geomview Object File Format) into vtkPolyData.
 *
 * VTK has no OFF reader; libcgal-demo's meshes (and many others) come as OFF. Polygons are
 * fan-triangulated on reading. Malformed files give an error with the line
 * number and an empty output.
 */
#pragma once

#include "CrossVolFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class CROSSVOLFILTERS_EXPORT vtkCrossVolOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkCrossVolOFFReader* New();
  vtkTypeMacro(vtkCrossVolOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// True when the file starts with an OFF header (used by ParaView's reader factory).
  static int CanReadFile(const char* fileName);

protected:
  vtkCrossVolOFFReader();
  ~vtkCrossVolOFFReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkCrossVolOFFReader(const vtkCrossVolOFFReader&) = delete;
  void operator=(const vtkCrossVolOFFReader&) = delete;
};
