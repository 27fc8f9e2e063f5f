// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The texture memory manager's rule (no GL, no VTK): which bricks the GPU holds, and
// in which form, for one view. Bricks outside the view hold nothing (they are
// evicted); every visible non-empty brick holds at least its structured form (its
// boundary shell and resampled 3D texture); the most important visible bricks are
// promoted to cell by cell while the difference fits the budget. Empty bricks (DOI
// 0) hold their shell when visible. Private to HybridVolume::RenderingOpenGL2.
//
// The interactive preset draws more bricks structured (the paper's interactive
// mode): only the most important promotions, within a share of the room the
// structured forms leave, are drawn cell by cell in interactive frames too. The other
// promoted bricks hold both forms, so that switching between interactive and still
// frames uploads and resamples nothing.
#ifndef hvBrickBudget_h
#define hvBrickBudget_h

#include "hvBrickClassify.h"

#include <vector>

namespace hv
{
struct BrickBudget
{
  // Per brick: 0 empty, else a candidate; and its bytes in each form.
  std::vector<BrickClass> BaseClass;
  std::vector<long long> StructuredBytes, UnstructuredBytes;
  std::vector<int> ByImportance; // the non-empty bricks, most important first
};

struct Residency
{
  std::vector<BrickClass> Class;            // per brick
  std::vector<BrickClass> InteractiveClass; // per brick: its class in interactive frames
  std::vector<char> Resident; // per brick: the GPU holds it (visible and drawn)
  long long StructuredBytes = 0; // what the visible bricks' structured forms need
  long long Bytes = 0;           // what the resident bricks hold in all
  bool Exceeded = false;         // even those exceed the budget: all structured
};

/**
 * The classes and residency of the bricks for `visible` (per brick) under `budget`
 * bytes (0: every visible brick structured; no budget applies without bricks in
 * ByImportance). Invisible non-empty bricks keep class 2, so that a brick that comes
 * into view is drawn structured until the next assignment.
 *
 * Promotions in importance order: first those of interactive frames too, while they
 * fit in StructuredBytes + interactiveShare x (budget - StructuredBytes) (each adds
 * its cell-by-cell bytes less its structured ones); then the still frames' others,
 * while they fit the budget, each adding its whole cell-by-cell bytes (it keeps its
 * structured form for interactive frames). interactiveShare 1: both presets alike.
 * promotable (per brick; empty: all): a brick marked 0 stays structured however much
 * room is left (its structured form is known to be as good as its walk).
 */
Residency AssignResidency(const BrickBudget& bricks, const std::vector<char>& visible,
  long long budget, double interactiveShare = 1.0, const std::vector<char>& promotable = {});

/// The budget when the driver reports nothing: 128 MiB.
constexpr long long FallbackTextureBudget = 128LL << 20;

/**
 * The automatic texture budget from the GPU memory the driver reports (bytes; 0: it
 * reports none): a quarter of it, so that the application's other data, the
 * framebuffers and other processes keep the rest; the fallback when nothing is
 * reported, and never below it (a driver that reports a small share of a large memory
 * would otherwise starve the walk).
 */
inline long long AutomaticTextureBudget(long long reportedBytes)
{
  return reportedBytes > 0 && reportedBytes / 4 > FallbackTextureBudget ? reportedBytes / 4
                                                                         : FallbackTextureBudget;
}
}

#endif
