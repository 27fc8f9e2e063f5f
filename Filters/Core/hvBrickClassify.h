// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvBrickClassify.h
 * @brief Brick classification numerics: histogram entropy, brick importance, the
 * texture-set size model of an unstructured brick, and the budgeted choice of
 * unstructured bricks. Plain C++17, no VTK.
 *
 * Importance (Muigg et al. 2007, section 3.3): mean DOI + normalized entropy of
 * the DOI histogram + normalized entropy of the scalar histogram, each in [0,1],
 * equal weights; we divide the sum by 3 so the importance is in [0,1] too (the
 * order is the same). Histograms have `bins` bins (default 64); the DOI histogram
 * spans [0,1], the scalar histogram the scalar's range over all bricks (so bricks
 * are comparable). Entropy is normalized by log(bins). A brick whose maximum DOI is
 * 0 is empty (only its boundary is drawn).
 *
 * Texture sets (our reading of the paper's section 3.4: cells, faces and vertices
 * of a brick in three textures with 16-bit indices, which is why a brick has at
 * most 65,536 cells and points):
 * - vertex set: 16 B per point (RGBA32F: x, y, z relative to the brick, scalar) +
 *   4 B DOI (R32F) = 20 B;
 * - face set: per distinct face, its vertex indices as 16-bit values padded to a
 *   multiple of 4 (8 B for a triangle or quad) + the two adjacent cells as 16-bit
 *   indices (4 B);
 * - cell set: per cell a 4 B header (first face reference and face count) + a
 *   16-bit face index per face of the cell.
 * A tetrahedral brick costs about 40 B per cell, a hexahedral one about 42.
 */
#ifndef hvBrickClassify_h
#define hvBrickClassify_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace hv
{
/// Topology counts of one brick, as the partition filter stores them.
struct BrickTopology
{
  long long cells = 0;
  long long points = 0;
  long long faces = 0;          ///< distinct faces
  long long cellFaceRefs = 0;   ///< sum over cells of their face counts
  long long faceVertexSlots = 0; ///< sum over distinct faces of their vertex count rounded up to 4
};

struct TextureSetBytes
{
  long long vertices = 0, faces = 0, cells = 0;
  long long Total() const { return vertices + faces + cells; }
};

inline TextureSetBytes UnstructuredBytes(const BrickTopology& t)
{
  TextureSetBytes b;
  b.vertices = 20 * t.points;
  b.faces = 2 * t.faceVertexSlots + 4 * t.faces;
  b.cells = 4 * t.cells + 2 * t.cellFaceRefs;
  return b;
}

/// Histogram of values over [lo, hi] with `bins` bins (values outside are clamped,
/// NaN ignored; hi <= lo puts everything in bin 0).
template <typename T>
void Histogram(const T* v, size_t n, double lo, double hi, int bins, std::vector<long long>& h)
{
  h.assign(bins, 0);
  const double scale = hi > lo ? bins / (hi - lo) : 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    const double x = static_cast<double>(v[i]);
    if (std::isnan(x))
    {
      continue;
    }
    int b = static_cast<int>((x - lo) * scale);
    b = std::min(std::max(b, 0), bins - 1);
    ++h[b];
  }
}

/// Shannon entropy of a histogram divided by log(bins): 0 for one occupied bin,
/// 1 for a uniform histogram.
inline double NormalizedEntropy(const std::vector<long long>& h)
{
  const double total = static_cast<double>(std::accumulate(h.begin(), h.end(), 0LL));
  if (total <= 0 || h.size() < 2)
  {
    return 0.0;
  }
  double e = 0;
  for (long long c : h)
  {
    if (c > 0)
    {
      const double p = c / total;
      e -= p * std::log(p);
    }
  }
  return std::min(1.0, std::max(0.0, e / std::log(static_cast<double>(h.size()))));
}

/** A brick's form (the paper's classes): boundary only, cell by cell, or resampled. */
enum class BrickClass : int
{
  Empty = 0,
  Unstructured = 1,
  Structured = 2
};

struct BrickStatistics
{
  double meanDOI = 0, maxDOI = 0, doiEntropy = 0, scalarEntropy = 0;
  double Importance() const { return (meanDOI + doiEntropy + scalarEntropy) / 3.0; }
};

/**
 * The DOI terms of a brick's statistics from its point values: mean and maximum of the
 * values clamped to [0,1], and the normalized entropy of their histogram over [0,1]
 * (NaN skipped). No values: all 0.
 */
inline void DOIStatistics(const double* doi, size_t n, int bins, BrickStatistics& s)
{
  s.meanDOI = s.maxDOI = s.doiEntropy = 0;
  if (n == 0)
  {
    return;
  }
  double sum = 0, mx = 0;
  size_t counted = 0;
  for (size_t i = 0; i < n; ++i)
  {
    if (!std::isnan(doi[i]))
    {
      const double c = std::min(1.0, std::max(0.0, doi[i]));
      sum += c;
      mx = std::max(mx, c);
      ++counted;
    }
  }
  s.meanDOI = counted ? sum / counted : 0.0;
  s.maxDOI = mx;
  std::vector<long long> h;
  Histogram(doi, n, 0.0, 1.0, bins, h);
  s.doiEntropy = NormalizedEntropy(h);
}

/// The scalar term: normalized entropy of the values' histogram over [lo, hi] (the
/// scalar's range over all bricks, so that bricks compare). No values: 0.
inline double ScalarEntropy(const double* values, size_t n, double lo, double hi, int bins)
{
  if (n == 0)
  {
    return 0.0;
  }
  std::vector<long long> h;
  Histogram(values, n, lo, hi, bins, h);
  return NormalizedEntropy(h);
}

/**
 * Choose classes: empty bricks (max DOI 0) are empty; the others, by decreasing
 * importance (ties: lower brick index first), are unstructured while the running
 * sum of their bytes stays within the budget; from the first brick that does not
 * fit on, the rest are structured (a strict prefix, so a more important brick is
 * never structured while a less important one is unstructured).
 * Returns the bytes used by the unstructured bricks.
 */
inline long long ChooseClasses(const std::vector<BrickStatistics>& stats, const std::vector<long long>& bytes,
  long long budget, std::vector<BrickClass>& classes, std::vector<int>* order = nullptr)
{
  const size_t n = stats.size();
  classes.assign(n, BrickClass::Structured);
  std::vector<int> idx;
  for (size_t i = 0; i < n; ++i)
  {
    if (stats[i].maxDOI <= 0)
    {
      classes[i] = BrickClass::Empty;
    }
    else
    {
      idx.push_back(static_cast<int>(i));
    }
  }
  std::stable_sort(idx.begin(), idx.end(),
    [&](int a, int b) { return stats[a].Importance() > stats[b].Importance(); });
  long long used = 0;
  bool full = false;
  for (int i : idx)
  {
    if (!full && used + bytes[i] <= budget)
    {
      classes[i] = BrickClass::Unstructured;
      used += bytes[i];
    }
    else
    {
      full = true;
    }
  }
  if (order)
  {
    *order = idx;
  }
  return used;
}
}

#endif
