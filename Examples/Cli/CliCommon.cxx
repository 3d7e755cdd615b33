// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CliCommon.h"

#include "vtkCrossVolAnchorAttacher.h"
#include "vtkCrossVolAnchorReader.h"
#include "vtkCrossVolOFFReader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>

namespace crossvol::cli
{
Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
  const std::vector<std::string>& flags)
{
  auto contains = [](const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
  };
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg.size() < 2 || arg[0] != '-')
    {
      this->Positional.push_back(arg);
    }
    else if (contains(valued, arg))
    {
      if (i + 1 >= args.size())
      {
        throw CliError("option " + arg + " needs a value", 2);
      }
      this->Values[arg] = args[++i];
    }
    else if (contains(flags, arg))
    {
      this->Values[arg] = "";
    }
    else
    {
      throw CliError("unknown option " + arg, 2);
    }
  }
}

std::string Arguments::value(const std::string& name, const std::string& fallback) const
{
  auto it = this->Values.find(name);
  return it == this->Values.end() ? fallback : it->second;
}

double Arguments::number(const std::string& name, double fallback) const
{
  if (!this->has(name))
  {
    return fallback;
  }
  const std::string text = this->value(name);
  size_t used = 0;
  double result = 0;
  try
  {
    result = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size())
  {
    throw CliError("option " + name + " expects a number, got '" + text + "'", 2);
  }
  return result;
}

long long Arguments::integer(const std::string& name, long long fallback) const
{
  const double result = this->number(name, static_cast<double>(fallback));
  if (result != static_cast<double>(static_cast<long long>(result)))
  {
    throw CliError("option " + name + " expects an integer", 2);
  }
  return static_cast<long long>(result);
}

namespace
{
/// VTK's error text looks like "ERROR: In file, line N\nvtkClass (0x..): message\n\n": keep the
/// message.
std::string essentialMessage(const char* text)
{
  std::string message = text ? text : "";
  const size_t start = message.find("): ");
  if (start != std::string::npos)
  {
    message = message.substr(start + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

void collectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<ErrorCatcher*>(clientData)->Messages.push_back(
    essentialMessage(static_cast<const char*>(callData)));
}

void collectWarning(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<ErrorCatcher*>(clientData)->Warnings.push_back(
    essentialMessage(static_cast<const char*>(callData)));
}

std::string lowerExtension(const std::string& path)
{
  std::string extension = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

void requireReadable(const std::string& path)
{
  if (!std::ifstream(path))
  {
    throw CliError("cannot open " + path);
  }
}

template <typename Reader>
auto runReader(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  updateOrThrow(reader, "reading " + path);
  return vtkSmartPointer<std::remove_pointer_t<decltype(reader->GetOutput())>>(reader->GetOutput());
}
} // namespace

ErrorCatcher::ErrorCatcher(vtkAlgorithm* algorithm)
  : Algorithm(algorithm)
{
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(collectError);
  callback->SetClientData(this);
  this->Tag = algorithm->AddObserver(vtkCommand::ErrorEvent, callback);
  vtkNew<vtkCallbackCommand> warningCallback;
  warningCallback->SetCallback(collectWarning);
  warningCallback->SetClientData(this);
  this->WarningTag = algorithm->AddObserver(vtkCommand::WarningEvent, warningCallback);
}

ErrorCatcher::~ErrorCatcher()
{
  this->Algorithm->RemoveObserver(this->Tag);
  this->Algorithm->RemoveObserver(this->WarningTag);
  for (const std::string& warning : this->Warnings)
  {
    std::cerr << "warning: " << warning << "\n";
  }
}

void ErrorCatcher::throwIfAny(const std::string& context) const
{
  if (!this->Messages.empty())
  {
    throw CliError(context + ": " + this->Messages.front());
  }
}

void updateOrThrow(vtkAlgorithm* algorithm, const std::string& context)
{
  ErrorCatcher errors(algorithm);
  algorithm->Update();
  errors.throwIfAny(context);
}

vtkSmartPointer<vtkPolyData> readSurfaceFile(const std::string& path)
{
  requireReadable(path);
  const std::string extension = lowerExtension(path);
  vtkSmartPointer<vtkPolyData> surface;
  if (extension == ".off")
    surface = runReader<vtkCrossVolOFFReader>(path);
  else if (extension == ".obj")
    surface = runReader<vtkOBJReader>(path);
  else if (extension == ".stl")
    surface = runReader<vtkSTLReader>(path);
  else if (extension == ".ply")
    surface = runReader<vtkPLYReader>(path);
  else if (extension == ".vtp")
    surface = runReader<vtkXMLPolyDataReader>(path);
  else if (extension == ".vtk")
    surface = runReader<vtkPolyDataReader>(path);
  else
    throw CliError("unknown surface format '" + extension + "' of " + path +
      " (use .off, .obj, .stl, .ply, .vtp or .vtk)");
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    throw CliError(path + " holds no surface");
  }
  return surface;
}

vtkSmartPointer<vtkUnstructuredGrid> readGridFile(const std::string& path)
{
  requireReadable(path);
  const std::string extension = lowerExtension(path);
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (extension == ".vtu")
    grid = runReader<vtkXMLUnstructuredGridReader>(path);
  else if (extension == ".vtk")
    grid = runReader<vtkUnstructuredGridReader>(path);
  else
    throw CliError("unknown grid format '" + extension + "' of " + path + " (use .vtu or .vtk)");
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    throw CliError(path + " holds no cells");
  }
  return grid;
}

void writeGridFile(vtkUnstructuredGrid* grid, const std::string& path)
{
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  ErrorCatcher errors(writer);
  if (writer->Write() == 0 || !errors.Messages.empty())
  {
    throw CliError("cannot write " + path);
  }
}

vtkSmartPointer<vtkPolyData> readAnchorFile(const std::string& path)
{
  requireReadable(path);
  return runReader<vtkCrossVolAnchorReader>(path);
}

bool isGridPath(const std::string& path)
{
  return lowerExtension(path) == ".vtu";
}

bool hasAnchors(vtkUnstructuredGrid* model)
{
  vtkDataArray* ids = model->GetPointData()->GetArray("AnchorId");
  return ids && ids->GetNumberOfTuples() > 0 && ids->GetRange(0)[1] >= 0;
}

vtkSmartPointer<vtkUnstructuredGrid> readModelFile(
  const std::string& path, const std::string& anchorsPath, const std::string& anchorsOption)
{
  vtkSmartPointer<vtkUnstructuredGrid> model = readGridFile(path);
  if (anchorsPath.empty())
  {
    return model;
  }
  if (hasAnchors(model))
  {
    throw CliError(path + " already has anchors; " + anchorsOption + " is only for a model without them", 2);
  }
  vtkNew<vtkCrossVolAnchorAttacher> attacher;
  attacher->SetInputData(model);
  attacher->SetAnchorsData(readAnchorFile(anchorsPath));
  updateOrThrow(attacher, "cannot attach the anchors of " + anchorsPath);
  return attacher->GetOutput();
}
} // namespace crossvol::cli
