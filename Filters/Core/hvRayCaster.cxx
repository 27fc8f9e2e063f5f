// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvRayCaster.h"

#include <algorithm>
#include <cmath>

namespace hv
{
RayCaster::RayCaster(const RayMesh& mesh, const Field& scalar, const Field& doi,
  const OpticalParameters& optics, const CastSettings& settings)
  : Mesh(mesh)
  , Scalar(scalar)
  , DOI(doi)
  , Optics(optics)
  , Settings(settings)
{
}

int RayCaster::FindCell(const glm::dvec3& x) const
{
  // Inside = behind every face plane of the cell (cells are star-shaped and nearly
  // convex); a linear scan, once per camera.
  for (int c = 0; c < this->Mesh.NumberOfCells(); ++c)
  {
    const int first = this->Mesh.FirstTriangle(c);
    const int count = this->Mesh.TriangleCount(c);
    const double tolerance = 1e-12 * this->Mesh.Cell(c).size;
    bool inside = count > 0;
    for (int t = first; t < first + count && inside; ++t)
    {
      const MeshTriangle& tri = this->Mesh.Triangle(t);
      inside = glm::dot(tri.Normal, x - this->Mesh.Point(tri.P[0])) <= tolerance;
    }
    if (inside)
    {
      return c;
    }
  }
  return -1;
}

void RayCaster::SetCamera(const PinholeCamera& camera)
{
  this->Camera = camera;
  this->EyeCell = this->FindCell(camera.Eye);
  this->TilesX = (camera.Width + this->TileSize - 1) / this->TileSize;
  this->TilesY = (camera.Height + this->TileSize - 1) / this->TileSize;
  this->Tiles.assign(static_cast<std::size_t>(this->TilesX) * this->TilesY, {});
  const double tanX = camera.TanHalfX;
  for (int b : this->Mesh.BoundaryTriangles())
  {
    const MeshTriangle& tri = this->Mesh.Triangle(b);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    int behind = 0;
    bool crossesEyePlane = false;
    for (int k = 0; k < 3; ++k)
    {
      const glm::dvec3 q = this->Mesh.Point(tri.P[k]) - camera.Eye;
      const double z = glm::dot(q, camera.Forward);
      if (z <= 0.0)
      {
        ++behind;
        crossesEyePlane = true;
        continue;
      }
      // Pixel coordinates, pixel centres at integer + 0.5.
      const double px = (glm::dot(q, camera.Right) / (z * tanX) + 1.0) * 0.5 * camera.Width;
      const double py =
        (glm::dot(q, camera.Up) / (z * camera.TanHalfY) + 1.0) * 0.5 * camera.Height;
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
    }
    if (behind == 3)
    {
      continue;
    }
    int tx0 = 0, tx1 = this->TilesX - 1, ty0 = 0, ty1 = this->TilesY - 1;
    if (!crossesEyePlane)
    {
      // One pixel of margin keeps rays through the triangle's edges inside the bin.
      tx0 = std::max(0, static_cast<int>(std::floor((x0 - 1.0) / this->TileSize)));
      tx1 = std::min(this->TilesX - 1, static_cast<int>(std::floor((x1 + 1.0) / this->TileSize)));
      ty0 = std::max(0, static_cast<int>(std::floor((y0 - 1.0) / this->TileSize)));
      ty1 = std::min(this->TilesY - 1, static_cast<int>(std::floor((y1 + 1.0) / this->TileSize)));
    }
    for (int ty = ty0; ty <= ty1; ++ty)
    {
      for (int tx = tx0; tx <= tx1; ++tx)
      {
        this->Tiles[static_cast<std::size_t>(ty) * this->TilesX + tx].push_back(b);
      }
    }
  }
}

double RayCaster::ValueAt(const Field& f, int triangle, const double b[3]) const
{
  if (f.Constant)
  {
    return f.ConstantValue;
  }
  const MeshTriangle& tri = this->Mesh.Triangle(triangle);
  if (f.OnCells)
  {
    return f.Values[this->Mesh.InputCell(tri.Cell)];
  }
  return b[0] * f.Values[tri.P[0]] + b[1] * f.Values[tri.P[1]] + b[2] * f.Values[tri.P[2]];
}

void RayCaster::TetraWeights(int cell, const glm::dvec3& x, double* w) const
{
  // Barycentric coordinates by Cramer's rule, relative to the first point.
  const glm::dvec3 p0 = this->Mesh.Point(this->Mesh.PointId(cell, 0));
  const glm::dmat3 m(this->Mesh.Point(this->Mesh.PointId(cell, 1)) - p0,
    this->Mesh.Point(this->Mesh.PointId(cell, 2)) - p0,
    this->Mesh.Point(this->Mesh.PointId(cell, 3)) - p0);
  const double det = glm::determinant(m);
  const glm::dvec3 b = det != 0.0 ? glm::inverse(m) * (x - p0) : glm::dvec3(0.25);
  w[0] = 1.0 - b.x - b.y - b.z;
  w[1] = b.x;
  w[2] = b.y;
  w[3] = b.z;
}

double RayCaster::CellValue(const Field& f, int cell, const double* w) const
{
  if (f.Constant)
  {
    return f.ConstantValue;
  }
  if (f.OnCells)
  {
    return f.Values[this->Mesh.InputCell(cell)];
  }
  const int n = static_cast<int>(this->Mesh.Cell(cell).points.size());
  double v = 0.0;
  for (int k = 0; k < n; ++k)
  {
    v += w[k] * f.Values[this->Mesh.PointId(cell, k)];
  }
  return v;
}

glm::dvec4 RayCaster::CastPixel(int i, int j, RayStats& stats) const
{
  const PinholeCamera& cam = this->Camera;
  const glm::dvec3 dir = PixelRayDirection(cam, i, j);
  const WatertightRay ray(cam.Eye, dir);
  ++stats.Rays;
  // A walk that reached the step cap ends the ray (as it does on the GPU, in the brick).
  const long long capped = stats.CappedWalks;

  std::vector<BoundaryHit> hits;
  const auto& tile =
    this->Tiles[static_cast<std::size_t>(j / this->TileSize) * this->TilesX + i / this->TileSize];
  for (int b : tile)
  {
    const MeshTriangle& tri = this->Mesh.Triangle(b);
    RayTriangleHit h;
    if (ray.Intersect(
          this->Mesh.Point(tri.P[0]), this->Mesh.Point(tri.P[1]), this->Mesh.Point(tri.P[2]), h) &&
      h.T > 0.0)
    {
      hits.push_back({ h.T, b, h.Entering, { h.B[0], h.B[1], h.B[2] } });
    }
  }
  // Visibility order; at equal depth (touching meshes) leave one mesh before entering the next.
  std::sort(hits.begin(), hits.end(),
    [](const BoundaryHit& a, const BoundaryHit& b)
    { return a.T < b.T || (a.T == b.T && !a.Entering && b.Entering); });
  // A ray through a shared boundary edge hits both triangles: keep one crossing.
  auto onEdge = [](const BoundaryHit& h)
  { return h.B[0] == 0.0 || h.B[1] == 0.0 || h.B[2] == 0.0; };
  std::vector<BoundaryHit> unique;
  for (const BoundaryHit& h : hits)
  {
    if (!unique.empty() && unique.back().Entering == h.Entering && onEdge(h) &&
      onEdge(unique.back()) && std::abs(h.T - unique.back().T) <= 1e-12 * (1.0 + h.T))
    {
      continue;
    }
    unique.push_back(h);
  }

  Accumulator acc;
  std::vector<char> done(unique.size(), 0);
  auto boundarySample = [&](const BoundaryHit& h)
  {
    double alpha;
    glm::dvec3 color;
    ++stats.BoundaryHits;
    if (EvaluateBoundary(this->Optics, this->Mesh.Triangle(h.Triangle).Normal, dir, alpha, color))
    {
      acc.Add(alpha, color);
    }
  };
  // After a walk that covered [.., exitT]: its exit crossing comes next, then whatever
  // lies at or beyond exitT (a touching mesh entered at the same depth).
  auto finishWalk = [&](std::size_t from, int exitTriangle, double exitT) {
    if (exitTriangle < 0)
    {
      return;
    }
    const double tolerance = 1e-9 * (1.0 + exitT);
    for (std::size_t m = from; m < unique.size(); ++m)
    {
      // Inside the walked interval, or the exit itself: through an edge, the hit kept
      // above may be the edge's other triangle.
      if (unique[m].T < exitT - tolerance ||
        (!unique[m].Entering && unique[m].T <= exitT + tolerance) ||
        unique[m].Triangle == exitTriangle)
      {
        done[m] = 1;
      }
    }
    if (!acc.Opaque())
    {
      BoundaryHit exitHit{ exitT, exitTriangle, false, { 0, 0, 0 } };
      boundarySample(exitHit);
    }
  };
  if (this->EyeCell >= 0)
  {
    // The camera is inside the mesh: the volume starts at the eye, in its cell.
    const PreparedCell<double>& pc = this->Mesh.Cell(this->EyeCell);
    std::vector<double> w(pc.points.size());
    if (pc.type == Tetra)
    {
      this->TetraWeights(this->EyeCell, cam.Eye, w.data());
    }
    else
    {
      Weights<double>(this->Settings.Interpolation, pc, ToLocal(pc, cam.Eye), w.data());
    }
    const Knot in{ 0.0, this->CellValue(this->Scalar, this->EyeCell, w.data()),
      this->CellValue(this->DOI, this->EyeCell, w.data()) };
    double exitT = 0.0;
    const int exitTriangle = this->Walk(ray, this->EyeCell, -1, in, acc, stats, exitT);
    finishWalk(0, exitTriangle, exitT);
  }
  for (std::size_t k = 0; k < unique.size() && !acc.Opaque() && stats.CappedWalks == capped; ++k)
  {
    if (done[k])
    {
      continue;
    }
    const BoundaryHit& h = unique[k];
    boundarySample(h);
    if (!h.Entering)
    {
      continue;
    }
    double exitT = h.T;
    const Knot in{ h.T, this->ValueAt(this->Scalar, h.Triangle, h.B),
      this->ValueAt(this->DOI, h.Triangle, h.B) };
    const int exitTriangle =
      this->Walk(ray, this->Mesh.Triangle(h.Triangle).Cell, h.Triangle, in, acc, stats, exitT);
    finishWalk(k + 1, exitTriangle, exitT);
  }
  return { acc.C, acc.A };
}

int RayCaster::Walk(const WatertightRay& ray, int cell, int triangle, Knot in, Accumulator& acc,
  RayStats& stats, double& exitT) const
{
  const glm::dvec3& dir = ray.Direction();
  // Each step crosses one cell; a walk longer than this has lost its way.
  const long long maxSteps = 8LL * this->Mesh.NumberOfCells() + 16;
  for (long long step = 0; step < maxSteps; ++step)
  {
    const int first = this->Mesh.FirstTriangle(cell);
    const int count = this->Mesh.TriangleCount(cell);
    const double tolerance = 1e-9 * this->Mesh.Cell(cell).size;
    const int back = triangle >= 0 ? this->Mesh.Triangle(triangle).Neighbour : -1;
    const int fromCell = back >= 0 ? this->Mesh.Triangle(back).Cell : -1;
    int exitTriangle = -1, behindTriangle = -1;
    RayTriangleHit best{ 1e300, { 0, 0, 0 }, false }, behind{ -1e300, { 0, 0, 0 }, false };
    for (int t = first; t < first + count; ++t)
    {
      const MeshTriangle& tri = this->Mesh.Triangle(t);
      // Only faces the ray leaves through. The normal rules out the clear entries
      // cheaply; for faces (nearly) along the ray the hit test's sign decides.
      if (t == triangle || glm::dot(tri.Normal, dir) < -1e-9)
      {
        continue;
      }
      RayTriangleHit h;
      if (!ray.Intersect(this->Mesh.Point(tri.P[0]), this->Mesh.Point(tri.P[1]),
            this->Mesh.Point(tri.P[2]), h) ||
        h.Entering)
      {
        continue;
      }
      if (h.T >= in.T - tolerance && h.T < best.T)
      {
        best = h;
        exitTriangle = t;
      }
      else if (h.T < in.T - tolerance && h.T > behind.T &&
        (tri.Neighbour < 0 || this->Mesh.Triangle(tri.Neighbour).Cell != fromCell))
      {
        behind = h;
        behindTriangle = t;
      }
    }
    if (exitTriangle < 0 && behindTriangle >= 0)
    {
      // A ray in or at a grazing angle to the plane of a face (a lattice seen along a
      // diagonal plane) crosses it where round-off says, possibly behind the entry:
      // it leaves there, at once. Not back into the cell it came from, though: through
      // the other half of a shared quad, that would start a cycle of the two cells.
      exitTriangle = behindTriangle;
      best = behind;
    }
    if (exitTriangle < 0)
    {
      ++stats.LostWalks;
      return -1;
    }
    best.T = std::max(best.T, in.T);
    const Knot out{ best.T, this->ValueAt(this->Scalar, exitTriangle, best.B),
      this->ValueAt(this->DOI, exitTriangle, best.B) };
    this->Integrate(ray, cell, in, out, acc, stats);
    exitT = out.T;
    const int neighbour = this->Mesh.Triangle(exitTriangle).Neighbour;
    if (neighbour < 0 || acc.Opaque())
    {
      return neighbour < 0 ? exitTriangle : -1;
    }
    triangle = neighbour;
    cell = this->Mesh.Triangle(neighbour).Cell;
    // The shared triangle has the same points in both cells: values carry over.
    in = out;
  }
  // Neighbour links that lead round a cycle of cells (cells that overlap or fold over).
  ++stats.CappedWalks;
  return -1;
}

void RayCaster::Integrate(const WatertightRay& ray, int cell, const Knot& k0, const Knot& k1,
  Accumulator& acc, RayStats& stats) const
{
  ++stats.CellSegments;
  if (!(k1.T > k0.T))
  {
    return;
  }
  const PreparedCell<double>& pc = this->Mesh.Cell(cell);
  // Interior samples only where the scheme's field is not linear along the ray: not in
  // tetrahedra (every scheme is barycentric there), not for the Linear scheme, not for
  // per-cell values.
  const bool pointData = (!this->Scalar.OnCells && !this->Scalar.Constant) ||
    (!this->DOI.OnCells && !this->DOI.Constant);
  const bool interior = this->Settings.Interpolation != Scheme::Linear && pc.type != Tetra &&
    pointData && this->Settings.MeanValueSpacing > 0.0;
  std::vector<Knot> knots{ k0 };
  if (interior)
  {
    std::vector<double> w(pc.points.size());
    const double ll = this->Settings.MeanValueSpacing;
    for (double k = std::floor(k0.T / ll) + 1.0; k * ll < k1.T; k += 1.0)
    {
      const double t = k * ll;
      const glm::dvec3 x = ray.Origin() + t * ray.Direction();
      Weights<double>(this->Settings.Interpolation, pc, ToLocal(pc, x), w.data());
      knots.push_back({ t, this->CellValue(this->Scalar, cell, w.data()),
        this->CellValue(this->DOI, cell, w.data()) });
      ++stats.InterpolatedSamples;
    }
  }
  knots.push_back(k1);
  const double lc = this->Settings.LinearSpacing;
  for (std::size_t k = 0; k + 1 < knots.size() && !acc.Opaque(); ++k)
  {
    const Knot& a = knots[k];
    const Knot& b = knots[k + 1];
    const double length = b.T - a.T;
    if (!(length > 0.0))
    {
      continue;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(length / lc)));
    const double dt = length / n;
    for (int m = 0; m < n; ++m)
    {
      // Midpoint rule on each sub-segment: exact for constant optics, O(dt^2) otherwise.
      const double f = (m + 0.5) / n;
      double sigma;
      glm::dvec3 c;
      EvaluateOptics(this->Optics, a.S + f * (b.S - a.S), a.D + f * (b.D - a.D), sigma, c);
      ++stats.Samples;
      if (sigma > 0.0)
      {
        acc.Add(-std::expm1(-sigma * dt), c);
      }
    }
  }
}
}
