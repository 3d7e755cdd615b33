// SPDX-License-Identifier: AGPL-3.0-or-later
// Shared pieces of the `crossvol` command-line app: argument parsing, file I/O by extension and
// turning VTK error events into one-line messages.
#pragma once

#include <vtkSmartPointer.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace crossvol::cli
{
/// A user error: printed as "crossvol: <message>" with exit code 1 (2 for usage errors).
struct CliError : std::runtime_error
{
  explicit CliError(const std::string& message, int exitCode = 1)
    : std::runtime_error(message), ExitCode(exitCode) {}
  int ExitCode;
};

/// Options `--name value` / `--flag` and positional arguments of one subcommand.
class Arguments
{
public:
  /// `valued` lists the options that take a value, `flags` those that do not; anything else
  /// starting with "-" is a usage error.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
    const std::vector<std::string>& flags);
  bool has(const std::string& name) const { return Values.count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback = {}) const;
  double number(const std::string& name, double fallback) const;
  long long integer(const std::string& name, long long fallback) const;
  const std::vector<std::string>& positional() const { return Positional; }

private:
  std::map<std::string, std::string> Values;
  std::vector<std::string> Positional;
};

/// Collects the error messages of an algorithm (and suppresses VTK's default printing) so the
/// app can report one clean line; its warnings are printed as "warning: <message>" lines when
/// the catcher goes.
class ErrorCatcher
{
public:
  explicit ErrorCatcher(vtkAlgorithm* algorithm);
  ~ErrorCatcher();
  /// Throws CliError with the first message if any error was raised.
  void throwIfAny(const std::string& context) const;
  std::vector<std::string> Messages;
  std::vector<std::string> Warnings;

private:
  vtkAlgorithm* Algorithm;
  unsigned long Tag;
  unsigned long WarningTag;
};

/// Updates the algorithm; throws CliError("<context>: <first error>") if it raised an error.
void updateOrThrow(vtkAlgorithm* algorithm, const std::string& context);

/// Surfaces: .off (CrossVol's reader), .obj, .stl, .ply, .vtp, .vtk (legacy polydata).
vtkSmartPointer<vtkPolyData> readSurfaceFile(const std::string& path);
/// Grids: .vtu or legacy .vtk.
vtkSmartPointer<vtkUnstructuredGrid> readGridFile(const std::string& path);
void writeGridFile(vtkUnstructuredGrid* grid, const std::string& path);
/// Anchors: an id,x,y,z CSV (vtkCrossVolAnchorReader).
vtkSmartPointer<vtkPolyData> readAnchorFile(const std::string& path);

/// True for the extensions readGridFile takes as a tet grid rather than a surface (.vtu).
bool isGridPath(const std::string& path);
/// Whether any point of the grid carries an AnchorId >= 0.
bool hasAnchors(vtkUnstructuredGrid* model);
/// A model grid with the anchors of `anchorsPath` attached (vtkCrossVolAnchorAttacher) when it
/// is not empty; a grid that has anchors already is then a usage error naming `anchorsOption`.
vtkSmartPointer<vtkUnstructuredGrid> readModelFile(
  const std::string& path, const std::string& anchorsPath, const std::string& anchorsOption);
} // namespace crossvol::cli
