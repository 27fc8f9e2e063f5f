#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Deterministic generator of HybridVolume's demo scene and test meshes.

A CFD-like channel x in [0,4], y in [0,1], z in [0,1] around a box obstacle, built
from a lattice of cubes (graded towards the floor z=0) that is split by region into
  0  boundary layer : 2 wedges per cube (thin cells, aspect down to 1e-2)
  1  tetra region   : 6 tets per cube (Kuhn / Freudenthal triangulation)
  2  transition     : 1 pyramid (base = top face, apex = cube centroid) + 10 tets
  3  hex region     : hexahedra
  4  polyhedra      : a few 2x1x1 hex pairs (10 quad faces) and one 6-face hex
Every split uses the global Kuhn diagonal (lower-lower to upper-upper corner of each
face), so neighbours always agree and the mesh is conforming by construction; the
script checks that anyway, and that every cell has positive volume, and exits 1
otherwise. Run with Debian's /usr/bin/python3 (it has ParaView 5.11's VTK 9.2):

  /usr/bin/python3 make_demo_mesh.py OUT.vtu [--resolution N] [--offset X Y Z] [--scale S]
"""
import argparse
import itertools
import os
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support as ns

# VTK's own face tables (vtkCell::GetFace), outward for a valid cell. Checked against
# vtkCellValidator: VTK's wedge wants its base (0,1,2) clockwise seen from the top
# (3,4,5), the opposite of gmsh's and of vtkWedge's own parametric coordinates.
FACES = {
    vtk.VTK_TETRA: [[0, 1, 3], [1, 2, 3], [2, 0, 3], [0, 2, 1]],
    vtk.VTK_PYRAMID: [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
    vtk.VTK_WEDGE: [[0, 1, 2], [3, 5, 4], [0, 3, 4, 1], [1, 4, 5, 2], [2, 5, 3, 0]],
    vtk.VTK_HEXAHEDRON: [[0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2],
                         [0, 3, 2, 1], [4, 5, 6, 7]],
}
NAMES = {vtk.VTK_TETRA: "tetra", vtk.VTK_PYRAMID: "pyramid", vtk.VTK_WEDGE: "wedge",
         vtk.VTK_HEXAHEDRON: "hexahedron"}

# Cube corners in VTK hexahedron order, as (a, b, c) offsets along (x, y, z); local
# index 8 is the cube centroid (transition layer only).
CORNER = np.array([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
                   (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1), (0.5, 0.5, 0.5)])


def oriented(tets):
    """Swap two nodes of every template tet whose signed volume in the unit cube is < 0."""
    flip = lambda t: np.linalg.det(CORNER[list(t[1:])] - CORNER[t[0]]) < 0
    return [(t[0], t[2], t[1], t[3]) if flip(t) else tuple(t) for t in tets]


def kuhn_tets():
    """The 6 tets of the cube along the paths (0,0,0) -> (1,1,1) that step one axis at a time."""
    index = {tuple(c): i for i, c in enumerate(CORNER[:8].astype(int))}
    tets = []
    for perm in itertools.permutations(range(3)):
        v, path = [0, 0, 0], [0]
        for axis in perm:
            v[axis] = 1
            path.append(index[tuple(v)])
        tets.append(path)
    return oriented(tets)


# Wedges split the cube along its Kuhn xy diagonal 0-2; base clockwise seen from the top.
WEDGES = [(0, 2, 1, 4, 6, 5), (0, 3, 2, 4, 7, 6)]
# Transition: the bottom and the 4 side faces split along their Kuhn diagonals (from
# the face's lower-lower to its upper-upper corner), each triangle coned to the centroid.
TRANSITION_TRIANGLES = [(0, 1, 2), (0, 2, 3),  # z = 0, diagonal 0-2
                        (0, 3, 7), (0, 7, 4),  # x = 0, diagonal 0-7
                        (1, 2, 6), (1, 6, 5),  # x = 1, diagonal 1-6
                        (0, 1, 5), (0, 5, 4),  # y = 0, diagonal 0-5
                        (3, 2, 6), (3, 6, 7)]  # y = 1, diagonal 3-6
TRANSITION_TETS = oriented([t + (8,) for t in TRANSITION_TRIANGLES])
PYRAMID = (4, 7, 6, 5, 8)  # base ccw seen from the apex below it


def grading(n, aspect):
    """z levels: geometric boundary layer (first cell = aspect * lateral spacing), then uniform."""
    ds = 1.0 / n
    nbl = max(2, round(n / 4))
    h0 = aspect * ds
    growth = (ds / h0) ** (1.0 / nbl)  # the next (first core) layer is about ds
    bl = np.concatenate([[0.0], np.cumsum(h0 * growth ** np.arange(nbl))])
    ncore = max(3, round((1.0 - bl[-1]) / ds))
    return np.concatenate([bl, np.linspace(bl[-1], 1.0, ncore + 1)[1:]]), nbl


def build(args):
    n = args.resolution
    nx, ny = 4 * n, n
    zl, nbl = grading(n, args.aspect)
    nz = len(zl) - 1
    nearest = lambda z: int(np.argmin(np.abs(zl - z)))
    kt = min(max(nearest(0.5), nbl + 1), nz - 2)  # transition layer index: tets below
    kobs = min(max(nearest(0.4), nbl + 1), kt)  # obstacle top level, at or below kt
    obs = (round(1.0 * n), round(1.5 * n), round(0.35 * n), n - round(0.35 * n), kobs)
    # The fields always see the obstacle's box, so --no-obstacle changes only the mesh.
    box = (np.array([4.0 * obs[0] / nx, 1.0 * obs[2] / ny, 0.0]),
           np.array([4.0 * obs[1] / nx, 1.0 * obs[3] / ny, zl[kobs]]))
    if args.no_obstacle:
        obs = (0, 0, 0, 0, 0)
    i0, i1, j0, j1, _ = obs

    # Lattice points and cubes, x fastest: point id(i, j, k) = (k * (ny + 1) + j) * (nx + 1) + i.
    K, J, I = [a.ravel() for a in np.meshgrid(np.arange(nz + 1), np.arange(ny + 1),
                                              np.arange(nx + 1), indexing="ij")]
    pts = np.column_stack([4.0 * I / nx, 1.0 * J / ny, zl[K]])
    ck, cj, ci = [a.ravel() for a in np.meshgrid(np.arange(nz), np.arange(ny),
                                                 np.arange(nx), indexing="ij")]
    keep = ~((ci >= i0) & (ci < i1) & (cj >= j0) & (cj < j1) & (ck < kobs))  # obstacle
    ci, cj, ck = ci[keep], cj[keep], ck[keep]
    off = CORNER[:8].astype(int)
    corners = ((ck[:, None] + off[:, 2]) * (ny + 1) + cj[:, None] + off[:, 1]) * (nx + 1) \
        + ci[:, None] + off[:, 0]
    cube_key = (ck * ny + cj) * nx + ci  # increasing: cube (i, j, k) is at searchsorted()

    # A few polyhedra in the hex region: 2x1x1 hex pairs along x, and one single hex.
    hexlayers = np.arange(kt + 1, nz)
    pairs = [(2 + m * ((nx - 6) // max(args.polyhedra, 1)), (3 * m + 1) % ny,
              hexlayers[m % len(hexlayers)]) for m in range(args.polyhedra)]
    single = [(nx - 2, ny // 2, nz - 1)] if args.polyhedra else []
    cube = lambda i, j, k: int(np.searchsorted(cube_key, (k * ny + j) * nx + i))
    poly_cubes = [[cube(i, j, k), cube(i + 1, j, k)] for i, j, k in pairs] \
        + [[cube(*s)] for s in single]
    in_poly = np.zeros(len(ci), bool)
    for qs in poly_cubes:
        if in_poly[qs].any():
            sys.exit("make_demo_mesh: --polyhedra too large for this --resolution (they overlap)")
        in_poly[qs] = True

    # Transition centroids are extra points after the lattice points.
    tr = np.nonzero(ck == kt)[0] if not args.all_tets else np.zeros(0, int)
    cid = len(pts) + np.arange(len(tr))
    pts = np.vstack([pts, pts[corners[tr]].mean(axis=1)])
    I, J, K = [np.concatenate([a, -np.ones(len(tr), int)]) for a in (I, J, K)]
    local = np.column_stack([corners[tr], cid])  # local ids 0..7 corners, 8 centroid

    groups = []  # (vtk type, region, connectivity (n, nv))

    def add(vtype, region, cubes_local, templates):
        conn = np.concatenate([cubes_local[:, list(t)] for t in templates])
        groups.append((vtype, region, conn))

    if args.all_tets:
        # Every cube in 6 Kuhn tetrahedra: conforming (the global diagonal), unlike a
        # tetrahedralization of the mixed cells cell by cell.
        add(vtk.VTK_TETRA, 1, corners, kuhn_tets())
    else:
        add(vtk.VTK_WEDGE, 0, corners[ck < nbl], WEDGES)
        add(vtk.VTK_TETRA, 1, corners[(ck >= nbl) & (ck < kt)], kuhn_tets())
        add(vtk.VTK_PYRAMID, 2, local, [PYRAMID])
        add(vtk.VTK_TETRA, 2, local, TRANSITION_TETS)
        add(vtk.VTK_HEXAHEDRON, 3, corners[(ck > kt) & ~in_poly], [tuple(range(8))])

    # Polyhedra as face streams, faces taken from the hexes' outward faces, minus the
    # internal face between the two hexes of a pair (x-max of the first = x-min of the next).
    hexf = FACES[vtk.VTK_HEXAHEDRON]
    polys = []
    for qs in poly_cubes:
        faces = []
        for m, q in enumerate(qs):
            for f, face in enumerate(hexf):
                if (f == 1 and m < len(qs) - 1) or (f == 0 and m > 0):
                    continue
                faces.append(corners[q, face])
        polys.append(faces)

    # Drop lattice points nobody uses (inside the obstacle) and renumber.
    used = np.zeros(len(pts), bool)
    for conn in [c for _, _, c in groups] + [corners[qs] for qs in poly_cubes]:
        used[conn] = True
    new = np.cumsum(used) - 1
    groups = [(t, r, new[c]) for t, r, c in groups]
    polys = [[new[f] for f in faces] for faces in polys]
    polyhex = [new[corners[qs]] for qs in poly_cubes]
    pts, I, J, K = pts[used], I[used], J[used], K[used]
    return dict(pts=pts, ijk=(I, J, K), dims=(nx, ny, nz), obs=obs, groups=groups,
                polys=polys, polyhex=polyhex, box=box, zl=zl, nbl=nbl, kt=kt)


def warp(m, twist):
    """Smooth warp, tangential on the channel walls (they stay planar), and a vertex
    checkerboard in z of +-twist of the local layer height above the transition layer,
    so that hex, pyramid-base and polyhedron quads get twisted (non-planar) by a known
    amount. (The thin wedges are left to the smooth warp: twisting a cell of aspect
    1e-2 by a fraction of its height is not what boundary-layer meshes look like.)"""
    p, (I, J, K), nz = m["pts"], m["ijk"], m["dims"][2]
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    pi = np.pi
    d = np.column_stack([
        0.05 * np.sin(pi * x / 2) * np.cos(pi * y) * np.sin(pi * z),
        0.03 * np.sin(pi * y) * np.sin(pi * x) * np.cos(pi * z),
        0.03 * np.sin(pi * z) * np.sin(pi * x / 2) * np.cos(2 * pi * y)])
    h = np.diff(m["zl"])
    inner = (K > m["kt"]) & (K < nz)  # centroids have K = -1
    k = K[inner]
    sign = np.where((I[inner] + J[inner] + k) % 2 == 0, 1.0, -1.0)
    d[inner, 2] += twist * sign * np.minimum(h[k - 1], h[k])
    m["pts"] = p + d


def fields(p, box):
    """Closed-form flow past the obstacle (smooth, not a Navier-Stokes solution): a thin
    floor boundary layer, a meandering hot wake behind the obstacle, upwash and a
    stagnation bump in front of it. Formulas in README.md; returns name -> array."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    (ax, ay, _), (bx, by, bz) = box
    xc, yc = 0.5 * (ax + bx), 0.5 * (ay + by)
    hx, hy, hz = max(0.5 * (bx - ax), 1e-3), max(0.5 * (by - ay), 1e-3), max(bz, 0.1)
    s = x - bx  # downstream of the obstacle's back face
    behind = 0.5 * (1 + np.tanh(s / 0.1))
    phase = 2 * np.pi * s / 0.8
    yw = yc + 0.1 * behind * np.sin(phase)  # wake centre line, meandering
    width = hy * np.sqrt(1 + (s / 0.6) ** 2)
    above = 0.5 * (1 - np.tanh((z - 1.1 * hz) / 0.08))
    wake = behind * np.exp(-((y - yw) / width) ** 2) * above * np.exp(-s / 3)
    front = np.exp(-((x - ax + 0.05) / 0.12) ** 2 - ((y - yc) / (1.5 * hy)) ** 2)
    u = np.tanh(z / 0.04) * (1 - 0.7 * wake)  # no-slip floor
    v = 0.3 * wake * np.cos(phase)
    w = 0.5 * front * (z / hz) * np.exp(-(z / hz) ** 2)
    speed = np.sqrt(u * u + v * v + w * w)
    pressure = 0.5 * (1 - speed ** 2) + 0.5 * front * np.exp(-(z / hz) ** 4)
    rbox = (((x - xc) / hx) ** 8 + ((y - yc) / hy) ** 8 + (z / hz) ** 8) ** 0.125 - 1
    temperature = (300 + 80 * np.exp(-(rbox / 0.3) ** 2) + 20 * np.exp(-z / 0.03)
                   + 110 * wake * np.exp(-s / 2.5))
    t = np.clip(wake / 0.5, 0, 1)
    return {"Pressure": pressure, "Temperature": temperature,
            "Velocity": np.column_stack([u, v, w]), "VelocityMagnitude": speed,
            "DOI": t * t * (3 - 2 * t)}


def fan_volumes(pts, conn, faces):
    """Per cell: the smallest and the sum of the signed volumes of the tets (cell
    centroid, face edge, face centroid) over its outward faces; a fan from the face
    centroid also covers non-planar quads. All > 0 means valid."""
    p = pts[conn]
    c = p.mean(axis=1)
    vmin, vsum = np.full(len(conn), np.inf), np.zeros(len(conn))
    for face in faces:
        q = p[:, face] - c[:, None]
        apex = q.mean(axis=1) if len(face) == 4 else q[:, 2]
        for e in range(len(face)) if len(face) == 4 else [0]:
            t = np.einsum("ij,ij->i", np.cross(q[:, e], q[:, (e + 1) % len(face)]), apex) / 6
            vmin, vsum = np.minimum(vmin, t), vsum + t
    return vmin, vsum, np.ptp(p, axis=1).max(axis=1) ** 3


def check(m, pts):
    """Exit 1 unless every cell has positive volume and every face is shared by exactly
    two cells (oppositely oriented) or lies on the channel walls / obstacle surface."""
    errors, tri, quad, vol = [], [], [], []
    for vtype, region, conn in m["groups"]:
        for face in FACES[vtype]:
            (tri if len(face) == 3 else quad).append(conn[:, face])
        vmin, vsum, scale = fan_volumes(pts, conn, FACES[vtype])
        bad = vmin <= 1e-7 * scale
        if bad.any():
            errors.append(f"{bad.sum()} inverted/degenerate {NAMES[vtype]} (region {region})")
        vol.append(vsum)
    # A polyhedron is checked as the hexes it was merged from (a fan from its own
    # centroid is degenerate: the centroid lies in the plane of its middle edges).
    for faces, hexes in zip(m["polys"], m["polyhex"]):
        quad += [f[None, :] for f in faces]
        vmin, vsum, scale = fan_volumes(pts, hexes, FACES[vtk.VTK_HEXAHEDRON])
        if (vmin <= 1e-7 * scale).any():
            errors.append("inverted/degenerate polyhedron")
        vol.append(vsum.sum(keepdims=True))

    (I, J, K), (nx, ny, nz), (i0, i1, j0, j1, ko) = m["ijk"], m["dims"], m["obs"]
    nopen = {}
    for kind, f in (("triangle", tri), ("quad", quad)):
        if not f:
            continue  # e.g. no quads: --all-tets
        f = np.vstack(f)
        key, inv, cnt = np.unique(np.sort(f, axis=1), axis=0, return_inverse=True,
                                  return_counts=True)
        inv = inv.ravel()
        if (cnt > 2).any():
            errors.append(f"{(cnt > 2).sum()} {kind} faces used by more than 2 cells")
        # Orientation: rotate the face to start at its smallest id; the two copies of an
        # interior face must run in opposite directions.
        r = np.arange(len(f))
        s = np.argmin(f, axis=1)
        k = f.shape[1]
        up = f[r, (s + 1) % k] < f[r, (s - 1) % k]
        ups = np.bincount(inv, weights=up, minlength=len(key))
        if (ups[cnt == 2] != 1).any():
            errors.append(f"{(ups[cnt == 2] != 1).sum()} interior {kind} faces with equal orientation")
        # A face used once must lie on a channel wall or on the obstacle's surface.
        fi, fj, fk = I[key], J[key], K[key]
        same = lambda a, v: (a == v).all(axis=1)
        inside = lambda a, lo, hi: ((a >= lo) & (a <= hi)).all(axis=1)
        wall = same(fi, 0) | same(fi, nx) | same(fj, 0) | same(fj, ny) | same(fk, 0) | same(fk, nz)
        ob = inside(fk, 0, ko) & ((same(fi, i0) | same(fi, i1)) & inside(fj, j0, j1)
                                  | (same(fj, j0) | same(fj, j1)) & inside(fi, i0, i1))
        ob |= same(fk, ko) & inside(fi, i0, i1) & inside(fj, j0, j1)
        if i0 == i1:
            ob[:] = False
        hanging = (cnt == 1) & ~(wall | ob)
        if hanging.any():
            errors.append(f"{hanging.sum()} {kind} faces used once away from the boundary "
                          "(non-conforming)")
        nopen[kind] = int((cnt == 1).sum())
    return errors, np.concatenate(vol), nopen


def to_vtk(pts, groups, polys):
    ug = vtk.vtkUnstructuredGrid()
    vp = vtk.vtkPoints()
    vp.SetData(ns.numpy_to_vtk(np.ascontiguousarray(pts, np.float64), deep=1))
    ug.SetPoints(vp)
    conn = np.concatenate([c.ravel() for _, _, c in groups]).astype(np.int64)
    sizes = np.concatenate([np.full(len(c), c.shape[1]) for _, _, c in groups])
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    types = np.concatenate([np.full(len(c), t, np.uint8) for t, _, c in groups])
    ca = vtk.vtkCellArray()
    ca.SetData(ns.numpy_to_vtkIdTypeArray(offsets, deep=1),
               ns.numpy_to_vtkIdTypeArray(conn, deep=1))
    ug.SetCells(ns.numpy_to_vtk(types, deep=1, array_type=vtk.VTK_UNSIGNED_CHAR), ca)
    for faces in polys:  # face stream: nFaces, n0, ids..., n1, ids...
        ids = vtk.vtkIdList()
        for v in [len(faces)] + [x for f in faces for x in [len(f)] + list(f)]:
            ids.InsertNextId(int(v))
        ug.InsertNextCell(vtk.VTK_POLYHEDRON, ids)
    return ug


def add_arrays(ug, point_arrays, cell_arrays):
    for data, arrays in ((ug.GetPointData(), point_arrays), (ug.GetCellData(), cell_arrays)):
        for name, a in arrays.items():
            va = ns.numpy_to_vtk(np.ascontiguousarray(a), deep=1)
            va.SetName(name)
            data.AddArray(va)
    ug.GetPointData().SetActiveScalars("Temperature")


def vtk_checks(m, vol, nopen):
    """VTK's own opinion, on the unscaled, untranslated mesh (the validator's tolerances
    are absolute): vtkDataSetSurfaceFilter must find our boundary faces, vtkCellSizeFilter
    positive volumes (all cells), vtkCellValidator no orientation errors. The
    validator is slow (~0.2 ms a cell), so it sees only non-tet cells (a tet's
    orientation is its signed volume, which check() computes exactly), at most 20000 of
    each type, evenly strided: it cross-checks conventions, check() is exhaustive."""
    errors, ug = [], to_vtk(m["pts"], m["groups"], m["polys"])
    sf = vtk.vtkDataSetSurfaceFilter()
    sf.SetInputData(ug)
    sf.Update()
    if sf.GetOutput().GetNumberOfCells() != nopen:
        errors.append(f"vtkDataSetSurfaceFilter: {sf.GetOutput().GetNumberOfCells()} boundary "
                      f"faces, we count {nopen}")
    cs = vtk.vtkCellSizeFilter()
    cs.SetInputData(ug)
    cs.ComputeVertexCountOff(), cs.ComputeLengthOff(), cs.ComputeAreaOff()
    cs.Update()
    v = ns.vtk_to_numpy(cs.GetOutput().GetCellData().GetArray("Volume"))
    if (v <= 0).any():
        errors.append(f"vtkCellSizeFilter: {(v <= 0).sum()} cells with volume <= 0")
    cv = vtk.vtkCellValidator()
    sample = [(t, r, c[::-(-len(c) // 20000)]) for t, r, c in m["groups"] if t != vtk.VTK_TETRA]
    if not sample and not m["polys"]:
        return errors, (f"  VTK: same boundary faces; vtkCellSizeFilter volumes all > 0, within "
                        f"{np.max(np.abs(v / vol - 1)):.2g} of ours; no non-tet cells to validate")
    cv.SetInputData(to_vtk(m["pts"], sample, m["polys"]))
    sys.stdout.flush()
    saved = os.dup(1)  # the validator prints every cell it flags to std::cout: mute it
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
        cv.Update()
    finally:
        os.dup2(saved, 1)
        os.close(saved)
    st = ns.vtk_to_numpy(cv.GetOutput().GetCellData().GetArray("ValidityState"))
    # Non-planar quads make VTK call a cell non-convex, and it reports the two nearly
    # coplanar quads on each side of a 2x1x1 polyhedron as intersecting faces; both
    # are expected. Anything else (orientation above all) is fatal.
    ok = np.full(len(st), vtk.vtkCellValidator.Nonconvex)
    ok[len(st) - len(m["polys"]):] |= vtk.vtkCellValidator.IntersectingFaces
    fatal = st & ~ok
    if fatal.any():
        errors.append(f"vtkCellValidator: {np.count_nonzero(fatal)} invalid cells, states "
                      f"{sorted(set(fatal[fatal != 0].tolist()))}")
    return errors, (f"  VTK: same boundary faces; vtkCellSizeFilter volumes all > 0, within {np.max(np.abs(v / vol - 1)):.2g} "
              f"of ours (they differ where faces are twisted); vtkCellValidator: {len(st)} "
              f"non-tet cells checked, {np.count_nonzero(st)} flagged, only as expected")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    arg = ap.add_argument
    arg("output", help="output .vtu")
    arg("--resolution", type=int, default=16, help="cubes per unit length (16: 74K cells; 40: 0.99M)")
    arg("--offset", type=float, nargs=3, default=[0.0, 0.0, 0.0], help="translate the points")
    arg("--scale", type=float, default=1.0, help="scale the points about the origin, before --offset")
    arg("--aspect", type=float, default=1e-2, help="first boundary-layer cell height / lateral spacing")
    arg("--twist", type=float, default=0.1, help="z checkerboard above the transition layer, in layer heights")
    arg("--polyhedra", type=int, default=6, help="number of 2x1x1 polyhedra (0: no polyhedra at all)")
    arg("--no-obstacle", action="store_true", help="plain channel (convex before the warp), same fields")
    arg("--all-tets", action="store_true",
        help="every cube in 6 tetrahedra (Kuhn, conforming), no other cell types, no polyhedra")
    arg("--no-vtk-check", action="store_true", help="skip the (slower) cross-checks with VTK's filters")
    args = ap.parse_args()
    if args.all_tets:
        args.polyhedra = 0
    if args.resolution < 4:
        ap.error("--resolution must be >= 4")

    t0 = time.time()
    m = build(args)
    warp(m, args.twist)
    f32 = lambda a: np.where(np.abs(a) < 1e-30, 0, a).astype(np.float32)  # no denormals
    # The fields live on the unscaled, untranslated mesh: --offset/--scale move only points.
    arrays = {k: f32(a) for k, a in fields(m["pts"], m["box"]).items()}
    pts = m["pts"] * args.scale + np.array(args.offset)
    region = np.concatenate([np.full(len(c), r) for _, r, c in m["groups"]] + [[4] * len(m["polys"])])
    cen = [m["pts"][c].mean(axis=1) for _, _, c in m["groups"]]
    cen += [m["pts"][np.unique(np.concatenate(f))].mean(axis=0)[None] for f in m["polys"]]
    cells = {"CellRegion": region.astype(np.int32),
             "CellTemperature": f32(fields(np.vstack(cen), m["box"])["Temperature"])}
    ug = to_vtk(pts, m["groups"], m["polys"])
    add_arrays(ug, arrays, cells)
    t1 = time.time()
    errors, vol, nopen = check(m, pts)
    t2 = time.time()
    if not args.no_vtk_check:
        vtk_errors, vtk_message = vtk_checks(m, vol / args.scale ** 3, sum(nopen.values()))
        errors += vtk_errors
    t3 = time.time()

    counts = {}
    for t, _, c in m["groups"]:
        counts[NAMES[t]] = counts.get(NAMES[t], 0) + len(c)
    counts["polyhedron"] = len(m["polys"])
    h = np.diff(m["zl"]) * args.scale
    rng = lambda a: f"[{a.min():.6g}, {a.max():.6g}]"
    print(f"{args.output}: {ug.GetNumberOfCells()} cells, {ug.GetNumberOfPoints()} points "
          "(lattice {}x{}x{}; wedge layers {}, transition layer {})".format(*m["dims"], m["nbl"], m["kt"]),
          "  cells: " + ", ".join(f"{k} {v}" for k, v in counts.items()),
          "  regions 0-4: " + ", ".join(str(np.count_nonzero(region == r)) for r in range(5)),
          "  bounds: " + " ".join(f"[{a:.9g}, {b:.9g}]" for a, b in zip(pts.min(0), pts.max(0))),
          f"  layer heights {h.min():.3g} .. {h.max():.3g}, lateral spacing "
          f"{args.scale / args.resolution:.3g}; cell volumes {rng(vol)}, total {vol.sum():.9g}",
          f"  boundary faces: {nopen['triangle']} triangles, {nopen.get('quad', 0)} quads", sep="\n")
    for name, a in list(arrays.items()) + list(cells.items()):
        print(f"  {name}: " + (rng(a) if a.ndim == 1 else " ".join(rng(c) for c in a.T)))
    if errors:
        print("FAILED:\n  " + "\n  ".join(errors), file=sys.stderr)
        return 1
    print(("" if args.no_vtk_check else vtk_message + "\n") + "  checks passed: positive "
          "volumes, conforming, consistently oriented faces, open faces only on the boundary")

    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(args.output)
    w.SetInputData(ug)
    # Inline base64 ("binary"), not appended: this VTK's XML reader with Debian's patched
    # expat (2.5.0+deb12u*, reparse deferral, VTK issue 19258) fails, depending on buffer
    # boundaries, on any <AppendedData> section, raw or base64.
    w.SetDataModeToBinary()
    w.SetCompressorTypeToZLib()
    w.SetHeaderTypeToUInt64()
    if not w.Write():
        print("FAILED: could not write " + args.output, file=sys.stderr)
        return 1
    print(f"  time: build {t1 - t0:.2f} s, checks {t2 - t1:.2f} s, VTK checks {t3 - t2:.2f} s, "
          f"write {time.time() - t3:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
