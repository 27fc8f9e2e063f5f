// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// One brick seen from one camera: what its passes' shaders need of the camera,
// relative to the brick's own origin (numerics.md: float offsets from a double
// origin), and whether and where on screen it can show. No GL. Private to
// HybridVolume::RenderingOpenGL2.
#ifndef hvBrickView_h
#define hvBrickView_h

#include "hvBrickGeometry.h"

#include <glm/glm.hpp>

class vtkMatrix4x4;

namespace hv
{
struct BrickView
{
  // Box: the brick's box, brick-local (the kD root's faces lie at +-1e299: no clipping
  // there; +-3e38 without a box); CellBox: the box cut to its cells' bounds, which
  // the box march crosses.
  float Eye[3], BoxMin[3], BoxMax[3], CellBoxMin[3], CellBoxMax[3];
  float MCDC[16]; // brick-local -> clip coordinates, column-major
  float BoxSlack; // how far outside its box an entry still counts (caps lie on it)
  // Bit f: the eye lies in front of box face f (-x, +x, -y, +y, -z, +z), within
  // BoxSlack, so rays may enter at its caps; the caps of the other faces face away.
  int CapFaces;
};

/** The view of brick b from eye (world) with world-to-clip matrix wcdc. */
BrickView MakeBrickView(const BrickGeometry& b, const glm::dvec3& eye, vtkMatrix4x4* wcdc);

/** Whether b's cells (its CellBox) lie beyond one of the view frustum's side planes. */
bool OutsideFrustum(const BrickGeometry& b, vtkMatrix4x4* wcdc);

/**
 * The pixels of a width x height target b can cover (x, y, width, height): its cells'
 * bounds cut to its box, projected, with a pixel of margin; the whole target when a
 * corner lies behind the eye or without a box.
 */
void ScreenRect(const BrickGeometry& b, vtkMatrix4x4* wcdc, int width, int height, int rect[4]);

/** Whether the eye lies in b's CellBox (then a box march would sample behind it). */
bool EyeInCellBox(const BrickGeometry& b, const glm::dvec3& eye);
}

#endif
