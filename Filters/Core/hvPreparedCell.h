// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvPreparedCell.h
 * @brief One cell made ready for evaluation: rebased, scaled (and normalised if
 * flat) in double, faces split into the triangles that both interpolation and
 * ray-face intersection use, per-triangle planes, shared edges, and the
 * inverted / degenerate flags.
 *
 * Preparation runs once per cell on the CPU in double; evaluation uses only the
 * Real (float or double) members, as a shader would use the uploaded buffers.
 */
#ifndef hvPreparedCell_h
#define hvPreparedCell_h

#include "hvCellTypes.h"
#include "hvLocalFrame.h"
#include "hvShapeFunctions.h"

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace hv
{
/// Local volumes (size 1) below this count as zero: the cell is degenerate.
constexpr double kZeroVolume = 1e-10;
/// Local triangle areas below this count as zero: the triangle is dropped.
constexpr double kZeroArea = 1e-14;

/// Plane and barycentric gradients of one triangle, computed in double from the
/// local points and rounded once to Real.
template <typename Real>
struct TriangleFrame
{
  using Vec3 = glm::vec<3, Real>;
  Vec3 normal;    ///< unit, outward
  Real offset;    ///< dot(normal, p0): signed distance = dot(normal, x) - offset
  Vec3 grad[3];   ///< lambda_k(x) = dot(grad[k], x) + grad0[k] (2D barycentrics of
  Real grad0[3];  ///< the projection of x onto the plane)
  Real height[3]; ///< distance of corner k from the opposite edge (lambda -> distance)
};

template <typename Real>
struct PreparedCell
{
  using Vec3 = glm::vec<3, Real>;
  int type = 0;
  glm::dvec3 origin{ 0.0 };
  glm::dmat3 toLocal{ 1.0 }; ///< x_local = toLocal * (x - origin)
  glm::dmat3 toWorld{ 1.0 }; ///< inverse of toLocal
  double size = 1.0;         ///< world diameter about the centroid
  bool normalised = false;   ///< flat cell mapped to unit aspect
  std::vector<Vec3> points;  ///< local coordinates
  std::vector<Triangle> triangles;
  std::vector<TriangleFrame<Real>> frames;  ///< one per triangle
  std::vector<std::array<int, 2>> edges;    ///< unique edges of the triangles
  std::vector<std::array<int, 3>> triEdges; ///< per triangle: edge opposite corner k
  std::vector<std::vector<int>> faces;      ///< loops used (repeated points removed)
  double volume = 0;       ///< signed world volume of the input (before reorienting)
  bool inverted = false;   ///< input faces pointed inward (triangles were flipped)
  bool degenerate = false; ///< ~zero volume or extent: evaluation uses the fallback
  int collapsedPoints = 0; ///< points that coincide with an earlier point
  /// Isoparametric map in local coordinates, x = sum_m isoMap[m] * monomial_m with
  /// monomials 1, r, s, t, rs, st, rt, rst (hexahedra, voxels, wedges, pyramids).
  std::array<Vec3, 8> isoMap{};
  bool hasIsoMap = false;
};

/// Signed volume enclosed by triangles over points (divergence theorem; exact
/// for closed surfaces, any origin).
inline double SignedVolume(const glm::dvec3* pts, const std::vector<Triangle>& tris)
{
  double v = 0;
  for (const Triangle& t : tris)
  {
    v += glm::dot(pts[t.v[0]], glm::cross(pts[t.v[1]], pts[t.v[2]]));
  }
  return v / 6.0;
}

/// Signed volume of a prepared cell in local units (its triangles are outward
/// after preparation, so this is >= 0 for non-degenerate cells).
template <typename Real>
Real SignedVolume(const PreparedCell<Real>& c)
{
  Real v = 0;
  for (const Triangle& t : c.triangles)
  {
    v += glm::dot(c.points[t.v[0]], glm::cross(c.points[t.v[1]], c.points[t.v[2]]));
  }
  return v / Real(6);
}

template <typename Real>
glm::vec<3, Real> ToLocal(const PreparedCell<Real>& c, const glm::dvec3& x)
{
  return glm::vec<3, Real>(c.toLocal * (x - c.origin));
}

/// Directions map without the origin, so a ray o + t d keeps its parameter t.
template <typename Real>
glm::vec<3, Real> ToLocalDirection(const PreparedCell<Real>& c, const glm::dvec3& d)
{
  return glm::vec<3, Real>(c.toLocal * d);
}

template <typename Real>
glm::dvec3 ToWorld(const PreparedCell<Real>& c, const glm::vec<3, Real>& x)
{
  return c.origin + c.toWorld * glm::dvec3(x);
}

namespace detail
{
inline TriangleFrame<double> MakeFrame(
  const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  TriangleFrame<double> f;
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  f.normal = n / std::sqrt(n2);
  f.offset = glm::dot(f.normal, a);
  const glm::dvec3 p[3] = { a, b, c };
  for (int k = 0; k < 3; ++k)
  {
    // grad lambda_k = n x (p_{k+2} - p_{k+1}) / |n|^2, in the plane, zero on the opposite edge.
    const glm::dvec3& p1 = p[(k + 1) % 3];
    const glm::dvec3& p2 = p[(k + 2) % 3];
    f.grad[k] = glm::cross(n, p2 - p1) / n2;
    f.grad0[k] = -glm::dot(f.grad[k], p1);
    f.height[k] = 1.0 / glm::length(f.grad[k]);
  }
  return f;
}

template <typename Real>
TriangleFrame<Real> ConvertFrame(const TriangleFrame<double>& d)
{
  TriangleFrame<Real> f;
  f.normal = glm::vec<3, Real>(d.normal);
  f.offset = static_cast<Real>(d.offset);
  for (int k = 0; k < 3; ++k)
  {
    f.grad[k] = glm::vec<3, Real>(d.grad[k]);
    f.grad0[k] = static_cast<Real>(d.grad0[k]);
    f.height[k] = static_cast<Real>(d.height[k]);
  }
  return f;
}
}

/**
 * What PrepareCell computes besides a cell's points, triangles and local frame.
 * - All: also the triangle frames (CPU mean value weights), edges (the GPU's), and
 *   the isoparametric map.
 * - TetraLean: as All, but a non-degenerate tetrahedron stops after its points: every
 *   scheme is barycentric there, which reads nothing else. Most cells of CFD meshes
 *   are tetrahedra, and their frames were most of their preparation's time.
 * - WithoutFrames: TetraLean, and no cell gets triangle frames (about 150 B per
 *   triangle: 115 MB for a brick of 64K hexahedra), for the GPU mesh, whose mean value
 *   weights are computed on the GPU from the points and edges.
 */
enum class CellParts
{
  All,
  TetraLean,
  WithoutFrames
};

/**
 * Prepare one cell. pts: npts world points in VTK order; globalIds: the mesh's
 * point ids (nullptr: local indices), used for the global diagonal rule and to
 * recognise repeated points; polyFaces: local-index loops for VTK_POLYHEDRON
 * (outward); forcedDiagonals: per face, two loop positions of a diagonal to use
 * ({-1,-1}: none). Returns false for unusable input (unknown type, wrong point
 * count, no faces); a degenerate cell still returns true with `degenerate` set.
 * parts: what is prepared beyond the points, triangles and frame (CellParts).
 * `out`'s arrays keep their capacity, so that a loop reusing one cell allocates
 * only while its cells grow.
 */
template <typename Real>
bool PrepareCell(int vtkCellType, const glm::dvec3* pts, int npts, const long long* globalIds,
  const std::vector<std::vector<int>>* polyFaces, PreparedCell<Real>& out,
  const std::vector<std::array<int, 2>>* forcedDiagonals = nullptr,
  CellParts parts = CellParts::All)
{
  {
    auto emptied = [](auto& v)
    {
      auto kept = std::move(v);
      kept.clear();
      return kept;
    };
    auto points = emptied(out.points);
    auto triangles = emptied(out.triangles);
    auto frames = emptied(out.frames);
    auto edges = emptied(out.edges);
    auto triEdges = emptied(out.triEdges);
    out = PreparedCell<Real>();
    out.points = std::move(points);
    out.triangles = std::move(triangles);
    out.frames = std::move(frames);
    out.edges = std::move(edges);
    out.triEdges = std::move(triEdges);
  }
  out.type = vtkCellType;
  const int expected = CellPointCount(vtkCellType);
  const std::vector<std::vector<int>>* loops = &CellFaces(vtkCellType);
  if (vtkCellType == Polyhedron)
  {
    loops = polyFaces;
  }
  else if (expected == 0 || npts != expected)
  {
    return false;
  }
  if (!loops || loops->empty() || npts < 4)
  {
    return false;
  }

  const LocalFrame frame = MakeLocalFrame(pts, npts);
  out.origin = frame.origin;
  out.toLocal = frame.toLocal;
  out.toWorld = frame.toWorld;
  out.size = frame.size;
  out.normalised = frame.normalised;
  std::vector<glm::dvec3> q(npts);
  for (int i = 0; i < npts; ++i)
  {
    q[i] = frame.toLocal * (pts[i] - frame.origin);
  }

  // Repeated points (collapsed edges): the same global id (without ids, the same
  // coordinates). Each maps to its first occurrence so that face loops can drop the
  // repetition. Two ids at one position are two mesh points (the sides of a
  // zero-thickness layer): merged, a face would take the other side's ids and lose
  // its neighbour; their zero-area triangles are dropped below instead.
  std::vector<int> rep(npts);
  for (int i = 0; i < npts; ++i)
  {
    rep[i] = i;
    for (int j = 0; j < i; ++j)
    {
      if (globalIds ? globalIds[i] == globalIds[j] : pts[i] == pts[j])
      {
        rep[i] = rep[j];
        ++out.collapsedPoints;
        break;
      }
    }
  }

  std::vector<Triangle> tris; // of all faces
  for (size_t f = 0; f < loops->size(); ++f)
  {
    const std::vector<int>& loop = (*loops)[f];
    const int n = static_cast<int>(loop.size());
    std::vector<int> kept; // loop without consecutive repeated points
    std::vector<int> newPos(n, -1);
    for (int k = 0; k < n; ++k)
    {
      if (loop[k] < 0 || loop[k] >= npts)
      {
        return false;
      }
      // Collapsed points are replaced by their first occurrence, so that the
      // triangles share edges by index (one angle per edge) and carry no zero edge.
      const int r = rep[loop[k]];
      if (!kept.empty() && kept.back() == r)
      {
        newPos[k] = static_cast<int>(kept.size()) - 1;
        continue;
      }
      newPos[k] = static_cast<int>(kept.size());
      kept.push_back(r);
    }
    while (kept.size() > 1 && kept.back() == kept.front())
    {
      kept.pop_back();
    }
    if (kept.size() < 3)
    {
      continue; // the face collapsed to an edge or point
    }
    int forced[2] = { -1, -1 };
    if (forcedDiagonals && f < forcedDiagonals->size())
    {
      const std::array<int, 2>& d = (*forcedDiagonals)[f];
      if (d[0] >= 0 && d[0] < n && d[1] >= 0 && d[1] < n)
      {
        forced[0] = newPos[d[0]];
        forced[1] = newPos[d[1]];
      }
    }
    const int fi = static_cast<int>(out.faces.size());
    out.faces.push_back(kept);
    TriangulateFace(kept.data(), static_cast<int>(kept.size()), globalIds, tris, fi,
      forced[0] >= 0 && forced[1] >= 0 ? forced : nullptr);
  }
  // Folds before the area test: the two copies of a fold go together even where
  // their areas, computed in different corner orders, straddle kZeroArea.
  DropFolds(tris);
  for (const Triangle& t : tris)
  {
    const glm::dvec3 n2 = glm::cross(q[t.v[1]] - q[t.v[0]], q[t.v[2]] - q[t.v[0]]);
    if (0.5 * glm::length(n2) > kZeroArea)
    {
      out.triangles.push_back(t);
    }
  }

  const double localVolume = SignedVolume(q.data(), out.triangles);
  out.volume = localVolume * glm::determinant(frame.toWorld);
  out.degenerate =
    out.triangles.empty() || std::abs(localVolume) < kZeroVolume || frame.minAspect < kZeroExtent;
  out.inverted = !out.degenerate && localVolume < 0;
  if (out.inverted)
  {
    // Keep the prepared triangles outward (ray entering/leaving relies on it);
    // mean value weights do not depend on the orientation.
    for (Triangle& t : out.triangles)
    {
      std::swap(t.v[1], t.v[2]);
    }
    for (std::vector<int>& loop : out.faces)
    {
      std::reverse(loop.begin(), loop.end());
    }
  }

  out.points.resize(npts);
  for (int i = 0; i < npts; ++i)
  {
    out.points[i] = glm::vec<3, Real>(q[i]);
  }
  if (parts != CellParts::All && vtkCellType == Tetra && npts == 4 && !out.degenerate)
  {
    return true;
  }
  glm::dvec3 iso[8];
  out.hasIsoMap = IsoMapCoefficients(vtkCellType, q.data(), iso);
  for (int m = 0; out.hasIsoMap && m < 8; ++m)
  {
    out.isoMap[m] = glm::vec<3, Real>(iso[m]);
  }
  for (const Triangle& t : out.triangles)
  {
    if (parts != CellParts::WithoutFrames)
    {
      out.frames.push_back(
        detail::ConvertFrame<Real>(detail::MakeFrame(q[t.v[0]], q[t.v[1]], q[t.v[2]])));
    }
    std::array<int, 3> te{};
    for (int k = 0; k < 3; ++k)
    {
      int a = t.v[(k + 1) % 3], b = t.v[(k + 2) % 3];
      if (a > b)
      {
        std::swap(a, b);
      }
      int e = 0;
      const int ne = static_cast<int>(out.edges.size());
      while (e < ne && !(out.edges[e][0] == a && out.edges[e][1] == b))
      {
        ++e;
      }
      if (e == ne)
      {
        out.edges.push_back({ { a, b } });
      }
      te[k] = e;
    }
    out.triEdges.push_back(te);
  }
  return true;
}
}

#endif
