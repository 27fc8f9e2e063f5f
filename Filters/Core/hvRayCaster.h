// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Casts the rays of the CPU reference renderer through a RayMesh: boundary
// crossings from a screen-space bin of the boundary triangles, the walk from cell
// to cell through shared triangles in between, and the integration of the optical
// model along each cell segment. Plain C++ so that it can be tested alone.
#ifndef hvRayCaster_h
#define hvRayCaster_h

#include "hvCamera.h"
#include "hvRayMesh.h"

#include <glm/glm.hpp>

#include <vector>

namespace hv
{
/** A scalar field on the mesh: one value per point, or one per input cell. */
struct Field
{
  std::vector<double> Values;
  bool OnCells = false;
  bool Constant = false; // no array: every value is ConstantValue
  double ConstantValue = 1.0;
};

struct CastSettings
{
  Scheme Interpolation = Scheme::MeanValue;
  double MeanValueSpacing = 0.0; // ll: spacing of interpolated samples inside cells (> 0)
  double LinearSpacing = 0.0;    // lc: spacing of linear sub-samples (> 0)
};


/** What rays met; summed over the image for stats and warnings. */
struct RayStats
{
  long long Rays = 0;
  long long Samples = 0;             // optical-model evaluations
  long long InterpolatedSamples = 0; // scheme evaluations inside cells
  long long CellSegments = 0;
  long long BoundaryHits = 0;
  long long LostWalks = 0; // a walk found no exit (degenerate geometry); the ray skipped on
  long long CappedWalks = 0; // a walk reached the step cap (a cycle of cells); the ray ended
  void Add(const RayStats& o)
  {
    this->Rays += o.Rays;
    this->Samples += o.Samples;
    this->InterpolatedSamples += o.InterpolatedSamples;
    this->CellSegments += o.CellSegments;
    this->BoundaryHits += o.BoundaryHits;
    this->LostWalks += o.LostWalks;
    this->CappedWalks += o.CappedWalks;
  }
};

class RayCaster
{
public:
  RayCaster(const RayMesh& mesh, const Field& scalar, const Field& doi,
    const OpticalParameters& optics, const CastSettings& settings);

  /** Bins the boundary triangles into screen tiles for this camera. */
  void SetCamera(const PinholeCamera& camera);

  /** Premultiplied RGBA of pixel (i, j), j = 0 the bottom row (VTK's order). */
  glm::dvec4 CastPixel(int i, int j, RayStats& stats) const;

private:
  struct BoundaryHit
  {
    double T;
    int Triangle;
    bool Entering;
    double B[3];
  };
  struct Knot
  {
    double T, S, D;
  };
  // Walks from `in` (at a crossing of `triangle`, or -1 inside `cell`) to the boundary
  // exit; returns the exit triangle (or -1 when lost, capped or opaque) and its ray
  // parameter.
  int Walk(const WatertightRay& ray, int cell, int triangle, Knot in, Accumulator& acc,
    RayStats& stats, double& exitT) const;
  // The cell that contains x, or -1.
  int FindCell(const glm::dvec3& x) const;
  void Integrate(const WatertightRay& ray, int cell, const Knot& k0, const Knot& k1,
    Accumulator& acc, RayStats& stats) const;
  double ValueAt(const Field& f, int triangle, const double b[3]) const;
  double CellValue(const Field& f, int cell, const double* w) const;
  // Barycentric weights of x in tetrahedron `cell` (whose prepared data is dropped).
  void TetraWeights(int cell, const glm::dvec3& x, double* w) const;

  const RayMesh& Mesh;
  const Field& Scalar;
  const Field& DOI;
  OpticalParameters Optics;
  CastSettings Settings;
  PinholeCamera Camera;
  int EyeCell = -1; // the cell holding the camera, when it is inside the mesh
  int TileSize = 16;
  int TilesX = 0, TilesY = 0;
  std::vector<std::vector<int>> Tiles; // boundary triangle indices per tile
};
}

#endif
