// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "hvFuzzPrepare.h"

#include "hvCellTypes.h"
#include "hvGPUMesh.h"
#include "hvRayMesh.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace hvfuzz
{
void Fail(const char* what)
{
  std::fprintf(stderr, "hvfuzz: check failed: %s\n", what);
  std::abort();
}

void PrepareLikeRenderers(const FuzzMesh& in)
{
  const long long np = in.NumberOfPoints(), nc = in.NumberOfCells();
  hv::MeshArrays m;
  m.Points.resize(static_cast<size_t>(np));
  for (long long p = 0; p < np; ++p)
  {
    m.Points[p] = glm::dvec3(in.Points[3 * p], in.Points[3 * p + 1], in.Points[3 * p + 2]);
  }
  m.Offsets.assign(1, 0);
  m.PolyhedronFaces.assign(static_cast<size_t>(nc), {});
  for (long long c = 0; c < nc; ++c)
  {
    m.CellTypes.push_back(in.Types[c]);
    m.Connectivity.insert(m.Connectivity.end(), in.Connectivity.begin() + in.Offsets[c],
      in.Connectivity.begin() + in.Offsets[c + 1]);
    m.Offsets.push_back(static_cast<long long>(m.Connectivity.size()));
    // vtkUnstructuredGrid::GetFaceStream: the cell's record, as CheckMesh validated it.
    if (in.Types[c] == hv::Polyhedron && !in.FaceLocations.empty() && in.FaceLocations[c] >= 0)
    {
      const long long* stream = in.Faces.data() + in.FaceLocations[c];
      const long long nfaces = *stream++;
      for (long long f = 0; f < nfaces; ++f)
      {
        const long long n = *stream++;
        m.PolyhedronFaces[c].emplace_back(stream, stream + n);
        stream += n;
      }
    }
  }

  hv::RayMesh ray;
  hv::MeshReport report;
  std::string error;
  if (!ray.Build(m, report, error))
  {
    HVFUZZ_CHECK(!error.empty());
    return;
  }
  HVFUZZ_CHECK(report.Cells == ray.NumberOfCells());
  HVFUZZ_CHECK(report.Cells + report.SkippedCells + report.NonClosedCells == nc);
  for (int c = 0; c < ray.NumberOfCells(); ++c)
  {
    HVFUZZ_CHECK(ray.InputCell(c) >= 0 && ray.InputCell(c) < nc);
    for (int t = ray.FirstTriangle(c); t < ray.FirstTriangle(c) + ray.TriangleCount(c); ++t)
    {
      const hv::MeshTriangle& tri = ray.Triangle(t);
      HVFUZZ_CHECK(tri.Cell == c);
      for (long long p : tri.P)
      {
        HVFUZZ_CHECK(p >= 0 && p < np);
      }
      // Neighbours are mutual and in another cell.
      if (tri.Neighbour >= 0)
      {
        HVFUZZ_CHECK(ray.Triangle(tri.Neighbour).Neighbour == t);
        HVFUZZ_CHECK(ray.Triangle(tri.Neighbour).Cell != c);
      }
    }
  }
  if (ray.NumberOfCells() == 0)
  {
    return;
  }

  // The brick's origin is the centre of its bounds (BuildBrickGeometry).
  glm::dvec3 lo(m.Points[0]), hi(m.Points[0]);
  for (const glm::dvec3& x : m.Points)
  {
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  const glm::dvec3 origin = 0.5 * (lo + hi);
  for (bool interior : { false, true })
  {
    hv::GPUMesh gpu;
    gpu.Build(ray, static_cast<std::size_t>(np), origin, interior);
    const size_t ntri = gpu.Triangles.size() / 4;
    HVFUZZ_CHECK(gpu.Triangles.size() == 4 * ntri);
    HVFUZZ_CHECK(gpu.TriangleCells.size() == 2 * ntri);
    HVFUZZ_CHECK(gpu.Cells.size() == 4 * static_cast<size_t>(ray.NumberOfCells()));
    const int npGPU = static_cast<int>(gpu.Points.size() / 4);
    for (size_t t = 0; t < ntri; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        HVFUZZ_CHECK(gpu.Triangles[4 * t + k] >= 0 && gpu.Triangles[4 * t + k] < npGPU);
      }
      const int nb = gpu.Triangles[4 * t + 3];
      HVFUZZ_CHECK(nb == hv::kNeighbourMeshBoundary || (nb >= 0 && nb < static_cast<int>(ntri)));
      HVFUZZ_CHECK(gpu.TriangleCells[2 * t] >= 0 && gpu.TriangleCells[2 * t] < ray.NumberOfCells());
    }
    for (int t : gpu.Boundary)
    {
      HVFUZZ_CHECK(t >= 0 && t < static_cast<int>(ntri));
    }
    // Where an eye inside the mesh starts its rays (the mapper asks at the eye).
    for (const glm::dvec3& eye : { origin, lo, m.Points[ray.Triangle(0).P[0]] })
    {
      for (int cell : gpu.CellsAround(eye, 16))
      {
        HVFUZZ_CHECK(cell >= 0 && cell < ray.NumberOfCells());
      }
    }
    hv::BoundaryShell shell;
    hv::ExtractBoundaryShell(gpu, shell);
    HVFUZZ_CHECK(shell.Triangles.size() % 4 == 0);
    const double box[6] = { lo.x, hi.x, lo.y, hi.y, lo.z, hi.z };
    const hv::BoxContact contact = hv::BoxMeetsBoundary(gpu, box);
    HVFUZZ_CHECK(contact.WallFaces >= 0 && contact.WallFaces < 64);
    HVFUZZ_CHECK(gpu.Bytes() > 0);
  }
}
}
