// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The pinhole camera both renderers cast rays from (Documentation/scene-files.md): one
// definition, plain C++, so that the CPU reference renderer and the OpenGL mapper
// cannot drift apart (they once did: only the mapper honoured a horizontal view angle).
#ifndef hvCamera_h
#define hvCamera_h

#include <glm/glm.hpp>

#include <cmath>

namespace hv
{
struct PinholeCamera
{
  glm::dvec3 Eye{ 0.0 }, Forward{ 0.0, 0.0, -1.0 }, Right{ 1.0, 0.0, 0.0 }, Up{ 0.0, 1.0, 0.0 };
  double TanHalfX = 0.0, TanHalfY = 0.0; // tangents of half the view angles
  int Width = 0, Height = 0;             // pixels
};

/**
 * The camera of a VTK-style perspective view: eye, focal point and view-up; the view
 * angle (degrees) is vertical, or horizontal with `horizontalAngle` (vtkCamera's
 * UseHorizontalViewAngle); the other angle follows from the image's aspect w / h.
 */
inline PinholeCamera MakePinholeCamera(const double position[3], const double focal[3],
  const double viewUp[3], double viewAngleDegrees, bool horizontalAngle, int width, int height)
{
  PinholeCamera c;
  c.Eye = glm::dvec3(position[0], position[1], position[2]);
  c.Forward = glm::normalize(glm::dvec3(focal[0], focal[1], focal[2]) - c.Eye);
  c.Right = glm::normalize(glm::cross(c.Forward, glm::dvec3(viewUp[0], viewUp[1], viewUp[2])));
  c.Up = glm::cross(c.Right, c.Forward);
  const double w = width > 0 ? width : 1.0, h = height > 0 ? height : 1.0;
  const double t = std::tan(0.5 * viewAngleDegrees * 3.14159265358979323846 / 180.0);
  c.TanHalfY = horizontalAngle ? t * h / w : t;
  c.TanHalfX = horizontalAngle ? t : t * w / h;
  c.Width = width;
  c.Height = height;
  return c;
}

/** The unit direction of the ray through the centre of pixel (i, j), row 0 at the bottom. */
inline glm::dvec3 PixelRayDirection(const PinholeCamera& c, int i, int j)
{
  const double nx = ((i + 0.5) / c.Width * 2.0 - 1.0) * c.TanHalfX;
  const double ny = ((j + 0.5) / c.Height * 2.0 - 1.0) * c.TanHalfY;
  return glm::normalize(c.Forward + nx * c.Right + ny * c.Up);
}
}

#endif
