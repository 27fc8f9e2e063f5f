// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeDOIFilter.h"

#include "hvBrickSetArrays.h"
#include "hvBrush.h"
#include "hvVTKArrays.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <vtk_jsoncpp.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeDOIFilter);

struct vtkHybridVolumeDOIFilter::vtkInternals
{
  struct NamedBrush
  {
    std::string Array;
    hv::Brush Brush;
  };
  std::vector<NamedBrush> Brushes;
};

using hv::FindArray;
using hv::ListArrays;
using hv::TupleValue;

namespace
{
// Point values from per-cell values: mean over the cells that use the point.
// Written here rather than through vtkCellDataToPointData because the filter needs
// it for a temporary array and per-point NaN handling.
void CellToPointAverage(
  vtkDataSet* input, const std::vector<double>& cellValues, std::vector<double>& out)
{
  const vtkIdType np = input->GetNumberOfPoints();
  out.assign(np, 0.0);
  // Call once single-threaded so the dataset builds its links before the SMP loop.
  if (np > 0)
  {
    vtkNew<vtkIdList> warm;
    input->GetPointCells(0, warm);
  }
  vtkSMPTools::For(0, np,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkNew<vtkIdList> cells;
      for (vtkIdType p = begin; p < end; ++p)
      {
        input->GetPointCells(p, cells);
        double sum = 0.0;
        vtkIdType n = 0;
        for (vtkIdType k = 0; k < cells->GetNumberOfIds(); ++k)
        {
          sum += cellValues[cells->GetId(k)];
          ++n;
        }
        out[p] = n > 0 ? sum / n : 0.0;
      }
    });
}

}

vtkHybridVolumeDOIFilter::vtkHybridVolumeDOIFilter()
  : Internals(new vtkInternals)
{
  this->SetOutputArrayName(hv::BrickArrays::DOI);
}

vtkHybridVolumeDOIFilter::~vtkHybridVolumeDOIFilter()
{
  this->SetInputDOIArrayName(nullptr);
  this->SetOutputArrayName(nullptr);
}

void vtkHybridVolumeDOIFilter::AddBrush(
  const char* arrayName, double low, double high, double smooth, bool negate)
{
  vtkInternals::NamedBrush b;
  b.Array = arrayName ? arrayName : "";
  b.Brush.Low = low;
  b.Brush.High = high;
  b.Brush.Smooth = smooth;
  b.Brush.Negate = negate;
  this->Internals->Brushes.push_back(b);
  this->Modified();
}

void vtkHybridVolumeDOIFilter::RemoveAllBrushes()
{
  if (!this->Internals->Brushes.empty())
  {
    this->Internals->Brushes.clear();
    this->Modified();
  }
}

int vtkHybridVolumeDOIFilter::GetNumberOfBrushes() const
{
  return static_cast<int>(this->Internals->Brushes.size());
}

bool vtkHybridVolumeDOIFilter::IsFunctionOfArray(const char* arrayName) const
{
  if ((this->InputDOIArrayName && *this->InputDOIArrayName) || !arrayName)
  {
    return false;
  }
  for (const auto& nb : this->Internals->Brushes)
  {
    if (nb.Array != arrayName)
    {
      return false;
    }
  }
  return true;
}

double vtkHybridVolumeDOIFilter::EvaluateBrushes(double value) const
{
  std::vector<double> d;
  for (const auto& nb : this->Internals->Brushes)
  {
    d.push_back(hv::EvaluateBrush(nb.Brush, value));
  }
  return hv::CombineBrushes(d.data(), d.size(),
    this->CombineMode == COMBINE_AND ? hv::BrushCombine::And : hv::BrushCombine::Or);
}

void vtkHybridVolumeDOIFilter::GetBrushList(std::vector<hv::Brush>& brushes) const
{
  brushes.clear();
  for (const auto& nb : this->Internals->Brushes)
  {
    brushes.push_back(nb.Brush);
  }
}

bool vtkHybridVolumeDOIFilter::SetDOIFromJSON(const char* json)
{
  if (!json || !*json)
  {
    // No description: no brushes and no array, so the DOI is 1 everywhere.
    this->SetInputDOIArrayName(nullptr);
    this->RemoveAllBrushes();
    return true;
  }
  Json::Value root;
  Json::CharReaderBuilder builder;
  std::string errors;
  std::istringstream in(json ? json : "");
  bool parsed = false;
  try
  {
    parsed = Json::parseFromStream(builder, in, &root, &errors);
  }
  catch (const std::exception& e)
  {
    // jsoncpp throws instead of reporting where arrays nest past its stack limit.
    errors = e.what();
  }
  if (!parsed)
  {
    vtkErrorMacro("doi: invalid JSON: " << errors);
    return false;
  }
  if (root.isString())
  {
    this->RemoveAllBrushes();
    this->SetInputDOIArrayName(root.asCString());
    return true;
  }
  if (!root.isObject())
  {
    vtkErrorMacro("doi: expected an array name or an object with \"brushes\"");
    return false;
  }
  int combine = COMBINE_OR;
  std::vector<vtkInternals::NamedBrush> brushes;
  for (const auto& key : root.getMemberNames())
  {
    const Json::Value& v = root[key];
    if (key == "combine")
    {
      if (v.isString() && v.asString() == "or")
      {
        combine = COMBINE_OR;
      }
      else if (v.isString() && v.asString() == "and")
      {
        combine = COMBINE_AND;
      }
      else
      {
        vtkErrorMacro("doi.combine: expected \"or\" or \"and\"");
        return false;
      }
    }
    else if (key == "brushes")
    {
      if (!v.isArray() || v.empty())
      {
        vtkErrorMacro("doi.brushes: expected a non-empty list of brushes");
        return false;
      }
      for (const auto& jb : v)
      {
        if (!jb.isObject())
        {
          vtkErrorMacro("doi.brushes: each brush must be an object");
          return false;
        }
        vtkInternals::NamedBrush nb;
        bool haveRange = false;
        for (const auto& bkey : jb.getMemberNames())
        {
          const Json::Value& bv = jb[bkey];
          if (bkey == "array" && bv.isString())
          {
            nb.Array = bv.asString();
          }
          else if (bkey == "range" && bv.isArray() && bv.size() == 2 && bv[0].isNumeric() &&
            bv[1].isNumeric())
          {
            nb.Brush.Low = bv[0].asDouble();
            nb.Brush.High = bv[1].asDouble();
            haveRange = true;
          }
          else if (bkey == "smooth" && bv.isNumeric() && bv.asDouble() >= 0.0)
          {
            nb.Brush.Smooth = bv.asDouble();
          }
          else if (bkey == "not" && bv.isBool())
          {
            nb.Brush.Negate = bv.asBool();
          }
          else if (bkey == "array" || bkey == "range" || bkey == "smooth" || bkey == "not")
          {
            vtkErrorMacro("doi.brushes." << bkey << ": bad value");
            return false;
          }
          else
          {
            vtkErrorMacro("doi.brushes: unknown key \"" << bkey << "\"");
            return false;
          }
        }
        if (nb.Array.empty() || !haveRange)
        {
          vtkErrorMacro("doi.brushes: every brush needs \"array\" and \"range\"");
          return false;
        }
        if (!(nb.Brush.Low <= nb.Brush.High))
        {
          vtkErrorMacro(
            "doi.brushes: range [" << nb.Brush.Low << ", " << nb.Brush.High << "] is empty");
          return false;
        }
        brushes.push_back(nb);
      }
    }
    else
    {
      vtkErrorMacro("doi: unknown key \"" << key << "\"");
      return false;
    }
  }
  if (brushes.empty())
  {
    vtkErrorMacro("doi: no \"brushes\" given");
    return false;
  }
  this->SetInputDOIArrayName(nullptr);
  this->Internals->Brushes = brushes;
  this->CombineMode = combine;
  this->Modified();
  return true;
}

int vtkHybridVolumeDOIFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input);
  this->NumberOfNaNValues = 0;
  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType nc = input->GetNumberOfCells();
  std::atomic<vtkIdType> nanCount(0);

  // One value list per source (brush or pass-through array), at the points.
  struct Source
  {
    vtkDataArray* Array;
    bool OnCells;
    hv::Brush Brush;
    bool PassThrough;
  };
  std::vector<Source> sources;
  auto findArray = [&](const std::string& name, Source& s)
  {
    s.Array = FindArray(input, name.c_str(), &s.OnCells);
    if (!s.Array)
    {
      vtkErrorMacro("DOI array '" << name << "' not found (" << ListArrays(input) << ")");
      return false;
    }
    return true;
  };
  if (this->InputDOIArrayName && *this->InputDOIArrayName)
  {
    Source s{ nullptr, false, {}, true };
    if (!findArray(this->InputDOIArrayName, s))
    {
      return 0;
    }
    sources.push_back(s);
  }
  else
  {
    for (const auto& nb : this->Internals->Brushes)
    {
      Source s{ nullptr, false, nb.Brush, false };
      if (!findArray(nb.Array, s))
      {
        return 0;
      }
      sources.push_back(s);
    }
  }

  std::vector<std::vector<double>> values(sources.size());
  for (std::size_t k = 0; k < sources.size(); ++k)
  {
    const Source& s = sources[k];
    const vtkIdType n = s.OnCells ? nc : np;
    std::vector<double> v(n);
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkIdType localNaN = 0;
        for (vtkIdType i = begin; i < end; ++i)
        {
          const double x = TupleValue(s.Array, i);
          localNaN += std::isnan(x) ? 1 : 0;
          v[i] = s.PassThrough ? hv::ClampDOI(x) : hv::EvaluateBrush(s.Brush, x);
        }
        nanCount += localNaN;
      });
    if (s.OnCells)
    {
      CellToPointAverage(input, v, values[k]);
    }
    else
    {
      values[k] = std::move(v);
    }
  }

  vtkNew<vtkFloatArray> doi;
  doi->SetName(this->OutputArrayName ? this->OutputArrayName : hv::BrickArrays::DOI);
  doi->SetNumberOfTuples(np);
  const auto mode = this->CombineMode == COMBINE_AND ? hv::BrushCombine::And : hv::BrushCombine::Or;
  vtkSMPTools::For(0, np,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> perSource(sources.size());
      for (vtkIdType p = begin; p < end; ++p)
      {
        for (std::size_t k = 0; k < sources.size(); ++k)
        {
          perSource[k] = values[k][p];
        }
        doi->SetValue(
          p, static_cast<float>(hv::CombineBrushes(perSource.data(), perSource.size(), mode)));
      }
    });
  output->GetPointData()->AddArray(doi);

  this->NumberOfNaNValues = nanCount;
  if (this->NumberOfNaNValues > 0)
  {
    vtkWarningMacro(<< this->NumberOfNaNValues
                    << " NaN values in the DOI input arrays were given DOI 0 (transparent)");
  }
  return 1;
}

void vtkHybridVolumeDOIFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "InputDOIArrayName: " << (this->InputDOIArrayName ? this->InputDOIArrayName : "(none)")
     << "\n";
  os << indent << "OutputArrayName: " << (this->OutputArrayName ? this->OutputArrayName : "(none)")
     << "\n";
  os << indent << "CombineMode: " << (this->CombineMode == COMBINE_OR ? "or" : "and") << "\n";
  os << indent << "Brushes: " << this->Internals->Brushes.size() << "\n";
}
