// SPDX-License-Identifier: AGPL-3.0-or-later
// Benchmark and acceptance table of the decomposition (issues: template + boundary patches,
// volumetric construction): for each case, a base model and an independently meshed deformed copy
// with the same anchors, the template from the base model's layout, and both models decomposed
// (boundary, then interior curves, patches and C-polys) and judged by the full oracle. Prints one
// row per model with per-stage times, sizes, peak memory and the verdict or the reason the
// construction stopped.
//
//   crossvol_decomposition_benchmark MESH_DIR [--quick] [--boundary-only] [--only TEXT]
//                                    [--take-out last|every|never]
//
// Peak memory is each row's own: the kernel's high-water mark is restarted before each model's run
// (both models are in memory for both rows); where it cannot be, the process's peak so far. The
// patch profile's "largest" line is the most tets the construction had after a patch, before and
// after its coarsening between patches (the second is what the construction's tet bound sees).
//
// Not a test: times are only reported. --quick runs fewer random anchor sets; --boundary-only
// stops after the boundary stage (the oracle's boundary mode); --only runs the cases whose name
// contains TEXT; --take-out sets VolumeDecompositionOptions::patchTakeOut (default: last).
#include "AnchorSampling.h"
#include "BoundaryDecomposition.h"
#include "DecompositionValidator.h"
#include "MeshQuality.h"
#include "PeakMemory.h"
#include "Stopwatch.h"
#include "TetGenMeshing.h"
#include "VolumeDecomposition.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace crossvol;

namespace
{
double seconds(const std::function<void()>& work)
{
  const Stopwatch stopwatch;
  work();
  return stopwatch.seconds();
}

struct Case
{
  std::string name;
  std::string surface;
  std::vector<Anchor> anchors;          ///< on the base surface
  std::vector<Anchor> interiorAnchors;  ///< shared by both models (the bend moves them too)
  Id baseTets = 0;                      ///< 0: TetGen's quality-driven size
  double deformedDensity = 2.0;         ///< deformed copy: this many times denser
  bool sphereTarget = false;            ///< cube -> sphere: the target is another surface
};

ModelComplex meshModel(const SurfaceMesh& surface, const std::vector<Anchor>& anchors, Id targetTets,
  double tolerance, std::string& error)
{
  MeshingOptions options;
  options.targetTets = targetTets;
  options.surfaceTolerance = tolerance;
  MeshingResult meshed = tetrahedralizeSurface(surface, anchors, options);
  error = meshed.error;
  return toModel(std::move(meshed));
}

/// Runs one case; returns whether both decompositions pass the oracle.
bool runCase(const std::string& meshDir,
  const Case& c,
  bool boundaryOnly,
  const VolumeDecompositionOptions& options)
{
  SurfaceMesh surface;
  std::string error = readOff(meshDir + "/" + c.surface, surface);
  SurfaceMesh target = surface;
  std::vector<Anchor> targetAnchors = c.anchors;
  if (c.sphereTarget)
  {
    error += readOff(meshDir + "/larger_sphere.off", target);
    for (Anchor& a : targetAnchors)
    {
      a.position = (1.0 / norm(a.position)) * a.position; // radial image on the unit sphere
    }
  }
  else
  {
    const Bend bend = bendAcross(surface, 0.6);
    for (Vec3& p : target.points)
    {
      p = bend(p);
    }
    for (Anchor& a : targetAnchors)
    {
      a.position = bend(a.position);
    }
  }
  std::vector<Anchor> baseAnchors = c.anchors;
  baseAnchors.insert(baseAnchors.end(), c.interiorAnchors.begin(), c.interiorAnchors.end());
  for (Anchor a : c.interiorAnchors)
  {
    a.position = c.sphereTarget ? a.position : bendAcross(surface, 0.6)(a.position); // moved with the solid
    targetAnchors.push_back(a);
  }

  ModelComplex base;
  ModelComplex deformed;
  TemplateComplex psi;
  double tMesh = 0, tLayout = 0;
  tMesh = seconds([&] {
    if (error.empty())
      base = meshModel(surface, baseAnchors, c.baseTets, 1e-6, error);
    if (error.empty())
    {
      const Id denser = static_cast<Id>(c.deformedDensity * static_cast<double>(base.mesh.numberOfTets()));
      // The sphere approximates the radial images only up to its faceting: a looser tolerance.
      deformed = meshModel(target, targetAnchors, denser, c.sphereTarget ? 0.01 : 1e-6, error);
    }
  });
  bool convex = false;
  if (error.empty())
  {
    TemplateBuildResult built;
    tLayout = seconds([&] { built = buildTemplate(base); });
    error = built.error;
    psi = built.psi;
    convex = built.convexRealization;
  }
  bool allPassed = error.empty();
  const char* names[2] = { "base", "copy" };
  int index = 0;
  for (ModelComplex* model : { &base, &deformed })
  {
    // Each row's peak is its own model's run where the kernel can restart the high-water mark
    // (resetPeakMemory; both models are in memory for both rows), else the process's so far.
    const bool ownPeak = resetPeakMemory();
    std::string verdict = error;
    double tBoundary = 0;
    VolumeDecompositionResult volume;
    if (verdict.empty())
    {
      BoundaryDecompositionResult boundary;
      tBoundary = seconds([&] { boundary = decomposeBoundary(*model, psi); });
      verdict = boundary.error;
    }
    if (verdict.empty() && !boundaryOnly)
    {
      volume = decomposeVolume(*model, psi, {}, options);
      verdict = volume.error;
    }
    if (verdict.empty())
    {
      const auto found = validateDecomposition(*model, psi, boundaryOnly ? ValidationScope::BoundaryOnly : ValidationScope::Full);
      verdict = found.empty() ? "" : "oracle: " + formatViolations(found).substr(0, 200);
    }
    allPassed = allPassed && verdict.empty();
    std::printf("%-28s %4s %4zu %8d %6.2f %6.2f %6s %6.2f %6.2f %6.2f %5d %4d %4d %7.0f  %s\n",
      c.name.c_str(),
      names[index++],
      c.anchors.size() + c.interiorAnchors.size(),
      model->mesh.numberOfTets(),
      tMesh,
      tLayout,
      convex ? "convex" : "-",
      tBoundary,
      volume.curveSeconds,
      volume.patchSeconds + volume.labelSeconds + volume.failedOrderSeconds + volume.coarsenSeconds,
      volume.patchesBuilt,
      volume.patchesCut,
      volume.patchesSpanned,
      ownPeak && statusMegabytes("VmHWM:") >= 0 ? statusMegabytes("VmHWM:") : peakMegabytes(),
      verdict.empty() ? "PASS" : ("FAIL " + verdict).c_str());
    if (!volume.failedOrderError.empty())
    {
      // The patch column holds every construction (decomposeVolume's fallback attempts).
      std::printf(
        "    earlier attempts failed after %.2f s (%s); passed with %s, coarsening growth %.2f\n",
        volume.failedOrderSeconds,
        volume.failedOrderError.substr(0, 240).c_str(),
        volume.curveOrder == CurveOrder::AllFirst ? "all curves traced first"
                                                  : "the curves cell by cell",
        volume.coarsenGrowthUsed);
    }
    if (volume.profile.curvesMoved > 0)
    {
      std::printf(
        "    %d curves taken out of a patch's way and traced again\n", volume.profile.curvesMoved);
    }
    if (volume.profile.patchesTakenOut > 0)
    {
      std::printf("    %d patches taken out of a later patch's way and built again\n",
        volume.profile.patchesTakenOut);
    }
    if (volume.patchesRebuiltForAnchors > 0)
    {
      std::printf("    %d patches rebuilt so as not to enclose an anchor (paper section 3.3)\n",
        volume.patchesRebuiltForAnchors);
    }
    const ConstructionProfile& p = volume.profile;
    if (p.tetsAtStart > 0)
    {
      // The patch stage's profile: tets added by each refinement, then seconds per kind of work.
      std::printf("    patch profile: %d tets at start; added: full skeleton %d, loop tubes %d, thin sectors %d, "
                  "closing %d, span room %d, contact room %d; seconds: cut %.2f, span %.2f, grow %.2f, refine %.2f\n",
        p.tetsAtStart, p.tetsFullSkeleton, p.tetsLoopTubes, p.tetsThinSectors, p.tetsClosing, p.tetsSpanRoom,
        p.tetsContactRoom, p.cutSeconds, p.spanSeconds, p.growSeconds, p.refineSeconds);
      std::printf(
        "    coarsening between patches: %d times, %d tets removed, %.2f s (in the patch time)\n",
        p.coarsenings,
        p.tetsCoarsenedAway,
        p.coarsenSeconds);
      std::printf(
        "    largest: %d tets after a patch, %d after its coarsening (%.2f times the start)\n",
        p.largestTets,
        p.largestKeptTets,
        static_cast<double>(p.largestKeptTets) /
          static_cast<double>(std::max<Id>(p.tetsAtStart, 1)));
      std::printf("    coarsening: %d -> %d tets by %d collapses in %.2f s (in the patch column)\n",
        volume.tetsBeforeCoarsening,
        model->mesh.numberOfTets(),
        volume.coarseningCollapses,
        volume.coarsenSeconds);
    }
    std::fflush(stdout);
  }
  return allPassed;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr,
      "usage: %s MESH_DIR [--quick] [--boundary-only] [--only TEXT] [--take-out "
      "last|every|never]\n",
      argv[0]);
    return 2;
  }
  const std::string meshDir = argv[1];
  bool quick = false;
  bool boundaryOnly = false;
  std::string only;
  VolumeDecompositionOptions options;
  for (int i = 2; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--take-out" && i + 1 < argc)
    {
      const std::string mode = argv[++i];
      using TakeOut = VolumeDecompositionOptions::PatchTakeOut;
      if (mode != "last" && mode != "every" && mode != "never")
      {
        std::fprintf(stderr, "--take-out must be last, every or never\n");
        return 2;
      }
      options.patchTakeOut = mode == "every"   ? TakeOut::EveryAttempt
                             : mode == "never" ? TakeOut::Never
                                               : TakeOut::LastAttempt;
    }
    else if (arg == "--quick")
      quick = true;
    else if (arg == "--boundary-only")
      boundaryOnly = true;
    else if (arg == "--only" && i + 1 < argc)
      only = argv[++i];
  }
  std::vector<Case> cases;
  auto surfaceOf = [&](const std::string& name) {
    SurfaceMesh s;
    readOff(meshDir + "/" + name, s);
    return s;
  };
  const SurfaceMesh hand = surfaceOf("hand.off");
  cases.push_back({ "hand 125k / bent hand", "hand.off", farthestPointAnchors(hand, 21), {}, 125000, 0.6 });
  const SurfaceMesh eight = surfaceOf("eight.off");
  cases.push_back({ "eight (genus 2) / bent", "eight.off", farthestPointAnchors(eight, 48), {}, 0, 2.0 });
  const SurfaceMesh cube = surfaceOf("cube.off");
  std::vector<Anchor> corners;
  for (size_t i = 0; i < cube.points.size(); ++i)
    corners.push_back({ static_cast<Id>(i), cube.points[i] });
  cases.push_back({ "cube / sphere, 8+1 anchors", "cube.off", corners, { { 8, { 0.0, 0.0, 0.0 } } }, 20000, 1.0, true });
  const SurfaceMesh sphere = surfaceOf("sphere.off");
  cases.push_back({ "sphere, 4 anchors / bent", "sphere.off", farthestPointAnchors(sphere, 4), {}, 0, 2.0 });
  {
    const std::vector<Anchor> four = farthestPointAnchors(sphere, 4);
    Vec3 centroid{ 0, 0, 0 };
    for (const Anchor& a : four)
      centroid = centroid + 0.25 * a.position;
    cases.push_back({ "sphere, 4+1 anchors / bent", "sphere.off", four, { { 4, centroid } }, 20000, 1.5 });
  }
  const int seeds = quick ? 3 : 10;
  for (const char* name : { "hand.off", "homer.off" })
  {
    const SurfaceMesh s = surfaceOf(name);
    for (int seed = 1; seed <= seeds; ++seed)
    {
      std::mt19937 random(static_cast<unsigned>(seed));
      const size_t count = 12 + random() % 19; // 12..30
      const Id start = static_cast<Id>(random() % s.points.size());
      cases.push_back({ std::string(name) + " seed " + std::to_string(seed), name,
        farthestPointAnchors(s, count, start), {}, 0, 1.5 });
    }
  }
  std::printf("%-28s %4s %4s %8s %6s %6s %6s %6s %6s %6s %5s %4s %4s %7s  %s\n", "case", "model", "anch", "tets", "mesh",
    "tmpl", "embed", "bound", "curves", "patch", "built", "cut", "span", "peakMB", "verdict");
  int passed = 0;
  int run = 0;
  for (const Case& c : cases)
  {
    if (c.name.find(only) == std::string::npos)
      continue;
    ++run;
    passed += runCase(meshDir, c, boundaryOnly, options) ? 1 : 0;
  }
  std::printf("%d passed, %d failed\n", passed, run - passed);
  return passed == run ? 0 : 1;
}
