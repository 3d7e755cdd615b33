// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SurfaceMesh.h"

#include "DisjointSets.h"
#include "TextParsing.h"

#include <algorithm>
#include <cfloat>
#include <fstream>
#include <iterator>
#include <sstream>
#include <tuple>

namespace crossvol
{
namespace
{
// ---------------------------------------------------------------------------------------------
// Reporting: each class of problem names its first offender and counts the others, so a message
// stays one line however broken the surface is.

class Finding
{
public:
  /// `describe` is only called for the first offender: building strings for all would be wasted.
  template<class Describe>
  void add(Describe describe)
  {
    if (Count++ == 0)
    {
      First = describe();
    }
  }

  /// Appends "<problem>: <count> <noun>, e.g. <first>" when there was an offender.
  void report(std::vector<std::string>& problems,
    const std::string& problem,
    const std::string& singular,
    const std::string& plural) const
  {
    if (Count > 0)
    {
      problems.push_back(problem + ": " + std::to_string(Count) + " " +
                         (Count == 1 ? singular : plural) + ", e.g. " + First);
    }
  }

private:
  Id Count = 0;
  std::string First;
};

std::string listText(std::initializer_list<Id> ids)
{
  std::string text = "(";
  for (const Id id : ids)
  {
    text += (text.size() > 1 ? ", " : "") + std::to_string(id);
  }
  return text + ")";
}

std::string triangleText(Id t, const Triangle& tri)
{
  return "triangle " + std::to_string(t) + " " + listText({ tri[0], tri[1], tri[2] });
}

std::string edgeText(Id a, Id b)
{
  return "edge " + listText({ a, b });
}

bool isFinite(const Vec3& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

bool hasRepeatedIndex(const Triangle& tri)
{
  return tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
}

/// Zero area up to rounding: the sine of the angle at the first corner is below a few ulps.
/// Such a triangle has no normal, so TetGen cannot recover it as a facet.
bool hasZeroArea(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a;
  return norm(cross(ab, ac)) <= 4 * DBL_EPSILON * norm(ab) * norm(ac);
}

// ---------------------------------------------------------------------------------------------
// Topology: a closed oriented 2-manifold has every edge in exactly two triangles that traverse it
// in opposite directions, and the triangles around every vertex form a single fan.

/// One side of a triangle: the edge (lo < hi) and whether the triangle traverses it lo -> hi.
struct HalfEdge
{
  Id lo, hi;
  Id triangle;
  bool forward;
};

std::vector<HalfEdge> sortedHalfEdges(const std::vector<Triangle>& triangles,
  const std::vector<Id>& usable)
{
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(3 * usable.size());
  for (const Id t : usable)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      halfEdges.push_back({ std::min(a, b), std::max(a, b), t, a < b });
    }
  }
  std::sort(halfEdges.begin(),
    halfEdges.end(),
    [](const HalfEdge& x, const HalfEdge& y)
    { return std::tie(x.lo, x.hi, x.triangle) < std::tie(y.lo, y.hi, y.triangle); });
  return halfEdges;
}

void checkEdges(const std::vector<Triangle>& triangles,
  const std::vector<Id>& usable,
  std::vector<std::string>& problems)
{
  const std::vector<HalfEdge> halfEdges = sortedHalfEdges(triangles, usable);
  Finding boundary, nonManifold, misoriented;
  for (size_t begin = 0, end = 0; begin < halfEdges.size(); begin = end)
  {
    const HalfEdge& first = halfEdges[begin];
    for (end = begin + 1;
         end < halfEdges.size() && halfEdges[end].lo == first.lo && halfEdges[end].hi == first.hi;
         ++end)
    {
    }
    const size_t uses = end - begin;
    if (uses == 1)
    {
      boundary.add([&] { return edgeText(first.lo, first.hi); });
    }
    else if (uses > 2)
    {
      nonManifold.add([&]
        { return edgeText(first.lo, first.hi) + " in " + std::to_string(uses) + " triangles"; });
    }
    else if (halfEdges[begin + 1].forward == first.forward)
    {
      misoriented.add(
        [&]
        {
          return edgeText(first.lo, first.hi) + " traversed in the same direction by triangles " +
                 std::to_string(first.triangle) + " and " +
                 std::to_string(halfEdges[begin + 1].triangle);
        });
    }
  }
  boundary.report(problems, "open surface", "boundary edge", "boundary edges");
  nonManifold.report(problems,
    "non-manifold edges",
    "edge in more than 2 triangles",
    "edges in more than 2 triangles");
  misoriented.report(problems, "inconsistent orientation", "edge", "edges");
}

/// Number of fans around a vertex: its triangles (given as the two other corners of each)
/// grouped by shared edges through the vertex.
Id countFans(const std::vector<std::array<Id, 2>>& otherCorners)
{
  // (other corner, triangle) pairs: triangles listing the same other corner share an edge.
  std::vector<std::pair<Id, Id>> spokes;
  for (Id i = 0; i < static_cast<Id>(otherCorners.size()); ++i)
  {
    spokes.emplace_back(otherCorners[i][0], i);
    spokes.emplace_back(otherCorners[i][1], i);
  }
  std::sort(spokes.begin(), spokes.end());
  DisjointSets fans(otherCorners.size());
  for (size_t k = 1; k < spokes.size(); ++k)
  {
    if (spokes[k].first == spokes[k - 1].first)
    {
      fans.unite(spokes[k].second, spokes[k - 1].second);
    }
  }
  return fans.countSets();
}

void checkVertexFans(const SurfaceMesh& surface,
  const std::vector<Id>& usable,
  std::vector<std::string>& problems)
{
  std::vector<std::vector<std::array<Id, 2>>> around(surface.points.size());
  for (const Id t : usable)
  {
    const Triangle& tri = surface.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      around[tri[k]].push_back({ tri[(k + 1) % 3], tri[(k + 2) % 3] });
    }
  }
  Finding nonManifold;
  for (Id v = 0; v < static_cast<Id>(around.size()); ++v)
  {
    const Id fans = around[v].empty() ? 1 : countFans(around[v]);
    if (fans > 1)
    {
      nonManifold.add(
        [&] {
          return "vertex " + std::to_string(v) + " (" + std::to_string(fans) + " triangle fans)";
        });
    }
  }
  nonManifold.report(problems, "non-manifold vertices", "vertex", "vertices");
}

void checkDuplicateTriangles(const std::vector<Triangle>& triangles,
  const std::vector<Id>& usable,
  std::vector<std::string>& problems)
{
  std::vector<std::pair<Triangle, Id>> keys;
  keys.reserve(usable.size());
  for (const Id t : usable)
  {
    Triangle key = triangles[t];
    std::sort(key.begin(), key.end());
    keys.emplace_back(key, t);
  }
  std::sort(keys.begin(), keys.end());
  Finding duplicates;
  for (size_t k = 1; k < keys.size(); ++k)
  {
    if (keys[k].first == keys[k - 1].first)
    {
      duplicates.add(
        [&]
        {
          return "triangles " + std::to_string(keys[k - 1].second) + " and " +
                 std::to_string(keys[k].second) + " on vertices " +
                 listText({ keys[k].first[0], keys[k].first[1], keys[k].first[2] });
        });
    }
  }
  duplicates.report(problems, "duplicate triangles", "repeated triangle", "repeated triangles");
}

/// Checks coordinates and each triangle on its own; returns the triangles whose corners are
/// valid and distinct, the only ones the topological checks can use.
std::vector<Id> checkPointsAndTriangles(const SurfaceMesh& surface,
  std::vector<std::string>& problems)
{
  Finding nonFinite, outOfRange, degenerate;
  for (Id v = 0; v < static_cast<Id>(surface.points.size()); ++v)
  {
    if (!isFinite(surface.points[v]))
    {
      nonFinite.add(
        [&]
        {
          const Vec3& p = surface.points[v];
          std::ostringstream text;
          text << "point " << v << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
          return text.str();
        });
    }
  }
  const Id numberOfPoints = static_cast<Id>(surface.points.size());
  std::vector<Id> usable;
  for (Id t = 0; t < static_cast<Id>(surface.triangles.size()); ++t)
  {
    const Triangle& tri = surface.triangles[t];
    const auto inRange = [&](Id v) { return v >= 0 && v < numberOfPoints; };
    if (!std::all_of(tri.begin(), tri.end(), inRange))
    {
      outOfRange.add([&]
        { return triangleText(t, tri) + " with " + std::to_string(numberOfPoints) + " points"; });
      continue;
    }
    if (hasRepeatedIndex(tri))
    {
      degenerate.add([&] { return triangleText(t, tri) + " repeats a vertex"; });
      continue;
    }
    if (hasZeroArea(surface.points[tri[0]], surface.points[tri[1]], surface.points[tri[2]]))
    {
      degenerate.add([&] { return triangleText(t, tri) + " has zero area"; });
    }
    usable.push_back(t);
  }
  nonFinite.report(problems, "non-finite coordinates", "point", "points");
  outOfRange.report(problems, "point index out of range", "triangle", "triangles");
  degenerate.report(problems, "degenerate triangles", "triangle", "triangles");
  return usable;
}

// ---------------------------------------------------------------------------------------------
// OFF reading, line by line so that every error names its line.

/// The content lines of a file: comments ('#' to end of line) and blank lines skipped.
class TokenLines
{
public:
  explicit TokenLines(const std::string& path)
    : In(path)
  {
  }
  bool isOpen() const { return In.is_open(); }
  int lineNumber() const { return LineNumber; }

  /// The next content line's whitespace-separated tokens; false at end of file.
  bool next(std::vector<std::string>& tokens)
  {
    std::string line;
    while (std::getline(In, line))
    {
      ++LineNumber;
      std::istringstream fields(line.substr(0, line.find('#')));
      tokens.assign(std::istream_iterator<std::string>(fields), {});
      if (!tokens.empty())
      {
        return true;
      }
    }
    return false;
  }

private:
  std::ifstream In;
  int LineNumber = 0;
};

/// What an OFF header promises about each vertex line.
struct OffVariant
{
  bool ok = false;
  bool extraVertexFields = false; ///< colours, normals or texture coordinates follow x y z
};

/// Accepts OFF and its per-vertex attribute variants ([ST][C][N]OFF), whose extra fields we skip.
/// 4OFF / nOFF (other dimensions) and binary OFF change the layout and are rejected.
OffVariant parseOffKeyword(const std::string& keyword)
{
  if (keyword == "OFF")
  {
    return { true, false };
  }
  std::string rest = keyword;
  for (const char* prefix : { "ST", "C", "N" })
  {
    if (rest.rfind(prefix, 0) == 0)
    {
      rest.erase(0, std::string(prefix).size());
    }
  }
  return { rest == "OFF", true };
}

class OffParser
{
public:
  explicit OffParser(const std::string& path)
    : Path(path)
    , Lines(path)
  {
  }

  std::string parse(SurfaceMesh& surface)
  {
    if (!Lines.isOpen())
    {
      return "cannot open " + Path;
    }
    std::vector<std::string> tokens;
    if (!Lines.next(tokens))
    {
      return Path + ": empty file, expected an OFF header";
    }
    const OffVariant variant = parseOffKeyword(tokens[0]);
    if (!variant.ok)
    {
      return at("expected an OFF header, found '" + tokens[0] + "'");
    }
    if (tokens.size() > 1 && tokens[1] == "BINARY")
    {
      return at("binary OFF is not supported");
    }
    // The counts may share the header line ("OFF 8 12 0").
    tokens.erase(tokens.begin());
    if (tokens.empty() && !Lines.next(tokens))
    {
      return at("unexpected end of file: expected the counts line");
    }
    long vertexCount = 0, faceCount = 0;
    if (tokens.size() < 2 || !text::parseIndex(tokens[0], vertexCount) ||
        !text::parseIndex(tokens[1], faceCount))
    {
      return at("expected the counts line 'vertices faces [edges]'");
    }
    SurfaceMesh parsed;
    std::string error = readVertices(vertexCount, variant, parsed);
    if (error.empty())
    {
      error = readFaces(faceCount, parsed);
    }
    if (error.empty())
    {
      surface = std::move(parsed);
    }
    return error;
  }

private:
  std::string at(const std::string& message) const
  {
    return Path + ":" + std::to_string(Lines.lineNumber()) + ": " + message;
  }

  std::string endOfFile(const char* what, long read, long expected) const
  {
    return at("unexpected end of file after " + std::to_string(read) + " of " +
              std::to_string(expected) + " " + what);
  }

  std::string readVertices(long count, const OffVariant& variant, SurfaceMesh& surface)
  {
    std::vector<std::string> tokens;
    // No resize(count): a corrupt count must fail at the end of the file, not in the allocator.
    for (long v = 0; v < count; ++v)
    {
      if (!Lines.next(tokens))
      {
        return endOfFile("vertices", v, count);
      }
      if (tokens.size() < 3 || (!variant.extraVertexFields && tokens.size() != 3))
      {
        return at("expected 3 coordinates for vertex " + std::to_string(v) + ", found " +
                  std::to_string(tokens.size()) + " fields");
      }
      Vec3& point = surface.points.emplace_back();
      for (int k = 0; k < 3; ++k)
      {
        if (!text::parseFiniteDouble(tokens[k], point[k]))
        {
          return at("vertex " + std::to_string(v) + ": '" + tokens[k] + "' is not a finite number");
        }
      }
    }
    return {};
  }

  std::string readFaces(long count, SurfaceMesh& surface)
  {
    std::vector<std::string> tokens;
    const long numberOfPoints = static_cast<long>(surface.points.size());
    for (long f = 0; f < count; ++f)
    {
      if (!Lines.next(tokens))
      {
        return endOfFile("faces", f, count);
      }
      long corners = 0;
      if (!text::parseIndex(tokens[0], corners) || corners < 3)
      {
        return at("face " + std::to_string(f) + ": expected a corner count >= 3, found '" +
                  tokens[0] + "'");
      }
      if (static_cast<long>(tokens.size()) < corners + 1)
      {
        return at("face " + std::to_string(f) + ": expected " + std::to_string(corners) +
                  " vertex indices, found " + std::to_string(tokens.size() - 1));
      }
      std::vector<Id> polygon(corners);
      for (long k = 0; k < corners; ++k)
      {
        long index = 0;
        if (!text::parseIndex(tokens[k + 1], index) || index >= numberOfPoints)
        {
          return at("face " + std::to_string(f) + ": vertex index '" + tokens[k + 1] +
                    "' is not in [0, " + std::to_string(numberOfPoints) + ")");
        }
        polygon[k] = static_cast<Id>(index);
      }
      // Fan triangulation keeps the polygon's orientation; fine for the convex polygons of
      // typical OFF files (remaining tokens are an optional colour).
      for (long k = 1; k + 1 < corners; ++k)
      {
        surface.triangles.push_back({ polygon[0], polygon[k], polygon[k + 1] });
      }
    }
    return {};
  }

  std::string Path;
  TokenLines Lines;
};
} // namespace

std::vector<std::string> checkClosedManifold(const SurfaceMesh& surface)
{
  if (surface.triangles.empty())
  {
    return { "empty surface: no triangles" };
  }
  std::vector<std::string> problems;
  const std::vector<Id> usable = checkPointsAndTriangles(surface, problems);
  checkDuplicateTriangles(surface.triangles, usable, problems);
  checkEdges(surface.triangles, usable, problems);
  checkVertexFans(surface, usable, problems);
  return problems;
}

long eulerCharacteristic(const SurfaceMesh& surface)
{
  std::vector<Id> vertices;
  std::vector<std::pair<Id, Id>> edges;
  for (const Triangle& tri : surface.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      vertices.push_back(tri[k]);
      const Id a = tri[k], b = tri[(k + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  const auto countUnique = [](auto& items)
  {
    std::sort(items.begin(), items.end());
    return static_cast<long>(std::unique(items.begin(), items.end()) - items.begin());
  };
  return countUnique(vertices) - countUnique(edges) + static_cast<long>(surface.triangles.size());
}

std::string readOff(const std::string& path, SurfaceMesh& surface)
{
  return OffParser(path).parse(surface);
}

std::string writeOff(const std::string& path, const SurfaceMesh& surface)
{
  std::ofstream out(path);
  if (!out)
  {
    return "cannot write " + path;
  }
  out << "OFF\n" << surface.points.size() << ' ' << surface.triangles.size() << " 0\n";
  for (const Vec3& p : surface.points)
  {
    out << text::formatExact(p[0]) << ' ' << text::formatExact(p[1]) << ' ' << text::formatExact(p[2]) << '\n';
  }
  for (const Triangle& t : surface.triangles)
  {
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  out.close();
  return out ? std::string() : "cannot write " + path;
}
} // namespace crossvol
