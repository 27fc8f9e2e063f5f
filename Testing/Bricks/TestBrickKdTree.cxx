// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Plain C++ tests of hvKdTree.h, hvConvexClip.h and hvPartition.h (no pipeline): limits and
// termination of BuildKdTree, front-to-back order as a visibility order, the flat
// round trip, and cell clipping: cap area and orientation on a cube, volumes of
// warped cells split by random planes adding up exactly, and the triangles of
// non-convex caps (ear clipping) covering each cap once; the partition's steps on
// plain arrays (classify, tree, gather, caps, topology counts).
#include "hvBrickTestMeshes.h"
#include "hvConvexClip.h"
#include "hvKdTree.h"
#include "hvPartition.h"
#include "hvPolygonTriangulation.h"

#include <algorithm>

#include <cmath>
#include <cstdio>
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
void ExpectBelow(double v, double bound, const std::string& what)
{
  const bool ok = v <= bound;
  std::printf("%s %s: %.3e (bound %.1e)\n", ok ? "OK  " : "FAIL", what.c_str(), v, bound);
  failures += ok ? 0 : 1;
}
using hvtest::Unit;

hv::KdBuildResult BuildPoints(const std::vector<glm::dvec3>& c, double r, long long maxCells)
{
  std::vector<uint32_t> ids(c.size());
  for (size_t i = 0; i < c.size(); ++i)
    ids[i] = static_cast<uint32_t>(i);
  hv::Box root;
  for (int a = 0; a < 3; ++a)
  {
    root.lo[a] = -r;
    root.hi[a] = 1 + r;
  }
  hv::KdBuildLimits lim;
  lim.maxCells = maxCells;
  lim.maxPoints = 1LL << 40;
  return hv::BuildKdTree(ids, root, lim, [&](uint32_t i, int a) { return c[i][a]; },
    [&](uint32_t i, int a, double& lo, double& hi) {
      lo = c[i][a] - r;
      hi = c[i][a] + r;
    },
    [&](const std::vector<uint32_t>& l) { return static_cast<long long>(l.size()); }, [](double) {});
}
// Signed area of triangle (a, b, c) in the plane normal to `axis`.
double Area2(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, int axis)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return 0.5 * ((b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]));
}

// Whether no two non-adjacent edges of `poly` (in the plane normal to `axis`) meet.
bool Simple(const hv::Polygon& poly, int axis)
{
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i + 2; j < n; ++j)
    {
      if (i == 0 && j == n - 1)
        continue;
      const glm::dvec3 &p = poly[i], &q = poly[(i + 1) % n], &r = poly[j], &t = poly[(j + 1) % n];
      if (Area2(p, q, r, axis) * Area2(p, q, t, axis) <= 0 &&
        Area2(r, t, p, axis) * Area2(r, t, q, axis) <= 0)
        return false;
    }
  }
  return true;
}

// How far the triangles of `poly` are from covering it once, with its orientation:
// |sum of their areas - its area| / |its area|, plus 1 for every triangle of the
// other orientation (a fan over a non-convex polygon has some).
double CoverError(const hv::Polygon& poly, int axis)
{
  std::vector<std::array<int, 3>> tris;
  hv::TriangulatePlanarPolygon(poly, axis, tris);
  double area = 0.0, sum = 0.0, flipped = 0.0;
  for (size_t k = 1; k + 1 < poly.size(); ++k)
    area += Area2(poly[0], poly[k], poly[k + 1], axis);
  for (const auto& t : tris)
  {
    const double a = Area2(poly[t[0]], poly[t[1]], poly[t[2]], axis);
    sum += a;
    flipped += a * area < -1e-14 * std::abs(area) ? 1.0 : 0.0;
  }
  const bool count = tris.size() + 2 == poly.size();
  return std::abs(sum - area) / std::abs(area) + flipped + (count ? 0.0 : 1.0);
}
}

int main()
{
  // ---- Build: random centroids with small extents.
  std::vector<glm::dvec3> c(20000);
  for (size_t i = 0; i < c.size(); ++i)
    c[i] = glm::dvec3(Unit(3 * i), Unit(3 * i + 1) * 0.5, Unit(3 * i + 2) * 0.25);
  hv::KdBuildResult r = BuildPoints(c, 0.002, 500);
  size_t worst = 0, owned = 0;
  for (size_t b = 0; b < r.brickCells.size(); ++b)
  {
    worst = std::max(worst, r.brickCells[b].size());
    for (uint8_t o : r.brickOwned[b])
      owned += o;
  }
  std::string why;
  Expect(r.tree.Validate(&why), "random tree is valid " + why);
  Expect(owned == c.size(), "every cell owned once (" + std::to_string(owned) + ")");
  ExpectBelow(static_cast<double>(worst), 500, "most cells per brick (" + std::to_string(r.brickCells.size()) + " bricks)");
  Expect(r.overLimit.empty(), "no over-limit bricks");

  // Longest axis first: the root splits x (extent 1 vs 0.5 and 0.25).
  Expect(r.tree.nodes[0].axis == 0, "root splits the longest axis");
  // Median: the root's children own about half the cells each.
  {
    size_t lower = 0;
    for (const glm::dvec3& p : c)
      lower += p.x < r.tree.nodes[0].split ? 1 : 0;
    ExpectBelow(std::abs(static_cast<double>(lower) - c.size() / 2.0), 1, "root split at the median (|lower - n/2|)");
  }

  // ---- Front to back: a visibility order for random eyes (independent pair check).
  int violations = 0, perms = 0;
  for (int e = 0; e < 50; ++e)
  {
    const double eye[3] = { 3 * Unit(1000 + e) - 1, 3 * Unit(2000 + e) - 1, 3 * Unit(3000 + e) - 1 };
    const std::vector<int> order = r.tree.FrontToBack(eye);
    std::vector<int> seen(r.brickCells.size(), 0);
    for (int b : order)
      seen[b]++;
    for (int s : seen)
      perms += s != 1;
    for (size_t i = 0; i < order.size(); ++i)
      for (size_t j = i + 1; j < order.size(); ++j)
      {
        const hv::Box& A = r.tree.BrickBounds(order[i]);
        const hv::Box& B = r.tree.BrickBounds(order[j]);
        bool onB = false, onA = false;
        for (int a = 0; a < 3; ++a)
        {
          if (A.hi[a] <= B.lo[a])
          {
            onB = onB || eye[a] > B.lo[a];
            onA = onA || eye[a] <= B.lo[a];
          }
          if (B.hi[a] <= A.lo[a])
          {
            onB = onB || eye[a] < B.hi[a];
            onA = onA || eye[a] >= B.hi[a];
          }
        }
        violations += onB && !onA;
      }
    const std::vector<int> back = r.tree.BackToFront(eye);
    perms += back.size() == order.size() && back.front() == order.back() ? 0 : 1;
  }
  Expect(perms == 0, "front-to-back is a permutation of the bricks, back-to-front its reverse");
  Expect(violations == 0, "front-to-back is a visibility order for 50 eyes (" + std::to_string(violations) + " violations)");

  // Flat round trip and FindBrick.
  {
    std::vector<int> axis, ch, brick;
    std::vector<double> split, bounds;
    r.tree.ToArrays(axis, split, ch, brick, bounds);
    hv::KdTree t = hv::KdTree::FromArrays(axis.size(), axis.data(), split.data(), ch.data(), brick.data(), bounds.data());
    bool same = t.nodes.size() == r.tree.nodes.size();
    for (size_t i = 0; same && i < t.nodes.size(); ++i)
      same = t.nodes[i].axis == r.tree.nodes[i].axis && t.nodes[i].split == r.tree.nodes[i].split &&
        t.nodes[i].brick == r.tree.nodes[i].brick && t.nodes[i].bounds.hi[2] == r.tree.nodes[i].bounds.hi[2];
    Expect(same, "ToArrays / FromArrays round trip");
    int wrong = 0;
    for (size_t b = 0; b < r.brickCells.size(); ++b)
      for (size_t k = 0; k < r.brickCells[b].size(); ++k)
        if (r.brickOwned[b][k])
        {
          const glm::dvec3& p = c[r.brickCells[b][k]];
          const double x[3] = { p.x, p.y, p.z };
          const hv::Box& box = r.tree.BrickBounds(static_cast<int>(b));
          wrong += box.Contains(x) ? 0 : 1;
        }
    Expect(wrong == 0, "owned centroids lie in their brick's region");
  }

  // ---- Termination: identical centroids, huge overlapping cells.
  {
    std::vector<glm::dvec3> same(5000, glm::dvec3(0.5));
    hv::KdBuildResult s = BuildPoints(same, 0.01, 100);
    Expect(s.brickCells.size() == 1 && s.overLimit.size() == 1 &&
        s.overLimit[0].second.find("coincide") != std::string::npos,
      "identical centroids: one over-limit brick, reason '" + (s.overLimit.empty() ? std::string() : s.overLimit[0].second) + "'");
    hv::KdBuildResult o = BuildPoints(c, 2.0, 100); // every cell overlaps the whole domain
    Expect(o.brickCells.size() == 1 && o.overLimit.size() == 1,
      "all cells overlapping: one over-limit brick, reason '" + (o.overLimit.empty() ? std::string() : o.overLimit[0].second) + "'");
  }

  // ---- Clipping: a unit cube split at x = 0.3.
  {
    const glm::dvec3 pts[8] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
      { 1, 1, 1 }, { 0, 1, 1 } };
    hv::CellSurface s;
    hv::BuildCellSurface(hv::Hexahedron, pts, 8, nullptr, nullptr, s);
    hv::Box lower, upper;
    for (int a = 0; a < 3; ++a)
    {
      lower.lo[a] = upper.lo[a] = -1;
      lower.hi[a] = upper.hi[a] = 2;
    }
    lower.hi[0] = upper.lo[0] = 0.3;
    std::vector<hv::Polygon> capsL, capsU;
    hv::FaceCaps(s, lower, 0, 1, capsL);
    hv::FaceCaps(s, upper, 0, 0, capsU);
    Expect(capsL.size() == 1 && capsU.size() == 1, "cube: one cap on each side of the plane");
    if (capsL.size() == 1 && capsU.size() == 1)
    {
      const glm::dvec3 al = hv::AreaVector(capsL[0]), au = hv::AreaVector(capsU[0]);
      ExpectBelow(std::abs(al.x - 1) + std::abs(au.x + 1) + glm::length(glm::dvec3(0, al.y, al.z)),
        1e-14, "cube caps: area 1 along +x (lower box) and -x (upper box)");
      ExpectBelow(std::abs(hv::ClippedVolume(s, lower, capsL) - 0.3) + std::abs(hv::ClippedVolume(s, upper, capsU) - 0.7),
        1e-14, "cube clipped volumes 0.3 and 0.7");
    }
  }
  // Warped cells of every kind split by random boxes into 8 octants: volumes add up.
  {
    auto grid = hvtest::MakeMixedMesh(4, 4, 4, 0.8);
    double worst = 0, worstCover = 0;
    int capCount = 0, reflex = 0, crossed = 0;
    for (vtkIdType cell = 0; cell < grid->GetNumberOfCells(); ++cell)
    {
      vtkNew<vtkIdList> ids;
      grid->GetCellPoints(cell, ids);
      const int n = static_cast<int>(ids->GetNumberOfIds());
      std::vector<glm::dvec3> x(n);
      std::vector<long long> g(n);
      for (int j = 0; j < n; ++j)
      {
        double p[3];
        grid->GetPoint(ids->GetId(j), p);
        x[j] = glm::dvec3(p[0], p[1], p[2]);
        g[j] = ids->GetId(j);
      }
      std::vector<std::vector<int>> faces;
      if (grid->GetCellType(cell) == VTK_POLYHEDRON)
      {
        static const std::vector<std::vector<int>> hexFaces = hv::CellFaces(hv::Hexahedron);
        faces = hexFaces;
      }
      hv::CellSurface s;
      hv::BuildCellSurface(grid->GetCellType(cell), x.data(), n, g.data(), &faces, s);
      glm::dvec3 lo(1e9), hi(-1e9);
      for (const auto& p : x)
      {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      const glm::dvec3 m = lo + (hi - lo) * glm::dvec3(0.2 + 0.6 * Unit(7 * cell), 0.2 + 0.6 * Unit(7 * cell + 1),
        0.2 + 0.6 * Unit(7 * cell + 2));
      double sum = 0;
      for (int oct = 0; oct < 8; ++oct)
      {
        hv::Box b;
        for (int a = 0; a < 3; ++a)
        {
          const bool up = (oct >> a) & 1;
          b.lo[a] = up ? m[a] : lo[a] - 1;
          b.hi[a] = up ? hi[a] + 1 : m[a];
        }
        std::vector<hv::Polygon> caps;
        for (int f = 0; f < 6; ++f)
        {
          const int a = f / 2;
          const double pos = f % 2 ? b.hi[a] : b.lo[a];
          const size_t first = caps.size();
          if (lo[a] < pos && pos < hi[a])
            hv::FaceCaps(s, b, a, f % 2, caps);
          for (size_t c = first; c < caps.size(); ++c)
          {
            const hv::Polygon& poly = caps[c];
            const double sense = Area2(poly[0], poly[1], poly[2], a) >= 0 ? 1.0 : -1.0;
            for (size_t k = 0; k < poly.size(); ++k)
            {
              const glm::dvec3& p = poly[(k + poly.size() - 1) % poly.size()];
              reflex += sense * Area2(p, poly[k], poly[(k + 1) % poly.size()], a) < 0 ? 1 : 0;
            }
            if (!Simple(poly, a))
            {
              ++crossed; // a section of a cell whose jittered faces cross each other
              continue;
            }
            worstCover = std::max(worstCover, CoverError(poly, a));
            ++capCount;
          }
        }
        sum += hv::ClippedVolume(s, b, caps);
      }
      worst = std::max(worst, std::abs(sum - s.volume) / s.volume);
    }
    ExpectBelow(worst, 1e-12, "warped cells (jitter 0.8) split into 8 octants: worst |sum - volume| / volume");
    std::printf("     %d simple caps of warped cells (%d not simple), %d reflex corners\n",
      capCount, crossed, reflex);
    Expect(reflex > 0, "warped cells give non-convex caps");
    ExpectBelow(
      worstCover, 1e-9, "ear clipping: warped cells' caps covered once, with their orientation");
  }
  // Cap triangles: an L-shaped (non-convex) polygon, either orientation, collinear
  // corners; then the caps of warped cells cut at their centre.
  {
    const hv::Polygon l = { { 0, 0, 0 }, { 0, 2, 0 }, { 0, 2, 1 }, { 0, 1, 1 }, { 0, 1, 2 },
      { 0, 0.5, 2 }, { 0, 0, 2 } };
    hv::Polygon reversed(l.rbegin(), l.rend()), rotated(l.begin() + 3, l.end());
    rotated.insert(rotated.end(), l.begin(), l.begin() + 3);
    ExpectBelow(CoverError(l, 0) + CoverError(reversed, 0) + CoverError(rotated, 0), 1e-12,
      "ear clipping: an L-shaped polygon, both orientations, rotated");
  }
  // The partition's steps on plain arrays (hvPartition.h): a 3x2x2 block of unit
  // hexahedra and one triangle, in 64-bit and 32-bit connectivity.
  {
    std::vector<double> points;
    for (int k = 0; k <= 2; ++k)
      for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 3; ++i)
          points.insert(points.end(), { double(i), double(j), double(k) });
    auto pid = [](int i, int j, int k) { return static_cast<long long>(i + 4 * (j + 3 * k)); };
    std::vector<long long> offsets{ 0 }, conn;
    std::vector<unsigned char> types;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
        {
          conn.insert(conn.end(),
            { pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
              pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1),
              pid(i, j + 1, k + 1) });
          offsets.push_back(static_cast<long long>(conn.size()));
          types.push_back(hv::Hexahedron);
        }
    conn.insert(conn.end(), { 0, 1, 4 });
    offsets.push_back(static_cast<long long>(conn.size()));
    types.push_back(5); // VTK_TRIANGLE
    const std::vector<int> offsets32(offsets.begin(), offsets.end());
    const std::vector<int> conn32(conn.begin(), conn.end());
    for (bool wide : { true, false })
    {
      const std::string bits = wide ? " (64-bit cells)" : " (32-bit cells)";
      hv::MeshArrays mesh;
      mesh.points = points.data();
      mesh.numberOfPoints = static_cast<long long>(points.size() / 3);
      mesh.numberOfCells = static_cast<long long>(types.size());
      mesh.types = types.data();
      if (wide)
      {
        mesh.offsets64 = offsets.data();
        mesh.connectivity64 = conn.data();
      }
      else
      {
        mesh.offsets32 = offsets32.data();
        mesh.connectivity32 = conn32.data();
      }
      const hv::CellCensus census = hv::ClassifyCells(mesh);
      Expect(
        census.volumeCells.size() == 12 && census.otherCount[5] == 1 && census.firstOther[5] == 12,
        "ClassifyCells: 12 hexahedra bricked, the triangle counted apart" + bits);
      hv::KdBuildLimits one;
      const hv::KdBuildResult whole = hv::BuildBrickTree(mesh, census.volumeCells, one, {});
      hv::BrickScratch scratch;
      hv::BrickCells cells;
      hv::GatherBrick(mesh, whole.brickCells[0], scratch, cells);
      const hv::BrickTopology t = hv::CountBrickTopology(cells);
      Expect(whole.brickCells.size() == 1 && t.cells == 12 && t.points == 36 && t.faces == 52 &&
          t.cellFaceRefs == 72 && t.faceVertexSlots == 208,
        "one brick: 12 cells, 36 points, 52 distinct faces, 72 face references, 208 slots" + bits);
      hv::KdBuildLimits six;
      six.maxCells = 6;
      const hv::KdBuildResult split = hv::BuildBrickTree(mesh, census.volumeCells, six, {});
      bool renumbered = true, capped = true;
      size_t capCount = 0;
      std::vector<int> owners(12, 0);
      for (size_t b = 0; b < split.brickCells.size(); ++b)
      {
        const std::vector<uint32_t>& list = split.brickCells[b];
        hv::GatherBrick(mesh, list, scratch, cells);
        renumbered = renumbered && std::is_sorted(cells.pointIds.begin(), cells.pointIds.end());
        for (size_t k = 0; k < list.size(); ++k)
        {
          owners[list[k]] += split.brickOwned[b][k];
          for (int j = 0; j < 8; ++j)
            renumbered = renumbered &&
              cells.pointIds[cells.connectivity[cells.offsets[k] + j]] ==
                mesh.CellPoint(list[k], j);
        }
        // The lattice's median splits run through cell centres: those cells straddle,
        // and each brick face one crosses has caps on that face's plane.
        const hv::Box& box = split.tree.BrickBounds(static_cast<int>(b));
        hv::BrickCaps caps;
        hv::ComputeClipFacesAndCaps(mesh, list, box, split.tree.nodes[0].bounds, true, caps);
        std::vector<unsigned char> capFaces(list.size(), 0);
        for (size_t c = 0; c < caps.cell.size(); ++c)
        {
          const int axis = caps.face[c] / 2;
          const double plane = caps.face[c] % 2 ? box.hi[axis] : box.lo[axis];
          capFaces[caps.cell[c]] |= static_cast<unsigned char>(1u << caps.face[c]);
          for (int i = caps.offsets[c]; i < caps.offsets[c + 1]; ++i)
            capped = capped && caps.points[3 * i + axis] == plane;
        }
        capped = capped && capFaces == caps.clipFaces;
        capCount += caps.cell.size();
      }
      Expect(split.brickCells.size() > 1 && hv::DuplicationFactor(split) > 1.0 &&
          std::all_of(owners.begin(), owners.end(), [](int n) { return n == 1; }),
        "bricks of 6 cells: each cell owned once, straddling cells duplicated" + bits);
      Expect(renumbered, "GatherBrick: points by ascending input id, cells renumbered" + bits);
      Expect(capped && capCount > 0,
        "ComputeClipFacesAndCaps: caps on exactly the faces marked, on their planes" + bits);
    }
    // A cell straddling the box's upper x face: one unit square cap there, outward.
    std::vector<double> cube;
    for (int k = 0; k <= 1; ++k)
      for (int j = 0; j <= 1; ++j)
        for (int i = 0; i <= 1; ++i)
          cube.insert(cube.end(), { double(i), double(j), double(k) });
    const std::vector<long long> cubeOffsets{ 0, 8 }, cubeConn{ 0, 1, 3, 2, 4, 5, 7, 6 };
    const unsigned char hexType = hv::Hexahedron;
    hv::MeshArrays mesh;
    mesh.points = cube.data();
    mesh.numberOfPoints = 8;
    mesh.numberOfCells = 1;
    mesh.types = &hexType;
    mesh.offsets64 = cubeOffsets.data();
    mesh.connectivity64 = cubeConn.data();
    hv::Box root, box;
    for (int a = 0; a < 3; ++a)
    {
      root.hi[a] = box.hi[a] = 1;
    }
    box.hi[0] = 0.5;
    hv::BrickCaps caps;
    hv::ComputeClipFacesAndCaps(mesh, { 0 }, box, root, true, caps);
    hv::Polygon cap;
    for (int i = caps.offsets.empty() ? 0 : caps.offsets[0];
         caps.offsets.size() == 2 && i < caps.offsets[1]; ++i)
      cap.emplace_back(caps.points[3 * i], caps.points[3 * i + 1], caps.points[3 * i + 2]);
    const glm::dvec3 area = hv::AreaVector(cap);
    Expect(caps.clipFaces.size() == 1 && caps.clipFaces[0] == 2 && caps.cell.size() == 1 &&
        caps.face[0] == 1 && std::abs(area.x - 1) < 1e-12 &&
        std::abs(area.y) + std::abs(area.z) < 1e-12,
      "ComputeClipFacesAndCaps: a cube cut at x = 0.5 has one unit cap there, along +x");
  }
  std::printf("%s: %d failure(s)\n", failures ? "FAILED" : "PASSED", failures);
  return failures ? 1 : 0;
}
