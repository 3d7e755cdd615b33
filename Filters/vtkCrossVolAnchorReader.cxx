// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolAnchorReader.h"

#include "AnchorSet.h"
#include "CrossVolGridConversion.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkCrossVolAnchorReader);

vtkCrossVolAnchorReader::vtkCrossVolAnchorReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkCrossVolAnchorReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  if (this->FileName.empty())
  {
    vtkErrorMacro("No file name set");
    return 1;
  }
  std::vector<crossvol::Anchor> anchors;
  const std::string error = crossvol::readAnchorsCsv(this->FileName, anchors);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot read anchors from " << this->FileName << ": " << error);
    return 1;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(crossvol::vtkbridge::AnchorIdArrayName);
  vtkNew<vtkCellArray> vertices;
  for (const crossvol::Anchor& anchor : anchors)
  {
    const vtkIdType p = points->InsertNextPoint(anchor.position.data());
    ids->InsertNextValue(anchor.id);
    vertices->InsertNextCell(1, &p);
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(ids);
  return 1;
}

void vtkCrossVolAnchorReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
