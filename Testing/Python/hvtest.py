# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Helpers shared by the Python tests: small meshes built by hand, the pinhole
camera of scene-files.md restated independently, and rendering through the
reference renderer into numpy arrays."""

import json
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

import hybridvolume

FAILURES = []


def check(ok, what):
    print(("OK   " if ok else "FAIL ") + what)
    if not ok:
        FAILURES.append(what)


def finish():
    print("%d failures" % len(FAILURES))
    sys.exit(1 if FAILURES else 0)


def grid_from(points, cells, point_arrays=None, cell_arrays=None):
    """cells: list of (vtk type, point ids) or (42, faces) for polyhedra."""
    g = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(*p)
    g.SetPoints(pts)
    for ctype, data in cells:
        if ctype == 42:
            faces = data
            ids = sorted({i for f in faces for i in f})
            stream = vtkIdList()
            stream.InsertNextId(len(faces))
            for f in faces:
                stream.InsertNextId(len(f))
                for i in f:
                    stream.InsertNextId(i)
            g.InsertNextCell(42, stream)
        else:
            idl = vtkIdList()
            for i in data:
                idl.InsertNextId(i)
            g.InsertNextCell(ctype, idl)
    for store, arrays in ((g.GetPointData(), point_arrays or {}), (g.GetCellData(), cell_arrays or {})):
        for name, values in arrays.items():
            a = vtkDoubleArray()
            a.SetName(name)
            for v in values:
                a.InsertNextValue(v)
            store.AddArray(a)
    return g


def box_grid(lo, hi, n, split=None):
    """A box [lo, hi] of n[0] x n[1] x n[2] hexahedra; split(i, j, k) may return
    'tet' (6 Kuhn tetrahedra) or 'wedge' (2 wedges) per cube to mix cell types.
    Point ids are lattice ids, so neighbouring cubes share points."""
    nx, ny, nz = n
    xs = [np.linspace(lo[d], hi[d], n[d] + 1) for d in range(3)]
    pid = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    points = [(xs[0][i], xs[1][j], xs[2][k]) for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1)]
    cells = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                c = [pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                     pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)]
                kind = split(i, j, k) if split else "hex"
                if kind == "hex":
                    cells.append((12, c))
                elif kind == "tet":
                    # Kuhn split along the main diagonal c0-c6: conforming between cubes.
                    for path in ((1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)):
                        a, b = path
                        cells.append((10, [c[0], c[a], c[b], c[6]]))
                elif kind == "wedge":
                    # Split along the diagonal c0-c2 of the bottom face (Kuhn-compatible).
                    cells.append((13, [c[0], c[2], c[1], c[4], c[6], c[5]]))
                    cells.append((13, [c[0], c[3], c[2], c[4], c[7], c[6]]))
    return points, cells


def camera_rays(cam, width, height):
    """Unit ray directions (height, width, 3) of the pinhole camera, row 0 = bottom."""
    eye = np.array(cam["position"], float)
    fwd = np.array(cam["focal_point"], float) - eye
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, np.array(cam["view_up"], float))
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    ty = math.tan(math.radians(cam["view_angle"]) / 2)
    tx = ty * width / height
    i = (np.arange(width) + 0.5) / width * 2 - 1
    j = (np.arange(height) + 0.5) / height * 2 - 1
    d = fwd[None, None, :] + (i[None, :, None] * tx) * right[None, None, :] + (j[:, None, None] * ty) * up[None, None, :]
    return eye, d / np.linalg.norm(d, axis=2)[:, :, None]


def render(grid, array, tf, cam, scheme=0, converge=True, tolerance=1e-7, ll=0.25, lc=1.0 / 16):
    """Premultiplied RGBA (height, width, 4) from the reference renderer."""
    scene = hybridvolume.vtkHybridVolumeScene()
    assert scene.ParseTransferFunction(json.dumps(tf))
    assert scene.ParseCamera(json.dumps(cam))
    r = hybridvolume.vtkHybridVolumeReferenceRenderer()
    r.SetScene(scene)
    r.SetScalarArrayName(array)
    r.SetInterpolationScheme(scheme)
    r.SetConverge(converge)
    r.SetConvergenceTolerance(tolerance)
    r.SetMeanValueSpacing(ll)
    r.SetLinearSpacing(lc)
    r.SetInputData(grid)
    r.Update()
    w, h = cam["size"]
    img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(h, w, 4).astype(float)
    return img, r


def convex_chords(planes, eye, dirs):
    """Entry/exit parameters of rays through the convex region {x: n.x <= c} of
    (n, c) planes (outward normals), independent of the renderer's triangles.
    Returns t0, t1, entry face index, exit face index (t1 <= t0: miss)."""
    shape = dirs.shape[:-1]
    t0 = np.full(shape, -np.inf)
    t1 = np.full(shape, np.inf)
    f0 = np.full(shape, -1)
    f1 = np.full(shape, -1)
    for k, (n, c) in enumerate(planes):
        n = np.asarray(n, float)
        denom = dirs @ n
        num = c - eye @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            t = num / denom
        entering = denom < 0
        leaving = denom > 0
        upd0 = entering & (t > t0)
        t0 = np.where(upd0, t, t0)
        f0 = np.where(upd0, k, f0)
        upd1 = leaving & (t < t1)
        t1 = np.where(upd1, t, t1)
        f1 = np.where(upd1, k, f1)
        outside = (denom == 0) & (num < 0)
        t1 = np.where(outside, -np.inf, t1)
    return t0, t1, f0, f1


def cell_planes(grid, cell_id=0):
    """Outward face planes of a convex cell with planar faces, from VTK's own faces."""
    cell = grid.GetCell(cell_id)
    if cell.GetCellType() == 11:  # a voxel's faces are pixels, not loops: use its box
        b = cell.GetBounds()
        return [((-1, 0, 0), -b[0]), ((1, 0, 0), b[1]), ((0, -1, 0), -b[2]), ((0, 1, 0), b[3]),
                ((0, 0, -1), -b[4]), ((0, 0, 1), b[5])]
    center = np.mean([grid.GetPoint(cell.GetPointId(i)) for i in range(cell.GetNumberOfPoints())], axis=0)
    planes = []
    for f in range(cell.GetNumberOfFaces()):
        face = cell.GetFace(f)
        p = np.array([grid.GetPoint(face.GetPointId(i)) for i in range(face.GetNumberOfPoints())])
        n = np.zeros(3)
        for i in range(len(p)):  # Newell normal
            n += np.cross(p[i], p[(i + 1) % len(p)])
        n /= np.linalg.norm(n)
        c = n @ p.mean(axis=0)
        if n @ center > c:  # make it outward
            n, c = -n, -c
        planes.append((n, c))
    return planes


def read_png(path):
    """RGB in [0, 1] (height, width, 3) of an 8-bit PNG."""
    from vtkmodules.vtkIOImage import vtkPNGReader

    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)[..., :3].astype(float) / 255
