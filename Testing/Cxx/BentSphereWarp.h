// SPDX-License-Identifier: AGPL-3.0-or-later
// The warp that works today, as a pipeline for the structure-transfer tests (filter and image):
// sphere.off with its 4 farthest-point anchors (a one-cell template) warped into its bent,
// independently and more densely meshed copy, the anchors moved by the same bend - the pair
// TestMVCWarp.cxx builds (0 inverted tets). Header-only and free of GoogleTest, so that both
// test executables can use it.
#pragma once

#include "ModelTestSupport.h" // farthestPoints, makeAnchors

#include "AnchorSampling.h" // crossvol::Bend

#include "vtkCrossVolMVCWarp.h"
#include "vtkCrossVolOFFReader.h"
#include "vtkCrossVolPatchDecomposition.h"
#include "vtkCrossVolPeeler.h"
#include "vtkCrossVolTemplateBuilder.h"
#include "vtkCrossVolTetGenMesher.h"

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace crossvol::test
{
struct BentSphereWarp
{
  vtkSmartPointer<vtkPolyData> sphere; ///< the source surface
  vtkNew<vtkPolyData> bent;            ///< the target surface
  vtkNew<vtkCrossVolTetGenMesher> sourceMesher;
  vtkNew<vtkCrossVolTetGenMesher> targetMesher;
  vtkNew<vtkCrossVolTemplateBuilder> builder;
  vtkNew<vtkCrossVolPatchDecomposition> sourcePatches;
  vtkNew<vtkCrossVolPeeler> sourcePeeler;
  vtkNew<vtkCrossVolPatchDecomposition> targetPatches;
  vtkNew<vtkCrossVolPeeler> targetPeeler;
  vtkNew<vtkCrossVolMVCWarp> warp;

  /// The pipeline, not updated; `meshDirectory` holds sphere.off.
  explicit BentSphereWarp(const std::string& meshDirectory)
  {
    vtkNew<vtkCrossVolOFFReader> reader;
    reader->SetFileName((meshDirectory + "/sphere.off").c_str());
    reader->Update();
    sphere = reader->GetOutput();
    const std::vector<std::array<double, 3>> anchors = farthestPoints(sphere, 4);
    double bounds[6];
    sphere->GetBounds(bounds);
    crossvol::Bend bend; // what crossvol::bendAcross(surface, 0.6) gives: the surface's x range
    bend.xMin = bounds[0];
    bend.xMax = bounds[1];
    bend.maxAngle = 0.6;
    bent->DeepCopy(sphere);
    for (vtkIdType p = 0; p < bent->GetNumberOfPoints(); ++p)
    {
      crossvol::Vec3 x;
      bent->GetPoint(p, x.data());
      bent->GetPoints()->SetPoint(p, bend(x).data());
    }
    std::vector<std::array<double, 3>> bentAnchors;
    for (const std::array<double, 3>& a : anchors)
    {
      bentAnchors.push_back(bend(a));
    }

    sourceMesher->SetInputData(sphere);
    sourceMesher->SetAnchorsData(makeAnchors(anchors, { 0, 1, 2, 3 }));
    sourceMesher->SetTargetNumberOfTets(3000);
    targetMesher->SetInputData(bent);
    targetMesher->SetAnchorsData(makeAnchors(bentAnchors, { 0, 1, 2, 3 }));
    targetMesher->SetTargetNumberOfTets(6000); // independently, more densely
    builder->SetInputConnection(sourceMesher->GetOutputPort());
    sourcePatches->SetInputConnection(sourceMesher->GetOutputPort());
    sourcePatches->SetTemplateConnection(builder->GetOutputPort());
    sourcePeeler->SetInputConnection(sourcePatches->GetOutputPort());
    sourcePeeler->SetTemplateConnection(builder->GetOutputPort());
    targetPatches->SetInputConnection(targetMesher->GetOutputPort());
    targetPatches->SetTemplateConnection(builder->GetOutputPort());
    targetPeeler->SetInputConnection(targetPatches->GetOutputPort());
    targetPeeler->SetTemplateConnection(builder->GetOutputPort());
    warp->SetSourceConnection(sourcePeeler->GetOutputPort());
    warp->SetTargetConnection(targetPeeler->GetOutputPort());
    warp->SetTemplateConnection(builder->GetOutputPort());
  }
};

/// A copy of the surface scaled by `factor` about the mean of its points (inside a star-shaped
/// solid such as the sphere for factor < 1).
inline vtkSmartPointer<vtkPolyData> scaledAboutCentroid(vtkPolyData* surface, double factor)
{
  double centroid[3] = { 0, 0, 0 };
  const vtkIdType n = surface->GetNumberOfPoints();
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double* x = surface->GetPoint(p);
    for (int axis = 0; axis < 3; ++axis)
    {
      centroid[axis] += x[axis] / static_cast<double>(n);
    }
  }
  auto scaled = vtkSmartPointer<vtkPolyData>::New();
  scaled->DeepCopy(surface);
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    for (int axis = 0; axis < 3; ++axis)
    {
      x[axis] = centroid[axis] + factor * (x[axis] - centroid[axis]);
    }
    scaled->GetPoints()->SetPoint(p, x);
  }
  return scaled;
}
} // namespace crossvol::test
