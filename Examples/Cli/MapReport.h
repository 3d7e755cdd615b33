// SPDX-License-Identifier: AGPL-3.0-or-later
// The report of `crossvol map`: per-stage wall times, counts, the figures of both warps and, on
// failure, the stage that failed and why. Written as JSON (--report) whether the run succeeded
// or not, so a failing pair still leaves its figures.
#pragma once

#include "JsonWriter.h"
#include "Stopwatch.h"

#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkFieldData;
class vtkObject;

namespace crossvol::cli
{
class MapReport
{
public:
  JsonObject Inputs;
  JsonObject Counts;
  JsonObject Mvc; ///< every field-data figure of the MVC warp's output
  JsonObject Tps; ///< every field-data figure of the thin-plate spline warp's output
  bool Stretch = true;
  std::string FailedStage;
  std::string Message;

  void addStageSeconds(const std::string& stage, double seconds);
  double stageSeconds(const std::string& stage) const;
  /// The whole report (with the peak memory so far).
  std::string json() const;
  /// Writes json() to `path`; throws CliError when it cannot.
  void write(const std::string& path) const;

private:
  std::vector<std::pair<std::string, double>> StageSeconds;
};

/// The line `crossvol map` prints as a stage finishes: "stage NAME done in S s (peak memory M MB)".
void printFinishedStage(const std::string& stage, double seconds);

/// Prints each new progress text of `algorithm` while it runs, as "  STAGE: TEXT (S s)", S since
/// construction: the map stage of a large pair runs for minutes, and its filter's progress text
/// says which step (domain image, untangling, location) it is in and how each went.
class ProgressTextLog
{
public:
  ProgressTextLog(vtkAlgorithm* algorithm, std::string stage);
  ~ProgressTextLog();
  ProgressTextLog(const ProgressTextLog&) = delete;
  ProgressTextLog& operator=(const ProgressTextLog&) = delete;

private:
  void onProgress(vtkObject* caller, unsigned long event, void* data);
  vtkAlgorithm* Algorithm;
  std::string Stage;
  std::string Last;
  unsigned long Observer;
  crossvol::Stopwatch Watch;
};

/// Times one stage into the report; a stage left by an exception is recorded as the failing one.
class StageTimer
{
public:
  StageTimer(MapReport& report, std::string stage);
  ~StageTimer();
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

private:
  MapReport& Report;
  std::string Stage;
  int Exceptions;
  crossvol::Stopwatch Watch;
};

/// Every array of the field data by name: one value as a number (a string array's first value
/// as a string), more as a list. Read generically so that figures a filter adds later reach the
/// report without changes here.
JsonObject fieldDataJson(vtkFieldData* fieldData);
} // namespace crossvol::cli
