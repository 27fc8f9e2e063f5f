// The texture memory manager's rule (no GL, no VTK): which bricks the GPU holds, and
// in which form, for one view. Bricks outside the view hold nothing (they are
// evicted); every visible non-empty brick holds at least its structured form (its
// boundary shell and resampled 3D texture); the most important visible bricks are
// promoted to cell by cell while the difference fits the budget. Empty bricks (DOI
// 0) hold their shell when visible. Private to HybridVolume::RenderingOpenGL2.
#ifndef hvBrickBudget_h
#define hvBrickBudget_h

#include <vector>

namespace hv
{
struct BrickBudget
{
  // Per brick: 0 empty, else a candidate; and its bytes in each form.
  std::vector<int> BaseClass;
  std::vector<long long> StructuredBytes, UnstructuredBytes;
  std::vector<int> ByImportance; // the non-empty bricks, most important first
};

struct Residency
{
  std::vector<int> Class;     // per brick: 0 empty, 1 unstructured, 2 structured
  std::vector<char> Resident; // per brick: the GPU holds it (visible and drawn)
  long long StructuredBytes = 0; // what the visible bricks' structured forms need
  bool Exceeded = false;         // even those exceed the budget: all structured
};

/**
 * The classes and residency of the bricks for `visible` (per brick) under `budget`
 * bytes (0: every visible brick structured; no budget applies without bricks in
 * ByImportance). Invisible non-empty bricks keep class 2, so that a brick that comes
 * into view is drawn structured until the next assignment.
 */
Residency AssignResidency(
  const BrickBudget& bricks, const std::vector<char>& visible, long long budget);
}

#endif
