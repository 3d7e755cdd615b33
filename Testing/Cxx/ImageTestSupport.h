// SPDX-License-Identifier: AGPL-3.0-or-later
// Shared by the image regression tests: a fixed categorical colouring of DomainId, a model's cells
// of one type as polydata, the actors for patches / C-polys and curves, and the end of every
// test: render, compare with the baseline named after the test (vtk_add_test_cxx passes it with
// -V), optionally go interactive (-I), and turn the verdict into the exit code.
#pragma once

#include <vtkActor.h>
#include <vtkExtractCellsByType.h>
#include <vtkGeometryFilter.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>
#include <vtkTubeFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVariant.h>

#include <cstdlib>
#include <string>

namespace crossvol::test
{
/// One distinct colour per id (a fixed qualitative palette, cycled), annotated "<label> <id>", so
/// that neighbouring patches or C-polys differ and the picture does not depend on a colour-map
/// range.
inline void setUpCategories(vtkLookupTable* table, vtkIdType categories, const std::string& label)
{
  static const double Palette[10][3] = { { 0.12, 0.47, 0.71 }, { 1.00, 0.50, 0.05 },
    { 0.17, 0.63, 0.17 }, { 0.84, 0.15, 0.16 }, { 0.58, 0.40, 0.74 }, { 0.55, 0.34, 0.29 },
    { 0.89, 0.47, 0.76 }, { 0.50, 0.50, 0.50 }, { 0.74, 0.74, 0.13 }, { 0.09, 0.75, 0.81 } };
  table->IndexedLookupOn();
  table->SetNumberOfTableValues(categories);
  for (vtkIdType id = 0; id < categories; ++id)
  {
    const double* rgb = Palette[id % 10];
    table->SetTableValue(id, rgb[0], rgb[1], rgb[2]);
    table->SetAnnotation(vtkVariant(id), label + " " + std::to_string(id));
  }
}

/// The grid's cells of one type as polydata (the outer surface, for 3D cells).
inline vtkSmartPointer<vtkPolyData> cellsOfType(vtkUnstructuredGrid* grid, int type)
{
  vtkNew<vtkExtractCellsByType> extract;
  extract->SetInputData(grid);
  extract->AddCellType(type);
  vtkNew<vtkGeometryFilter> geometry;
  geometry->SetInputConnection(extract->GetOutputPort());
  geometry->Update();
  return geometry->GetOutput();
}

/// The cells coloured by their cell data DomainId through `categories` (see setUpCategories).
inline vtkSmartPointer<vtkActor> domainActor(vtkPolyData* cells, vtkLookupTable* categories)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cells);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("DomainId");
  mapper->SetLookupTable(categories);
  mapper->UseLookupTableScalarRangeOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// The lines drawn as thin dark tubes.
inline vtkSmartPointer<vtkActor> curveActor(vtkPolyData* lines, double radius)
{
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(lines);
  tubes->SetRadius(radius);
  tubes->SetNumberOfSides(8);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tubes->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.05, 0.05, 0.05);
  return actor;
}

inline int compareWithBaseline(vtkRenderWindow* window, int argc, char* argv[])
{
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
} // namespace crossvol::test
