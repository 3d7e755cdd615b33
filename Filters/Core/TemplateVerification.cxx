// SPDX-License-Identifier: AGPL-3.0-or-later
// The checks of a template against a model (verifyTemplateAgainstModel()) and of a model's
// boundary topology (boundaryTopology(), minimumLayoutAnchors(), checkLayoutAnchorCount()).
#include "TemplateBuilder.h"

#include "FaceSetTopology.h"
#include "TemplateTopology.h"

#include <cmath>
#include <map>
#include <set>

namespace crossvol
{
namespace
{
using templates::analyzeClosedSurface;
using templates::findCrossings;
using templates::genusText;
using templates::idList;
using templates::SurfaceCheck;

// ---------------------------------------------------------------------------------------------
// Template against model.

/// The template's boundary faces, oriented outwards.
std::vector<Triangle> boundaryFacesOf(const TemplateComplex& psi)
{
  std::vector<Triangle> faces;
  for (std::size_t f = 0; f < psi.faces.size(); ++f)
  {
    if (psi.isBoundaryFace(static_cast<Id>(f)))
    {
      faces.push_back(psi.orientedBoundaryFace(static_cast<Id>(f)));
    }
  }
  return faces;
}

/// The faces by point index, for the self-intersection detector.
std::vector<Triangle> facesByPoint(const TemplateComplex& psi, const std::vector<Triangle>& faces)
{
  std::vector<Triangle> byPoint;
  for (const Triangle& face : faces)
  {
    byPoint.push_back(
      { psi.pointOfAnchor(face[0]), psi.pointOfAnchor(face[1]), psi.pointOfAnchor(face[2]) });
  }
  return byPoint;
}

/// anchor id -> model vertex; an id on two vertices is an error.
std::string modelAnchors(const ModelComplex& model, std::map<Id, Id>& vertexOf)
{
  for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()); ++v)
  {
    const Id a = model.anchorOfPoint[v];
    if (a != InvalidId && !vertexOf.emplace(a, v).second)
    {
      return "anchor " + std::to_string(a) + " is on two model vertices (" +
             std::to_string(vertexOf[a]) + " and " + std::to_string(v) + ")";
    }
  }
  return {};
}

std::string compareAnchorIds(const TemplateComplex& psi, const std::map<Id, Id>& vertexOf)
{
  const std::set<Id> inTemplate(psi.anchorIds.begin(), psi.anchorIds.end());
  std::vector<Id> onlyModel, onlyTemplate;
  for (const auto& entry : vertexOf)
  {
    if (!inTemplate.count(entry.first))
    {
      onlyModel.push_back(entry.first);
    }
  }
  for (const Id a : inTemplate)
  {
    if (!vertexOf.count(a))
    {
      onlyTemplate.push_back(a);
    }
  }
  if (onlyModel.empty() && onlyTemplate.empty())
  {
    return {};
  }
  return "the anchor ids of the model and the template differ: only in the model: " +
         (onlyModel.empty() ? "none" : idList(onlyModel)) +
         "; only in the template: " + (onlyTemplate.empty() ? "none" : idList(onlyTemplate));
}

std::string compareSurfaceAnchors(const TemplateComplex& psi, const ModelComplex& model,
  const std::map<Id, Id>& vertexOf)
{
  for (const auto& [a, v] : vertexOf)
  {
    const bool onModelSurface = model.mesh.isBoundaryVertex(v);
    if (onModelSurface != psi.isBoundaryAnchor(a))
    {
      return "anchor " + std::to_string(a) +
             (onModelSurface ? " is on the model's surface but inside the template"
                             : " is inside the model but on the template's boundary") +
             "; a surface anchor must be a boundary vertex of both (move it onto or off the "
             "surface, or fix the template)";
    }
  }
  return {};
}

std::string compareGenus(const ClosedSurfaceTopology& model, const ClosedSurfaceTopology& psi)
{
  if (model.components == psi.components &&
      model.eulerCharacteristic == psi.eulerCharacteristic)
  {
    return {};
  }
  const auto describe = [](const ClosedSurfaceTopology& t)
  {
    return genusText(t.genus()) +
           (t.components == 1 ? "" : " in " + std::to_string(t.components) + " pieces");
  };
  return "genus mismatch: the model's boundary has " + describe(model) +
         ", the template's boundary " + describe(psi) + "; they must be the same surface";
}
} // namespace

std::string verifyTemplateAgainstModel(const TemplateComplex& psi, const ModelComplex& model)
{
  std::map<Id, Id> vertexOf;
  std::string error = modelAnchors(model, vertexOf);
  if (error.empty())
  {
    error = compareAnchorIds(psi, vertexOf);
  }
  if (!error.empty())
  {
    return error;
  }
  const std::vector<Triangle> boundary = boundaryFacesOf(psi);
  const SurfaceCheck check = analyzeClosedSurface(boundary, "the template's boundary");
  error = check.problem;
  if (error.empty())
  {
    error = compareGenus(boundaryTopology(model.mesh), check.topology);
  }
  if (error.empty())
  {
    error = compareSurfaceAnchors(psi, model, vertexOf);
  }
  return error.empty() ? findCrossings(psi.positions, facesByPoint(psi, boundary), boundary,
                          "the template's boundary")
                       : error;
}

ClosedSurfaceTopology boundaryTopology(const TetMesh& mesh)
{
  const FaceSetTopology shape = analyzeFaceSet(mesh, mesh.boundaryFaces());
  ClosedSurfaceTopology topology;
  topology.components = shape.components;
  topology.eulerCharacteristic = shape.eulerCharacteristic();
  return topology;
}

int minimumLayoutAnchors(long genus)
{
  if (genus == 2)
  {
    return 10;
  }
  const double heawood = (7.0 + std::sqrt(1.0 + 48.0 * static_cast<double>(genus))) / 2.0;
  // The bound is an integer for g = 0 and 1; the epsilon keeps rounding from lifting it by one.
  return static_cast<int>(std::ceil(heawood - 1e-9));
}

std::string checkLayoutAnchorCount(const ModelComplex& model)
{
  const ClosedSurfaceTopology topology = boundaryTopology(model.mesh);
  if (topology.components != 1)
  {
    return "the model's boundary has " + std::to_string(topology.components) +
           " separate surfaces; the template builder needs one closed boundary surface";
  }
  std::vector<Id> interior;
  int surfaceAnchors = 0;
  for (Id v = 0; v < static_cast<Id>(model.anchorOfPoint.size()); ++v)
  {
    if (model.anchorOfPoint[v] == InvalidId)
    {
      continue;
    }
    if (model.mesh.isBoundaryVertex(v))
    {
      ++surfaceAnchors;
    }
    else
    {
      interior.push_back(model.anchorOfPoint[v]);
    }
  }
  const int needed = minimumLayoutAnchors(topology.genus());
  if (surfaceAnchors >= needed)
  {
    return {};
  }
  const int missing = needed - surfaceAnchors;
  std::string message = "too few surface anchors for a " + genusText(topology.genus()) +
                        " boundary: the model has " + std::to_string(surfaceAnchors) +
                        ", a triangle layout needs at least " + std::to_string(needed) + "; add " +
                        std::to_string(missing) + " surface anchor" + (missing == 1 ? "" : "s") +
                        (topology.genus() > 0 ? " (spread around and along every handle)" : "");
  if (!interior.empty())
  {
    message += interior.size() == 1 ? "; anchor " + idList(interior) + " is inside the solid"
                                    : "; anchors " + idList(interior) + " are inside the solid";
    message += ", not on its surface";
  }
  return message;
}
} // namespace crossvol
