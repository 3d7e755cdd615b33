// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkCrossVolTemplateBuilder.h"

#include "BoundaryDecomposition.h"
#include "CrossVolFieldData.h"
#include "CrossVolGridConversion.h"
#include "CrossVolProgress.h"
#include "TemplateBuilder.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkCrossVolTemplateBuilder);

vtkCrossVolTemplateBuilder::vtkCrossVolTemplateBuilder()
{
  this->SetNumberOfInputPorts(2);
}

int vtkCrossVolTemplateBuilder::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkCrossVolTemplateBuilder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace bridge = crossvol::vtkbridge;
  vtkUnstructuredGrid* modelInput = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* userTemplate = vtkUnstructuredGrid::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  output->Initialize();
  this->ConvexRealization = false;

  crossvol::ModelComplex model;
  crossvol::TemplateComplex psi;
  bool convex = false;
  std::string error = bridge::readModel(modelInput, model);
  if (error.empty() && userTemplate)
  {
    error = bridge::readTemplate(userTemplate, psi);
    error = error.empty() ? error : "the user template is invalid: " + error;
  }
  else if (error.empty())
  {
    // buildTemplate checks the anchor count for the genus first (checkLayoutAnchorCount).
    crossvol::TemplateBuildResult built = crossvol::buildTemplate(model, bridge::progressOf(this, 0.0, 0.9));
    error = built.error;
    psi = std::move(built.psi);
    convex = built.convexRealization;
  }
  // Also for a built template: a layout that lost or moved an anchor is caught here, not by the
  // next filter.
  if (error.empty())
  {
    error = crossvol::verifyTemplateAgainstModel(psi, model);
    error = error.empty() ? error : "the template does not match the model: " + error;
  }
  if (!error.empty())
  {
    vtkErrorMacro("Cannot build the template: " << error);
    return 1;
  }

  bridge::writeTemplate(psi, output);
  this->ConvexRealization = convex;
  bridge::addFieldValue(output->GetFieldData(), "ConvexRealization", vtkIdType{ convex ? 1 : 0 });
  vtkDebugMacro(<< "template: " << psi.anchorIds.size() << " anchors, " << psi.cellFaces.size()
                << " cells, " << psi.faces.size() << " faces, " << psi.edges.size() << " edges");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCrossVolTemplateBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConvexRealization: " << this->ConvexRealization << "\n";
}
