#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A benchmark mesh of warped hexahedra: N x N x N cells over [0,2] x [0,1] x [0,1],
every point displaced smoothly (non-planar faces), with the analytic point field
Temperature = 350 + 40 sin(3x) cos(2y) + 30z. Run with Debian's /usr/bin/python3:

  /usr/bin/python3 make_warped_hex_mesh.py OUT.vtu [--cells-per-axis N]   (default 64: 262K cells)

Render it with warped_hex_tf.json and warped_hex_camera.json (README, speed).
"""
import argparse

import numpy as np
import vtk
from vtk.util import numpy_support as ns


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("output")
    ap.add_argument("--cells-per-axis", type=int, default=64)
    n = ap.parse_args().cells_per_axis
    s = np.linspace(0.0, 1.0, n + 1)
    z, y, x = np.meshgrid(s, s, s, indexing="ij")  # x fastest, as the ids below
    p = np.stack([2.0 * x.ravel(), y.ravel(), z.ravel()], 1)
    q = p.copy()
    q[:, 0] += 0.02 * np.sin(2 * np.pi * p[:, 1]) * np.sin(3 * np.pi * p[:, 2])
    q[:, 2] += 0.015 * np.sin(2.6 * np.pi * p[:, 0])

    def idx(i, j, k):
        return i + (n + 1) * (j + (n + 1) * k)

    k, j, i = [a.ravel() for a in np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")]
    conn = np.stack([idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                     idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)], 1)
    cells = vtk.vtkCellArray()
    cells.SetCells(len(conn), ns.numpy_to_vtkIdTypeArray(
        np.hstack([np.full((len(conn), 1), 8), conn]).ravel().astype(np.int64), deep=1))
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetData(ns.numpy_to_vtk(q, deep=1))
    grid.SetPoints(points)
    grid.SetCells(vtk.VTK_HEXAHEDRON, cells)
    t = ns.numpy_to_vtk(350 + 40 * np.sin(3 * q[:, 0]) * np.cos(2 * q[:, 1]) + 30 * q[:, 2], deep=1)
    t.SetName("Temperature")
    grid.GetPointData().AddArray(t)
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(ap.parse_args().output)
    w.SetInputData(grid)
    w.Write()
    print("%s: %d warped hexahedra" % (ap.parse_args().output, grid.GetNumberOfCells()))


if __name__ == "__main__":
    main()
