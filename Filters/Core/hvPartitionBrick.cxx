// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The partition's per-brick steps: gather the cells, cut the caps, count the topology.
#include "hvPartition.h"

#include "hvCellTypes.h"
#include "hvConvexClip.h"

#include <glm/glm.hpp>

#include <algorithm>

namespace hv
{
void GatherBrick(const MeshArrays& mesh, const std::vector<uint32_t>& cells, BrickScratch& scratch,
  BrickCells& brick)
{
  std::vector<int>& local = scratch.localPoint;
  if (local.size() != static_cast<size_t>(mesh.numberOfPoints))
  {
    local.assign(static_cast<size_t>(mesh.numberOfPoints), -1);
  }
  const size_t ncb = cells.size();

  // Points in ascending input id, so that the rules that triangulate faces by point
  // ids (a quad's diagonal through its smallest id) decide in the brick as in the
  // whole mesh and in the caps (which use input ids). Ordered by first use instead, a
  // non-planar quad could be split along its other diagonal here: another boundary
  // than the reference renderer's, and caps that do not fit it.
  brick.pointIds.clear();
  long long total = 0;
  for (uint32_t c : cells)
  {
    total += mesh.CellSize(c);
    for (long long j = 0, m = mesh.CellSize(c); j < m; ++j)
    {
      const long long g = mesh.CellPoint(c, j);
      if (local[g] < 0)
      {
        local[g] = 0;
        brick.pointIds.push_back(g);
      }
    }
  }
  std::sort(brick.pointIds.begin(), brick.pointIds.end());
  for (size_t i = 0; i < brick.pointIds.size(); ++i)
  {
    local[brick.pointIds[i]] = static_cast<int>(i);
  }

  brick.offsets.resize(ncb + 1);
  brick.connectivity.resize(static_cast<size_t>(total));
  brick.types.resize(ncb);
  int at = 0;
  bool polyhedra = false;
  for (size_t k = 0; k < ncb; ++k)
  {
    const uint32_t c = cells[k];
    brick.offsets[k] = at;
    brick.types[k] = mesh.types[c];
    polyhedra = polyhedra || mesh.types[c] == Polyhedron;
    for (long long j = 0, m = mesh.CellSize(c); j < m; ++j)
    {
      brick.connectivity[at++] = local[mesh.CellPoint(c, j)];
    }
  }
  brick.offsets[ncb] = at;

  brick.faceLocations.clear();
  brick.faces.clear();
  if (polyhedra && mesh.faces)
  {
    brick.faceLocations.resize(ncb);
    for (size_t k = 0; k < ncb; ++k)
    {
      const uint32_t c = cells[k];
      if (mesh.types[c] != Polyhedron)
      {
        brick.faceLocations[k] = -1;
        continue;
      }
      brick.faceLocations[k] = static_cast<long long>(brick.faces.size());
      const long long* fs = mesh.PolyhedronFaces(c);
      const long long nf = fs ? fs[0] : 0;
      brick.faces.push_back(nf);
      const long long* f = fs ? fs + 1 : nullptr;
      for (long long i = 0; i < nf; ++i)
      {
        const long long n = *f++;
        brick.faces.push_back(n);
        for (long long j = 0; j < n; ++j)
        {
          brick.faces.push_back(local[*f++]);
        }
      }
    }
  }

  // The map is all -1 again for the next brick of this thread.
  for (long long g : brick.pointIds)
  {
    local[g] = -1;
  }
}

void ComputeClipFacesAndCaps(const MeshArrays& mesh, const std::vector<uint32_t>& cells,
  const Box& box, const Box& cellBounds, bool withCaps, BrickCaps& caps)
{
  const size_t ncb = cells.size();
  caps.clipFaces.assign(ncb, 0);
  caps.cell.clear();
  caps.face.clear();
  caps.offsets.assign(1, 0);
  caps.points.clear();
  CellSurface surface;
  std::vector<glm::dvec3> cp;
  std::vector<long long> gids;
  std::vector<std::vector<int>> polyFaces;
  std::vector<Polygon> polys;
  for (size_t k = 0; k < ncb; ++k)
  {
    const uint32_t c = cells[k];
    const long long n = mesh.CellSize(c);
    unsigned char mask = 0;
    for (int a = 0; a < 3; ++a)
    {
      double lo = 1e300, hi = -1e300;
      for (long long j = 0; j < n; ++j)
      {
        const double x = mesh.points[3 * mesh.CellPoint(c, j) + a];
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      if (box.lo[a] > cellBounds.lo[a] && lo < box.lo[a])
      {
        mask |= static_cast<unsigned char>(1u << (2 * a));
      }
      if (box.hi[a] < cellBounds.hi[a] && hi > box.hi[a])
      {
        mask |= static_cast<unsigned char>(1u << (2 * a + 1));
      }
    }
    caps.clipFaces[k] = mask;
    if (!mask || !withCaps)
    {
      continue;
    }
    cp.resize(n);
    gids.resize(n);
    for (long long j = 0; j < n; ++j)
    {
      const long long g = mesh.CellPoint(c, j);
      gids[j] = g;
      cp[j] = glm::dvec3(mesh.points[3 * g], mesh.points[3 * g + 1], mesh.points[3 * g + 2]);
    }
    polyFaces.clear();
    const long long* fs = mesh.types[c] == Polyhedron ? mesh.PolyhedronFaces(c) : nullptr;
    if (fs)
    {
      // Face loops as the cell's local point indices.
      const long long* f = fs + 1;
      for (long long i = 0; i < fs[0]; ++i)
      {
        const long long m = *f++;
        std::vector<int> loop;
        for (long long j = 0; j < m; ++j, ++f)
        {
          const auto it = std::find(gids.begin(), gids.end(), *f);
          loop.push_back(static_cast<int>(it - gids.begin()));
        }
        polyFaces.push_back(loop);
      }
    }
    if (!BuildCellSurface(
          mesh.types[c], cp.data(), static_cast<int>(n), gids.data(), &polyFaces, surface))
    {
      continue;
    }
    for (int face = 0; face < 6; ++face)
    {
      if (!(mask & (1u << face)))
      {
        continue;
      }
      polys.clear();
      FaceCaps(surface, box, face / 2, face % 2, polys);
      for (const Polygon& poly : polys)
      {
        caps.cell.push_back(static_cast<int>(k));
        caps.face.push_back(static_cast<unsigned char>(face));
        for (const glm::dvec3& q : poly)
        {
          caps.points.insert(caps.points.end(), { q.x, q.y, q.z });
        }
        caps.offsets.push_back(static_cast<int>(caps.points.size() / 3));
      }
    }
  }
}

BrickTopology CountBrickTopology(const BrickCells& brick)
{
  const long long ncb = static_cast<long long>(brick.types.size());
  const long long npl = static_cast<long long>(brick.pointIds.size());
  BrickTopology topo;
  topo.cells = ncb;
  topo.points = npl;
  // Distinct faces by their sorted point ids: triangles and quads as one key (16 bits
  // per id while the ids fit, else four 32-bit ids), larger polygons as their id list.
  std::vector<uint64_t> keys;
  std::vector<std::array<uint32_t, 4>> wide;
  std::vector<std::vector<long long>> bigFaces;
  keys.reserve(4 * static_cast<size_t>(ncb));
  const bool pack = npl < 65535;
  auto addFace = [&](long long* ids, int n) {
    topo.cellFaceRefs += 1;
    std::sort(ids, ids + n);
    if (n > 4)
    {
      bigFaces.emplace_back(ids, ids + n);
      return;
    }
    std::array<uint32_t, 4> w = { 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu };
    for (int i = 0; i < n; ++i)
    {
      w[i] = static_cast<uint32_t>(ids[i]);
    }
    if (pack)
    {
      uint64_t key = 0;
      for (int i = 0; i < 4; ++i)
      {
        key = (key << 16) | (w[i] & 0xFFFFu);
      }
      keys.push_back(key);
    }
    else
    {
      wide.push_back(w);
    }
  };
  // Faces of more than 64 points count as their first 64 (no cell of a CFD mesh has one).
  long long fids[64];
  for (long long k = 0; k < ncb; ++k)
  {
    const int t = brick.types[k];
    if (t == Polyhedron && !brick.faceLocations.empty())
    {
      const long long* fs = brick.faces.data() + brick.faceLocations[k];
      const long long* f = fs + 1;
      for (long long i = 0; i < fs[0]; ++i)
      {
        const long long m = *f++;
        for (long long j = 0; j < m; ++j, ++f)
        {
          fids[std::min<long long>(j, 63)] = *f;
        }
        addFace(fids, static_cast<int>(std::min<long long>(m, 64)));
      }
      continue;
    }
    const int* conn = brick.connectivity.data() + brick.offsets[k];
    for (const std::vector<int>& loop : CellFaces(t))
    {
      for (size_t j = 0; j < loop.size(); ++j)
      {
        fids[j] = conn[loop[j]];
      }
      addFace(fids, static_cast<int>(loop.size()));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::sort(wide.begin(), wide.end());
  wide.erase(std::unique(wide.begin(), wide.end()), wide.end());
  std::sort(bigFaces.begin(), bigFaces.end());
  bigFaces.erase(std::unique(bigFaces.begin(), bigFaces.end()), bigFaces.end());
  topo.faces = static_cast<long long>(keys.size() + wide.size() + bigFaces.size());
  // Triangles and quads take 4 slots, larger polygons a multiple of 4.
  topo.faceVertexSlots = 4 * static_cast<long long>(keys.size() + wide.size());
  for (const auto& f : bigFaces)
  {
    topo.faceVertexSlots += 4 * ((static_cast<long long>(f.size()) + 3) / 4);
  }
  return topo;
}
}
