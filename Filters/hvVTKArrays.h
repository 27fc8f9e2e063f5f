// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Small VTK adapters shared by the filters and renderers (private to the project):
// reading one scalar of a tuple, naming a dataset's arrays in error messages.
#ifndef hvVTKArrays_h
#define hvVTKArrays_h

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace hv
{
/** Component `component` of tuple i, or the magnitude for component -1 (as ParaView colours). */
inline double TupleValue(vtkDataArray* a, vtkIdType i, int component = -1)
{
  const int nc = a->GetNumberOfComponents();
  if (component >= 0 || nc == 1)
  {
    return a->GetComponent(i, component >= 0 ? component : 0);
  }
  double s = 0.0;
  for (int c = 0; c < nc; ++c)
  {
    const double v = a->GetComponent(i, c);
    s += v * v;
  }
  return std::sqrt(s);
}
// The range of the finite values of a (TupleValue of `component`): NaN and Inf are
// left out, as the renderers draw them transparent; [0, 0] when no value is finite.
inline void FiniteRange(vtkDataArray* a, int component, double range[2])
{
  range[0] = VTK_DOUBLE_MAX;
  range[1] = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const double v = TupleValue(a, i, component);
    if (!std::isnan(v) && !std::isinf(v))
    {
      range[0] = std::min(range[0], v);
      range[1] = std::max(range[1], v);
    }
  }
  if (range[0] > range[1])
  {
    range[0] = range[1] = 0.0;
  }
}


/**
 * The array `name` of ds's point data, else of its cell data (onCells says which);
 * nullptr when neither has it or name is null.
 */
inline vtkDataArray* FindArray(vtkDataSet* ds, const char* name, bool* onCells = nullptr)
{
  vtkDataArray* a = name ? ds->GetPointData()->GetArray(name) : nullptr;
  const bool cells = !a && name;
  if (cells)
  {
    a = ds->GetCellData()->GetArray(name);
  }
  if (onCells)
  {
    *onCells = cells && a;
  }
  return a;
}

/**
 * The nodes (x, y) of f with x on a window's axis, (x - w0) / (w1 - w0) (the default
 * window keeps x): the opacity map rows the renderers evaluate (hvOptics.h).
 */
inline std::vector<std::array<double, 2>> WindowAxisNodes(
  vtkPiecewiseFunction* f, double w0 = 0.0, double w1 = 1.0)
{
  std::vector<std::array<double, 2>> rows;
  for (int i = 0; f && i < f->GetSize(); ++i)
  {
    double node[4];
    f->GetNodeValue(i, node);
    rows.push_back({ (node[0] - w0) / (w1 - w0), node[1] });
  }
  return rows;
}

/** "point arrays: 'a' 'b'; cell arrays: 'c'", for messages about missing arrays. */
inline std::string ListArrays(vtkDataSet* ds)
{
  std::ostringstream s;
  s << "point arrays:";
  for (int i = 0; i < ds->GetPointData()->GetNumberOfArrays(); ++i)
  {
    const char* name = ds->GetPointData()->GetArrayName(i);
    s << " '" << (name ? name : "") << "'";
  }
  s << "; cell arrays:";
  for (int i = 0; i < ds->GetCellData()->GetNumberOfArrays(); ++i)
  {
    const char* name = ds->GetCellData()->GetArrayName(i);
    s << " '" << (name ? name : "") << "'";
  }
  return s.str();
}
}

#endif
