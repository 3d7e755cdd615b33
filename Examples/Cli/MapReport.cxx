// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MapReport.h"

#include "CliCommon.h"
#include "PeakMemory.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <exception>
#include <fstream>
#include <iostream>

namespace crossvol::cli
{
void MapReport::addStageSeconds(const std::string& stage, double seconds)
{
  for (auto& [name, total] : this->StageSeconds)
  {
    if (name == stage)
    {
      total += seconds;
      return;
    }
  }
  this->StageSeconds.emplace_back(stage, seconds);
}

double MapReport::stageSeconds(const std::string& stage) const
{
  for (const auto& [name, total] : this->StageSeconds)
  {
    if (name == stage)
    {
      return total;
    }
  }
  return 0.0;
}

std::string MapReport::json() const
{
  JsonObject stages;
  double total = 0;
  for (const auto& [name, seconds] : this->StageSeconds)
  {
    stages.add(name, seconds);
    total += seconds;
  }
  stages.add("total", total);
  JsonObject report;
  report.add("command", "map");
  report.add("ok", this->FailedStage.empty());
  if (!this->FailedStage.empty())
  {
    report.add("failed_stage", this->FailedStage);
    report.add("error", this->Message);
  }
  report.add("inputs", this->Inputs);
  report.add("stretch", this->Stretch);
  report.add("counts", this->Counts);
  report.add("stage_seconds", stages);
  report.add("peak_rss_mb", crossvol::peakMegabytes());
  report.add("mvc", this->Mvc);
  report.add("tps", this->Tps);
  return report.text() + "\n";
}

void MapReport::write(const std::string& path) const
{
  std::ofstream out(path);
  out << this->json();
  out.close();
  if (!out)
  {
    throw CliError("cannot write " + path);
  }
}

StageTimer::StageTimer(MapReport& report, std::string stage)
  : Report(report)
  , Stage(std::move(stage))
  , Exceptions(std::uncaught_exceptions())
{
}

StageTimer::~StageTimer()
{
  const double seconds = this->Watch.seconds();
  this->Report.addStageSeconds(this->Stage, seconds);
  const bool failed = std::uncaught_exceptions() > this->Exceptions;
  if (failed && this->Report.FailedStage.empty())
  {
    this->Report.FailedStage = this->Stage;
  }
  if (!failed)
  {
    printFinishedStage(this->Stage, seconds);
  }
}

void printFinishedStage(const std::string& stage, double seconds)
{
  // A line per finished stage: a map of large meshes runs for minutes, and this says where it is.
  std::cout << "stage " << stage << " done in " << seconds << " s (peak memory " << crossvol::peakMegabytes()
            << " MB)" << std::endl;
}

ProgressTextLog::ProgressTextLog(vtkAlgorithm* algorithm, std::string stage)
  : Algorithm(algorithm)
  , Stage(std::move(stage))
  , Observer(algorithm->AddObserver(vtkCommand::ProgressEvent, this, &ProgressTextLog::onProgress))
{
}

ProgressTextLog::~ProgressTextLog()
{
  this->Algorithm->RemoveObserver(this->Observer);
}

void ProgressTextLog::onProgress(vtkObject*, unsigned long, void*)
{
  const char* text = this->Algorithm->GetProgressText();
  if (text && this->Last != text)
  {
    this->Last = text;
    std::cout << "  " << this->Stage << ": " << text << " (" << this->Watch.seconds() << " s)" << std::endl;
  }
}

JsonObject fieldDataJson(vtkFieldData* fieldData)
{
  JsonObject figures;
  for (int a = 0; fieldData && a < fieldData->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fieldData->GetAbstractArray(a);
    if (!array || !array->GetName() || array->GetNumberOfValues() == 0)
    {
      continue;
    }
    if (auto* strings = vtkStringArray::SafeDownCast(array))
    {
      figures.add(array->GetName(), strings->GetValue(0));
    }
    else if (auto* numbers = vtkDataArray::SafeDownCast(array))
    {
      if (numbers->GetNumberOfValues() == 1)
      {
        figures.add(array->GetName(), numbers->GetComponent(0, 0));
      }
      else
      {
        std::vector<double> values;
        for (vtkIdType t = 0; t < numbers->GetNumberOfTuples(); ++t)
        {
          for (int c = 0; c < numbers->GetNumberOfComponents(); ++c)
          {
            values.push_back(numbers->GetComponent(t, c));
          }
        }
        figures.add(array->GetName(), values);
      }
    }
  }
  return figures;
}
} // namespace crossvol::cli
