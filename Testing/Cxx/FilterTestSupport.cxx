// SPDX-License-Identifier: AGPL-3.0-or-later
#include "FilterTestSupport.h"

#include "AnchorSampling.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolTetGenMesher.h"

#include <ExactPredicates.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <stdexcept>

namespace crossvol::test
{
std::string meshPath(const std::string& name)
{
  return std::string(CROSSVOL_TEST_MESH_DIR) + "/" + name;
}

std::string examplePath(const std::string& name)
{
  return std::string(CROSSVOL_EXAMPLE_DATA_DIR) + "/" + name;
}

std::string temporaryPath(const std::string& name)
{
  static std::atomic<int> counter{ 0 };
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return "/tmp/crossvol-test-" + std::string(info ? info->name() : "x") + "-" +
    std::to_string(counter++) + "-" + name;
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

vtkSmartPointer<vtkPolyData> readOff(const std::string& path)
{
  vtkNew<vtkCrossVolOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> makeSurface(
  const std::vector<std::array<double, 3>>& points, const std::vector<std::array<int, 3>>& triangles)
{
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  for (const auto& p : points)
  {
    vtkpoints->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(vtkpoints);
  surface->SetPolys(polys);
  return surface;
}

vtkSmartPointer<vtkPolyData> unitCube()
{
  return makeSurface({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
                       { 1, 1, 1 }, { 0, 1, 1 } },
    { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 }, { 0, 5, 4 }, { 1, 2, 6 },
      { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } });
}

vtkSmartPointer<vtkUnstructuredGrid> meshModel(vtkPolyData* surface,
  const std::vector<std::array<double, 3>>& anchors, const std::vector<long long>& ids, vtkIdType tets)
{
  vtkNew<vtkCrossVolTetGenMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetAnchorsData(makeAnchors(anchors, ids));
  mesher->SetTargetNumberOfTets(tets);
  EXPECT_TRUE(updateCollectingErrors(mesher).empty());
  auto model = vtkSmartPointer<vtkUnstructuredGrid>::New();
  model->ShallowCopy(mesher->GetOutput());
  return model;
}

BentCopy bentCopy(vtkPolyData* surface, const std::vector<std::array<double, 3>>& anchors, double maxAngle)
{
  double bounds[6];
  surface->GetBounds(bounds);
  crossvol::Bend bend;
  bend.xMin = bounds[0];
  bend.xMax = bounds[1];
  bend.maxAngle = maxAngle;
  BentCopy bent;
  bent.surface = vtkSmartPointer<vtkPolyData>::New();
  bent.surface->DeepCopy(surface);
  for (vtkIdType p = 0; p < bent.surface->GetNumberOfPoints(); ++p)
  {
    crossvol::Vec3 x;
    bent.surface->GetPoint(p, x.data());
    bent.surface->GetPoints()->SetPoint(p, bend(x).data());
  }
  for (const std::array<double, 3>& a : anchors)
  {
    bent.anchors.push_back(bend(a));
  }
  return bent;
}

namespace
{
void collect(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<std::vector<std::string>*>(clientData)->push_back(static_cast<const char*>(callData));
}
} // namespace

DecompositionPipeline::DecompositionPipeline()
  : patches(vtkSmartPointer<vtkCrossVolPatchDecomposition>::New())
  , peeler(vtkSmartPointer<vtkCrossVolPeeler>::New())
{
}

DecompositionPipeline::~DecompositionPipeline() = default;

void DecompositionPipeline::connect(vtkUnstructuredGrid* model, vtkAlgorithmOutput* psi)
{
  this->patches->SetInputData(model);
  this->patches->SetTemplateConnection(psi);
  this->peeler->SetInputConnection(this->patches->GetOutputPort());
  this->peeler->SetTemplateConnection(psi);
}

std::vector<std::string> updateCollectingErrors(vtkAlgorithm* algorithm)
{
  return updateCollecting(algorithm, vtkCommand::ErrorEvent);
}

std::vector<std::string> updateCollecting(vtkAlgorithm* algorithm, unsigned long event)
{
  std::vector<std::string> messages;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(collect);
  callback->SetClientData(&messages);
  const unsigned long tag = algorithm->AddObserver(event, callback);
  algorithm->Update();
  algorithm->RemoveObserver(tag);
  return messages;
}

void recordProgress(vtkAlgorithm* algorithm, std::vector<double>& values)
{
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&values);
  callback->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData));
  });
  algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
}

std::vector<Tet> tetsOf(vtkUnstructuredGrid* grid)
{
  std::vector<Tet> tets;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) == VTK_TETRA)
    {
      grid->GetCellPoints(c, ids);
      tets.push_back({ static_cast<Id>(ids->GetId(0)), static_cast<Id>(ids->GetId(1)),
        static_cast<Id>(ids->GetId(2)), static_cast<Id>(ids->GetId(3)) });
    }
  }
  return tets;
}

long long countTets(vtkUnstructuredGrid* grid)
{
  long long count = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    count += grid->GetCellType(c) == VTK_TETRA ? 1 : 0;
  }
  return count;
}

long long countAnchors(vtkUnstructuredGrid* grid)
{
  vtkDataArray* ids = grid->GetPointData()->GetArray("AnchorId");
  long long count = 0;
  for (vtkIdType p = 0; ids && p < grid->GetNumberOfPoints(); ++p)
  {
    count += ids->GetTuple1(p) >= 0 ? 1 : 0;
  }
  return count;
}

long long countNonPositiveTets(vtkUnstructuredGrid* grid)
{
  long long count = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_TETRA)
    {
      continue;
    }
    grid->GetCellPoints(c, ids);
    crossvol::Vec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(ids->GetId(k), p[k].data());
    }
    count += crossvol::orientation(p[0], p[1], p[2], p[3]) <= 0 ? 1 : 0;
  }
  return count;
}

std::array<double, 3> anchorPosition(vtkUnstructuredGrid* grid, long long id)
{
  vtkDataArray* ids = grid->GetPointData()->GetArray("AnchorId");
  vtkIdType found = -1;
  for (vtkIdType p = 0; ids && p < grid->GetNumberOfPoints(); ++p)
  {
    if (static_cast<long long>(ids->GetTuple1(p)) == id)
    {
      if (found >= 0)
      {
        throw std::runtime_error("anchor " + std::to_string(id) + " is on two vertices");
      }
      found = p;
    }
  }
  if (found < 0)
  {
    throw std::runtime_error("anchor " + std::to_string(id) + " is on no vertex");
  }
  std::array<double, 3> position;
  grid->GetPoint(found, position.data());
  return position;
}
} // namespace crossvol::test
