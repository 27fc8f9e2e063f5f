// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The OpenGL loader of the VTK in use: vtk_glew.h up to VTK 9.3, vtk_glad.h from 9.4.
// Private to the mapper and its tests: GL types stay out of public headers.
#ifndef hvOpenGL_h
#define hvOpenGL_h

#if __has_include(<vtk_glad.h>)
#include <vtk_glad.h>
#else
#include <vtk_glew.h>
#endif

#endif
