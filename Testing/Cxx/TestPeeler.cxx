// SPDX-License-Identifier: AGPL-3.0-or-later
// The Peeler in a pipeline on the case the advancing front decomposes today, sphere.off with 4
// farthest-point anchors (a one-cell template): after the patch decomposition, or after the
// curve tracer, every tet must land in C-poly 0 and the full oracle must accept the model; and a
// model whose boundary is not decomposed must be refused with a clear error.
#include "FilterTestSupport.h"

#include "vtkCrossVolCurveTracer.h"
#include "vtkCrossVolDecompositionValidator.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolTemplateBuilder.h"

#include <vtkCellType.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

using namespace crossvol::test;

namespace
{
/// sphere.off meshed with 4 farthest-point anchors, its template, and its boundary decomposed.
struct SphereCase
{
  vtkSmartPointer<vtkUnstructuredGrid> model;
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  vtkNew<vtkCrossVolPatchDecomposition> patches;

  SphereCase()
  {
    vtkSmartPointer<vtkPolyData> sphere = readOff(meshPath("sphere.off"));
    model = meshModel(sphere, farthestPoints(sphere, 4), { 0, 1, 2, 3 });
    builder->SetInputData(model);
    patches->SetInputData(model);
    patches->SetTemplateConnection(builder->GetOutputPort());
  }
};

/// Runs the Peeler on `input` and checks its result: no error, progress to the end, every tet in
/// C-poly 0, the figures in the field data, and no violation of the full oracle.
void expectOneCPoly(vtkAlgorithmOutput* input, vtkAlgorithmOutput* psi)
{
  vtkNew<vtkCrossVolPeeler> peeler;
  peeler->SetInputConnection(input);
  peeler->SetTemplateConnection(psi);
  std::vector<double> progress;
  recordProgress(peeler, progress);
  const std::vector<std::string> errors = updateCollectingErrors(peeler);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);

  vtkUnstructuredGrid* output = peeler->GetOutput();
  EXPECT_GT(countTets(output), 0);
  EXPECT_EQ(domainsOf(output, VTK_TETRA), std::set<vtkIdType>{ 0 });
  EXPECT_EQ(countNonPositiveTets(output), 0);
  EXPECT_EQ(countAnchors(output), 4);
  // One cell: its six edges and four faces are all on the boundary, nothing interior to build.
  EXPECT_EQ(peeler->GetNumberOfCurves(), 0);
  EXPECT_EQ(peeler->GetNumberOfPatches(), 0);
  for (const char* name : { "NumberOfSplits",
         "NumberOfCurves",
         "NumberOfPatches",
         "CurveSeconds",
         "PatchSeconds",
         "LabelSeconds",
         "CurvesTracedFirst",
         "FailedOrderSeconds",
         "PatchesRebuiltForAnchors",
         "CurvesMoved",
         "PatchesTakenOut" })
  {
    EXPECT_NE(output->GetFieldData()->GetArray(name), nullptr) << name;
  }

  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputData(output);
  validator->SetTemplateConnection(psi);
  ASSERT_TRUE(updateCollectingErrors(validator).empty());
  EXPECT_EQ(validator->GetNumberOfViolations(), 0) << validator->GetViolation(0);
}
} // namespace

TEST(Peeler, SphereWithFourAnchorsIsOneCPoly)
{
  SphereCase sphere;
  expectOneCPoly(sphere.patches->GetOutputPort(), sphere.builder->GetOutputPort());
}

TEST(Peeler, AfterTheCurveTracerGivesTheSame)
{
  SphereCase sphere;
  vtkNew<vtkCrossVolCurveTracer> tracer;
  tracer->SetInputConnection(sphere.patches->GetOutputPort());
  tracer->SetTemplateConnection(sphere.builder->GetOutputPort());
  expectOneCPoly(tracer->GetOutputPort(), sphere.builder->GetOutputPort());
}

TEST(Peeler, UndecomposedBoundaryIsAnError)
{
  SphereCase sphere;
  vtkNew<vtkCrossVolPeeler> peeler;
  peeler->SetInputData(sphere.model); // the mesher's output, no patch decomposition
  peeler->SetTemplateConnection(sphere.builder->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(peeler);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("Cannot decompose the interior: the boundary is not decomposed"),
    std::string::npos)
    << errors.front();
  EXPECT_EQ(peeler->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(peeler->GetOutput()->GetNumberOfPoints(), 0);
}
