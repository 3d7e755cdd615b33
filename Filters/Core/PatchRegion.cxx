// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PatchRegion.h"

#include <cassert>

namespace crossvol
{
int tetEdgeIndex(int a, int b)
{
  for (int j = 0; j < 6; ++j)
  {
    if ((TetEdgeVertices[j][0] == a && TetEdgeVertices[j][1] == b) ||
      (TetEdgeVertices[j][0] == b && TetEdgeVertices[j][1] == a))
    {
      return j;
    }
  }
  return -1;
}

double faceArea(const TetMesh& mesh, Id f)
{
  const Triangle& v = mesh.faceVertices(f);
  return 0.5 * norm(cross(mesh.point(v[1]) - mesh.point(v[0]), mesh.point(v[2]) - mesh.point(v[0])));
}

PatchRegion::PatchRegion(const TetMesh& mesh)
  : Mesh(&mesh)
  , TetLocal(mesh.numberOfTets(), InvalidId)
  , VertexLocal(mesh.numberOfPoints(), InvalidId)
  , EdgeLocal(mesh.numberOfEdges(), InvalidId)
{
}

void PatchRegion::clear()
{
  for (Id t : Tets)
  {
    TetLocal[t] = InvalidId;
  }
  for (Id v : Vertices)
  {
    VertexLocal[v] = InvalidId;
  }
  for (Id e : Edges)
  {
    EdgeLocal[e] = InvalidId;
  }
  Tets.clear();
  Vertices.clear();
  Edges.clear();
  InS.clear();
  TetVertices.clear();
  TetEdgesLocal.clear();
  VertexUse.clear();
  VertexStar.clear();
  EdgeUse.clear();
  EdgeRing.clear();
  VertexOnMeshBoundary.clear();
  EdgeOnMeshBoundary.clear();
  TetsInS = 0;
}

Id PatchRegion::touchVertex(Id v)
{
  if (VertexLocal[v] == InvalidId)
  {
    VertexLocal[v] = vertexCount();
    Vertices.push_back(v);
    VertexUse.push_back(0);
    VertexStar.push_back(static_cast<Id>(Mesh->vertexTets(v).size()));
    VertexOnMeshBoundary.push_back(Mesh->isBoundaryVertex(v) ? 1 : 0);
  }
  return VertexLocal[v];
}

Id PatchRegion::touchEdge(Id e)
{
  if (EdgeLocal[e] == InvalidId)
  {
    EdgeLocal[e] = edgeCount();
    Edges.push_back(e);
    EdgeUse.push_back(0);
    EdgeRing.push_back(static_cast<Id>(Mesh->edgeTets(e).size()));
    EdgeOnMeshBoundary.push_back(Mesh->isBoundaryEdge(e) ? 1 : 0);
  }
  return EdgeLocal[e];
}

Id PatchRegion::add(Id t)
{
  Id lt = TetLocal[t];
  if (lt == InvalidId)
  {
    lt = tetCount();
    TetLocal[t] = lt;
    Tets.push_back(t);
    InS.push_back(0);
    std::array<Id, 4> vertices{};
    for (int i = 0; i < 4; ++i)
    {
      vertices[i] = touchVertex(Mesh->tet(t)[i]);
    }
    std::array<Id, 6> edges{};
    for (int j = 0; j < 6; ++j)
    {
      edges[j] = touchEdge(Mesh->tetEdge(t, j));
    }
    TetVertices.push_back(vertices);
    TetEdgesLocal.push_back(edges);
  }
  assert(!InS[lt]);
  InS[lt] = 1;
  ++TetsInS;
  countTet(lt, +1);
  return lt;
}

void PatchRegion::remove(Id lt)
{
  assert(InS[lt]);
  InS[lt] = 0;
  --TetsInS;
  countTet(lt, -1);
}

void PatchRegion::countTet(Id lt, int delta)
{
  for (Id lv : TetVertices[lt])
  {
    VertexUse[lv] += delta;
  }
  for (Id le : TetEdgesLocal[lt])
  {
    EdgeUse[le] += delta;
  }
}

bool PatchRegion::vertexOnBoundary(Id lv) const
{
  return VertexUse[lv] > 0 && (VertexUse[lv] < VertexStar[lv] || VertexOnMeshBoundary[lv]);
}

bool PatchRegion::edgeOnBoundary(Id le) const
{
  return EdgeUse[le] > 0 && (EdgeUse[le] < EdgeRing[le] || EdgeOnMeshBoundary[le]);
}

bool PatchRegion::faceOnBoundary(Id lt, int i) const
{
  const Id other = Mesh->neighbor(Tets[lt], i);
  return other == InvalidId || !contains(other);
}

int PatchRegion::boundaryFaceCount(Id lt) const
{
  int k = 0;
  for (int i = 0; i < 4; ++i)
  {
    k += faceOnBoundary(lt, i) ? 1 : 0;
  }
  return k;
}

bool PatchRegion::canAdd(Id t) const
{
  // Faces of t shared with S; t meets S in those faces plus whatever of its remaining vertex or
  // edge S already holds, and that union must be a disk.
  int shared[4];
  int j = 0;
  for (int i = 0; i < 4; ++i)
  {
    const Id other = Mesh->neighbor(t, i);
    if (other != InvalidId && contains(other))
    {
      shared[j++] = i;
    }
  }
  if (j == 1)
  {
    // The vertex opposite the shared face must be new to S.
    const Id lv = VertexLocal[Mesh->tet(t)[shared[0]]];
    return lv == InvalidId || VertexUse[lv] == 0;
  }
  if (j == 2)
  {
    // The edge joining the two vertices opposite the shared faces must be new to S.
    const Id le = EdgeLocal[Mesh->tetEdge(t, tetEdgeIndex(shared[0], shared[1]))];
    return le == InvalidId || EdgeUse[le] == 0;
  }
  return j == 3; // j == 0: not adjacent; j == 4: t is a cavity of S, which a ball has not
}

bool PatchRegion::canRemove(Id lt) const
{
  int onBoundary[4];
  int k = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (faceOnBoundary(lt, i))
    {
      onBoundary[k++] = i;
    }
  }
  if (k == 1)
  {
    // Removing t would otherwise pinch S at the opposite vertex (non-manifold vertex).
    return !vertexOnBoundary(TetVertices[lt][onBoundary[0]]);
  }
  if (k == 2)
  {
    // The two boundary faces share the edge through the two other vertices; the edge joining
    // the vertices opposite those faces must be interior, else S would pinch along it.
    return !edgeOnBoundary(TetEdgesLocal[lt][tetEdgeIndex(onBoundary[0], onBoundary[1])]);
  }
  return k == 3; // k == 0: a void; k == 4: the last tet
}
} // namespace crossvol
