#include "hvBrickBudget.h"

namespace hv
{
Residency AssignResidency(
  const BrickBudget& bricks, const std::vector<char>& visible, long long budget)
{
  const std::size_t n = bricks.BaseClass.size();
  Residency r;
  r.Class.assign(n, 0);
  r.Resident.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p)
  {
    r.Resident[p] = p < visible.size() && visible[p] ? 1 : 0;
    r.Class[p] = bricks.BaseClass[p] == 0 ? 0 : 2;
    if (r.Resident[p] && r.Class[p] != 0)
    {
      r.StructuredBytes += bricks.StructuredBytes[p];
    }
  }
  r.Exceeded = r.StructuredBytes > budget && budget > 0;
  long long used = r.StructuredBytes;
  for (int p : bricks.ByImportance)
  {
    if (!r.Resident[p])
    {
      continue;
    }
    const long long extra = bricks.UnstructuredBytes[p] - bricks.StructuredBytes[p];
    if (used <= budget && extra <= budget - used)
    {
      r.Class[p] = 1;
      used += extra;
    }
  }
  return r;
}
}
