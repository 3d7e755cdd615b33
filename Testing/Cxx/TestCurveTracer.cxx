// SPDX-License-Identifier: AGPL-3.0-or-later
// The curve tracer in a pipeline: mesher -> template builder -> patch decomposition -> curve
// tracer, judged by the oracle's boundary mode and by the curves it adds; and its clear error on
// a template that does not fit the model.
#include "FilterTestSupport.h"

#include "vtkCrossVolCurveTracer.h"
#include "vtkCrossVolDecompositionValidator.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolTemplateBuilder.h"
#include "vtkCrossVolTetGenMesher.h"

#include <vtkCellType.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <set>

using namespace crossvol::test;

namespace
{
/// The unit cube meshed with its 8 corners (anchors 0..7) and, optionally, anchor 8 at the centre.
void configureCubeMesher(vtkCrossVolTetGenMesher* mesher, bool withCentre)
{
  std::vector<std::array<double, 3>> anchors;
  std::vector<long long> ids;
  for (int c = 0; c < 8; ++c)
  {
    anchors.push_back({ double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1) });
    ids.push_back(c);
  }
  if (withCentre)
  {
    anchors.push_back({ 0.5, 0.5, 0.5 });
    ids.push_back(8);
  }
  mesher->SetInputData(unitCube());
  mesher->SetAnchorsData(makeAnchors(anchors, ids));
  mesher->SetTargetNumberOfTets(3000);
}
} // namespace

TEST(CurveTracer, CubeWithCentreAnchorGetsEveryCurve)
{
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  configureCubeMesher(mesher, true);
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputConnection(mesher->GetOutputPort());
  vtkNew<vtkCrossVolPatchDecomposition> patches;
  patches->SetInputConnection(mesher->GetOutputPort());
  patches->SetTemplateConnection(builder->GetOutputPort());
  vtkNew<vtkCrossVolCurveTracer> tracer;
  tracer->SetInputConnection(patches->GetOutputPort());
  tracer->SetTemplateConnection(builder->GetOutputPort());
  std::vector<double> progress;
  recordProgress(tracer, progress);
  const std::vector<std::string> errors = updateCollectingErrors(tracer);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);

  vtkUnstructuredGrid* output = tracer->GetOutput();
  vtkUnstructuredGrid* psi = builder->GetOutput();
  const std::set<vtkIdType> boundaryCurves = domainsOf(patches->GetOutput(), VTK_LINE);
  // Every template edge has a curve now; the new ones are the interior edges (centre to corners).
  EXPECT_EQ(domainsOf(output, VTK_LINE), domainsOf(psi, VTK_LINE));
  EXPECT_EQ(tracer->GetNumberOfCurves(), static_cast<vtkIdType>(domainsOf(psi, VTK_LINE).size() - boundaryCurves.size()));
  EXPECT_GE(tracer->GetNumberOfCurves(), 8);
  EXPECT_NE(output->GetFieldData()->GetArray("NumberOfSplits"), nullptr);
  EXPECT_EQ(countNonPositiveTets(output), 0);
  EXPECT_EQ(countAnchors(output), 9);
  EXPECT_GE(output->GetNumberOfPoints(), patches->GetOutput()->GetNumberOfPoints());

  vtkNew<vtkCrossVolDecompositionValidator> validator;
  validator->SetInputData(output);
  validator->SetTemplateData(psi);
  validator->BoundaryOnlyOn();
  ASSERT_TRUE(updateCollectingErrors(validator).empty());
  EXPECT_EQ(validator->GetNumberOfViolations(), 0) << validator->GetViolation(0);
}

TEST(CurveTracer, TemplateOfOtherAnchorsIsRefused)
{
  vtkNew<vtkCrossVolTetGenMesher> withCentre;
  configureCubeMesher(withCentre, true);
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  builder->SetInputConnection(withCentre->GetOutputPort());
  vtkNew<vtkCrossVolTetGenMesher> cornersOnly;
  configureCubeMesher(cornersOnly, false);
  vtkNew<vtkCrossVolCurveTracer> tracer;
  tracer->SetInputConnection(cornersOnly->GetOutputPort());
  tracer->SetTemplateConnection(builder->GetOutputPort());
  const std::vector<std::string> errors = updateCollectingErrors(tracer);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("Cannot trace the interior curves: the model does not match the template"),
    std::string::npos)
    << errors.front();
  EXPECT_EQ(tracer->GetOutput()->GetNumberOfCells(), 0);
}
