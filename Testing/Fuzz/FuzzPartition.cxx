// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the kD brick partition (hvPartition.h, as
// vtkHybridVolumeBrickPartition runs it) on a small random grid that passed the mesh
// checks, with small brick limits from the first bytes, then each brick through what
// the mapper prepares from it (hvFuzzPrepare.h).
#include "hvFuzzPrepare.h"
#include "hvPartition.h"

#include <algorithm>
#include <string>

namespace
{
hv::MeshArrays PartitionInput(const hvfuzz::FuzzMesh& f)
{
  hv::MeshArrays m;
  m.points = f.Points.data();
  m.numberOfPoints = f.NumberOfPoints();
  m.numberOfCells = f.NumberOfCells();
  m.types = f.Types.data();
  if (f.Use32)
  {
    m.offsets32 = f.Offsets32.data();
    m.connectivity32 = f.Connectivity32.data();
  }
  else
  {
    m.offsets64 = f.Offsets.data();
    m.connectivity64 = f.Connectivity.data();
  }
  if (!f.FaceLocations.empty())
  {
    m.faceLocations = f.FaceLocations.data();
    m.faces = f.Faces.data();
  }
  return m;
}

// The brick as the grid NewBrickGrid makes of it (hvBrickGrids.cxx), read back.
hvfuzz::FuzzMesh BrickMesh(const hvfuzz::FuzzMesh& input, const hv::BrickCells& b)
{
  hvfuzz::FuzzMesh m;
  for (long long g : b.pointIds)
  {
    m.Points.insert(m.Points.end(), input.Points.begin() + 3 * g, input.Points.begin() + 3 * g + 3);
  }
  m.Types = b.types;
  m.Offsets.assign(b.offsets.begin(), b.offsets.end());
  m.Connectivity.assign(b.connectivity.begin(), b.connectivity.end());
  m.FaceLocations = b.faceLocations;
  m.Faces = b.faces;
  return m;
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 3)
  {
    return 0;
  }
  hv::KdBuildLimits limits;
  limits.maxCells = 1 + data[0] % 16;
  limits.maxPoints = 4 + data[1] % 64;
  limits.maxDepth = data[2] % 16;
  const hvfuzz::FuzzMesh mesh = hvfuzz::DecodeMesh(data + 3, size - 3);
  std::string error;
  if (!hv::CheckMesh(mesh.CheckInput(), error))
  {
    return 0;
  }
  const hv::MeshArrays arrays = PartitionInput(mesh);
  const hv::CellCensus census = hv::ClassifyCells(arrays);
  if (census.volumeCells.empty())
  {
    return 0; // the adaptor warns and makes no bricks
  }
  const hv::KdBuildResult built =
    hv::BuildBrickTree(arrays, census.volumeCells, limits, [](double) {});
  const int nb = static_cast<int>(built.brickCells.size());
  HVFUZZ_CHECK(nb >= 1 && nb == built.tree.NumberOfBricks());
  HVFUZZ_CHECK(built.brickOwned.size() == built.brickCells.size());
  // Every brickable cell is owned by exactly one brick.
  std::vector<int> owners(static_cast<size_t>(mesh.NumberOfCells()), 0);
  for (int b = 0; b < nb; ++b)
  {
    const std::vector<uint32_t>& cells = built.brickCells[b];
    HVFUZZ_CHECK(std::is_sorted(cells.begin(), cells.end()));
    HVFUZZ_CHECK(built.brickOwned[b].size() == cells.size());
    for (size_t k = 0; k < cells.size(); ++k)
    {
      HVFUZZ_CHECK(cells[k] < owners.size() && hv::IsBrickable(mesh.Types[cells[k]]));
      owners[cells[k]] += built.brickOwned[b][k];
    }
  }
  for (uint32_t c : census.volumeCells)
  {
    HVFUZZ_CHECK(owners[c] == 1);
  }
  HVFUZZ_CHECK(hv::DuplicationFactor(built) >= 1.0);

  const hv::Box& root = built.tree.nodes[0].bounds;
  hv::BrickScratch scratch;
  for (int b = 0; b < nb; ++b)
  {
    hv::BrickCells cells;
    hv::GatherBrick(arrays, built.brickCells[b], scratch, cells);
    HVFUZZ_CHECK(std::is_sorted(cells.pointIds.begin(), cells.pointIds.end()));
    HVFUZZ_CHECK(cells.types.size() == built.brickCells[b].size());
    for (int id : cells.connectivity)
    {
      HVFUZZ_CHECK(id >= 0 && id < static_cast<int>(cells.pointIds.size()));
    }
    hv::BrickCaps caps;
    hv::ComputeClipFacesAndCaps(
      arrays, built.brickCells[b], built.tree.BrickBounds(b), root, true, caps);
    HVFUZZ_CHECK(caps.clipFaces.size() == cells.types.size());
    HVFUZZ_CHECK(caps.offsets.size() == caps.cell.size() + 1);
    HVFUZZ_CHECK(static_cast<size_t>(caps.offsets.back()) * 3 == caps.points.size());
    const hv::BrickTopology topology = hv::CountBrickTopology(cells);
    HVFUZZ_CHECK(topology.cells == static_cast<long long>(cells.types.size()));
    HVFUZZ_CHECK(topology.faces <= topology.cellFaceRefs);
    // The mapper checks nothing more between the partition and its brick geometry.
    hvfuzz::PrepareLikeRenderers(BrickMesh(mesh, cells));
  }
  return 0;
}
