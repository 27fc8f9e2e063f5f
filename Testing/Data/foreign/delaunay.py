# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""delaunay: vtkDelaunay3D of a jittered point cloud in a torus (tets only)."""
import numpy as np
from vtkmodules.util import numpy_support as ns
from vtkmodules.vtkCommonCore import vtkObject, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

from .common import check, face_pairs, make_grid

TORUS = dict(R=1.0, r=0.38)


def torus_distance(p):
    """Signed distance to the torus surface (negative inside)."""
    return np.hypot(np.hypot(p[:, 0], p[:, 1]) - TORUS["R"], p[:, 2]) - TORUS["r"]


def make_delaunay(s):
    R, r = TORUS["R"], TORUS["r"]
    rng = np.random.default_rng(20240611)
    # Interior: a lattice jittered by up to 0.35 s (no two points closer than 0.3 s, no
    # empty sphere wider than about 1.5 s), kept half a spacing inside the surface.
    ax = np.arange(-(R + r), R + r + s, s)
    zs = np.arange(-r, r + s, s)
    x, y, z = [a.ravel() for a in np.meshgrid(ax, ax, zs, indexing="ij")]
    p = np.stack([x, y, z], 1) + rng.uniform(-0.35 * s, 0.35 * s, (len(x), 3))
    p = p[torus_distance(p) < -0.5 * s]
    # Surface: rings around the tube, about s apart both ways, alternately offset.
    surf = []
    nphi = int(round(2 * np.pi * r / s))
    for i, phi in enumerate(np.arange(nphi) * 2 * np.pi / nphi):
        rho = R + r * np.cos(phi)
        nth = int(round(2 * np.pi * rho / s))
        th = (np.arange(nth) + 0.5 * (i % 2) + rng.uniform(-0.15, 0.15, nth)) * 2 * np.pi / nth
        surf.append(np.stack([rho * np.cos(th), rho * np.sin(th), np.full(nth, r * np.sin(phi))], 1))
    # Shuffled: vtkDelaunay3D inserts a random order about 1.5x faster than the lattice's.
    p = np.vstack([p] + surf)
    p = p[rng.permutation(len(p))]

    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(ns.numpy_to_vtk(p, deep=1))
    pd.SetPoints(pts)
    dl = vtkDelaunay3D()
    dl.SetInputData(pd)
    # Alpha drops the wide flat tets over the hull and across the hole; no interior
    # tet has a circumsphere this wide. Only tets are kept (no alpha triangles).
    dl.SetAlpha(1.6 * s)
    dl.AlphaTetsOn()
    dl.AlphaTrisOff()
    dl.AlphaLinesOff()
    dl.AlphaVertsOff()
    dl.SetTolerance(1e-4)
    # It warns of "degenerate triangles" on near-cospherical points; the checks below
    # (conformity, boundary on the torus, volumes) are what tells whether the mesh is sound.
    warn = vtkObject.GetGlobalWarningDisplay()
    vtkObject.GlobalWarningDisplayOff()
    dl.Update()
    vtkObject.SetGlobalWarningDisplay(warn)
    out = dl.GetOutput()
    types = ns.vtk_to_numpy(out.GetCellTypesArray())
    check(np.all(types == VTK_TETRA), "vtkDelaunay3D made cells other than tets")
    tets = ns.vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 4).astype(np.int64)
    points = ns.vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    # The torus is not convex: keep the tets whose centroid lies inside it.
    tets = tets[torus_distance(points[tets].mean(1)) < 0]
    # Peel slivers off the surface (radius ratio > 4, VTK's verdict), layer by layer;
    # interior slivers stay, so that the mesh has no inner voids.
    q = radius_ratio(points, tets)
    for _ in range(10):
        exposed = np.zeros(len(tets), bool)
        exposed[boundary_cells(tets)] = True
        drop = exposed & (q > 4)
        if not drop.any():
            break
        tets, q = tets[~drop], q[~drop]

    def on_boundary(f):
        # Surface triangles' centroids are within a sagitta of the torus; a pit or void
        # would bring an interior point (at least s/2 deep) into a boundary face.
        return np.abs(torus_distance(f)) < 0.1 * s

    volume = 2 * np.pi ** 2 * R * r ** 2
    return points, [(VTK_TETRA, tets)], dict(on_boundary=on_boundary, volume=volume, width=1.5 * s,
                                             volume_rtol=0.05)


def radius_ratio(points, tets):
    grid = make_grid(points, [(VTK_TETRA, tets)])
    mq = vtkMeshQuality()
    mq.SetInputData(grid)
    mq.SetTetQualityMeasureToRadiusRatio()
    mq.Update()
    return ns.vtk_to_numpy(mq.GetOutput().GetCellData().GetArray("Quality")).copy()


def boundary_cells(tets):
    """Indices of the tets with a face used once."""
    return face_pairs([(VTK_TETRA, tets)])[0][3]


