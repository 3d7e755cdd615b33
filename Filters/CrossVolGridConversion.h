// SPDX-License-Identifier: AGPL-3.0-or-later
// The one place where VTK data and the core's structures meet (DESIGN.md section 2).
//
// A model is one vtkUnstructuredGrid: VTK_TETRA cells are the solid, VTK_TRIANGLE cells are patch
// faces, VTK_LINE cells are curve edges, VTK_VERTEX cells mark anchors. Point data `AnchorId`
// (vtkIdTypeArray, -1 elsewhere) is authoritative for anchors; cell data `DomainId` gives each
// cell its template entity in the cell's own dimension (-1 = not assigned yet).
// The template uses the same convention: its points are the anchors, its tets the base-domain
// cells, and it lists every edge (VTK_LINE) and face (VTK_TRIANGLE) once with its canonical id.
//
// Every filter reads its inputs and writes its outputs through these functions, so the contract
// lives in one file. This header is not wrapped (it exposes core types).
#pragma once

#include "AnchorSet.h"
#include "CellComplex.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

class vtkDataSet;
class vtkPointSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace crossvol::vtkbridge
{
inline constexpr const char* AnchorIdArrayName = "AnchorId";
inline constexpr const char* DomainIdArrayName = "DomainId";

/// Reads a model grid. Non-tet 3D cells are an error; lines/triangles become the skeleton.
/// Returns an empty string on success, else what is wrong with the grid.
std::string readModel(vtkUnstructuredGrid* grid, ModelComplex& model);
/// Writes a model grid (replaces the output's content).
void writeModel(const ModelComplex& model, vtkUnstructuredGrid* output);

std::string readTemplate(vtkUnstructuredGrid* grid, TemplateComplex& psi);
/// Reads a model and its template and checks that they belong together
/// (verifyTemplateAgainstModel) before a stage works on them: a mismatch would otherwise surface
/// far from its cause, as some curve or patch that cannot be built.
std::string readModelAndTemplate(
  vtkUnstructuredGrid* modelGrid, vtkUnstructuredGrid* templateGrid, ModelComplex& model, TemplateComplex& psi);
/// The same with the template already read (it is only read here: safe to call for two models
/// on two threads, each with its own grid).
std::string readModelOfTemplate(vtkUnstructuredGrid* modelGrid,
  const TemplateComplex& psi,
  ModelComplex& model);
void writeTemplate(const TemplateComplex& psi, vtkUnstructuredGrid* output);

/// Reads a surface from polygons (and triangle strips) of a vtkPolyData, fan-triangulating
/// polygons. Lines and vertices are ignored.
std::string readSurface(vtkPolyData* input, SurfaceMesh& surface);

/// Reads anchors from any point set: positions are its points, ids come from the point-data
/// array `AnchorId` when present, else 0..n-1.
std::string readAnchors(vtkDataSet* input, std::vector<Anchor>& anchors);
} // namespace crossvol::vtkbridge
