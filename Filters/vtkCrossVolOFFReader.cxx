// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolOFFReader.h"

#include "SurfaceMesh.h"

#include <vtkCellArray.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <fstream>

vtkStandardNewMacro(vtkCrossVolOFFReader);

vtkCrossVolOFFReader::vtkCrossVolOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkCrossVolOFFReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  std::string header;
  return (in >> header) && header.size() >= 3 && header.compare(header.size() - 3, 3, "OFF") == 0;
}

int vtkCrossVolOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  if (this->FileName.empty())
  {
    vtkErrorMacro("No file name set");
    return 1;
  }
  crossvol::SurfaceMesh surface;
  const std::string error = crossvol::readOff(this->FileName, surface);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error);
    return 1;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(surface.points.size()));
  for (size_t i = 0; i < surface.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), surface.points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(surface.triangles.size()),
    3 * static_cast<vtkIdType>(surface.triangles.size()));
  for (const crossvol::Triangle& t : surface.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return 1;
}

void vtkCrossVolOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
