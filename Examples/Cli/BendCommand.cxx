// SPDX-License-Identifier: AGPL-3.0-or-later
// crossvol bend: a surface (+ anchors) -> its bent copy (+ the anchors bent alike), the deformed
// partner of a model pair (crossvol::bendAcross, as the tests and benchmarks make theirs).
#include "CliCommon.h"
#include "Commands.h"

#include "AnchorSampling.h"
#include "AnchorSet.h"
#include "SurfaceMesh.h"

#include <cmath>
#include <iostream>

namespace crossvol::cli
{
const char* const BendUsage = R"(usage: crossvol bend SURFACE.off -o OUT.off [--angle A] [--anchors A.csv --out-anchors B.csv]

Bends the surface smoothly about the z-parallel axis through its smallest x: a point at relative
position t of the x range turns by A * t^2 radians (crossvol::bendAcross). Points map to points,
so anchors on surface vertices stay on the bent surface's vertices; the coordinates are written
with all their digits, so they stay there exactly.

  -o OUT.off               the bent surface (OFF)
  --angle A                the bend at the far end, in radians (default 0.6)
  --anchors A.csv          anchors (id,x,y,z) to bend alike ...
  --out-anchors B.csv      ... written here, same ids
)";

int bendCommand(const std::vector<std::string>& args)
{
  const Arguments arguments(args, { "-o", "--angle", "--anchors", "--out-anchors" }, {});
  if (arguments.positional().size() != 1)
  {
    throw CliError("expected exactly one SURFACE.off argument", 2);
  }
  if (!arguments.has("-o"))
  {
    throw CliError("missing -o OUT.off", 2);
  }
  if (arguments.has("--anchors") != arguments.has("--out-anchors"))
  {
    throw CliError("--anchors and --out-anchors go together", 2);
  }
  const double angle = arguments.number("--angle", 0.6);
  if (!std::isfinite(angle))
  {
    throw CliError("--angle must be a finite number of radians", 2);
  }
  SurfaceMesh surface;
  std::string error = readOff(arguments.positional()[0], surface);
  if (error.empty() && surface.points.empty())
  {
    error = arguments.positional()[0] + " holds no points";
  }
  if (!error.empty())
  {
    throw CliError(error);
  }
  std::vector<Anchor> anchors;
  if (arguments.has("--anchors"))
  {
    error = readAnchorsCsv(arguments.value("--anchors"), anchors);
    if (!error.empty())
    {
      throw CliError(error);
    }
  }

  const Bend bend = bendAcross(surface, angle);
  for (Vec3& p : surface.points)
  {
    p = bend(p);
  }
  for (Anchor& anchor : anchors)
  {
    anchor.position = bend(anchor.position);
  }
  error = writeOff(arguments.value("-o"), surface);
  if (error.empty() && arguments.has("--out-anchors"))
  {
    error = writeAnchorsCsv(arguments.value("--out-anchors"), anchors);
  }
  if (!error.empty())
  {
    throw CliError(error);
  }
  std::cout << "wrote " << arguments.value("-o") << ": " << surface.points.size() << " points bent by up to "
            << angle << " rad over x in [" << bend.xMin << ", " << bend.xMax << "]";
  if (arguments.has("--out-anchors"))
  {
    std::cout << "; " << anchors.size() << " anchors to " << arguments.value("--out-anchors");
  }
  std::cout << "\n";
  return 0;
}
} // namespace crossvol::cli
