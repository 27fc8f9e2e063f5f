// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvBrickBudget.h"

#include <algorithm>

namespace hv
{
Residency AssignResidency(const BrickBudget& bricks, const std::vector<char>& visible,
  long long budget, double interactiveShare, const std::vector<char>& promotable)
{
  auto mayPromote = [&](int p)
  { return promotable.empty() || (static_cast<std::size_t>(p) < promotable.size() && promotable[p]); };
  const std::size_t n = bricks.BaseClass.size();
  Residency r;
  r.Class.assign(n, hv::BrickClass::Empty);
  r.Resident.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p)
  {
    r.Resident[p] = p < visible.size() && visible[p] ? 1 : 0;
    r.Class[p] = bricks.BaseClass[p] == hv::BrickClass::Empty ? hv::BrickClass::Empty
                                                               : hv::BrickClass::Structured;
    if (r.Resident[p] && r.Class[p] != hv::BrickClass::Empty)
    {
      r.StructuredBytes += bricks.StructuredBytes[p];
    }
  }
  r.Exceeded = r.StructuredBytes > budget && budget > 0;
  r.InteractiveClass = r.Class;
  long long used = r.StructuredBytes;
  const double share = std::min(1.0, std::max(0.0, interactiveShare));
  const long long interactiveBudget = used > budget
    ? budget
    : used + static_cast<long long>(share * static_cast<double>(budget - used));
  for (int p : bricks.ByImportance)
  {
    const long long extra = bricks.UnstructuredBytes[p] - bricks.StructuredBytes[p];
    if (r.Resident[p] && mayPromote(p) && used <= interactiveBudget &&
      extra <= interactiveBudget - used)
    {
      r.Class[p] = r.InteractiveClass[p] = hv::BrickClass::Unstructured;
      used += extra;
    }
  }
  for (int p : bricks.ByImportance)
  {
    const long long extra = bricks.UnstructuredBytes[p];
    if (r.Resident[p] && mayPromote(p) && r.Class[p] == hv::BrickClass::Structured &&
      used <= budget && extra <= budget - used)
    {
      r.Class[p] = hv::BrickClass::Unstructured; // and InteractiveClass 2: both forms
      used += extra;
    }
  }
  r.Bytes = used;
  return r;
}
}
