// SPDX-License-Identifier: AGPL-3.0-or-later
// The seven checks of DESIGN.md section 5, one function each. A Context maps the model's labels
// onto mesh ids once (flat per-mesh arrays); every check is then linear in the mesh, or k log k in
// the size of the entity it looks at, so that a 125k-tet model validates in a fraction of a second.
//
// Checks report what they see and do not stop at the first problem: a wrong model usually breaks
// several checks (a missing curve edge also opens its patches), and the full list helps debugging.
// Where a later check needs a result an earlier one refused (an anchor's vertex, a curve's path),
// it skips that entity silently: the earlier check has already said what is wrong.
#include "DecompositionValidator.h"

#include "CyclicOrder.h"
#include "DisjointSets.h"
#include "ExactPredicates.h"
#include "FaceSetTopology.h"
#include "TetRing.h"

#include <algorithm>
#include <map>
#include <utility>

namespace crossvol
{
namespace
{
/// The side of a boundary face that is outside the solid (distinct from InvalidId, "unlabelled").
constexpr Id Outside = -2;
/// A badly broken model would produce one violation per mesh entity; keep the report readable.
constexpr std::size_t MaxViolationsPerKind = 50;

class Report
{
public:
  void add(ViolationKind kind, std::string entity, std::string message)
  {
    if (Counts[static_cast<int>(kind)]++ < MaxViolationsPerKind)
    {
      Violations.push_back({ kind, std::move(entity), std::move(message) });
    }
  }

  /// The violations in check order, each kind's overflow summarised in one more entry.
  std::vector<Violation> take()
  {
    for (int k = 1; k <= 7; ++k)
    {
      if (Counts[k] > MaxViolationsPerKind)
      {
        Violations.push_back({ static_cast<ViolationKind>(k),
          "(more)",
          std::to_string(Counts[k] - MaxViolationsPerKind) + " more violations not listed" });
      }
    }
    std::stable_sort(Violations.begin(),
      Violations.end(),
      [](const Violation& a, const Violation& b) { return a.kind < b.kind; });
    return std::move(Violations);
  }

private:
  std::vector<Violation> Violations;
  std::size_t Counts[8] = {};
};

/// Gathers one problem met by many mesh entities (same entity, same message) into a single
/// violation with a count and an example, e.g. "has 212 faces in no patch (e.g. face 4-9-17)".
class Tally
{
public:
  void add(ViolationKind kind,
    const std::string& entity,
    const std::string& problem,
    const std::string& example)
  {
    Entry& entry = Entries[{ entity, problem }];
    if (entry.count++ == 0)
    {
      entry.kind = kind;
      entry.example = example;
    }
  }
  void reportTo(Report& report) const
  {
    for (const auto& [key, entry] : Entries)
    {
      report.add(entry.kind,
        key.first,
        key.second + " (" + std::to_string(entry.count) + "x, e.g. " + entry.example + ")");
    }
  }

private:
  struct Entry
  {
    ViolationKind kind = ViolationKind::Anchor;
    std::size_t count = 0;
    std::string example;
  };
  std::map<std::pair<std::string, std::string>, Entry> Entries;
};

/// "3 7 12" (or "3-7-12" with separator "-") for any sequence of ids.
template<typename Ids>
std::string join(const Ids& ids, const char* separator = " ")
{
  std::string text;
  for (Id id : ids)
  {
    text += (text.empty() ? "" : separator) + std::to_string(id);
  }
  return text;
}

/// Everything the checks share: the inputs, the labels mapped onto mesh ids, and the results one
/// check hands to a later one.
struct Context
{
  Context(const ModelComplex& model, const TemplateComplex& psi, ValidationScope scope);

  const ModelComplex& model;
  const TetMesh& mesh;
  const TemplateComplex& psi;
  const bool full; ///< Full scope; else BoundaryOnly
  Report report;

  std::vector<Id> anchorOf;                    ///< per mesh vertex: anchor id or InvalidId
  std::vector<std::vector<Id>> anchorVertices; ///< per template point: vertices with its id
  std::vector<Id> foreignAnchorVertices;       ///< vertices with an id the template lacks
  std::vector<Id> vertexOfAnchor;              ///< per template point: its one vertex or InvalidId
  std::vector<char> edgeInScope, faceInScope, anchorInScope; ///< per template edge/face/point

  std::vector<Id> curveOf;                 ///< per mesh edge: template edge or InvalidId
  std::vector<std::vector<Id>> curveEdges; ///< per template edge: its mesh edges
  std::vector<char> onCurve;               ///< per mesh vertex
  std::vector<Id> patchOf;                 ///< per mesh face: template face or InvalidId
  std::vector<std::vector<Id>> patchFaces; ///< per template face: its mesh faces
  std::vector<Id> cellOf;                  ///< per tet: template cell or InvalidId
  /// Per template edge: the curve's vertices from edges[e][0]'s anchor to edges[e][1]'s, filled
  /// by check 2 when the curve is a simple path (check 5 walks it).
  std::vector<std::vector<Id>> curvePaths;

  Id cellOfSide(Id t) const { return t == InvalidId ? Outside : cellOf[t]; }

  // Names for messages.
  std::string vertexName(Id v) const
  {
    return "vertex " + std::to_string(v) +
           (anchorOf[v] != InvalidId ? " (anchor " + std::to_string(anchorOf[v]) + ")" : "");
  }
  std::string edgeName(Id e) const { return "edge " + join(mesh.edgeVertices(e), "-"); }
  std::string faceName(Id f) const { return "face " + join(mesh.faceVertices(f), "-"); }
  std::string curveName(Id e) const
  {
    return "curve " + std::to_string(e) + " (anchors " + join(psi.edges[e], "-") + ")";
  }
  std::string patchName(Id f) const
  {
    return "patch " + std::to_string(f) + " (anchors " + join(psi.faces[f], "-") + ")";
  }
  std::string anchorName(Id p) const { return "anchor " + std::to_string(psi.anchorIds[p]); }
  static std::string cellName(Id c)
  {
    return c == Outside ? "the outside" : "C-poly " + std::to_string(c);
  }

private:
  void mapAnchors();
  template<std::size_t N>
  void mapLabels(const std::vector<std::pair<std::array<Id, N>, Id>>& labels,
    const std::vector<char>& inScope,
    std::vector<Id>& of,
    std::vector<std::vector<Id>>& members);
};

/// Labels as (vertices, domain) pairs, so that curve edges and patch faces share one mapper.
template<typename Labeled>
auto asPairs(const std::vector<Labeled>& labeled)
{
  std::vector<std::pair<decltype(Labeled::vertices), Id>> pairs;
  pairs.reserve(labeled.size());
  for (const Labeled& l : labeled)
  {
    pairs.emplace_back(l.vertices, l.domain);
  }
  return pairs;
}

Context::Context(const ModelComplex& m, const TemplateComplex& t, ValidationScope scope)
  : model(m)
  , mesh(m.mesh)
  , psi(t)
  , full(scope == ValidationScope::Full)
{
  edgeInScope.resize(psi.edges.size());
  for (std::size_t e = 0; e < psi.edges.size(); ++e)
  {
    edgeInScope[e] = full || psi.isBoundaryEdge(static_cast<Id>(e));
  }
  faceInScope.resize(psi.faces.size());
  for (std::size_t f = 0; f < psi.faces.size(); ++f)
  {
    faceInScope[f] = full || psi.isBoundaryFace(static_cast<Id>(f));
  }
  anchorInScope.resize(psi.anchorIds.size());
  for (std::size_t p = 0; p < psi.anchorIds.size(); ++p)
  {
    anchorInScope[p] = full || psi.isBoundaryAnchor(psi.anchorIds[p]);
  }
  mapAnchors();

  mapLabels(asPairs(model.curveEdges), edgeInScope, curveOf, curveEdges);
  onCurve.assign(mesh.numberOfPoints(), 0);
  for (const std::vector<Id>& edges : curveEdges)
  {
    for (Id e : edges)
    {
      onCurve[mesh.edgeVertices(e)[0]] = onCurve[mesh.edgeVertices(e)[1]] = 1;
    }
  }
  mapLabels(asPairs(model.patchFaces), faceInScope, patchOf, patchFaces);

  const Id cellCount = static_cast<Id>(psi.cellFaces.size());
  cellOf.assign(mesh.numberOfTets(), InvalidId);
  for (Id tet = 0; tet < mesh.numberOfTets() && tet < Id(model.tetDomain.size()); ++tet)
  {
    const Id c = model.tetDomain[tet];
    cellOf[tet] = (c >= 0 && c < cellCount) ? c : InvalidId;
  }
  curvePaths.resize(psi.edges.size());
}

void Context::mapAnchors()
{
  anchorOf.assign(mesh.numberOfPoints(), InvalidId);
  std::copy_n(model.anchorOfPoint.begin(),
    std::min<std::size_t>(model.anchorOfPoint.size(), anchorOf.size()),
    anchorOf.begin());
  anchorVertices.resize(psi.anchorIds.size());
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (anchorOf[v] == InvalidId)
    {
      continue;
    }
    const Id p = psi.pointOfAnchor(anchorOf[v]);
    (p == InvalidId ? foreignAnchorVertices : anchorVertices[p]).push_back(v);
  }
  vertexOfAnchor.assign(psi.anchorIds.size(), InvalidId);
  for (std::size_t p = 0; p < psi.anchorIds.size(); ++p)
  {
    if (anchorVertices[p].size() == 1)
    {
      vertexOfAnchor[p] = anchorVertices[p].front();
    }
  }
}

/// Maps labelled simplices (curve edges, N = 2, or patch faces, N = 3) onto mesh ids. Labels of
/// template entities out of scope are ignored. Unknown domains, simplices that are not in the
/// mesh and simplices with two labels are reported (check 2 for edges, check 3 for faces).
template<std::size_t N>
void Context::mapLabels(const std::vector<std::pair<std::array<Id, N>, Id>>& labels,
  const std::vector<char>& inScope,
  std::vector<Id>& of,
  std::vector<std::vector<Id>>& members)
{
  const bool edges = N == 2;
  const ViolationKind kind = edges ? ViolationKind::Curve : ViolationKind::Patch;
  const char* what = edges ? "curve edge " : "patch face ";
  of.assign(edges ? mesh.numberOfEdges() : mesh.numberOfFaces(), InvalidId);
  members.assign(inScope.size(), {});
  for (const auto& [vertices, domain] : labels)
  {
    const std::string name = what + join(vertices, "-");
    if (domain < 0 || domain >= Id(inScope.size()))
    {
      report.add(kind,
        name,
        "has DomainId " + std::to_string(domain) + ", which is no template " +
          (edges ? "edge" : "face"));
      continue;
    }
    if (!inScope[domain])
    {
      continue;
    }
    Id id = InvalidId;
    if constexpr (N == 2)
    {
      id = mesh.findEdge(vertices[0], vertices[1]);
    }
    else
    {
      id = mesh.findFace(vertices[0], vertices[1], vertices[2]);
    }
    if (id == InvalidId)
    {
      report.add(
        kind, name, std::string("is not ") + (edges ? "an edge" : "a face") + " of the mesh");
    }
    else if (of[id] != InvalidId)
    {
      report.add(kind,
        name,
        of[id] == domain ? "is listed twice"
                         : "is in two " + std::string(edges ? "curves: " : "patches: ") +
                             std::to_string(of[id]) + " and " + std::to_string(domain));
    }
    else
    {
      of[id] = domain;
      members[domain].push_back(id);
    }
  }
  for (std::vector<Id>& ids : members)
  {
    std::sort(ids.begin(), ids.end());
  }
}

/// A per-point or per-tet array must have one value per entity (the rest of the checks read
/// missing values as "no label").
void checkArraySize(Context& ctx,
  ViolationKind kind,
  const char* array,
  std::size_t size,
  Id expected,
  const char* entities)
{
  if (size != std::size_t(expected))
  {
    ctx.report.add(kind,
      "model",
      std::string(array) + " has " + std::to_string(size) + " values for " +
        std::to_string(expected) + " " + entities);
  }
}

// ---- Check 1: every template anchor is exactly one model vertex, on the right side. ----------

void checkAnchors(Context& ctx)
{
  checkArraySize(ctx,
    ViolationKind::Anchor,
    "AnchorId",
    ctx.model.anchorOfPoint.size(),
    ctx.mesh.numberOfPoints(),
    "points");
  for (Id v : ctx.foreignAnchorVertices)
  {
    ctx.report.add(ViolationKind::Anchor, ctx.vertexName(v), "has an anchor id the template lacks");
  }
  for (std::size_t p = 0; p < ctx.psi.anchorIds.size(); ++p)
  {
    const std::vector<Id>& vertices = ctx.anchorVertices[p];
    const std::string name = ctx.anchorName(static_cast<Id>(p));
    if (vertices.size() > 1)
    {
      ctx.report.add(ViolationKind::Anchor,
        name,
        "is on " + std::to_string(vertices.size()) + " vertices (" + join(vertices) +
          "), expected one");
    }
    if (!ctx.anchorInScope[p])
    {
      continue;
    }
    if (vertices.empty())
    {
      ctx.report.add(ViolationKind::Anchor, name, "is on no model vertex");
    }
    else if (vertices.size() == 1)
    {
      // Surface anchors must stay on the surface and interior ones inside, or no curve layout
      // can match the template.
      const bool onSurface = ctx.mesh.isBoundaryVertex(vertices[0]);
      if (onSurface != ctx.psi.isBoundaryAnchor(ctx.psi.anchorIds[p]))
      {
        ctx.report.add(ViolationKind::Anchor,
          name,
          onSurface ? "is interior in the template but vertex " + std::to_string(vertices[0]) +
                        " is on the boundary surface"
                    : "is on the template's boundary but vertex " + std::to_string(vertices[0]) +
                        " is inside the solid");
      }
    }
  }
}

// ---- Check 2: curves are simple edge paths between their anchors, meeting only at anchors. ---

/// Curve e's end vertices are known (check 1 found each of its anchors on exactly one vertex).
bool curveEndsKnown(const Context& ctx, Id e)
{
  return ctx.vertexOfAnchor[ctx.psi.pointOfAnchor(ctx.psi.edges[e][0])] != InvalidId &&
         ctx.vertexOfAnchor[ctx.psi.pointOfAnchor(ctx.psi.edges[e][1])] != InvalidId;
}

/// Follows curve e from vertex `start`, each step along the curve edge not used by the last one.
/// Only called once every vertex has degree 1 (the ends) or 2, so the walk is deterministic.
std::vector<Id> walkCurve(const Context& ctx, Id e, Id start)
{
  std::vector<Id> path{ start };
  Id previous = InvalidId;
  while (path.size() <= ctx.curveEdges[e].size())
  {
    const Id v = path.back();
    const std::vector<Id>& incident = ctx.mesh.vertexEdges(v);
    const auto next = std::find_if(incident.begin(),
      incident.end(),
      [&](Id edge) { return edge != previous && ctx.curveOf[edge] == e; });
    if (next == incident.end())
    {
      break;
    }
    previous = *next;
    path.push_back(ctx.mesh.otherVertex(*next, v));
  }
  return path;
}

/// Each vertex of a simple path from a to b has one curve edge at a and b and two elsewhere.
/// Reports every vertex that breaks this; returns whether none does.
bool checkCurveDegrees(Context& ctx, Id e, Id a, Id b)
{
  std::vector<Id> ends;
  for (Id edge : ctx.curveEdges[e])
  {
    ends.push_back(ctx.mesh.edgeVertices(edge)[0]);
    ends.push_back(ctx.mesh.edgeVertices(edge)[1]);
  }
  std::sort(ends.begin(), ends.end());
  bool ok = true;
  for (Id anchorVertex : { a, b })
  {
    if (!std::binary_search(ends.begin(), ends.end(), anchorVertex))
    {
      ok = false;
      ctx.report.add(ViolationKind::Curve,
        ctx.curveName(e),
        "does not reach its end " + ctx.vertexName(anchorVertex));
    }
  }
  for (std::size_t i = 0, j = 0; i < ends.size(); i = j)
  {
    for (j = i + 1; j < ends.size() && ends[j] == ends[i]; ++j)
    {
    }
    const Id v = ends[i];
    const std::size_t degree = j - i;
    const bool isEnd = v == a || v == b;
    if (degree == (isEnd ? 1u : 2u))
    {
      continue;
    }
    ok = false;
    const std::string count = std::to_string(degree) + " of its edges";
    ctx.report.add(ViolationKind::Curve,
      ctx.curveName(e),
      isEnd        ? "has " + count + " at its end " + ctx.vertexName(v) + ", expected 1"
      : degree > 2 ? "branches at " + ctx.vertexName(v) + " (" + count + ")"
                   : "ends at " + ctx.vertexName(v) + ", which is not one of its anchors");
  }
  return ok;
}

void checkCurvePath(Context& ctx, Id e)
{
  if (ctx.curveEdges[e].empty())
  {
    ctx.report.add(ViolationKind::Curve, ctx.curveName(e), "has no mesh edges");
    return;
  }
  if (!curveEndsKnown(ctx, e))
  {
    return;
  }
  const Id a = ctx.vertexOfAnchor[ctx.psi.pointOfAnchor(ctx.psi.edges[e][0])];
  const Id b = ctx.vertexOfAnchor[ctx.psi.pointOfAnchor(ctx.psi.edges[e][1])];
  if (!checkCurveDegrees(ctx, e, a, b))
  {
    return;
  }
  std::vector<Id> path = walkCurve(ctx, e, a);
  if (path.size() != ctx.curveEdges[e].size() + 1)
  {
    ctx.report.add(ViolationKind::Curve,
      ctx.curveName(e),
      std::to_string(ctx.curveEdges[e].size() + 1 - path.size()) +
        " of its edges form closed loops apart from its path");
    return;
  }
  bool ok = true;
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
  {
    if (ctx.anchorOf[path[i]] != InvalidId)
    {
      ok = false;
      ctx.report.add(ViolationKind::Curve,
        ctx.curveName(e),
        "passes through " + ctx.vertexName(path[i]) + " in its middle");
    }
  }
  if (ok)
  {
    ctx.curvePaths[e] = std::move(path);
  }
}

void checkCurvesMeetOnlyAtAnchors(Context& ctx)
{
  std::vector<Id> curveAt(ctx.mesh.numberOfPoints(), InvalidId);
  Tally tally;
  for (std::size_t e = 0; e < ctx.curveEdges.size(); ++e)
  {
    if (!curveEndsKnown(ctx, static_cast<Id>(e)))
    {
      continue; // where its anchor should be, curves meet legitimately: check 1 reported it
    }
    for (Id edge : ctx.curveEdges[e])
    {
      for (Id v : ctx.mesh.edgeVertices(edge))
      {
        Id& first = curveAt[v];
        if (ctx.anchorOf[v] == InvalidId && first != InvalidId && first != Id(e))
        {
          tally.add(ViolationKind::Curve,
            ctx.curveName(first),
            "meets curve " + std::to_string(e) + " away from the anchors",
            ctx.vertexName(v));
        }
        first = first == InvalidId ? Id(e) : first;
      }
    }
  }
  tally.reportTo(ctx.report);
}

void checkCurves(Context& ctx)
{
  for (std::size_t e = 0; e < ctx.psi.edges.size(); ++e)
  {
    if (ctx.edgeInScope[e])
    {
      checkCurvePath(ctx, static_cast<Id>(e));
    }
  }
  checkCurvesMeetOnlyAtAnchors(ctx);
}

// ---- Check 3: patches are disks bounded by their curves, meeting along curves, covering ∂M. --

/// Reports "<problem>N <what> (e.g. <the first, named>)" for patch f, when there are any.
template<typename Namer>
void reportPatchEntities(Context& ctx,
  Id f,
  const std::string& problem,
  const std::vector<Id>& ids,
  const char* what,
  Namer name)
{
  if (!ids.empty())
  {
    ctx.report.add(ViolationKind::Patch,
      ctx.patchName(f),
      problem + std::to_string(ids.size()) + " " + what + " (e.g. " + name(ids.front()) + ")");
  }
}

void checkPatchIsDisk(Context& ctx, Id f, const FaceSetTopology& shape)
{
  auto edgeName = [&](Id e) { return ctx.edgeName(e); };
  auto vertexName = [&](Id v) { return ctx.vertexName(v); };
  reportPatchEntities(ctx,
    f,
    "is not a 2-manifold: ",
    shape.nonManifoldEdges,
    "edges in 3 or more of its faces",
    edgeName);
  reportPatchEntities(ctx,
    f,
    "is not a 2-manifold: ",
    shape.nonManifoldVertices,
    "vertices where it is pinched",
    vertexName);
  if (shape.components != 1)
  {
    ctx.report.add(ViolationKind::Patch,
      ctx.patchName(f),
      "is in " + std::to_string(shape.components) + " edge-connected pieces");
  }
  if (shape.eulerCharacteristic() != 1 || shape.boundaryLoops != 1)
  {
    ctx.report.add(ViolationKind::Patch,
      ctx.patchName(f),
      "is not a disk: Euler characteristic " + std::to_string(shape.eulerCharacteristic()) + ", " +
        std::to_string(shape.boundaryLoops) + " boundary loops");
  }
}

/// The patch's boundary edges must be exactly the curve edges of its template face's three edges.
void checkPatchBoundary(Context& ctx, Id f, const FaceSetTopology& shape)
{
  const Triangle& a = ctx.psi.faces[f];
  std::vector<Id> expected;
  for (int i = 0; i < 3; ++i)
  {
    const Id e = ctx.psi.edgeId(a[i], a[(i + 1) % 3]);
    if (e != InvalidId) // a hand-edited template may lack it
    {
      expected.insert(expected.end(), ctx.curveEdges[e].begin(), ctx.curveEdges[e].end());
    }
  }
  std::sort(expected.begin(), expected.end());
  const std::vector<Id>& actual = shape.boundaryEdges;
  std::vector<Id> extra, missing;
  std::set_difference(
    actual.begin(), actual.end(), expected.begin(), expected.end(), std::back_inserter(extra));
  std::set_difference(
    expected.begin(), expected.end(), actual.begin(), actual.end(), std::back_inserter(missing));
  auto describe = [&](Id e)
  {
    return ctx.edgeName(e) +
           (ctx.curveOf[e] == InvalidId ? "" : " of curve " + std::to_string(ctx.curveOf[e]));
  };
  reportPatchEntities(ctx, f, "has boundary off its three curves: ", extra, "edges", describe);
  reportPatchEntities(
    ctx, f, "is not bounded by all of its curves, missing ", missing, "curve edges", describe);
}

/// A patch's inside (edges and vertices off its boundary) must avoid every curve and anchor.
void checkPatchInside(Context& ctx, Id f, const FaceSetTopology& shape)
{
  std::vector<Id> curveEdgesInside, curveVerticesInside, anchorsInside;
  for (Id e : shape.interiorEdges)
  {
    if (ctx.curveOf[e] != InvalidId)
    {
      curveEdgesInside.push_back(e);
    }
  }
  for (Id v : shape.interiorVertices)
  {
    if (ctx.anchorOf[v] != InvalidId)
    {
      anchorsInside.push_back(v);
    }
    else if (ctx.onCurve[v])
    {
      curveVerticesInside.push_back(v);
    }
  }
  auto edgeName = [&](Id e)
  { return ctx.edgeName(e) + " of curve " + std::to_string(ctx.curveOf[e]); };
  auto vertexName = [&](Id v) { return ctx.vertexName(v); };
  reportPatchEntities(ctx, f, "has curve edges inside: ", curveEdgesInside, "edges", edgeName);
  reportPatchEntities(
    ctx, f, "touches curves inside: ", curveVerticesInside, "vertices", vertexName);
  reportPatchEntities(ctx, f, "has anchors inside: ", anchorsInside, "vertices", vertexName);
}

/// Two patches may share only curve vertices and edges: nothing of one may touch the inside of
/// another. Marks each patch's inside, then looks at every patch's vertices and edges.
void checkPatchesMeetAlongCurves(Context& ctx, const std::vector<FaceSetTopology>& shapes)
{
  std::vector<Id> insideVertexOf(ctx.mesh.numberOfPoints(), InvalidId);
  std::vector<Id> insideEdgeOf(ctx.mesh.numberOfEdges(), InvalidId);
  for (std::size_t f = 0; f < shapes.size(); ++f)
  {
    for (Id v : shapes[f].interiorVertices)
    {
      insideVertexOf[v] = static_cast<Id>(f);
    }
    for (Id e : shapes[f].interiorEdges)
    {
      insideEdgeOf[e] = static_cast<Id>(f);
    }
  }
  Tally tally;
  auto touch = [&](Id f, Id owner, const std::string& where)
  {
    if (owner != InvalidId && owner != f)
    {
      tally.add(ViolationKind::Patch,
        ctx.patchName(f),
        "touches the inside of patch " + std::to_string(owner),
        where);
    }
  };
  for (std::size_t i = 0; i < shapes.size(); ++i)
  {
    const Id f = static_cast<Id>(i);
    for (Id v : shapes[f].vertices)
    {
      touch(f, insideVertexOf[v], ctx.vertexName(v));
    }
    for (const std::vector<Id>* edges : { &shapes[f].boundaryEdges, &shapes[f].interiorEdges })
    {
      for (Id e : *edges)
      {
        touch(f, insideEdgeOf[e], ctx.edgeName(e));
      }
    }
  }
  tally.reportTo(ctx.report);
}

/// The boundary patches are exactly the boundary surface; interior patches stay off it.
void checkBoundaryCover(Context& ctx)
{
  Tally tally;
  for (Id face = 0; face < ctx.mesh.numberOfFaces(); ++face)
  {
    const Id p = ctx.patchOf[face];
    const bool onSurface = ctx.mesh.isBoundaryFace(face);
    if (onSurface && p == InvalidId)
    {
      tally.add(ViolationKind::Patch,
        "boundary surface",
        "has faces in no boundary patch",
        ctx.faceName(face));
    }
    else if (p != InvalidId && onSurface != ctx.psi.isBoundaryFace(p))
    {
      tally.add(ViolationKind::Patch,
        ctx.patchName(p),
        onSurface ? "is interior in the template but has faces on the boundary surface"
                  : "is on the template's boundary but has faces inside the solid",
        ctx.faceName(face));
    }
  }
  tally.reportTo(ctx.report);
}

void checkPatches(Context& ctx)
{
  std::vector<FaceSetTopology> shapes(ctx.psi.faces.size());
  for (std::size_t i = 0; i < ctx.psi.faces.size(); ++i)
  {
    const Id f = static_cast<Id>(i);
    if (!ctx.faceInScope[f])
    {
      continue;
    }
    if (ctx.patchFaces[f].empty())
    {
      ctx.report.add(ViolationKind::Patch, ctx.patchName(f), "has no mesh faces");
      continue;
    }
    shapes[f] = analyzeFaceSet(ctx.mesh, ctx.patchFaces[f]);
    checkPatchIsDisk(ctx, f, shapes[f]);
    checkPatchBoundary(ctx, f, shapes[f]);
    checkPatchInside(ctx, f, shapes[f]);
  }
  checkPatchesMeetAlongCurves(ctx, shapes);
  checkBoundaryCover(ctx);
}

// ---- Check 4: C-polys are face-connected and bounded by exactly their patches (a sphere). ----

void checkTetLabels(Context& ctx)
{
  checkArraySize(ctx,
    ViolationKind::CPoly,
    "tet DomainId",
    ctx.model.tetDomain.size(),
    ctx.mesh.numberOfTets(),
    "tets");
  Tally tally;
  for (Id t = 0; t < ctx.mesh.numberOfTets(); ++t)
  {
    if (ctx.cellOf[t] == InvalidId)
    {
      const Id raw = t < Id(ctx.model.tetDomain.size()) ? ctx.model.tetDomain[t] : InvalidId;
      tally.add(ViolationKind::CPoly,
        "tets",
        "have C-poly id " + std::to_string(raw) + ", which is no template cell",
        "tet " + std::to_string(t));
    }
  }
  tally.reportTo(ctx.report);
}

void checkCPolyConnectivity(Context& ctx)
{
  DisjointSets pieces(ctx.mesh.numberOfTets());
  for (Id face = 0; face < ctx.mesh.numberOfFaces(); ++face)
  {
    const auto& tets = ctx.mesh.faceTets(face);
    if (tets[1] != InvalidId && ctx.cellOf[tets[0]] == ctx.cellOf[tets[1]])
    {
      pieces.unite(tets[0], tets[1]);
    }
  }
  std::vector<int> pieceCount(ctx.psi.cellFaces.size(), 0);
  for (Id t = 0; t < ctx.mesh.numberOfTets(); ++t)
  {
    if (ctx.cellOf[t] != InvalidId && pieces.isRepresentative(t))
    {
      ++pieceCount[ctx.cellOf[t]];
    }
  }
  for (std::size_t c = 0; c < pieceCount.size(); ++c)
  {
    if (pieceCount[c] != 1)
    {
      ctx.report.add(ViolationKind::CPoly,
        Context::cellName(static_cast<Id>(c)),
        pieceCount[c] == 0 ? "has no tets"
                           : "is in " + std::to_string(pieceCount[c]) + " face-connected pieces");
    }
  }
}

/// Whether template face p is the one between cells c0 and c1 (Outside for a boundary face).
bool patchSeparates(const TemplateComplex& psi, Id p, Id c0, Id c1)
{
  if (p == InvalidId)
  {
    return false;
  }
  const std::vector<Id>& cells = psi.FaceCells[p];
  const Id a = cells[0], b = cells.size() > 1 ? cells[1] : Outside;
  return (a == c0 && b == c1) || (a == c1 && b == c0);
}

/// One pass over the faces: a face between two different C-polys (or a C-poly and the outside)
/// must be in the patch of their shared template face, a face inside one C-poly in no patch.
/// Then each C-poly's boundary faces must form a sphere.
void checkCPolyBoundaries(Context& ctx)
{
  std::vector<std::vector<Id>> boundaryOf(ctx.psi.cellFaces.size());
  Tally tally;
  for (Id face = 0; face < ctx.mesh.numberOfFaces(); ++face)
  {
    const auto& tets = ctx.mesh.faceTets(face);
    const Id c0 = ctx.cellOfSide(tets[0]), c1 = ctx.cellOfSide(tets[1]);
    const Id p = ctx.patchOf[face];
    if (c0 == InvalidId || c1 == InvalidId)
    {
      continue; // an unlabelled tet: checkTetLabels reported it
    }
    if (c0 == c1)
    {
      if (p != InvalidId)
      {
        tally.add(ViolationKind::CPoly,
          Context::cellName(c0),
          "is cut inside by patch " + std::to_string(p),
          ctx.faceName(face));
      }
      continue;
    }
    for (Id c : { c0, c1 })
    {
      if (c != Outside)
      {
        boundaryOf[c].push_back(face);
      }
    }
    if (!patchSeparates(ctx.psi, p, c0, c1))
    {
      // Name the lower C-poly first and the outside last, so each pair is tallied once.
      Id first = std::min(c0, c1), second = std::max(c0, c1);
      if (first == Outside)
      {
        std::swap(first, second);
      }
      tally.add(ViolationKind::CPoly,
        Context::cellName(first),
        "meets " + Context::cellName(second) +
          (p == InvalidId ? " along faces in no patch"
                          : " along patch " + std::to_string(p) + ", which is not between them"),
        ctx.faceName(face));
    }
  }
  tally.reportTo(ctx.report);
  for (std::size_t c = 0; c < boundaryOf.size(); ++c)
  {
    if (boundaryOf[c].empty())
    {
      continue; // no tets: checkCPolyConnectivity reported it
    }
    std::sort(boundaryOf[c].begin(), boundaryOf[c].end());
    const FaceSetTopology shape = analyzeFaceSet(ctx.mesh, boundaryOf[c]);
    if (!shape.isSphere())
    {
      ctx.report.add(ViolationKind::CPoly,
        Context::cellName(static_cast<Id>(c)),
        "has a boundary that is not a 2-sphere: Euler characteristic " +
          std::to_string(shape.eulerCharacteristic()) + ", " + std::to_string(shape.components) +
          " pieces, " + std::to_string(shape.boundaryEdges.size()) + " open edges, " +
          std::to_string(shape.nonManifoldEdges.size() + shape.nonManifoldVertices.size()) +
          " non-manifold edges/vertices");
    }
  }
}

void checkCPolys(Context& ctx)
{
  checkTetLabels(ctx);
  checkCPolyConnectivity(ctx);
  checkCPolyBoundaries(ctx);
}

// ---- Check 5: patches around each curve, and curves around each surface anchor, in the
// ---- template's cyclic order.

/// The patch labels of the faces around mesh edge (u, v), counter-clockwise by the right-hand rule
/// about u -> v. `closed` is false for an open fan (a boundary edge), which then starts at the
/// boundary face that has the solid on its counter-clockwise side, as the template's fans do.
struct PatchRing
{
  bool valid = false; ///< false when the tets around the edge form no single ring or fan
  bool closed = false;
  std::vector<Id> patches;
};

PatchRing patchesAroundEdge(const Context& ctx, Id u, Id v)
{
  const TetRing tets = tetRingAroundEdge(ctx.mesh, u, v);
  PatchRing ring;
  ring.valid = tets.valid;
  ring.closed = tets.closed;
  for (Id face : tets.faces)
  {
    if (ctx.patchOf[face] != InvalidId)
    {
      ring.patches.push_back(ctx.patchOf[face]);
    }
  }
  return ring;
}

void checkOrderAroundCurve(Context& ctx, Id e)
{
  const std::vector<Id> expected = ctx.psi.facesAroundEdge(e);
  const bool open = ctx.psi.isBoundaryEdge(e);
  const std::vector<Id>& path = ctx.curvePaths[e];
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const PatchRing ring = patchesAroundEdge(ctx, path[i], path[i + 1]);
    const std::string where =
      "around its edge " + std::to_string(path[i]) + "->" + std::to_string(path[i + 1]);
    if (!ring.valid)
    {
      ctx.report.add(ViolationKind::CyclicOrder,
        ctx.curveName(e),
        where + " the tets form no single ring or fan");
      return;
    }
    const bool ok = open ? (!ring.closed && ring.patches == expected)
                         : (ring.closed && sameCyclicOrder(ring.patches, expected));
    if (!ok)
    {
      ctx.report.add(ViolationKind::CyclicOrder,
        ctx.curveName(e),
        where + " the patches are (" + join(ring.patches) + ")" +
          (ring.closed ? " in a closed ring" : " in an open fan") + ", the template has (" +
          join(expected) + ")" + (open ? " in an open fan" : " in a closed ring"));
      return; // one edge is enough to show the curve is wrong
    }
  }
}

/// Boundary faces around a surface vertex, counter-clockwise seen from outside.
std::vector<Triangle> boundaryFan(const TetMesh& mesh, Id v)
{
  std::vector<Triangle> fan;
  for (Id t : mesh.vertexTets(v))
  {
    const int iv = mesh.localIndex(t, v);
    for (int i = 0; i < 4; ++i)
    {
      if (i != iv && mesh.neighbor(t, i) == InvalidId)
      {
        fan.push_back(mesh.orientedBoundaryFace(mesh.tetFace(t, i)));
      }
    }
  }
  return fan;
}

void checkOrderAtAnchor(Context& ctx, Id p)
{
  const Id v = ctx.vertexOfAnchor[p];
  if (v == InvalidId || !ctx.mesh.isBoundaryVertex(v))
  {
    return; // check 1 reported it
  }
  const std::vector<Id> neighbors = fanNeighbors(v, boundaryFan(ctx.mesh, v));
  if (neighbors.empty())
  {
    ctx.report.add(ViolationKind::CyclicOrder,
      ctx.anchorName(p),
      "has no disk-like boundary surface around " + ctx.vertexName(v));
    return;
  }
  std::vector<Id> curves;
  for (Id n : neighbors)
  {
    const Id c = ctx.curveOf[ctx.mesh.findEdge(v, n)];
    if (c != InvalidId)
    {
      curves.push_back(c);
    }
  }
  const std::vector<Id> expected = ctx.psi.boundaryEdgesAroundAnchor(ctx.psi.anchorIds[p]);
  if (!sameCyclicOrder(curves, expected))
  {
    ctx.report.add(ViolationKind::CyclicOrder,
      ctx.anchorName(p),
      "has the boundary curves (" + join(curves) +
        ") around it counter-clockwise from outside, "
        "the template has (" +
        join(expected) + ")");
  }
}

void checkCyclicOrders(Context& ctx)
{
  if (ctx.full)
  {
    for (std::size_t e = 0; e < ctx.curvePaths.size(); ++e)
    {
      if (!ctx.curvePaths[e].empty())
      {
        checkOrderAroundCurve(ctx, static_cast<Id>(e));
      }
    }
  }
  for (std::size_t p = 0; p < ctx.psi.anchorIds.size(); ++p)
  {
    if (ctx.psi.isBoundaryAnchor(ctx.psi.anchorIds[p]))
    {
      checkOrderAtAnchor(ctx, static_cast<Id>(p));
    }
  }
}

// ---- Check 6: no anchor strictly inside a C-poly (non-blocking). ----------------------------

void checkBlocking(Context& ctx)
{
  for (Id v = 0; v < ctx.mesh.numberOfPoints(); ++v)
  {
    const std::vector<Id>& tets = ctx.mesh.vertexTets(v);
    if (ctx.anchorOf[v] == InvalidId || tets.empty() || ctx.mesh.isBoundaryVertex(v))
    {
      continue;
    }
    const Id c = ctx.cellOf[tets.front()];
    const bool inside =
      c != InvalidId &&
      std::all_of(tets.begin(), tets.end(), [&](Id t) { return ctx.cellOf[t] == c; });
    if (!inside)
    {
      continue;
    }
    // Even one of the C-poly's own corners is wrong there: corners lie on its boundary.
    const std::vector<Id>& corners = ctx.psi.cellAnchors[c];
    const bool corner = std::find(corners.begin(), corners.end(), ctx.anchorOf[v]) != corners.end();
    ctx.report.add(ViolationKind::Blocking,
      ctx.vertexName(v),
      "lies strictly inside " + Context::cellName(c) +
        (corner ? ", although it is one of its corners (which lie on its boundary)"
                : ", which does not have it as a corner"));
  }
}

// ---- Check 7: no degenerate or inverted tet. ------------------------------------------------

void checkOrientation(Context& ctx)
{
  for (Id t = 0; t < ctx.mesh.numberOfTets(); ++t)
  {
    const Tet& tet = ctx.mesh.tet(t);
    const int sign = orientation(ctx.mesh.point(tet[0]),
      ctx.mesh.point(tet[1]),
      ctx.mesh.point(tet[2]),
      ctx.mesh.point(tet[3]));
    if (sign <= 0)
    {
      ctx.report.add(ViolationKind::Inverted,
        "tet " + std::to_string(t),
        sign == 0 ? "is degenerate (its four points are coplanar)" : "is inverted");
    }
  }
}

bool isFinalized(const TemplateComplex& psi)
{
  return psi.FaceCells.size() == psi.faces.size() && psi.EdgeFaces.size() == psi.edges.size() &&
         psi.AnchorLookup.size() == psi.anchorIds.size();
}
} // namespace

std::vector<Violation> validateDecomposition(const ModelComplex& model,
  const TemplateComplex& psi,
  ValidationScope scope)
{
  if (!isFinalized(psi))
  {
    return { { ViolationKind::Anchor,
      "template",
      "its lookups are missing or stale: call buildFromTets() or finalize()" } };
  }
  Context ctx(model, psi, scope);
  checkAnchors(ctx);
  checkCurves(ctx);
  checkPatches(ctx);
  if (ctx.full)
  {
    checkCPolys(ctx);
  }
  checkCyclicOrders(ctx);
  if (ctx.full)
  {
    checkBlocking(ctx);
  }
  // Always: inverted tets are wrong at every stage, and the check is cheap.
  checkOrientation(ctx);
  return ctx.report.take();
}

std::string formatViolations(const std::vector<Violation>& violations)
{
  std::string text;
  for (const Violation& v : violations)
  {
    text += "check " + std::to_string(static_cast<int>(v.kind)) + ": " + v.entity + ": " +
            v.message + "\n";
  }
  return text;
}
} // namespace crossvol
