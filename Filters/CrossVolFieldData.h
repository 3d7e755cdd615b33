// SPDX-License-Identifier: AGPL-3.0-or-later
// One-value field data arrays: how the filters report their figures (NumberOfSplits,
// NumberOfViolations, stage seconds, ...) on their outputs, so that ParaView's information panel
// and Python scripts can read them from the data alone.
#pragma once

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>

namespace crossvol::vtkbridge
{
/// Adds (or replaces) the array `name` holding the one value `value`.
inline void addFieldValue(vtkFieldData* fieldData, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

inline void addFieldValue(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}
} // namespace crossvol::vtkbridge
