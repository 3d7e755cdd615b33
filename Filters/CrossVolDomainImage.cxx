// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CrossVolDomainImage.h"

#include "CrossVolProgress.h"
#include "ExactPredicates.h"
#include "MeanValueInterpolation.h"
#include "SkeletonParameterization.h"

#include <vtkAlgorithm.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace crossvol::vtkbridge
{
namespace
{
std::string idText(vtkIdType id)
{
  return std::to_string(static_cast<long long>(id));
}

/// The boundary mesh of C-poly c (its patch faces, outward from c, in model coordinates) as MVC
/// input: points, triangles on local point ids, and the boundary points' template positions.
std::string cpolyBoundary(const ModelComplex& model,
  const TemplateComplex& psi,
  Id c,
  const DomainImage& image,
  std::vector<Vec3>& boundaryPoints,
  std::vector<Triangle>& triangles,
  std::vector<Vec3>& boundaryDomain)
{
  const TetMesh& mesh = model.mesh;
  const std::set<Id> faces(psi.cellFaces[c].begin(), psi.cellFaces[c].end());
  std::map<Id, Id> local;
  for (const LabeledFace& face : model.patchFaces)
  {
    if (!faces.count(face.domain))
    {
      continue;
    }
    const Id f = mesh.findFace(face.vertices[0], face.vertices[1], face.vertices[2]);
    if (f == InvalidId)
    {
      return "a patch face of template face " + idText(face.domain) + " is not a face of the tet mesh";
    }
    Id inside = InvalidId;
    for (Id t : mesh.faceTets(f))
    {
      if (t != InvalidId && model.tetDomain[t] == c)
      {
        inside = t;
      }
    }
    if (inside == InvalidId)
    {
      return "a patch face of template face " + idText(face.domain) + " is on no tet of C-poly " + idText(c);
    }
    // The face as seen from inside its tet of c is outward from c.
    const Tet& tet = mesh.tet(inside);
    int opposite = 0;
    while (opposite < 4 &&
           std::find(face.vertices.begin(), face.vertices.end(), tet[opposite]) != face.vertices.end())
    {
      ++opposite;
    }
    Triangle triangle;
    for (int k = 0; k < 3; ++k)
    {
      const Id v = tet[TetFaceVertices[opposite][k]];
      if (!image.mapped[v])
      {
        return "patch point " + idText(v) + " has no template position";
      }
      auto it = local.find(v);
      if (it == local.end())
      {
        it = local.emplace(v, static_cast<Id>(boundaryPoints.size())).first;
        boundaryPoints.push_back(mesh.point(v));
        boundaryDomain.push_back(image.domain[v]);
      }
      triangle[k] = it->second;
    }
    triangles.push_back(triangle);
  }
  if (triangles.empty())
  {
    return "C-poly " + idText(c) + " has interior points but no patch faces";
  }
  return {};
}

/// The C-poly of every point off the skeleton (all its tets must agree), InvalidId on it.
std::string cpolyOfPoints(const ModelComplex& model, const DomainImage& image, std::vector<Id>& cellOfPoint)
{
  const TetMesh& mesh = model.mesh;
  cellOfPoint.assign(static_cast<size_t>(mesh.numberOfPoints()), InvalidId);
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    for (Id v : mesh.tet(t))
    {
      if (image.mapped[v])
      {
        continue;
      }
      Id& c = cellOfPoint[v];
      if (c != InvalidId && c != model.tetDomain[t])
      {
        return "point " + idText(v) + " is off the skeleton but in C-polys " + idText(c) + " and " +
               idText(model.tetDomain[t]);
      }
      c = model.tetDomain[t];
    }
  }
  return {};
}

/// Every point off the skeleton by the mean value coordinates of its C-poly's boundary.
std::string mapInteriors(const ModelComplex& model,
  const TemplateComplex& psi,
  DomainImage& image,
  const ProgressCallback& progress)
{
  const TetMesh& mesh = model.mesh;
  std::vector<Id> cellOfPoint;
  std::string error = cpolyOfPoints(model, image, cellOfPoint);
  if (!error.empty())
  {
    return error;
  }
  const Id toMap = static_cast<Id>(
    std::count_if(cellOfPoint.begin(), cellOfPoint.end(), [](Id c) { return c != InvalidId; }));
  Id done = 0;
  for (Id c = 0; c < static_cast<Id>(psi.cellFaces.size()); ++c)
  {
    std::vector<Id> interior;
    for (Id v = 0; v < mesh.numberOfPoints(); ++v)
    {
      if (cellOfPoint[v] == c)
      {
        interior.push_back(v);
      }
    }
    if (interior.empty())
    {
      continue;
    }
    std::vector<Vec3> boundaryPoints, boundaryDomain;
    std::vector<Triangle> triangles;
    error = cpolyBoundary(model, psi, c, image, boundaryPoints, triangles, boundaryDomain);
    if (!error.empty())
    {
      return error;
    }
    const MeanValueInterpolator interpolator(std::move(boundaryPoints), std::move(triangles), std::move(boundaryDomain));
    // Each point is independent (the interpolator is read-only), so they run in parallel on
    // vtkSMPTools' backend (CrossVol's CLI picks STDThread), in batches so that progress and
    // abort are checked between them; the result is the same on any backend.
    std::vector<char> valid(interior.size(), 0);
    std::vector<double> sums(interior.size(), 0.0);
    const auto interpolate = [&](vtkIdType begin, vtkIdType stop)
    {
      for (vtkIdType k = begin; k < stop; ++k)
      {
        const Id v = interior[k];
        Vec3 p{ 0, 0, 0 };
        valid[k] = interpolator.interpolate(mesh.point(v), p, &sums[k]) ? 1 : 0;
        image.domain[v] = p;
        image.mapped[v] = 1;
      }
    };
    const auto checkBatch = [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        if (!valid[k])
        {
          error = "the mean value coordinates of point " + idText(interior[k]) + " in C-poly " +
                  idText(c) + " are degenerate (their weight sum is " + std::to_string(sums[k]) +
                  (sums[k] < 0 ? ": the point lies outside the C-poly's boundary patches)" : ")");
          return false;
        }
      }
      done += static_cast<Id>(last - first);
      if (!progress(static_cast<double>(done) / static_cast<double>(std::max<Id>(toMap, 1))))
      {
        error = "aborted";
        return false;
      }
      return true;
    };
    if (!forInBatches(static_cast<vtkIdType>(interior.size()), 4096, interpolate, checkBatch))
    {
      return error;
    }
  }
  return {};
}

/// Regions of the global untangling after the local sweeps: 2, 4 and 8 rings around what they
/// leave (CrossVolDomainImage.h).
constexpr int MaxUntanglingRegions = 3;

/// How each point may move while its domain image is untangled: points off the skeleton are
/// free; curve points slide along their template edge, patch points in their template face's
/// plane (the local sweeps and the retries of Untangling.h slide them); anchors and points of no
/// tet are fixed.
std::vector<PointFreedom> untanglingFreedom(const ModelComplex& model, const TemplateComplex& psi, const DomainImage& image)
{
  std::vector<PointFreedom> freedom(image.domain.size());
  for (size_t v = 0; v < freedom.size(); ++v)
  {
    freedom[v].kind = image.mapped[v] && !image.skeleton[v] ? PointFreedom::Free : PointFreedom::Fixed;
  }
  for (const LabeledFace& face : model.patchFaces)
  {
    const Triangle& corners = psi.faces[face.domain];
    const Vec3 normal = cross(psi.anchorPosition(corners[1]) - psi.anchorPosition(corners[0]),
      psi.anchorPosition(corners[2]) - psi.anchorPosition(corners[0]));
    for (Id v : face.vertices)
    {
      freedom[v] = { PointFreedom::Plane, normal };
    }
  }
  // After the patches: a curve point is on several patches, and the edge is what they share.
  for (const LabeledEdge& edge : model.curveEdges)
  {
    const EdgeVertices& ends = psi.edges[edge.domain];
    const Vec3 direction = psi.anchorPosition(ends[1]) - psi.anchorPosition(ends[0]);
    for (Id v : edge.vertices)
    {
      freedom[v] = { PointFreedom::Line, direction };
    }
  }
  for (size_t v = 0; v < freedom.size(); ++v)
  {
    if (model.anchorOfPoint[v] != InvalidId)
    {
      freedom[v].kind = PointFreedom::Fixed;
    }
  }
  return freedom;
}

vtkIdType countInverted(const TetMesh& mesh, const std::vector<Vec3>& domain)
{
  vtkIdType inverted = 0;
  for (const Tet& tet : mesh.tets())
  {
    inverted += orientation(domain[tet[0]], domain[tet[1]], domain[tet[2]], domain[tet[3]]) <= 0 ? 1 : 0;
  }
  return inverted;
}
} // namespace

/// One line on an untangling: the counts before, after the local sweeps and at the end, times.
std::string describeUntangling(const UntanglingReport& report)
{
  std::ostringstream text;
  text.precision(3);
  text << report.invertedBefore << " inverted tets, " << report.invertedAfterLocal
       << " after the first local sweeps (" << report.localSweeps << " sweeps in all, "
       << report.localKicks << " kicks of which " << report.localKicksKept << " kept, "
       << report.localSeconds << " s), " << report.invertedAfter << " after " << report.regions
       << " global regions (" << report.seconds << " s in all)";
  if (report.regions > 0)
  {
    // Why regions leave folds: held tets, refused retries, stalled schedules.
    text << "; regions: " << report.invertedFixed << " inverted with four held points, "
         << report.groups << " groups in the last, " << report.iterations << " eps updates and "
         << report.innerIterations << " L-BFGS iterations, " << report.stalled
         << " schedules stalled, " << report.retries << " retries (" << report.retriesKept
         << " kept)";
  }
  return text.str();
}

std::string checkDecomposed(const ModelComplex& model, const TemplateComplex& psi)
{
  const Id cells = static_cast<Id>(psi.cellFaces.size());
  for (Id t = 0; t < model.mesh.numberOfTets(); ++t)
  {
    const Id c = t < static_cast<Id>(model.tetDomain.size()) ? model.tetDomain[t] : InvalidId;
    if (c < 0 || c >= cells)
    {
      return "tet " + idText(t) + " has DomainId " + idText(c) + ", not a template cell (0.." +
             idText(cells - 1) + "); the model must be decomposed into C-polys (vtkCrossVolPeeler)";
    }
  }
  return {};
}

std::string mapOntoTemplate(const ModelComplex& model,
  const TemplateComplex& psi,
  ImageUntangling untangling,
  DomainImage& image,
  vtkAlgorithm* algorithm,
  double begin,
  double end,
  const std::string& role)
{
  const std::string name = role.empty() ? std::string("domain image") : role + " domain image";
  const TetMesh& mesh = model.mesh;
  SkeletonParameterization skeleton = parameterizeSkeleton(model, psi);
  if (!skeleton.error.empty())
  {
    return "cannot map the skeleton onto the template: " + skeleton.error;
  }
  image.domain = std::move(skeleton.domain);
  image.mapped = std::move(skeleton.mapped);
  image.domain.resize(static_cast<size_t>(mesh.numberOfPoints()));
  image.mapped.resize(static_cast<size_t>(mesh.numberOfPoints()), 0);
  image.skeleton = image.mapped;

  // Untangling gets the larger share of the progress range when it runs: it costs more.
  const double middle = untangling != ImageUntangling::None ? begin + 0.3 * (end - begin) : end;
  algorithm->SetProgressText((name + ": mean value coordinates").c_str());
  const std::string error = mapInteriors(model, psi, image, progressOf(algorithm, begin, middle));
  if (!error.empty())
  {
    return error;
  }
  image.invertedBefore = countInverted(mesh, image.domain);
  image.inverted = image.invertedBefore;
  if (untangling != ImageUntangling::None && image.invertedBefore > 0)
  {
    algorithm->SetProgressText(
      (name + ": untangling " + std::to_string(image.invertedBefore) + " inverted tets").c_str());
    UntanglingOptions options;
    options.maxRegions =
      untangling == ImageUntangling::Global ? MaxUntanglingRegions : -1; // the sweeps only
    options.localKicks = ImageLocalKicks;                                // see the header
    image.untangling = crossvol::untangle(mesh.tets(), mesh.points(), image.domain,
      untanglingFreedom(model, psi, image), options, progressOf(algorithm, middle, end));
    algorithm->SetProgressText((name + ": " + describeUntangling(image.untangling)).c_str());
    if (!image.untangling.error.empty())
    {
      return image.untangling.error == "aborted" ? "aborted" : "cannot untangle: " + image.untangling.error;
    }
    image.inverted = image.untangling.invertedAfter;
  }
  algorithm->UpdateProgress(end);
  return {};
}
} // namespace crossvol::vtkbridge
