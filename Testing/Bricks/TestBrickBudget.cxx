// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The texture memory manager's rule (Filters/Core/hvBrickBudget.h, plain C++):
// bricks out of view hold nothing, the visible ones hold their structured form, and
// promotions follow importance while the difference fits the budget.
#include "hvBrickBudget.h"

#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  std::printf("%s %s\n", ok ? "OK  " : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

// Classes from their numbers (0 empty, 1 unstructured, 2 structured), for short tables.
std::vector<hv::BrickClass> Classes(std::initializer_list<int> values)
{
  std::vector<hv::BrickClass> c;
  for (int v : values)
  {
    c.push_back(static_cast<hv::BrickClass>(v));
  }
  return c;
}

// Four bricks: brick 1 empty; importance 3, 0, 2; structured 10 bytes each, cell by
// cell 40 (so a promotion adds 30).
hv::BrickBudget FourBricks()
{
  hv::BrickBudget b;
  b.BaseClass = Classes({ 2, 0, 2, 2 });
  b.StructuredBytes = { 10, 0, 10, 10 };
  b.UnstructuredBytes = { 40, 0, 40, 40 };
  b.ByImportance = { 3, 0, 2 };
  return b;
}
}

int main()
{
  // The automatic budget: a quarter of the reported GPU memory, 128 MiB when none is
  // reported or a quarter would be less.
  Expect(hv::AutomaticTextureBudget(0) == 128LL << 20, "no reported memory: 128 MiB");
  Expect(hv::AutomaticTextureBudget(80LL << 30) == 20LL << 30, "80 GiB reported: 20 GiB");
  Expect(hv::AutomaticTextureBudget(256LL << 20) == 128LL << 20, "256 MiB reported: 128 MiB");
  Expect(hv::AutomaticTextureBudget(-5) == 128LL << 20, "a negative report: 128 MiB");
  const hv::BrickBudget b = FourBricks();
  const std::vector<char> all = { 1, 1, 1, 1 };

  hv::Residency r = hv::AssignResidency(b, all, 30 + 30);
  Expect(r.StructuredBytes == 30 && !r.Exceeded, "all in view: the structured forms need 30 bytes");
  Expect(r.Class == Classes({ 2, 0, 2, 1 }),
    "budget 60: the most important brick (3) is promoted, the next (0) does not fit");

  r = hv::AssignResidency(b, all, 30 + 60);
  Expect(r.Class == Classes({ 1, 0, 2, 1 }),
    "budget 90 (exactly two promotions): bricks 3 and 0 are promoted, in importance order");

  // Brick 3's structured form is as good as its walk: it stays structured, and the
  // room goes to the next brick in importance order (0).
  r = hv::AssignResidency(b, all, 30 + 60, 1.0, { 1, 1, 1, 0 });
  Expect(r.Class == Classes({ 1, 0, 1, 2 }),
    "budget 90, brick 3 not promotable: bricks 0 and 2 are promoted instead");
  r = hv::AssignResidency(b, all, 1000, 1.0, { 0, 0, 0, 0 });
  Expect(r.Class == Classes({ 2, 0, 2, 2 }) && r.InteractiveClass == r.Class,
    "no brick promotable: every brick structured in both presets whatever the budget");

  r = hv::AssignResidency(b, { 0, 1, 1, 0 }, 30 + 30);
  Expect(r.Resident == std::vector<char>({ 0, 1, 1, 0 }), "out of view: not resident");
  Expect(r.StructuredBytes == 10 && r.Class == Classes({ 2, 0, 1, 2 }),
    "bricks 0 and 3 out of view: the budget goes to brick 2, the only visible candidate");

  r = hv::AssignResidency(b, all, 0);
  Expect(!r.Exceeded && r.Class == Classes({ 2, 0, 2, 2 }),
    "budget 0: every brick structured, no excess reported");

  r = hv::AssignResidency(b, all, 20);
  Expect(r.Exceeded && r.Class == Classes({ 2, 0, 2, 2 }),
    "budget 20 < 30: every brick structured and the excess reported");

  r = hv::AssignResidency(b, { 0, 0, 0, 0 }, 1000);
  Expect(r.StructuredBytes == 0 && r.Class == Classes({ 2, 0, 2, 2 }) &&
      r.Resident == std::vector<char>({ 0, 0, 0, 0 }),
    "nothing in view: nothing resident, nothing promoted");

  // Interactive frames: promotions within a share of the room the structured forms
  // leave (90 bytes here) are drawn cell by cell in both presets; the still frames'
  // other promotions keep their structured form too (a whole 40 bytes each).
  r = hv::AssignResidency(b, all, 30 + 90, 1.0);
  Expect(r.Class == Classes({ 1, 0, 1, 1 }) && r.InteractiveClass == r.Class &&
      r.Bytes == 120,
    "share 1: both presets promote bricks 3, 0 and 2 (120 bytes)");
  r = hv::AssignResidency(b, all, 30 + 90, 1.0 / 3.0);
  Expect(r.Class == Classes({ 1, 0, 2, 1 }) &&
      r.InteractiveClass == Classes({ 2, 0, 2, 1 }) && r.Bytes == 100,
    "share 1/3 (30 bytes): brick 3 cell by cell in both presets, brick 0 in still frames "
    "only, holding both forms (100 bytes); brick 2 no longer fits");
  r = hv::AssignResidency(b, all, 30 + 90, 0.0);
  Expect(r.Class == Classes({ 1, 0, 2, 1 }) &&
      r.InteractiveClass == Classes({ 2, 0, 2, 2 }) && r.Bytes == 110,
    "share 0: interactive frames draw every brick structured; still frames promote 3 and 0");
  r = hv::AssignResidency(b, all, 20, 0.5);
  Expect(r.Exceeded && r.InteractiveClass == Classes({ 2, 0, 2, 2 }),
    "budget below the structured forms: every brick structured in both presets");

  std::printf("%d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
