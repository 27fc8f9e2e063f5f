// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvConvexClip.h
 * @brief Clipping of cells against brick boxes: the closed triangulated surface of
 * a linear cell (the interpolation core's global diagonal rule for polygon faces),
 * Sutherland-Hodgman clipping of polygons by axis-aligned half-spaces, the "caps"
 * (the polygons where a cell meets a brick face it crosses), and the volume of a
 * cell clipped to a box.
 *
 * Plain C++17 + GLM, no VTK, all in double.
 *
 * Conventions. A point is kept by a half-space when its signed distance is <= 0
 * (closed half-spaces), everywhere in this file, so a cell face lying on a brick
 * plane is kept and the pieces fit together. Crossing points on a cell edge are
 * computed from its endpoints in a fixed order (lower local index first), so the
 * two triangles sharing the edge get the same point bit for bit, and its
 * coordinate along the plane's axis is set to the plane's position exactly.
 *
 * Caps. For a brick face (axis a, side s) the cap is the cross-section of the cell
 * with the face plane, restricted to the face's rectangle, oriented with the
 * brick's outward normal (so that clipped surface + caps bound cell ∩ brick). It is
 * built by chaining the segments that the cell's triangles cut from the plane
 * (by edge, not by coordinates, so it is robust to vertices on the plane) and then
 * clipping each loop to the rectangle. For convex cells the cap is one convex
 * polygon; a non-convex cell (twisted quads) can give a non-convex loop or several
 * loops: triangulate them (hvPolygonTriangulation.h), not as fans.
 */
#ifndef hvConvexClip_h
#define hvConvexClip_h

#include "hvCellTypes.h"
#include "hvKdTree.h"

#include <glm/glm.hpp>

#include <array>
#include <unordered_map>
#include <vector>

namespace hv
{
using Polygon = std::vector<glm::dvec3>;

/// Closed surface of one cell: world points and outward triangles over them.
struct CellSurface
{
  std::vector<glm::dvec3> points;
  std::vector<std::array<int, 3>> triangles;
  double volume = 0; ///< enclosed volume (>= 0 after orientation)
};

/// Signed volume of the cone from o over a polygon (fan from its first vertex).
inline double ConeVolume(const Polygon& p, const glm::dvec3& o)
{
  double v = 0;
  for (size_t i = 1; i + 1 < p.size(); ++i)
  {
    v += glm::dot(p[0] - o, glm::cross(p[i] - o, p[i + 1] - o));
  }
  return v / 6.0;
}

/// Area vector (normal * area) of a closed polygon.
inline glm::dvec3 AreaVector(const Polygon& p)
{
  glm::dvec3 a(0.0);
  for (size_t i = 1; i + 1 < p.size(); ++i)
  {
    a += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
  }
  return 0.5 * a;
}

/**
 * Build the closed surface of a linear 3D cell. pts: npts world points in VTK
 * order; ids: global point ids (used for the diagonal rule and to merge repeated
 * points; nullptr: local indices); polyFaces: local loops for VTK_POLYHEDRON.
 * Repeated points are merged and consecutive repeats removed from each loop, as
 * PrepareCell does, and folds dropped (DropFolds), but zero-area triangles are kept
 * so that every edge stays shared by exactly two triangles. The triangles are
 * flipped if the cell is inverted. Returns false for unknown types or wrong point
 * counts.
 */
inline bool BuildCellSurface(int type, const glm::dvec3* pts, int npts, const long long* ids,
  const std::vector<std::vector<int>>* polyFaces, CellSurface& out)
{
  out.points.assign(pts, pts + npts);
  out.triangles.clear();
  out.volume = 0;
  const std::vector<std::vector<int>>* loops = &CellFaces(type);
  if (type == Polyhedron)
  {
    loops = polyFaces;
  }
  else if (CellPointCount(type) == 0 || npts != CellPointCount(type))
  {
    return false;
  }
  if (!loops || loops->empty())
  {
    return false;
  }
  std::vector<int> rep(npts);
  for (int i = 0; i < npts; ++i)
  {
    rep[i] = i;
    for (int j = 0; j < i; ++j)
    {
      if ((ids && ids[i] == ids[j]) || pts[i] == pts[j])
      {
        rep[i] = rep[j];
        break;
      }
    }
  }
  std::vector<Triangle> tris;
  std::vector<int> kept;
  for (size_t f = 0; f < loops->size(); ++f)
  {
    kept.clear();
    for (int v : (*loops)[f])
    {
      if (v < 0 || v >= npts)
      {
        return false;
      }
      if (kept.empty() || kept.back() != rep[v])
      {
        kept.push_back(rep[v]);
      }
    }
    while (kept.size() > 1 && kept.back() == kept.front())
    {
      kept.pop_back();
    }
    if (kept.size() >= 3)
    {
      TriangulateFace(kept.data(), static_cast<int>(kept.size()), ids, tris, static_cast<int>(f));
    }
  }
  DropFolds(tris); // as PrepareCell: every edge in two triangles
  double v = 0;
  const glm::dvec3 o = pts[0];
  for (const Triangle& t : tris)
  {
    out.triangles.push_back({ { t.v[0], t.v[1], t.v[2] } });
    v += glm::dot(pts[t.v[0]] - o, glm::cross(pts[t.v[1]] - o, pts[t.v[2]] - o));
  }
  v /= 6.0;
  if (v < 0)
  {
    for (auto& t : out.triangles)
    {
      std::swap(t[1], t[2]);
    }
    v = -v;
  }
  out.volume = v;
  return true;
}

/// Signed distance to the face plane of a box face (axis, side 0 = lower, 1 =
/// upper), positive outside the box.
inline double FaceDistance(const glm::dvec3& x, int axis, int side, double pos)
{
  return side == 1 ? x[axis] - pos : pos - x[axis];
}

/// Point on segment a-b where the distance (da at a, db at b, of opposite sides) is 0,
/// computed in an order independent of the segment's direction.
inline glm::dvec3 CrossingPoint(const glm::dvec3& a, double da, const glm::dvec3& b, double db, bool aFirst)
{
  if (!aFirst)
  {
    return CrossingPoint(b, db, a, da, true);
  }
  const double t = da / (da - db);
  return a + t * (b - a);
}

inline bool LexLess(const glm::dvec3& a, const glm::dvec3& b)
{
  return a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z)));
}

/// Sutherland-Hodgman: keep the part of polygon `in` with FaceDistance <= 0.
inline void ClipPolygon(const Polygon& in, int axis, int side, double pos, Polygon& out)
{
  out.clear();
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i)
  {
    const glm::dvec3& a = in[i];
    const glm::dvec3& b = in[(i + 1) % n];
    const double da = FaceDistance(a, axis, side, pos);
    const double db = FaceDistance(b, axis, side, pos);
    const bool ina = da <= 0, inb = db <= 0;
    if (ina)
    {
      out.push_back(a);
    }
    if (ina != inb)
    {
      out.push_back(CrossingPoint(a, da, b, db, LexLess(a, b)));
      out.back()[axis] = pos; // exactly on the plane
    }
  }
  if (out.size() < 3)
  {
    out.clear();
  }
}

/// Clip a polygon to a box (all six closed half-spaces, skipping `skipFace` =
/// 2*axis+side, e.g. the plane a cap lies on). Returns false if nothing is left.
inline bool ClipPolygonToBox(Polygon& poly, const Box& box, int skipFace = -1)
{
  Polygon tmp;
  for (int a = 0; a < 3 && !poly.empty(); ++a)
  {
    for (int s = 0; s < 2 && !poly.empty(); ++s)
    {
      if (2 * a + s == skipFace)
      {
        continue;
      }
      ClipPolygon(poly, a, s, s == 0 ? box.lo[a] : box.hi[a], tmp);
      poly.swap(tmp);
    }
  }
  return poly.size() >= 3;
}

/**
 * Cross-section loops of a cell surface with the plane of box face (axis, side),
 * oriented along that face's outward normal (the cap of the part of the cell on the
 * box's side). Not clipped to the face's rectangle.
 */
inline void CrossSection(const CellSurface& s, int axis, int side, double pos, std::vector<Polygon>& loops)
{
  loops.clear();
  const int np = static_cast<int>(s.points.size());
  std::vector<double> d(np);
  for (int i = 0; i < np; ++i)
  {
    d[i] = FaceDistance(s.points[i], axis, side, pos);
  }
  auto key = [np](int a, int b) { return a < b ? a * np + b : b * np + a; };
  struct Segment
  {
    int start, end; // edge keys
    glm::dvec3 from;
    bool used;
  };
  std::vector<Segment> segs;
  std::unordered_map<int, int> byStart;
  for (const auto& t : s.triangles)
  {
    int entry = -1, exit = -1;
    glm::dvec3 entryPoint(0.0);
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      const bool ina = d[a] <= 0, inb = d[b] <= 0;
      if (ina == inb)
      {
        continue;
      }
      if (!ina)
      {
        entry = key(a, b);
        entryPoint = CrossingPoint(s.points[a], d[a], s.points[b], d[b], a < b);
        entryPoint[axis] = pos; // exactly on the plane
      }
      else
      {
        exit = key(a, b);
      }
    }
    if (entry >= 0 && exit >= 0)
    {
      byStart[entry] = static_cast<int>(segs.size());
      segs.push_back({ entry, exit, entryPoint, false });
    }
  }
  for (size_t first = 0; first < segs.size(); ++first)
  {
    if (segs[first].used)
    {
      continue;
    }
    Polygon loop;
    int cur = static_cast<int>(first);
    while (cur >= 0 && !segs[cur].used)
    {
      segs[cur].used = true;
      if (loop.empty() || loop.back() != segs[cur].from)
      {
        loop.push_back(segs[cur].from);
      }
      auto it = byStart.find(segs[cur].end);
      cur = it == byStart.end() ? -1 : it->second;
    }
    while (loop.size() > 1 && loop.back() == loop.front())
    {
      loop.pop_back();
    }
    if (loop.size() >= 3)
    {
      loops.push_back(std::move(loop));
    }
  }
}

/**
 * Caps of a cell on box face (axis, side): the cross-section clipped to the face's
 * rectangle (closed). Appends the non-empty polygons to caps; returns how many.
 */
inline int FaceCaps(const CellSurface& s, const Box& box, int axis, int side, std::vector<Polygon>& caps)
{
  std::vector<Polygon> loops;
  CrossSection(s, axis, side, side == 0 ? box.lo[axis] : box.hi[axis], loops);
  int n = 0;
  for (Polygon& p : loops)
  {
    if (ClipPolygonToBox(p, box, 2 * axis + side))
    {
      caps.push_back(std::move(p));
      ++n;
    }
  }
  return n;
}

/**
 * Volume of cell ∩ box by the divergence theorem: the cell's triangles clipped to
 * the box plus the given caps (cones from the box centre). The caps must be the
 * caps of every box face the cell crosses (FaceCaps); faces the cell only touches
 * need none.
 */
inline double ClippedVolume(const CellSurface& s, const Box& box, const std::vector<Polygon>& caps)
{
  const glm::dvec3 o(0.5 * (box.lo[0] + box.hi[0]), 0.5 * (box.lo[1] + box.hi[1]),
    0.5 * (box.lo[2] + box.hi[2]));
  double v = 0;
  Polygon p;
  for (const auto& t : s.triangles)
  {
    p = { s.points[t[0]], s.points[t[1]], s.points[t[2]] };
    if (ClipPolygonToBox(p, box))
    {
      v += ConeVolume(p, o);
    }
  }
  for (const Polygon& c : caps)
  {
    v += ConeVolume(c, o);
  }
  return v;
}
}

#endif
