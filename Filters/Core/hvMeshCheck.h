// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file hvMeshCheck.h
 * @brief The checks a mesh must pass before either renderer reads it: cells that
 * index past their arrays, polyhedron face streams that run past theirs, and
 * coordinates no image can come from. Plain C++ on the arrays as VTK stores them
 * (hvVTKMesh.h CheckGrid is the adaptor both backends call), so a broken grid ends in
 * one error line instead of an out-of-bounds read.
 */
#ifndef hvMeshCheck_h
#define hvMeshCheck_h

#include <string>

namespace hv
{
/// Coordinates beyond this are refused: the GPU path computes squared distances in
/// float (about 3.4e38), and one far point makes the default view a speck.
constexpr double MaxCoordinate = 1e18;
/// Image sides beyond this are refused (GL_MAX_VIEWPORT_DIMS of common drivers; a
/// float RGBA image of 16384^2 is already 4 GiB).
constexpr int MaxImageSide = 16384;

/** A grid's arrays, read in place (set one of each 32/64-bit or float/double pair). */
struct MeshCheckInput
{
  long long NumberOfPoints = 0;
  const double* PointsD = nullptr; ///< 3 per point
  const float* PointsF = nullptr;
  long long NumberOfCells = 0;
  const unsigned char* Types = nullptr;
  const long long* Offsets64 = nullptr; ///< NumberOfCells + 1 (VTK's vtkCellArray)
  const long long* Connectivity64 = nullptr;
  const int* Offsets32 = nullptr;
  const int* Connectivity32 = nullptr;
  long long ConnectivitySize = 0;
  const long long* FaceLocations = nullptr; ///< per cell: -1 or the start of its record
  const long long* Faces = nullptr;         ///< records: face count, then size + ids per face
  long long FacesSize = 0;
};

/** False with a one-line `error` (no trailing period) on the first problem found. */
bool CheckMesh(const MeshCheckInput& mesh, std::string& error);
}

#endif
