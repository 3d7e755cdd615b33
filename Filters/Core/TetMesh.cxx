// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TetMesh.h"

#include "ExactPredicates.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <sstream>

namespace crossvol
{
namespace
{
Triangle sorted(Id a, Id b, Id c)
{
  // A three-element sorting network: build() sorts four of these per tet.
  if (a > b)
  {
    std::swap(a, b);
  }
  if (b > c)
  {
    std::swap(b, c);
  }
  if (a > b)
  {
    std::swap(a, b);
  }
  return { a, b, c };
}

EdgeVertices sorted(Id a, Id b)
{
  return a < b ? EdgeVertices{ a, b } : EdgeVertices{ b, a };
}

/// Sorted vertices of face i (opposite vertex i) of tet t.
Triangle faceKey(const Tet& t, int i)
{
  return sorted(t[TetFaceVertices[i][0]], t[TetFaceVertices[i][1]], t[TetFaceVertices[i][2]]);
}

/// Sorted vertices of local edge j of tet t.
EdgeVertices edgeKey(const Tet& t, int j)
{
  return sorted(t[TetEdgeVertices[j][0]], t[TetEdgeVertices[j][1]]);
}

/// Face i of tet t as seen counter-clockwise from outside t.
Triangle orientedFace(const Tet& t, int i)
{
  return { t[TetFaceVertices[i][0]], t[TetFaceVertices[i][1]], t[TetFaceVertices[i][2]] };
}

/// True when b is a rotation of a (same cyclic order).
bool sameCyclicOrder(const Triangle& a, const Triangle& b)
{
  for (int r = 0; r < 3; ++r)
  {
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3])
    {
      return true;
    }
  }
  return false;
}

template<class Ids>
std::string listIds(const Ids& ids)
{
  std::ostringstream out;
  out << "(";
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    out << (i ? ", " : "") << ids[i];
  }
  out << ")";
  return out.str();
}

/// A slot (a tet's face or edge) in its key's bucket: `rest` packs the key's vertices after the
/// first, so that keys are compared as integers.
struct SlotEntry
{
  std::uint64_t rest;
  Id slot;
};

std::uint64_t packRest(const Triangle& key)
{
  return (std::uint64_t(std::uint32_t(key[1])) << 32) | std::uint32_t(key[2]);
}

std::uint64_t packRest(const EdgeVertices& key)
{
  return std::uint32_t(key[1]);
}

/// Calls visit(first, last) for each run [first, last) of slots with equal keys, in lexicographic
/// key order, stopping when visit returns false. A counting sort on key[0] (the smallest vertex,
/// since keys are sorted) puts each slot into its vertex's bucket in O(n); a bucket is only as
/// large as a vertex's star, so sorting inside it is cheap. This keeps build() O(n) without a
/// global map of all faces or edges.
template<class Key, class Visit>
bool forEachGroupOfEqualKeys(const std::vector<Key>& keys, Id numberOfPoints, Visit visit)
{
  std::vector<Id> start(static_cast<std::size_t>(numberOfPoints) + 1, 0);
  for (const Key& key : keys)
  {
    ++start[key[0] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Id> next(start.begin(), start.end() - 1);
  std::vector<SlotEntry> entries(keys.size());
  for (Id slot = 0; slot < static_cast<Id>(keys.size()); ++slot)
  {
    entries[next[keys[slot][0]]++] = { packRest(keys[slot]), slot };
  }
  const auto byRestThenSlot = [](const SlotEntry& x, const SlotEntry& y)
  { return x.rest < y.rest || (x.rest == y.rest && x.slot < y.slot); };
  for (Id v = 0; v < numberOfPoints; ++v)
  {
    SlotEntry* const bucketEnd = entries.data() + start[v + 1];
    std::sort(entries.data() + start[v], bucketEnd, byRestThenSlot);
    for (SlotEntry* first = entries.data() + start[v]; first != bucketEnd;)
    {
      SlotEntry* last = first + 1;
      while (last != bucketEnd && last->rest == first->rest)
      {
        ++last;
      }
      if (!visit(first, last))
      {
        return false;
      }
      first = last;
    }
  }
  return true;
}

/// Makes room for one more element, growing by an eighth rather than doubling. Why: a split
/// appends to the mesh's arrays (millions of entries), which build() sizes exactly, so doubling
/// them at the first split after each rebuild (every coarsening between patches rebuilds the
/// mesh) left up to half of their memory unused until the next rebuild. An eighth keeps the
/// copies amortized (each element is copied about eight times over a growth from zero).
template<class T>
void roomForOneMore(std::vector<T>& values)
{
  if (values.size() == values.capacity())
  {
    values.reserve(values.size() + values.size() / 8 + 64);
  }
}

/// Position of value in values, -1 when absent.
int indexOf(const std::array<Id, 4>& values, Id value)
{
  const auto it = std::find(values.begin(), values.end(), value);
  return it == values.end() ? -1 : static_cast<int>(it - values.begin());
}

void removeValue(std::vector<Id>& values, Id value)
{
  const auto it = std::find(values.begin(), values.end(), value);
  if (it != values.end())
  {
    *it = values.back();
    values.pop_back();
  }
}

void replaceValue(std::array<Id, 2>& values, Id from, Id to)
{
  values[values[0] == from ? 0 : 1] = to;
}

/// Orientation of tet t with its vertex at position `pos` moved to p.
int orientationWith(const std::vector<Vec3>& points, const Tet& t, int pos, const Vec3& p)
{
  std::array<Vec3, 4> x;
  for (int i = 0; i < 4; ++i)
  {
    x[i] = i == pos ? p : points[t[i]];
  }
  return orientation(x[0], x[1], x[2], x[3]);
}

std::string checkTetVertices(const std::vector<Vec3>& points, const std::vector<Tet>& tets)
{
  const Id n = static_cast<Id>(points.size());
  for (Id t = 0; t < static_cast<Id>(tets.size()); ++t)
  {
    const Tet& tet = tets[t];
    for (int i = 0; i < 4; ++i)
    {
      if (tet[i] < 0 || tet[i] >= n)
      {
        return "tet " + std::to_string(t) + " " + listIds(tet) + ": vertex index " +
               std::to_string(tet[i]) + " out of range [0, " + std::to_string(n) + ")";
      }
      for (int j = 0; j < i; ++j)
      {
        if (tet[i] == tet[j])
        {
          return "tet " + std::to_string(t) + " " + listIds(tet) + ": repeated vertex " +
                 std::to_string(tet[i]);
        }
      }
    }
    const int o = orientation(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]]);
    if (o <= 0)
    {
      return "tet " + std::to_string(t) + " " + listIds(tet) + " is " +
             (o == 0 ? "degenerate (zero volume)" : "inverted") +
             ": tets must be positively oriented, (b - a) x (c - a) . (d - a) > 0";
    }
  }
  return {};
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Building

std::string TetMesh::build(std::vector<Vec3> points, std::vector<Tet> tets)
{
  *this = TetMesh();
  std::string error = checkTetVertices(points, tets);
  if (!error.empty())
  {
    return error;
  }
  Points = std::move(points);
  Tets = std::move(tets);
  const Id nt = numberOfTets();
  TetNeighbors.assign(nt, { InvalidId, InvalidId, InvalidId, InvalidId });
  TetFaces.resize(nt);
  TetEdges.resize(nt);

  error = buildFaces();
  if (!error.empty())
  {
    *this = TetMesh();
    return error;
  }
  buildEdges();
  buildVertexIncidence();
  return {};
}

std::string TetMesh::buildFaces()
{
  // Slot 4 t + i is face i of tet t; equal keys are the same face.
  std::vector<Triangle> keys(4 * Tets.size());
  for (Id t = 0; t < numberOfTets(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      keys[4 * t + i] = faceKey(Tets[t], i);
    }
  }
  // Interior faces are shared: about 2 per tet, plus half the boundary's (reserved for a
  // boundary of up to half the tets, as on coarse meshes; pushing back from empty left up to
  // half unused).
  Faces.reserve(2 * Tets.size() + Tets.size() / 4 + 64);
  FaceTets.reserve(Faces.capacity());
  std::string error;
  forEachGroupOfEqualKeys(keys,
    numberOfPoints(),
    [&](const SlotEntry* first, const SlotEntry* last)
    {
      const Triangle& key = keys[first->slot];
      if (last - first > 2)
      {
        std::vector<Id> tets;
        for (const SlotEntry* s = first; s != last; ++s)
        {
          tets.push_back(s->slot / 4);
        }
        error = "face " + listIds(key) + " is shared by more than two tets " + listIds(tets);
        return false;
      }
      const Id f = numberOfFaces();
      const Id t0 = first->slot / 4, i0 = first->slot % 4;
      Faces.push_back(key);
      FaceTets.push_back({ t0, InvalidId });
      TetFaces[t0][i0] = f;
      if (last - first == 2)
      {
        const Id t1 = first[1].slot / 4, i1 = first[1].slot % 4;
        // Positive tets on both sides of a face see it in opposite cyclic orders; the same order
        // means they overlap (e.g. a duplicated tet).
        if (sameCyclicOrder(orientedFace(Tets[t0], i0), orientedFace(Tets[t1], i1)))
        {
          error = "tets " + std::to_string(t0) + " and " + std::to_string(t1) +
                  " lie on the same side of their shared face " + listIds(key) + " (they overlap)";
          return false;
        }
        FaceTets.back()[1] = t1;
        TetFaces[t1][i1] = f;
        TetNeighbors[t0][i0] = t1;
        TetNeighbors[t1][i1] = t0;
      }
      return true;
    });
  return error;
}

void TetMesh::buildEdges()
{
  // Slot 6 t + j is local edge j of tet t.
  std::vector<EdgeVertices> keys(6 * Tets.size());
  for (Id t = 0; t < numberOfTets(); ++t)
  {
    for (int j = 0; j < 6; ++j)
    {
      keys[6 * t + j] = edgeKey(Tets[t], j);
    }
  }
  // Euler: V - E + F - T = 1 - genus for a solid, so E = V + F - T - 1 + genus (room for a
  // genus up to 65; F >= 2T, so no unsigned wrap).
  Edges.reserve(Points.size() + Faces.size() - Tets.size() + 64);
  forEachGroupOfEqualKeys(keys,
    numberOfPoints(),
    [&](const SlotEntry* first, const SlotEntry* last)
    {
      const Id e = numberOfEdges();
      Edges.push_back(keys[first->slot]);
      for (const SlotEntry* s = first; s != last; ++s)
      {
        TetEdges[s->slot / 6][s->slot % 6] = e;
      }
      return true;
    });
}

void TetMesh::buildVertexIncidence()
{
  std::vector<Id> tetCount(Points.size(), 0), edgeCount(Points.size(), 0);
  for (const Tet& tet : Tets)
  {
    for (Id v : tet)
    {
      ++tetCount[v];
    }
  }
  for (const EdgeVertices& edge : Edges)
  {
    ++edgeCount[edge[0]];
    ++edgeCount[edge[1]];
  }
  VertexTets.assign(Points.size(), {});
  VertexEdges.assign(Points.size(), {});
  for (std::size_t v = 0; v < Points.size(); ++v)
  {
    VertexTets[v].reserve(tetCount[v]);
    VertexEdges[v].reserve(edgeCount[v]);
  }
  for (Id t = 0; t < numberOfTets(); ++t)
  {
    for (Id v : Tets[t])
    {
      VertexTets[v].push_back(t);
    }
  }
  for (Id e = 0; e < numberOfEdges(); ++e)
  {
    VertexEdges[Edges[e][0]].push_back(e);
    VertexEdges[Edges[e][1]].push_back(e);
  }
}

// ---------------------------------------------------------------------------------------------
// Queries

Triangle TetMesh::orientedBoundaryFace(Id f) const
{
  const Id t = FaceTets[f][0];
  return orientedFace(Tets[t], localIndexOfFace(t, f));
}

int TetMesh::localIndex(Id t, Id v) const
{
  return indexOf(Tets[t], v);
}

int TetMesh::localIndexOfFace(Id t, Id f) const
{
  return indexOf(TetFaces[t], f);
}

bool TetMesh::isValidPoint(Id v) const
{
  return v >= 0 && v < numberOfPoints();
}

std::vector<Id> TetMesh::edgeTets(Id e) const
{
  std::vector<Id> result;
  Id a = Edges[e][0], b = Edges[e][1];
  if (VertexTets[a].size() > VertexTets[b].size())
  {
    std::swap(a, b);
  }
  for (Id t : VertexTets[a])
  {
    if (localIndex(t, b) >= 0)
    {
      result.push_back(t);
    }
  }
  return result;
}

Id TetMesh::findEdge(Id a, Id b) const
{
  if (!isValidPoint(a) || !isValidPoint(b) || a == b)
  {
    return InvalidId;
  }
  if (VertexEdges[a].size() > VertexEdges[b].size())
  {
    std::swap(a, b);
  }
  for (Id e : VertexEdges[a])
  {
    if (otherVertex(e, a) == b)
    {
      return e;
    }
  }
  return InvalidId;
}

Id TetMesh::findFace(const Triangle& vertices, Id guess) const
{
  Triangle sorted = vertices;
  std::sort(sorted.begin(), sorted.end());
  if (guess >= 0 && guess < this->numberOfFaces() && this->Faces[guess] == sorted)
  {
    return guess;
  }
  return this->findFace(vertices[0], vertices[1], vertices[2]);
}

Id TetMesh::findEdge(const EdgeVertices& vertices, Id guess) const
{
  const EdgeVertices sorted{ std::min(vertices[0], vertices[1]), std::max(vertices[0], vertices[1]) };
  if (guess >= 0 && guess < this->numberOfEdges() && this->Edges[guess] == sorted)
  {
    return guess;
  }
  return this->findEdge(vertices[0], vertices[1]);
}

Id TetMesh::findFace(Id a, Id b, Id c) const
{
  if (!isValidPoint(a) || !isValidPoint(b) || !isValidPoint(c) || a == b || b == c || a == c)
  {
    return InvalidId;
  }
  // Through the smallest star of the three (anchors and loop vertices have thousands of tets).
  if (VertexTets[b].size() < VertexTets[a].size())
  {
    std::swap(a, b);
  }
  if (VertexTets[c].size() < VertexTets[a].size())
  {
    std::swap(a, c);
  }
  for (Id t : VertexTets[a])
  {
    if (localIndex(t, b) >= 0 && localIndex(t, c) >= 0)
    {
      // The face is opposite the fourth vertex: its local index is 6 minus the other three's.
      return TetFaces[t][6 - localIndex(t, a) - localIndex(t, b) - localIndex(t, c)];
    }
  }
  return InvalidId;
}

bool TetMesh::isBoundaryEdge(Id e) const
{
  Id a = Edges[e][0], b = Edges[e][1];
  if (VertexTets[b].size() < VertexTets[a].size())
  {
    std::swap(a, b); // through the smaller star
  }
  for (Id t : VertexTets[a])
  {
    const int ib = localIndex(t, b);
    if (ib < 0)
    {
      continue;
    }
    const int ia = localIndex(t, a);
    // The two faces of t that contain the edge are the ones opposite its other two vertices.
    for (int i = 0; i < 4; ++i)
    {
      if (i != ia && i != ib && TetNeighbors[t][i] == InvalidId)
      {
        return true;
      }
    }
  }
  return false;
}

bool TetMesh::isBoundaryVertex(Id v) const
{
  for (Id t : VertexTets[v])
  {
    const int iv = localIndex(t, v);
    for (int i = 0; i < 4; ++i)
    {
      if (i != iv && TetNeighbors[t][i] == InvalidId)
      {
        return true;
      }
    }
  }
  return false;
}

std::vector<Id> TetMesh::boundaryFaces() const
{
  std::vector<Id> result;
  for (Id f = 0; f < numberOfFaces(); ++f)
  {
    if (isBoundaryFace(f))
    {
      result.push_back(f);
    }
  }
  return result;
}

std::vector<Id> TetMesh::boundaryVertices() const
{
  std::vector<char> onBoundary(Points.size(), 0);
  for (Id f = 0; f < numberOfFaces(); ++f)
  {
    if (isBoundaryFace(f))
    {
      for (Id v : Faces[f])
      {
        onBoundary[v] = 1;
      }
    }
  }
  std::vector<Id> result;
  for (Id v = 0; v < numberOfPoints(); ++v)
  {
    if (onBoundary[v])
    {
      result.push_back(v);
    }
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Splits

namespace detail
{
/// One split: the tets containing simplex S (k = 2, 3 or 4 vertices) are each replaced by k
/// children, child i having the new point P in place of S's vertex s_i. Everything it touches is
/// in the star of S:
/// - the face of child i opposite P is the old face opposite s_i: same id, same outer neighbour;
/// - every other face of a child contains P: either a piece of an old face that contained S (the
///   piece without s_0 keeps the old id), or a new face inside an old tet. These are matched among
///   the children only, by sorting their vertex triples;
/// - edges not containing P are old edges; edges (P, v) are the pieces of S when k = 2 (the piece
///   without s_0 keeps S's id), else new.
class StarSplitter
{
public:
  StarSplitter(TetMesh& mesh, std::vector<Id> simplex, std::vector<Id> tets, Id splitEdge)
    : M(mesh)
    , S(std::move(simplex))
    , SplitEdge(splitEdge)
  {
    std::sort(S.begin(), S.end());
    for (Id t : tets)
    {
      Star.push_back(snapshot(t));
    }
  }

  /// p by value: the caller may pass a reference into the points array, which run() grows.
  SplitResult run(Vec3 p)
  {
    SplitResult result;
    if (!childrenPositive(p))
    {
      return result;
    }
    P = M.numberOfPoints();
    roomForOneMore(M.Points);
    roomForOneMore(M.VertexTets);
    roomForOneMore(M.VertexEdges);
    M.Points.push_back(p);
    M.VertexTets.emplace_back();
    M.VertexEdges.emplace_back();
    createChildTets(result);
    connectOuterFaces();
    connectInnerFaces(result);
    connectEdges(result);
    result.ok = true;
    result.newPoint = P;
    return result;
  }

private:
  /// An old tet of the star, copied before its slot is reused for child 0.
  struct StarTet
  {
    Id id;
    Tet vertices;
    std::array<Id, 4> faces, neighbors;
    std::array<Id, 6> edges;
    std::array<int, 4> simplexPos; ///< local index of s_i
    std::array<Id, 4> children;    ///< child i (children[0] == id)
  };

  /// A face of a child that contains P, waiting to be matched with its twin.
  struct InnerFace
  {
    Triangle key;
    Id tet;
    int pos;
    Id parent; ///< old face it is a piece of, or InvalidId for a face inside an old tet
    int piece; ///< which s_i P replaced
  };

  int k() const { return static_cast<int>(S.size()); }

  StarTet snapshot(Id t) const
  {
    StarTet s{ t, M.Tets[t], M.TetFaces[t], M.TetNeighbors[t], M.TetEdges[t], {}, {} };
    for (int i = 0; i < k(); ++i)
    {
      s.simplexPos[i] = M.localIndex(t, S[i]);
    }
    return s;
  }

  bool childrenPositive(const Vec3& p) const
  {
    for (const StarTet& s : Star)
    {
      for (int i = 0; i < k(); ++i)
      {
        if (orientationWith(M.Points, s.vertices, s.simplexPos[i], p) <= 0)
        {
          return false;
        }
      }
    }
    return true;
  }

  Id appendTet()
  {
    const Id t = M.numberOfTets();
    roomForOneMore(M.Tets);
    roomForOneMore(M.TetNeighbors);
    roomForOneMore(M.TetFaces);
    roomForOneMore(M.TetEdges);
    M.Tets.emplace_back();
    M.TetNeighbors.emplace_back();
    M.TetFaces.emplace_back();
    M.TetEdges.emplace_back();
    return t;
  }

  void createChildTets(SplitResult& result)
  {
    for (StarTet& s : Star)
    {
      s.children[0] = s.id;
      for (int i = 1; i < k(); ++i)
      {
        s.children[i] = appendTet();
        result.tetChildren.emplace_back(s.id, s.children[i]);
      }
      for (int i = 0; i < k(); ++i)
      {
        const Id c = s.children[i];
        M.Tets[c] = s.vertices;
        M.Tets[c][s.simplexPos[i]] = P;
        M.VertexTets[P].push_back(c);
        if (i == 0)
        {
          continue; // the old id already is in its vertices' lists, except s_0's
        }
        for (int pos = 0; pos < 4; ++pos)
        {
          if (pos != s.simplexPos[i])
          {
            M.VertexTets[s.vertices[pos]].push_back(c);
          }
        }
      }
      removeValue(M.VertexTets[S[0]], s.id);
    }
  }

  /// The face of child i opposite P is the old face opposite s_i, with the old outer neighbour
  /// (never a star tet: a tet containing that face and S would be the old tet itself).
  void connectOuterFaces()
  {
    for (const StarTet& s : Star)
    {
      for (int i = 0; i < k(); ++i)
      {
        const int pos = s.simplexPos[i];
        const Id c = s.children[i], f = s.faces[pos], n = s.neighbors[pos];
        M.TetFaces[c][pos] = f;
        M.TetNeighbors[c][pos] = n;
        replaceValue(M.FaceTets[f], s.id, c);
        if (n != InvalidId)
        {
          M.TetNeighbors[n][M.localIndexOfFace(n, f)] = c;
        }
      }
    }
  }

  std::vector<InnerFace> innerFaces() const
  {
    std::vector<InnerFace> faces;
    for (const StarTet& s : Star)
    {
      for (int i = 0; i < k(); ++i)
      {
        for (int pos = 0; pos < 4; ++pos)
        {
          if (pos == s.simplexPos[i])
          {
            continue;
          }
          const bool insideOldTet = std::binary_search(S.begin(), S.end(), s.vertices[pos]);
          faces.push_back({ faceKey(M.Tets[s.children[i]], pos),
            s.children[i],
            pos,
            insideOldTet ? InvalidId : s.faces[pos],
            i });
        }
      }
    }
    std::sort(faces.begin(),
      faces.end(),
      [](const InnerFace& a, const InnerFace& b)
      { return a.key < b.key || (a.key == b.key && a.tet < b.tet); });
    return faces;
  }

  /// Faces containing P come in twins (one per side) except pieces of boundary faces.
  void connectInnerFaces(SplitResult& result)
  {
    const std::vector<InnerFace> faces = innerFaces();
    for (std::size_t first = 0; first < faces.size();)
    {
      const InnerFace& a = faces[first];
      const bool twin = first + 1 < faces.size() && faces[first + 1].key == a.key;
      const InnerFace* b = twin ? &faces[first + 1] : nullptr;
      first += twin ? 2 : 1;

      const Id f = innerFaceId(a, result);
      M.Faces[f] = a.key;
      M.FaceTets[f] = { a.tet, b ? b->tet : InvalidId };
      M.TetFaces[a.tet][a.pos] = f;
      M.TetNeighbors[a.tet][a.pos] = b ? b->tet : InvalidId;
      if (b)
      {
        M.TetFaces[b->tet][b->pos] = f;
        M.TetNeighbors[b->tet][b->pos] = a.tet;
      }
    }
  }

  /// The old id for the piece of a split face without s_0, else a new id, reported as a piece of
  /// its parent or as a face inside an old tet.
  Id innerFaceId(const InnerFace& face, SplitResult& result)
  {
    if (face.parent != InvalidId && face.piece == 0)
    {
      return face.parent;
    }
    const Id f = M.numberOfFaces();
    roomForOneMore(M.Faces);
    roomForOneMore(M.FaceTets);
    M.Faces.emplace_back();
    M.FaceTets.emplace_back();
    if (face.parent == InvalidId)
    {
      result.newFaces.push_back(f);
    }
    else
    {
      result.faceChildren.emplace_back(face.parent, f);
    }
    return f;
  }

  /// Id of edge (P, v), created on first use.
  Id edgeToP(Id v, SplitResult& result)
  {
    for (const auto& [other, e] : EdgesToP)
    {
      if (other == v)
      {
        return e;
      }
    }
    Id e = M.numberOfEdges();
    if (SplitEdge != InvalidId && v == S[1])
    {
      // (P, s_1) is the piece of the split edge without s_0: it keeps the old id.
      e = SplitEdge;
      removeValue(M.VertexEdges[S[0]], e);
      M.Edges[e] = sorted(v, P);
    }
    else
    {
      roomForOneMore(M.Edges);
      M.Edges.push_back(sorted(v, P));
      M.VertexEdges[v].push_back(e);
      if (SplitEdge != InvalidId && v == S[0])
      {
        result.edgeChildren.emplace_back(SplitEdge, e);
      }
      else
      {
        result.newEdges.push_back(e);
      }
    }
    M.VertexEdges[P].push_back(e);
    EdgesToP.emplace_back(v, e);
    return e;
  }

  void connectEdges(SplitResult& result)
  {
    for (const StarTet& s : Star)
    {
      for (int i = 0; i < k(); ++i)
      {
        const int pos = s.simplexPos[i];
        for (int j = 0; j < 6; ++j)
        {
          const int u = TetEdgeVertices[j][0], w = TetEdgeVertices[j][1];
          Id e = s.edges[j];
          if (u == pos || w == pos)
          {
            e = edgeToP(s.vertices[u == pos ? w : u], result);
          }
          M.TetEdges[s.children[i]][j] = e;
        }
      }
    }
  }

  TetMesh& M;
  std::vector<Id> S;
  Id SplitEdge; ///< the edge being split, InvalidId for face and tet splits
  std::vector<StarTet> Star;
  Id P = InvalidId;
  std::vector<std::pair<Id, Id>> EdgesToP; ///< (v, edge (P, v)) created so far
};
} // namespace detail

SplitResult TetMesh::splitEdge(Id e, const Vec3& p)
{
  if (e < 0 || e >= numberOfEdges())
  {
    return {};
  }
  return detail::StarSplitter(*this, { Edges[e][0], Edges[e][1] }, edgeTets(e), e).run(p);
}

SplitResult TetMesh::splitFace(Id f, const Vec3& p)
{
  if (f < 0 || f >= numberOfFaces())
  {
    return {};
  }
  std::vector<Id> tets{ FaceTets[f][0] };
  if (FaceTets[f][1] != InvalidId)
  {
    tets.push_back(FaceTets[f][1]);
  }
  return detail::StarSplitter(
    *this, std::vector<Id>(Faces[f].begin(), Faces[f].end()), tets, InvalidId)
    .run(p);
}

SplitResult TetMesh::splitTet(Id t, const Vec3& p)
{
  if (t < 0 || t >= numberOfTets())
  {
    return {};
  }
  return detail::StarSplitter(
    *this, std::vector<Id>(Tets[t].begin(), Tets[t].end()), { t }, InvalidId)
    .run(p);
}

// ---------------------------------------------------------------------------------------------
// Consistency check: the incremental adjacency against a build from scratch. Tet ids are shared by
// both meshes; face and edge ids may differ, so those are compared through the tets.

namespace
{
class Problems
{
public:
  void add(const std::string& message)
  {
    if (List.size() < MaxListed)
    {
      List.push_back(message);
    }
    else if (List.size() == MaxListed)
    {
      List.push_back("(more problems not listed)");
    }
  }
  std::vector<std::string> take() { return std::move(List); }

private:
  static constexpr std::size_t MaxListed = 50;
  std::vector<std::string> List;
};

std::string slotName(const char* kind, Id t, int i)
{
  return std::string(kind) + " " + std::to_string(i) + " of tet " + std::to_string(t);
}

std::vector<Id> sortedCopy(std::vector<Id> ids)
{
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// Whether a face or edge id from a tet slot is in range and stands for the expected vertices.
template<class Key, class KeyOf>
bool slotMatches(Id id, Id count, KeyOf keyOf, const Key& expected)
{
  return id >= 0 && id < count && keyOf(id) == expected;
}

void checkTetRelations(const TetMesh& mesh, const TetMesh& fresh, Problems& problems)
{
  const auto faceVertices = [&mesh](Id f) { return mesh.faceVertices(f); };
  const auto edgeVertices = [&mesh](Id e) { return mesh.edgeVertices(e); };
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.neighbor(t, i) != fresh.neighbor(t, i))
      {
        problems.add(slotName("neighbor", t, i) + " is " + std::to_string(mesh.neighbor(t, i)) +
                     ", expected " + std::to_string(fresh.neighbor(t, i)));
      }
      const Id f = mesh.tetFace(t, i);
      if (!slotMatches(f, mesh.numberOfFaces(), faceVertices, faceKey(mesh.tet(t), i)))
      {
        problems.add(slotName("face", t, i) + " is face id " + std::to_string(f) +
                     ", which is not face " + listIds(faceKey(mesh.tet(t), i)));
      }
    }
    for (int j = 0; j < 6; ++j)
    {
      const Id e = mesh.tetEdge(t, j);
      if (!slotMatches(e, mesh.numberOfEdges(), edgeVertices, edgeKey(mesh.tet(t), j)))
      {
        problems.add(slotName("edge", t, j) + " is edge id " + std::to_string(e) +
                     ", which is not edge " + listIds(edgeKey(mesh.tet(t), j)));
      }
    }
  }
}

/// Maps the mesh's face (or edge) ids to the fresh build's through the tet slots that use them;
/// reports ids used by no tet and two ids standing for the same entity. idOf(m, t, i) is the id of
/// slot i of tet t in mesh m. Assumes equal entity counts and slots already checked in range.
template<class IdOf>
std::vector<Id> matchIds(const TetMesh& mesh,
  const TetMesh& fresh,
  const char* kind,
  Id count,
  int slotsPerTet,
  IdOf idOf,
  Problems& problems)
{
  std::vector<Id> map(count, InvalidId);
  for (Id t = 0; t < mesh.numberOfTets(); ++t)
  {
    for (int i = 0; i < slotsPerTet; ++i)
    {
      const Id id = idOf(mesh, t, i);
      if (id >= 0 && id < count && map[id] == InvalidId)
      {
        map[id] = idOf(fresh, t, i);
      }
    }
  }
  std::vector<char> used(count, 0);
  for (Id id = 0; id < count; ++id)
  {
    if (map[id] == InvalidId)
    {
      problems.add(std::string(kind) + " " + std::to_string(id) + " belongs to no tet");
    }
    else if (used[map[id]]++)
    {
      problems.add(std::string(kind) + " " + std::to_string(id) + " duplicates another " + kind);
    }
  }
  return map;
}

void checkFaceTets(const TetMesh& mesh,
  const TetMesh& fresh,
  const std::vector<Id>& faceMap,
  Problems& problems)
{
  for (Id f = 0; f < mesh.numberOfFaces(); ++f)
  {
    if (faceMap[f] == InvalidId)
    {
      continue;
    }
    const std::array<Id, 2>& have = mesh.faceTets(f);
    const std::array<Id, 2>& want = fresh.faceTets(faceMap[f]);
    const bool sameSet =
      (have[0] == want[0] && have[1] == want[1]) || (have[0] == want[1] && have[1] == want[0]);
    if (!sameSet || have[0] == InvalidId)
    {
      problems.add("face " + std::to_string(f) + " has tets " + listIds(have) + ", expected " +
                   listIds(want) + " (boundary faces list their tet first)");
    }
  }
}

void checkVertexStars(const TetMesh& mesh, const TetMesh& fresh, Problems& problems)
{
  for (Id v = 0; v < mesh.numberOfPoints(); ++v)
  {
    if (sortedCopy(mesh.vertexTets(v)) != sortedCopy(fresh.vertexTets(v)))
    {
      problems.add("vertex " + std::to_string(v) + " has tets " + listIds(mesh.vertexTets(v)) +
                   ", expected " + listIds(fresh.vertexTets(v)));
    }
    std::vector<Id> have, want;
    for (Id e : mesh.vertexEdges(v))
    {
      const bool valid = e >= 0 && e < mesh.numberOfEdges() &&
                         (mesh.edgeVertices(e)[0] == v || mesh.edgeVertices(e)[1] == v);
      have.push_back(valid ? mesh.otherVertex(e, v) : InvalidId);
    }
    for (Id e : fresh.vertexEdges(v))
    {
      want.push_back(fresh.otherVertex(e, v));
    }
    if (sortedCopy(have) != sortedCopy(want))
    {
      problems.add("vertex " + std::to_string(v) + " has edges to " + listIds(have) +
                   ", expected " + listIds(want));
    }
  }
}
} // namespace

bool TetMesh::tryMovePoint(Id v, const Vec3& p)
{
  const Vec3 old = Points[v];
  Points[v] = p;
  for (const Id t : VertexTets[v])
  {
    const Tet& tet = Tets[t];
    if (orientation(Points[tet[0]], Points[tet[1]], Points[tet[2]], Points[tet[3]]) <= 0)
    {
      Points[v] = old;
      return false;
    }
  }
  return true;
}

std::vector<std::string> TetMesh::checkConsistency() const
{
  Problems problems;
  const std::size_t nt = Tets.size(), nf = Faces.size();
  if (TetNeighbors.size() != nt || TetFaces.size() != nt || TetEdges.size() != nt ||
      FaceTets.size() != nf || VertexTets.size() != Points.size() ||
      VertexEdges.size() != Points.size())
  {
    problems.add("array sizes disagree");
    return problems.take();
  }
  TetMesh fresh;
  const std::string error = fresh.build(Points, Tets);
  if (!error.empty())
  {
    problems.add("a build from scratch fails: " + error);
    return problems.take();
  }
  if (numberOfFaces() != fresh.numberOfFaces() || numberOfEdges() != fresh.numberOfEdges())
  {
    problems.add("counts differ: " + std::to_string(numberOfFaces()) + " faces and " +
                 std::to_string(numberOfEdges()) + " edges, expected " +
                 std::to_string(fresh.numberOfFaces()) + " and " +
                 std::to_string(fresh.numberOfEdges()));
  }
  checkTetRelations(*this, fresh, problems);
  checkVertexStars(*this, fresh, problems);
  if (numberOfFaces() == fresh.numberOfFaces() && numberOfEdges() == fresh.numberOfEdges())
  {
    const auto faceOf = [](const TetMesh& m, Id t, int i) { return m.tetFace(t, i); };
    const auto edgeOf = [](const TetMesh& m, Id t, int j) { return m.tetEdge(t, j); };
    const std::vector<Id> faceMap =
      matchIds(*this, fresh, "face", numberOfFaces(), 4, faceOf, problems);
    matchIds(*this, fresh, "edge", numberOfEdges(), 6, edgeOf, problems);
    checkFaceTets(*this, fresh, faceMap, problems);
  }
  return problems.take();
}
} // namespace crossvol
