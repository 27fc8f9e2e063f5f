// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvGPUMesh.h"

#include "hvConvexClip.h" // ClipPolygonToBox, AreaVector

#include <algorithm>
#include <cmath>
#include <limits>

namespace hv
{
namespace
{
// Interior record of one non-tetrahedral cell (see hvGPUMesh.h for the layout).
void AddInterior(GPUMesh& m, const RayMesh& mesh, int c, const glm::dvec3& origin)
{
  const PreparedCell<double>& pc = mesh.Cell(c);
  const int npts = static_cast<int>(pc.points.size());
  m.Interior.push_back(static_cast<int>(m.CellPoints.size() / 4));
  m.Interior.push_back(static_cast<int>(m.CellPointIds.size()));
  m.Interior.push_back(static_cast<int>(m.CellEdges.size()));
  m.Interior.push_back(static_cast<int>(pc.edges.size()));
  const glm::dvec3 o = pc.origin - origin;
  m.CellPoints.insert(m.CellPoints.end(),
    { static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z),
      static_cast<float>(pc.size) });
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      m.CellPoints.push_back(static_cast<float>(pc.toLocal[k][r])); // glm: [column][row]
    }
    m.CellPoints.push_back(0.0f);
  }
  for (int k = 0; k < npts; ++k)
  {
    m.CellPoints.insert(m.CellPoints.end(),
      { static_cast<float>(pc.points[k].x), static_cast<float>(pc.points[k].y),
        static_cast<float>(pc.points[k].z), 0.0f });
    m.CellPointIds.push_back(static_cast<int>(mesh.PointId(c, k)));
  }
  // Shared edges: the mean value weights compute each spherical edge angle once per
  // sample instead of once per triangle (each edge bounds two triangles).
  for (const auto& e : pc.edges)
  {
    m.CellEdges.push_back((e[0] & 255) | ((e[1] & 255) << 8));
  }
  for (std::size_t t = 0; t < pc.triangles.size(); ++t)
  {
    int code = 0;
    for (int k = 0; k < 3; ++k)
    {
      const int e = pc.triEdges[t][k];
      // The edge opposite corner k runs from corner k+1 to corner k+2.
      const bool reversed = pc.edges[e][0] != pc.triangles[t].v[(k + 1) % 3];
      code |= ((e & 511) | (reversed ? 512 : 0)) << (10 * k);
    }
    m.CellEdges.push_back(code);
  }
  m.MaxCellEdges = std::max(m.MaxCellEdges, static_cast<int>(pc.edges.size()));
}
}

void GPUMesh::Build(const RayMesh& mesh, std::size_t numberOfPoints, const glm::dvec3& origin, bool interior,
  std::size_t extraTriangles, std::size_t extraPoints)
{
  *this = GPUMesh();
  this->Origin = origin;
  this->HasInterior = interior;
  this->Points.reserve(4 * (numberOfPoints + extraPoints));
  this->Points.resize(4 * numberOfPoints);
  this->NumberOfPoints = numberOfPoints;
  for (std::size_t p = 0; p < numberOfPoints; ++p)
  {
    const glm::dvec3 x = mesh.Point(static_cast<long long>(p)) - origin;
    for (int k = 0; k < 3; ++k)
    {
      this->Points[4 * p + k] = static_cast<float>(x[k]);
    }
    this->Points[4 * p + 3] = 0.0f;
  }
  const int nc = mesh.NumberOfCells();
  this->Cells.resize(4 * static_cast<std::size_t>(nc));
  this->CellSizes.resize(nc);
  this->InputCells.resize(nc);
  std::size_t triangles = 0;
  for (int c = 0; c < nc; ++c)
  {
    triangles += mesh.TriangleCount(c);
  }
  this->Triangles.reserve(4 * (triangles + extraTriangles));
  this->Triangles.resize(4 * triangles);
  this->TriangleCells.reserve(2 * (triangles + extraTriangles));
  this->TriangleCells.resize(2 * triangles);
  for (int c = 0; c < nc; ++c)
  {
    const PreparedCell<double>& pc = mesh.Cell(c);
    const int npts = static_cast<int>(pc.points.size());
    const int first = mesh.FirstTriangle(c);
    const int count = mesh.TriangleCount(c);
    this->MaxCellPoints = std::max(this->MaxCellPoints, npts);
    this->HasNonTetrahedra = this->HasNonTetrahedra || pc.type != Tetra;
    this->MaxCellDiameter = std::max(this->MaxCellDiameter, pc.size);
    this->CellSizes[c] = static_cast<float>(pc.size);
    this->InputCells[c] = mesh.InputCell(c);
    int* h = &this->Cells[4 * static_cast<std::size_t>(c)];
    h[0] = first;
    h[1] = count;
    h[2] = -1;
    h[3] = (pc.type & 255) | (std::min(npts, 255) << 8) | ((pc.degenerate ? 1 : 0) << 16);
    if (interior && pc.type != Tetra)
    {
      h[2] = static_cast<int>(this->Interior.size() / 4);
      AddInterior(*this, mesh, c, origin);
    }
    for (int t = first; t < first + count; ++t)
    {
      const MeshTriangle& mt = mesh.Triangle(t);
      int* tr = &this->Triangles[4 * static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k)
      {
        tr[k] = static_cast<int>(mt.P[k]);
      }
      tr[3] = mt.Neighbour;
      const Triangle& local = pc.triangles[t - first];
      this->TriangleCells[2 * static_cast<std::size_t>(t)] = c;
      this->TriangleCells[2 * static_cast<std::size_t>(t) + 1] =
        (local.v[0] & 255) | ((local.v[1] & 255) << 8) | ((local.v[2] & 255) << 16);
    }
  }
  this->Boundary = mesh.BoundaryTriangles();
  std::fill(this->EntryGroupEnd, this->EntryGroupEnd + 7, static_cast<int>(this->Boundary.size()));
  this->ShrinkToFit(); // the interior records grew cell by cell
}

void GPUMesh::ShrinkToFit()
{
  // Only where the spare capacity is worth a copy (shrinking reallocates).
  auto shrink = [](auto& v)
  {
    if (v.capacity() > v.size() + v.size() / 8 + 64)
    {
      v.shrink_to_fit();
    }
  };
  for (std::vector<float>* v : { &this->Points, &this->CellPoints, &this->CellSizes })
  {
    shrink(*v);
  }
  for (std::vector<int>* v : { &this->Triangles, &this->TriangleCells, &this->Cells, &this->Interior,
         &this->CellPointIds, &this->CellEdges, &this->Boundary, &this->Entries })
  {
    shrink(*v);
  }
  shrink(this->InputCells);
}

std::vector<int> GPUMesh::CellsAround(const glm::dvec3& x, std::size_t maxCells) const
{
  const glm::dvec3 local = x - this->Origin;
  auto point = [&](int p)
  {
    const float* q = &this->Points[4 * static_cast<std::size_t>(p)];
    return glm::dvec3(q[0], q[1], q[2]) - local;
  };
  std::vector<std::pair<double, int>> around; // (winding, cell)
  double bestWinding = 0.0;
  const std::size_t cells = this->Cells.size() / 4;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const int first = this->Cells[4 * c], count = this->Cells[4 * c + 1];
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (int t = first; t < first + count; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const glm::dvec3 p = point(this->Triangles[4 * static_cast<std::size_t>(t) + k]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
    // Bounds with float slack (the points are floats): x on a face still counts.
    const glm::dvec3 slack = 1e-6 * (hi - lo) + 1e-30;
    if (glm::any(glm::greaterThan(lo - slack, glm::dvec3(0.0))) ||
      glm::any(glm::lessThan(hi + slack, glm::dvec3(0.0))))
    {
      continue;
    }
    // Winding number: the solid angles of the outward triangles (Van Oosterom and
    // Strackee) sum to 4 pi inside, 0 outside.
    double solidAngle = 0.0;
    for (int t = first; t < first + count; ++t)
    {
      const int* tr = &this->Triangles[4 * static_cast<std::size_t>(t)];
      const glm::dvec3 a = point(tr[0]), b = point(tr[1]), d = point(tr[2]);
      const double la = glm::length(a), lb = glm::length(b), ld = glm::length(d);
      const double numerator = glm::dot(a, glm::cross(b, d));
      const double denominator =
        la * lb * ld + glm::dot(a, b) * ld + glm::dot(a, d) * lb + glm::dot(b, d) * la;
      solidAngle += 2.0 * std::atan2(numerator, denominator);
    }
    const double winding = solidAngle / (4.0 * 3.14159265358979323846);
    bestWinding = std::max(bestWinding, winding);
    around.emplace_back(winding, static_cast<int>(c));
  }
  std::vector<int> result;
  // Inside a cell (winding 1), or on the boundary, where the cells around x (winding
  // 1/2 on a face, less on an edge or corner) are still where inward rays start;
  // none: outside the mesh.
  if (!(bestWinding > 1e-3))
  {
    return result;
  }
  std::stable_sort(around.begin(), around.end(),
    [](const std::pair<double, int>& l, const std::pair<double, int>& r) { return l.first > r.first; });
  for (std::size_t i = 0; i < around.size() && result.size() < maxCells; ++i)
  {
    result.push_back(around[i].second);
  }
  return result;
}

std::size_t GPUMesh::Bytes() const
{
  return sizeof(float) * (this->Points.size() + this->CellPoints.size() + this->CellSizes.size()) +
    sizeof(int) *
    (this->Triangles.size() + this->TriangleCells.size() + this->Cells.size() +
      this->Interior.size() + this->CellPointIds.size() + this->CellEdges.size() +
      this->Boundary.size());
}

void ExtractBoundaryShell(const GPUMesh& mesh, BoundaryShell& shell)
{
  shell = BoundaryShell();
  std::vector<int> newId(mesh.Points.size() / 4, -1);
  for (int t : mesh.Boundary)
  {
    const int* tr = &mesh.Triangles[4 * static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k)
    {
      int& id = newId[tr[k]];
      if (id < 0)
      {
        id = static_cast<int>(shell.Points.size() / 4);
        shell.Points.insert(
          shell.Points.end(), mesh.Points.begin() + 4 * tr[k], mesh.Points.begin() + 4 * tr[k] + 4);
      }
      shell.Triangles.push_back(id);
    }
    shell.Triangles.push_back(tr[3]); // -1 mesh boundary or -2 cut: boundary triangles
    shell.Boundary.push_back(static_cast<int>(shell.Boundary.size()));
  }
}

BoxContact BoxMeetsBoundary(const GPUMesh& mesh, const double box[6])
{
  BoxContact contact;
  glm::dvec3 lo, hi, slack;
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = box[2 * k] - mesh.Origin[k];
    hi[k] = box[2 * k + 1] - mesh.Origin[k];
    // Relative to the box (the points are float offsets from the brick's origin),
    // above the double rounding of a box far from the origin.
    slack[k] = 1e-6 * (hi[k] - lo[k]) +
      64.0 * std::numeric_limits<double>::epsilon() * std::fabs(box[2 * k]);
  }
  // Triangles meeting the box shrunk by the slack are inside it.
  const glm::dvec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo) - slack;
  if (glm::any(glm::lessThanEqual(half, glm::dvec3(0.0))))
  {
    return contact; // a flat box: nothing to march through
  }
  double wallArea[6] = { 0, 0, 0, 0, 0, 0 };
  Box faceBox;
  for (int k = 0; k < 3; ++k)
  {
    faceBox.lo[k] = lo[k];
    faceBox.hi[k] = hi[k];
  }
  auto point = [&](int id)
  {
    const float* p = &mesh.Points[4 * static_cast<std::size_t>(id)];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  for (int t : mesh.Boundary)
  {
    const int* tr = &mesh.Triangles[4 * static_cast<std::size_t>(t)];
    if (tr[3] != -1)
    {
      continue; // a cut face: the mesh goes on beyond it
    }
    const glm::dvec3 p[3] = { point(tr[0]), point(tr[1]), point(tr[2]) };
    // On a box face: part of a wall.
    bool onFace = false;
    for (int face = 0; face < 6 && !onFace; ++face)
    {
      const int k = face / 2;
      const double plane = face % 2 ? hi[k] : lo[k];
      if (std::fabs(p[0][k] - plane) <= slack[k] && std::fabs(p[1][k] - plane) <= slack[k] &&
        std::fabs(p[2][k] - plane) <= slack[k])
      {
        // Its part on the face (not clipped by the face's own plane, which it lies on
        // within the slack).
        Polygon poly{ p[0], p[1], p[2] };
        if (ClipPolygonToBox(poly, faceBox, face))
        {
          wallArea[face] += glm::length(AreaVector(poly));
        }
        onFace = true;
      }
    }
    if (onFace)
    {
      continue;
    }
    // Meets the shrunk box? Two of the separating axis families: the box's axes and
    // the triangle's normal (conservative without the edge axes).
    const glm::dvec3 tlo = glm::min(p[0], glm::min(p[1], p[2]));
    const glm::dvec3 thi = glm::max(p[0], glm::max(p[1], p[2]));
    if (glm::any(glm::lessThan(thi, centre - half)) || glm::any(glm::greaterThan(tlo, centre + half)))
    {
      continue;
    }
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (std::fabs(glm::dot(n, centre - p[0])) > glm::dot(half, glm::abs(n)))
    {
      continue;
    }
    return contact;
  }
  for (int face = 0; face < 6; ++face)
  {
    const int k = face / 2, u = (k + 1) % 3, v = (k + 2) % 3;
    const double area = (hi[u] - lo[u]) * (hi[v] - lo[v]);
    const double covered = wallArea[face] / area;
    if (std::fabs(covered - 1.0) <= 1e-4)
    {
      contact.WallFaces |= 1 << face;
    }
    else if (covered > 1e-4)
    {
      return contact; // partly boundary (or doubly: touching meshes): rays peel there
    }
  }
  contact.Inside = true;
  return contact;
}
}
