// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvKdTree.h
 * @brief The kD-tree of bricks: its nodes (split axis and position, children,
 * region bounds), front-to-back traversal from any viewpoint, and the build
 * (median of cell centroids on the longest axis) that balances cell counts under
 * per-brick limits of cells and points.
 *
 * Plain C++17, no VTK: the brick partition filter (vtkHybridVolumeBrickPartition)
 * feeds it centroids and per-cell extents through callbacks and stores the tree in
 * its output's field data; renderers rebuild it with KdTree::FromArrays.
 *
 * Build heuristic. A node holds every cell whose extent overlaps its region (cells
 * stay whole, so a cell straddling a split plane goes to both children) and "owns"
 * the cells whose centroid lies in its region (each cell is owned by exactly one
 * brick). A node is a leaf when its cells and their distinct points are within the
 * limits. Otherwise it splits on the axis of the largest extent of its owned
 * centroids, at their median (centroid < split goes left, >= split right); if the
 * median equals the smallest coordinate (many equal centroids), at the next larger
 * distinct coordinate; other axes are tried in order of decreasing extent. A split
 * is rejected when a child would keep more than 90% of the parent's cells (every
 * cell straddles: splitting again would only duplicate them). A node that cannot be
 * split becomes an over-limit brick (reported, never an endless recursion): that
 * happens for more cells than the limit at one spot (identical centroids, or cells
 * that all overlap), or beyond MaxDepth.
 */
#ifndef hvKdTree_h
#define hvKdTree_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hv
{
/// Axis-aligned box [lo, hi].
struct Box
{
  double lo[3] = { 0, 0, 0 };
  double hi[3] = { 0, 0, 0 };
  double Extent(int a) const { return hi[a] - lo[a]; }
  bool Contains(const double x[3]) const
  {
    return x[0] >= lo[0] && x[0] <= hi[0] && x[1] >= lo[1] && x[1] <= hi[1] && x[2] >= lo[2] &&
      x[2] <= hi[2];
  }
};

struct KdNode
{
  int axis = -1;          ///< split axis (0, 1, 2); -1 for a leaf
  double split = 0;       ///< split position: lower child x[axis] <= split, upper >= split
  int child[2] = { -1, -1 }; ///< lower and upper child node index (-1 for a leaf)
  int brick = -1;         ///< brick index of a leaf, -1 for an inner node
  Box bounds;             ///< region of the node (a brick's region for a leaf)
};

/**
 * The tree. nodes[0] is the root; leaves carry brick indices 0..n-1 in depth-first
 * order (lower child first). The regions of the leaves tile the root box without
 * overlap, so compositing bricks in FrontToBack order is a correct visibility order
 * for any eye point (perspective or, with the eye far away, orthographic).
 */
class KdTree
{
public:
  std::vector<KdNode> nodes;

  bool Empty() const { return this->nodes.empty(); }

  int NumberOfBricks() const
  {
    int n = 0;
    for (const KdNode& node : this->nodes)
    {
      n += node.brick >= 0 ? 1 : 0;
    }
    return n;
  }

  /// Region of a brick (the leaf's bounds).
  const Box& BrickBounds(int brick) const
  {
    static const Box none;
    for (const KdNode& node : this->nodes)
    {
      if (node.brick == brick)
      {
        return node.bounds;
      }
    }
    return none;
  }

  /**
   * Brick indices in front-to-back order seen from eye: at every node the child
   * on the eye's side of the split plane comes first. An eye on a plane (or
   * outside the root box) is fine: the order is still a valid visibility order.
   */
  std::vector<int> FrontToBack(const double eye[3]) const
  {
    std::vector<int> order;
    if (this->nodes.empty())
    {
      return order;
    }
    std::vector<int> stack{ 0 };
    while (!stack.empty())
    {
      const KdNode& node = this->nodes[stack.back()];
      stack.pop_back();
      if (node.axis < 0)
      {
        if (node.brick >= 0)
        {
          order.push_back(node.brick);
        }
        continue;
      }
      const int nearSide = eye[node.axis] < node.split ? 0 : 1;
      stack.push_back(node.child[1 - nearSide]); // far, visited after near
      stack.push_back(node.child[nearSide]);
    }
    return order;
  }

  /// Reverse of FrontToBack.
  std::vector<int> BackToFront(const double eye[3]) const
  {
    std::vector<int> order = this->FrontToBack(eye);
    std::reverse(order.begin(), order.end());
    return order;
  }

  /// The brick whose region contains x (lower child on a split plane); -1 outside.
  int FindBrick(const double x[3]) const
  {
    if (this->nodes.empty() || !this->nodes[0].bounds.Contains(x))
    {
      return -1;
    }
    int n = 0;
    while (this->nodes[n].axis >= 0)
    {
      n = this->nodes[n].child[x[this->nodes[n].axis] <= this->nodes[n].split ? 0 : 1];
    }
    return this->nodes[n].brick;
  }

  /**
   * Structural check: children inside the node, regions split exactly at the plane,
   * every brick index once. Returns false and the reason on failure.
   */
  bool Validate(std::string* why = nullptr) const
  {
    auto fail = [&](const std::string& s) {
      if (why)
      {
        *why = s;
      }
      return false;
    };
    if (this->nodes.empty())
    {
      return fail("no nodes");
    }
    std::vector<int> seen;
    for (size_t i = 0; i < this->nodes.size(); ++i)
    {
      const KdNode& n = this->nodes[i];
      if (n.axis < 0)
      {
        if (n.brick < 0)
        {
          return fail("leaf " + std::to_string(i) + " without brick");
        }
        seen.push_back(n.brick);
        continue;
      }
      for (int c = 0; c < 2; ++c)
      {
        if (n.child[c] <= static_cast<int>(i) || n.child[c] >= static_cast<int>(this->nodes.size()))
        {
          return fail("node " + std::to_string(i) + " has a bad child index");
        }
        const Box& b = this->nodes[n.child[c]].bounds;
        for (int a = 0; a < 3; ++a)
        {
          const double lo = a == n.axis && c == 1 ? n.split : n.bounds.lo[a];
          const double hi = a == n.axis && c == 0 ? n.split : n.bounds.hi[a];
          if (b.lo[a] != lo || b.hi[a] != hi)
          {
            return fail("child region of node " + std::to_string(i) + " does not match its split");
          }
        }
      }
    }
    std::sort(seen.begin(), seen.end());
    for (size_t k = 0; k < seen.size(); ++k)
    {
      if (seen[k] != static_cast<int>(k))
      {
        return fail("brick indices are not 0..n-1 once each");
      }
    }
    return true;
  }

  ///@{
  /**
   * Flat form (what the partition filter writes to field data, one tuple per
   * node): axis (-1 leaf), split, children (2 per node), brick (-1 inner node),
   * bounds (6 per node: xmin xmax ymin ymax zmin zmax, VTK's order).
   */
  void ToArrays(std::vector<int>& axis, std::vector<double>& split, std::vector<int>& children,
    std::vector<int>& brick, std::vector<double>& bounds) const
  {
    const size_t n = this->nodes.size();
    axis.resize(n);
    split.resize(n);
    children.resize(2 * n);
    brick.resize(n);
    bounds.resize(6 * n);
    for (size_t i = 0; i < n; ++i)
    {
      const KdNode& node = this->nodes[i];
      axis[i] = node.axis;
      split[i] = node.split;
      children[2 * i] = node.child[0];
      children[2 * i + 1] = node.child[1];
      brick[i] = node.brick;
      for (int a = 0; a < 3; ++a)
      {
        bounds[6 * i + 2 * a] = node.bounds.lo[a];
        bounds[6 * i + 2 * a + 1] = node.bounds.hi[a];
      }
    }
  }
  static KdTree FromArrays(size_t n, const int* axis, const double* split, const int* children,
    const int* brick, const double* bounds)
  {
    KdTree t;
    t.nodes.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
      KdNode& node = t.nodes[i];
      node.axis = axis[i];
      node.split = split[i];
      node.child[0] = children[2 * i];
      node.child[1] = children[2 * i + 1];
      node.brick = brick[i];
      for (int a = 0; a < 3; ++a)
      {
        node.bounds.lo[a] = bounds[6 * i + 2 * a];
        node.bounds.hi[a] = bounds[6 * i + 2 * a + 1];
      }
    }
    return t;
  }
  ///@}
};

struct KdBuildLimits
{
  long long maxCells = 65536;
  long long maxPoints = 65536;
  int maxDepth = 48;
  /// A split is rejected if a child keeps more than this fraction of the cells.
  double maxChildFraction = 0.9;
};

struct KdBuildResult
{
  KdTree tree;
  /// Per brick: the cells it holds (ascending ids), and the owned subset flag.
  std::vector<std::vector<uint32_t>> brickCells;
  std::vector<std::vector<uint8_t>> brickOwned;
  /// Per brick: number of distinct points (as counted by the callback; 0 if the
  /// brick was split without counting, which never happens for a leaf).
  std::vector<long long> brickPoints;
  /// Bricks over a limit (they could not be split), with the reason.
  std::vector<std::pair<int, std::string>> overLimit;
  /// Bounds of the bricked cells' points: the root box, unless a region clipped it
  /// (BuildBrickTree), where cells reach past the root's faces.
  Box cellBounds;
};

/**
 * Build the tree over ncells cells.
 * - centroid(i, a): centroid coordinate of cell i on axis a (any floating type;
 *   the values are compared as given, so the same cell always goes the same way);
 * - extent(i, a, lo, hi): the cell's coordinate range on axis a (from its points);
 * - countPoints(cells): number of distinct points of those cells;
 * - progress(fraction): called with the fraction of owned cells placed in leaves.
 * root: the root region (the grid's bounds). Cells listed in `cells` only (others
 * are not placed; pass all 3D cells).
 */
template <typename CentroidFn, typename ExtentFn, typename CountFn, typename ProgressFn>
KdBuildResult BuildKdTree(const std::vector<uint32_t>& cells, const Box& root, const KdBuildLimits& limits,
  CentroidFn&& centroid, ExtentFn&& extent, CountFn&& countPoints, ProgressFn&& progress)
{
  KdBuildResult result;
  struct Work
  {
    int node;
    int depth;
    std::vector<uint32_t> cells;  // all cells overlapping the region, ascending
    std::vector<uint8_t> owned;   // parallel to cells
  };
  const double totalOwned = std::max<double>(1.0, static_cast<double>(cells.size()));
  double placed = 0;

  result.tree.nodes.emplace_back();
  result.tree.nodes[0].bounds = root;
  std::vector<Work> stack;
  stack.push_back({ 0, 0, cells, std::vector<uint8_t>(cells.size(), 1) });
  std::vector<double> coords;
  while (!stack.empty())
  {
    Work w = std::move(stack.back());
    stack.pop_back();
    const long long nCells = static_cast<long long>(w.cells.size());
    long long nPoints = -1;
    if (nCells <= limits.maxCells)
    {
      nPoints = countPoints(w.cells);
    }
    const bool fits = nCells <= limits.maxCells && nPoints <= limits.maxPoints;
    std::string reason;
    bool didSplit = false;
    if (!fits && w.depth >= limits.maxDepth)
    {
      reason = "maximum depth " + std::to_string(limits.maxDepth) + " reached";
    }
    else if (!fits)
    {
      // Owned centroids: their bounding box picks the axes.
      double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
      long long nOwned = 0;
      for (size_t k = 0; k < w.cells.size(); ++k)
      {
        if (!w.owned[k])
        {
          continue;
        }
        ++nOwned;
        for (int a = 0; a < 3; ++a)
        {
          const double c = static_cast<double>(centroid(w.cells[k], a));
          lo[a] = std::min(lo[a], c);
          hi[a] = std::max(hi[a], c);
        }
      }
      int axes[3] = { 0, 1, 2 };
      std::sort(axes, axes + 3, [&](int a, int b) {
        const double ea = hi[a] - lo[a], eb = hi[b] - lo[b];
        return ea > eb || (ea == eb && a < b);
      });
      reason = nOwned < 2 ? "a single cell centroid" : "all cell centroids coincide";
      for (int ai = 0; ai < 3 && !didSplit && nOwned >= 2; ++ai)
      {
        const int axis = axes[ai];
        if (!(hi[axis] > lo[axis]))
        {
          break; // the remaining axes have zero extent too
        }
        coords.clear();
        for (size_t k = 0; k < w.cells.size(); ++k)
        {
          if (w.owned[k])
          {
            coords.push_back(static_cast<double>(centroid(w.cells[k], axis)));
          }
        }
        auto mid = coords.begin() + coords.size() / 2;
        std::nth_element(coords.begin(), mid, coords.end());
        double split = *mid;
        if (!(split > lo[axis]))
        {
          // At least half the centroids sit at the minimum: split just above it.
          double next = hi[axis];
          for (double c : coords)
          {
            if (c > lo[axis] && c < next)
            {
              next = c;
            }
          }
          split = next;
        }
        // Assign: lower child gets cells reaching below the plane, upper child
        // cells reaching above it; owned cells go by centroid.
        Work child[2];
        for (size_t k = 0; k < w.cells.size(); ++k)
        {
          const uint32_t id = w.cells[k];
          double elo, ehi;
          extent(id, axis, elo, ehi);
          const double c = static_cast<double>(centroid(id, axis));
          const bool ownedHere = w.owned[k] != 0;
          const bool ownLower = ownedHere && c < split;
          const bool ownUpper = ownedHere && !(c < split);
          // A cell reaches a side if its extent goes beyond the plane there; a
          // flat cell on the plane goes with its centroid.
          const bool lower = elo < split || ownLower;
          const bool upper = ehi > split || ownUpper;
          if (lower)
          {
            child[0].cells.push_back(id);
            child[0].owned.push_back(ownLower ? 1 : 0);
          }
          if (upper)
          {
            child[1].cells.push_back(id);
            child[1].owned.push_back(ownUpper ? 1 : 0);
          }
        }
        const double limit = limits.maxChildFraction * static_cast<double>(nCells);
        if (static_cast<double>(child[0].cells.size()) > limit ||
          static_cast<double>(child[1].cells.size()) > limit)
        {
          reason = "the cells overlap (a split would keep more than " +
            std::to_string(static_cast<int>(100 * limits.maxChildFraction)) + "% of them in one brick)";
          continue;
        }
        didSplit = true;
        const int self = w.node;
        const int lowerIndex = static_cast<int>(result.tree.nodes.size());
        result.tree.nodes.emplace_back();
        result.tree.nodes.emplace_back();
        KdNode& node = result.tree.nodes[self];
        node.axis = axis;
        node.split = split;
        node.child[0] = lowerIndex;
        node.child[1] = lowerIndex + 1;
        for (int c = 0; c < 2; ++c)
        {
          KdNode& cn = result.tree.nodes[lowerIndex + c];
          cn.bounds = node.bounds;
          if (c == 0)
          {
            cn.bounds.hi[axis] = split;
          }
          else
          {
            cn.bounds.lo[axis] = split;
          }
          child[c].node = lowerIndex + c;
          child[c].depth = w.depth + 1;
        }
        // Lower child on top of the stack: leaves are numbered depth first, lower first.
        stack.push_back(std::move(child[1]));
        stack.push_back(std::move(child[0]));
      }
    }
    if (didSplit)
    {
      continue;
    }
    // Leaf.
    const int brick = static_cast<int>(result.brickCells.size());
    result.tree.nodes[w.node].brick = brick;
    if (nPoints < 0)
    {
      nPoints = countPoints(w.cells);
    }
    if (!fits)
    {
      result.overLimit.emplace_back(brick,
        std::to_string(nCells) + " cells, " + std::to_string(nPoints) + " points: " + reason);
    }
    for (uint8_t o : w.owned)
    {
      placed += o;
    }
    result.brickCells.push_back(std::move(w.cells));
    result.brickOwned.push_back(std::move(w.owned));
    result.brickPoints.push_back(nPoints);
    progress(placed / totalOwned);
  }
  return result;
}
}

#endif
