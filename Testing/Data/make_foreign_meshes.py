#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Deterministic generator of test and benchmark meshes made by generators other than
make_demo_mesh.py (gmsh and VTK's own Delaunay), with point arrays and no active scalars.

  duct      gmsh: channel around a cylinder; Delaunay tets in the bulk, an extruded
            boundary layer of wedges on the cylinder, a transfinite hex block downstream,
            joined to the tets by gmsh's pyramids
  delaunay  vtkDelaunay3D of a jittered point cloud in a torus (alpha, then the tets
            inside the torus; exposed slivers peeled)
  twobody   gmsh: a tilted hexahedral block and the tetrahedral air around it, meshed as
            two models, so the interface points are duplicated (the faces match)

Point arrays smooth, steep, velocity (3 components), pressure; cell array cellvalue;
no active scalars unless --active names one. Run with Debian's /usr/bin/python3:

  /usr/bin/python3 make_foreign_meshes.py OUTDIR [--size small|medium|large] [--only NAME ...]
      [--active ARRAY]

Writes OUTDIR/NAME.vtu and prints one line per mesh. Exits 2 if gmsh's Python API
(python3-gmsh) is missing, 1 if a check fails. See foreign_meshes.md.
"""
import argparse
import ast
import itertools
import os
import pickle
import subprocess
import sys
import time

import numpy as np
from vtkmodules.util import numpy_support as ns
from vtkmodules.vtkCommonCore import vtkObject, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE,
                                           vtkCellArray, vtkPolyData, vtkUnstructuredGrid)
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter, vtkMeshQuality
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

MESHES = ("duct", "delaunay", "twobody")
GMSH_MESHES = ("duct", "twobody")
POINT_ARRAYS = ("smooth", "steep", "velocity", "pressure")

# Per size: duct bulk size h, delaunay lattice spacing s, twobody air size h.
# Calibrated for cell counts of about 30K / 125K / 1M per mesh.
SIZES = {
    "small": {"duct": 0.068, "delaunay": 0.082, "twobody": 0.115},
    "medium": {"duct": 0.042, "delaunay": 0.053, "twobody": 0.072},
    "large": {"duct": 0.021, "delaunay": 0.0265, "twobody": 0.033},
}

# VTK's face tables (vtkCell::GetFace), outward for a valid cell; the wedge's base
# (0,1,2) is clockwise seen from its top, the opposite of gmsh (make_demo_mesh.py).
FACES = {
    VTK_TETRA: [[0, 1, 3], [1, 2, 3], [2, 0, 3], [0, 2, 1]],
    VTK_PYRAMID: [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
    VTK_WEDGE: [[0, 1, 2], [3, 5, 4], [0, 3, 4, 1], [1, 4, 5, 2], [2, 5, 3, 0]],
    VTK_HEXAHEDRON: [[0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2],
                     [0, 3, 2, 1], [4, 5, 6, 7]],
}
NAMES = {VTK_TETRA: "tetra", VTK_PYRAMID: "pyramid", VTK_WEDGE: "wedge", VTK_HEXAHEDRON: "hexahedron"}
# gmsh element type -> (VTK type, VTK node i = gmsh node GMSH_TO_VTK[i]). Tet, pyramid and
# hex orders are the same; the wedge's triangles are reversed (see FACES).
GMSH_TO_VTK = {4: (VTK_TETRA, [0, 1, 2, 3]), 7: (VTK_PYRAMID, [0, 1, 2, 3, 4]),
               6: (VTK_WEDGE, [0, 2, 1, 3, 5, 4]), 5: (VTK_HEXAHEDRON, list(range(8)))}
# The same cell with the other orientation (used only where a whole cell comes reversed).
MIRROR = {VTK_TETRA: [0, 2, 1, 3], VTK_PYRAMID: [0, 3, 2, 1, 4], VTK_WEDGE: [0, 2, 1, 3, 5, 4],
          VTK_HEXAHEDRON: [0, 3, 2, 1, 4, 7, 6, 5]}


class CheckError(Exception):
    pass


def check(ok, message):
    if not ok:
        raise CheckError(message)


# --- gmsh -----------------------------------------------------------------------------

def import_gmsh():
    try:
        import gmsh
    except (ImportError, OSError) as e:  # OSError: gmsh.py present, libgmsh missing
        sys.stderr.write("make_foreign_meshes.py: gmsh's Python API is missing (%s); install it with\n"
                         "  apt-get install -y --no-install-recommends python3-gmsh\n"
                         "or pass --only delaunay\n" % e)
        sys.exit(2)
    return gmsh


def gmsh_start(gmsh, name):
    # No user config files, quiet, one thread: gmsh's meshes depend on its thread count.
    gmsh.initialize([], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    for d in ("1D", "2D", "3D"):
        gmsh.option.setNumber("Mesh.MaxNumThreads" + d, 1)
    # gmsh 4.8's tet optimizer overlaps tets next to its pyramids (faces used by 4 cells).
    gmsh.option.setNumber("Mesh.Optimize", 0)
    gmsh.model.add(name)


def in_child(mesher, *args):
    """Run one gmsh session in a fresh interpreter and return its (points, blocks).
    At the large size gmsh 4.8's output depends on the process's heap layout (it breaks
    ties by address): the child is isolated (-I, a fixed environment, this source on
    stdin, no path in its arguments), so that its output depends on the arguments only,
    not on what ran before (--only), the checkout's path or the caller's environment. A
    child also keeps gmsh 4.8's extrudeBoundaryLayer alive, which aborts (an Eigen
    assertion) in every gmsh session of a process but the first."""
    sys.stdout.flush()
    with open(os.path.abspath(__file__), "rb") as f:
        source = f.read()
    run = subprocess.run([sys.executable, "-I", "-c", "import sys; exec(sys.stdin.read())",
                          "--gmsh-session", mesher.__name__] + [repr(a) for a in args],
                         input=source, stdout=subprocess.PIPE, env={"PATH": "/usr/bin:/bin", "LC_ALL": "C"})
    ok, result = (pickle.loads(run.stdout) if run.stdout else
                  (False, "gmsh died (exit status %d)" % run.returncode))
    check(ok, "%s in gmsh (%s)" % (result, mesher.__name__))
    return result


def gmsh_session(name, *args):
    """The child's side of in_child: the result, pickled, on the original stdout."""
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # anything gmsh prints goes to stderr
    code = 0
    try:
        result = (True, globals()[name](*args))
    except Exception as e:  # CheckError and gmsh's own errors
        result, code = (False, "%s: %s" % (type(e).__name__, e)), 1
    pickle.dump(result, out)
    out.close()
    return code


def gmsh_cells(gmsh):
    """Points and (VTK type, connectivity) blocks of the current model's 3D elements."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = np.full(int(tags.max()) + 1, -1, np.int64)
    index[tags.astype(np.int64)] = np.arange(len(tags))
    points = coords.reshape(-1, 3)
    blocks = []
    for etype, _, nodes in zip(*gmsh.model.mesh.getElements(3)):
        check(etype in GMSH_TO_VTK, "gmsh made elements of type %d (not linear 3D)" % etype)
        vtype, order = GMSH_TO_VTK[etype]
        conn = index[nodes.astype(np.int64)].reshape(-1, len(order))[:, order]
        blocks.append((vtype, conn))
    return points, blocks


def gmsh_box(g, lo, hi, lc):
    """Corner points P[i,j,k] and the 6 face curve loops of an axis box (shared lines)."""
    P = {(i, j, k): g.addPoint([lo[0], hi[0]][i], [lo[1], hi[1]][j], [lo[2], hi[2]][k], lc)
         for i in (0, 1) for j in (0, 1) for k in (0, 1)}
    return P, box_loops(g, P, {})


def box_loops(g, P, lines):
    def line(a, b):
        if (b, a) in lines:
            return -lines[b, a]
        if (a, b) not in lines:
            lines[a, b] = g.addLine(a, b)
        return lines[a, b]

    def loop(*c):
        return g.addCurveLoop([line(P[c[i]], P[c[(i + 1) % 4]]) for i in range(4)])

    return {"xlo": loop((0, 0, 0), (0, 1, 0), (0, 1, 1), (0, 0, 1)),
            "xhi": loop((1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)),
            "ylo": loop((0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)),
            "yhi": loop((0, 1, 0), (1, 1, 0), (1, 1, 1), (0, 1, 1)),
            "zlo": loop((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)),
            "zhi": loop((0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1))}, lines


def transfinite_box(gmsh, lines, P, counts):
    """Make the box's lines transfinite, counts[axis] nodes along each (unrotated) axis."""
    corner = {tag: key for key, tag in P.items()}
    for (a, b), tag in lines.items():
        axis = int(np.flatnonzero(np.subtract(corner[a], corner[b]))[0])
        gmsh.model.mesh.setTransfiniteCurve(tag, counts[axis])


DUCT = dict(Lt=2.0, Lh=1.0, H=1.0, W=0.6, cx=0.6, cy=0.5, R=0.15)


def duct_mesh(h):
    gmsh = import_gmsh()
    d = DUCT
    gmsh_start(gmsh, "duct")
    try:
        g = gmsh.model.geo
        # The cylinder wall: 4 arcs at z=0 extruded to z=W; finer than the bulk.
        c = g.addPoint(d["cx"], d["cy"], 0, h)
        ring = [g.addPoint(d["cx"] + d["R"] * np.cos(a), d["cy"] + d["R"] * np.sin(a), 0, 0.5 * h)
                for a in np.arange(4) * np.pi / 2]
        arcs = [g.addCircleArc(ring[i], c, ring[(i + 1) % 4]) for i in range(4)]
        gmsh.option.setNumber("Geometry.ExtrudeReturnLateralEntities", 1)
        wall = [e for e in g.extrude([(1, a) for a in arcs], 0, 0, d["W"]) if e[0] == 2]
        g.synchronize()
        # Boundary layer: the wall's triangles extruded along their normals into wedges
        # (recombine), first layer 0.12 h, growth 1.4.
        layers = 4 if h > 0.05 else 5 if h > 0.03 else 6
        heights = list(np.cumsum(0.12 * h * 1.4 ** np.arange(layers)))
        bl = g.extrudeBoundaryLayer(wall, [1] * layers, heights, True)
        g.synchronize()
        # Per wall surface: top, volume, then one lateral surface per boundary curve of
        # the wall surface, in its order: the arc at z=0, a seam, the arc at z=W, a seam.
        stride = len(bl) // len(wall)
        tops = [bl[i * stride] for i in range(len(wall))]
        lateral = [bl[i * stride + 2:i * stride + stride] for i in range(len(wall))]

        def curves(dimtag):
            return set(t for _, t in gmsh.model.getBoundary([dimtag], oriented=False))

        hole_lo = sorted(set().union(*[curves(t) & curves(l[0]) for t, l in zip(tops, lateral)]))
        hole_hi = sorted(set().union(*[curves(t) & curves(l[2]) for t, l in zip(tops, lateral)]))
        # Tet region x in [0, Lt] with the layer's outer surface as a hole; hex block
        # x in [Lt, Lt+Lh] behind it, sharing the face x=Lt (quads: gmsh adds pyramids).
        P, (loops, lines) = gmsh_box(g, (0, 0, 0), (d["Lt"], d["H"], d["W"]), h)
        S = {k: g.addPlaneSurface([loops[k]]) for k in ("xlo", "xhi", "ylo", "yhi")}
        S["zlo"] = g.addPlaneSurface([loops["zlo"], g.addCurveLoop(hole_lo)])
        S["zhi"] = g.addPlaneSurface([loops["zhi"], g.addCurveLoop(hole_hi)])
        g.addVolume([g.addSurfaceLoop(list(S.values()) + [t[1] for t in tops])])
        Q = {}
        for j in (0, 1):
            for k in (0, 1):
                Q[0, j, k] = P[1, j, k]
                Q[1, j, k] = g.addPoint(d["Lt"] + d["Lh"], [0, d["H"]][j], [0, d["W"]][k], h)
        face = set(Q[0, j, k] for j in (0, 1) for k in (0, 1))
        qloops, hex_lines = box_loops(g, Q, {key: v for key, v in lines.items() if set(key) <= face})
        SQ = {k: (S["xhi"] if k == "xlo" else g.addPlaneSurface([qloops[k]])) for k in qloops}
        vh = g.addVolume([g.addSurfaceLoop(list(SQ.values()))])
        g.synchronize()
        transfinite_box(gmsh, hex_lines, Q, [int(round(L / h)) + 1 for L in (d["Lh"], d["H"], d["W"])])
        for s in SQ.values():
            gmsh.model.mesh.setTransfiniteSurface(s)
            gmsh.model.mesh.setRecombine(2, s)
        gmsh.model.mesh.setTransfiniteVolume(vh)
        gmsh.model.mesh.generate(3)
        return gmsh_cells(gmsh)
    finally:
        gmsh.finalize()


def make_duct(h):
    d = DUCT
    points, blocks = in_child(duct_mesh, h)
    # gmsh extrudes the layer along averaged triangle normals, which lean a little out
    # of the walls z=0 and z=W at the cylinder's ends (about 1e-3 at h=0.068): put the
    # nodes of boundary faces that lie within h/10 of a wall back on it.
    points = points.copy()
    singles = [single for _, _, single, _ in face_pairs(blocks)]
    for wall in (0.0, d["W"]):
        for single in singles:
            near = np.all(np.abs(points[single][:, :, 2] - wall) < 0.1 * h, 1)
            points[np.unique(single[near]), 2] = wall

    def on_boundary(f):
        r = np.hypot(f[:, 0] - d["cx"], f[:, 1] - d["cy"])
        ends = ((0, d["Lt"] + d["Lh"]), (1, d["H"]), (2, d["W"]))
        walls = [np.abs(f[:, axis] - x) < 1e-9 for axis, hi in ends for x in (0.0, hi)]
        # Face centroids on the cylinder lie on chords, inside the circle by < 1.5 %.
        return np.logical_or.reduce(walls + [(r < d["R"] * (1 + 1e-9)) & (r > 0.985 * d["R"])])

    volume = (d["Lt"] + d["Lh"]) * d["H"] * d["W"] - np.pi * d["R"] ** 2 * d["W"]
    return points, blocks, dict(on_boundary=on_boundary, volume=volume, width=1.5 * h)


# --- VTK's Delaunay ----------------------------------------------------------------------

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


# --- two bodies ------------------------------------------------------------------------

TWOBODY = dict(lo=(0.0, 0.0, 0.0), hi=(2.0, 1.2, 1.0), centre=(1.0, 0.6, 0.5),
               half=(0.6, 0.3, 0.25), tilt_z=0.35, tilt_x=0.2)


def twobody_mesh(h, body):
    """One body in its own gmsh session: the tilted hex block ("solid") or the air around it."""
    gmsh = import_gmsh()
    d = TWOBODY
    c = d["centre"]
    # Block edges at h/2: the solid is finer than the air, as a meshed part would be.
    n = [max(2, int(round(2 * a / (0.5 * h)))) + 1 for a in d["half"]]
    gmsh_start(gmsh, body)
    try:
        g = gmsh.model.geo
        P, (loops, lines) = gmsh_box(g, np.subtract(c, d["half"]), np.add(c, d["half"]), h)
        faces = [g.addPlaneSurface([l]) for l in loops.values()]
        # Rotating the corners (about z, then about x) moves the lines and faces with them.
        corners = [(0, t) for t in P.values()]
        g.rotate(corners, c[0], c[1], c[2], 0, 0, 1, d["tilt_z"])
        g.rotate(corners, c[0], c[1], c[2], 1, 0, 0, d["tilt_x"])
        if body == "solid":
            vol = g.addVolume([g.addSurfaceLoop(faces)])
        else:
            _, (outer, _) = gmsh_box(g, d["lo"], d["hi"], h)
            g.addVolume([g.addSurfaceLoop([g.addPlaneSurface([l]) for l in outer.values()]),
                         g.addSurfaceLoop(faces)])
        g.synchronize()
        # The block's faces are transfinite quads in both sessions, made from the same
        # corners: the faces match, the points are the bodies' own.
        transfinite_box(gmsh, lines, P, n)
        for f in faces:
            gmsh.model.mesh.setTransfiniteSurface(f)
            gmsh.model.mesh.setRecombine(2, f)
        if body == "solid":
            gmsh.model.mesh.setTransfiniteVolume(vol)
        gmsh.model.mesh.generate(3)
        return gmsh_cells(gmsh)
    finally:
        gmsh.finalize()


def make_twobody(h):
    d = TWOBODY
    c = d["centre"]
    (ps, bs), (pa, ba) = [in_child(twobody_mesh, h, body) for body in ("solid", "air")]
    points = np.vstack([ps, pa])
    blocks = bs + [(t, conn + len(ps)) for t, conn in ba]

    def on_boundary(f):
        lo, hi = np.array(d["lo"]), np.array(d["hi"])
        outer = np.any((np.abs(f - lo) < 1e-9) | (np.abs(f - hi) < 1e-9), 1)
        # The block's faces, in the block's frame (inverse of the two rotations).
        q = f - c
        a, b = -d["tilt_x"], -d["tilt_z"]
        q = np.stack([q[:, 0], np.cos(a) * q[:, 1] - np.sin(a) * q[:, 2],
                      np.sin(a) * q[:, 1] + np.cos(a) * q[:, 2]], 1)
        q = np.stack([np.cos(b) * q[:, 0] - np.sin(b) * q[:, 1],
                      np.sin(b) * q[:, 0] + np.cos(b) * q[:, 1], q[:, 2]], 1)
        inner = np.any(np.abs(np.abs(q) - np.array(d["half"])) < 1e-9, 1)
        return outer | inner

    volume = np.prod(np.subtract(d["hi"], d["lo"]))
    return points, blocks, dict(on_boundary=on_boundary, volume=volume, width=1.5 * h, solid_blocks=len(bs))


# --- grid, fields, checks, output --------------------------------------------------------

def compact(points, blocks):
    """Drop the points no cell uses (gmsh's and Delaunay's leftovers)."""
    used = np.unique(np.concatenate([c.ravel() for _, c in blocks]))
    remap = np.full(len(points), -1, np.int64)
    remap[used] = np.arange(len(used))
    return points[used], [(t, remap[c]) for t, c in blocks]


def make_grid(points, blocks):
    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetData(ns.numpy_to_vtk(np.ascontiguousarray(points, np.float64), deep=1))
    grid.SetPoints(pts)
    sizes = np.concatenate([np.full(len(c), c.shape[1], np.int64) for _, c in blocks])
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    conn = np.concatenate([c.ravel() for _, c in blocks]).astype(np.int64)
    cells = vtkCellArray()
    cells.SetData(ns.numpy_to_vtkIdTypeArray(offsets, deep=1), ns.numpy_to_vtkIdTypeArray(conn, deep=1))
    types = np.concatenate([np.full(len(c), t, np.uint8) for t, c in blocks])
    grid.SetCells(ns.numpy_to_vtk(types, deep=1, array_type=vtkUnsignedCharArray().GetDataType()), cells)
    return grid


def face_tets(points, vtype, conn):
    """Per cell, for each outward face (VTK's tables) and face edge, the volume of the tet
    (edge, face centroid, cell centroid) over the cell's bbox size cubed: all > 0 for a
    valid cell, twisted quads included, all < 0 for a reversed one."""
    p = points[conn]
    cc = p.mean(1)
    vols = []
    for face in FACES[vtype]:
        f = p[:, face]
        fc = f.mean(1)
        for i in range(len(face)):
            a, b = f[:, i], f[:, (i + 1) % len(face)]
            vols.append(-np.einsum("ij,ij->i", np.cross(b - a, fc - a), cc - a) / 6)
    return np.stack(vols, 1) / (np.ptp(p, 1).max(1) ** 3)[:, None]


def orient(points, blocks):
    """Mirror the cells that come reversed (all face tets negative); fail on folded ones
    (mixed signs). Returns the blocks, the mirrored count per type and the smallest
    face tet over its cell's bbox^3."""
    out, mirrored, worst = [], {}, np.inf
    for vtype, conn in blocks:
        v = face_tets(points, vtype, conn)
        reversed_ = np.all(v < 0, 1)
        if reversed_.any():
            conn = conn.copy()
            conn[reversed_] = conn[reversed_][:, MIRROR[vtype]]
            v = face_tets(points, vtype, conn)
        bad = ~np.all(v > 0, 1)
        if bad.any():
            raise CheckError("%d folded %s cells (mixed face orientations), e.g. cell %d of them" % (
                bad.sum(), NAMES[vtype], np.flatnonzero(bad)[0]))
        mirrored[NAMES[vtype]] = int(reversed_.sum())
        worst = min(worst, v.min())
        out.append((vtype, conn))
    return out, mirrored, worst


def faces_of(blocks):
    """All faces (triangles, quads) with their cell index (in grid order)."""
    tri, quad = [], []
    first = 0
    for vtype, conn in blocks:
        ids = np.arange(first, first + len(conn))
        for face in FACES[vtype]:
            (tri if len(face) == 3 else quad).append((conn[:, face], ids))
        first += len(conn)
    return [(np.vstack([f for f, _ in group]), np.concatenate([i for _, i in group]))
            for group in (tri, quad) if group]


def face_pairs(blocks):
    """Per face size: (cells on both sides of each face used twice, whether the two
    orientations are opposite as they should be, faces used once, their cells). Fails on
    a face used by more than two cells."""
    out = []
    for faces, ids in faces_of(blocks):
        k = faces.shape[1]
        # Orientation: rotate the smallest id first; then second < last or not.
        rot = np.take_along_axis(faces, (np.argmin(faces, 1)[:, None] + np.arange(k)) % k, 1)
        flag = rot[:, 1] < rot[:, -1]
        # The sorted ids as one or two int64 keys (fast to sort; ids < 2M).
        s = np.sort(faces, 1).astype(np.int64)
        n = int(s.max()) + 1
        check(n < 2 ** 21, "too many points for the face keys")
        if k == 3:
            key = (s[:, 0] * n + s[:, 1]) * n + s[:, 2]
            order = np.argsort(key, kind="stable")
            key = key[order]
            start = np.concatenate([[True], key[1:] != key[:-1]])
        else:
            k1, k2 = s[:, 0] * n + s[:, 1], s[:, 2] * n + s[:, 3]
            order = np.lexsort((k2, k1))
            k1, k2 = k1[order], k2[order]
            start = np.concatenate([[True], (k1[1:] != k1[:-1]) | (k2[1:] != k2[:-1])])
        flag, faces, ids = flag[order], faces[order], ids[order]
        count = np.bincount(np.cumsum(start) - 1)
        check(count.max() <= 2, "a face is used by %d cells" % count.max())
        first = np.flatnonzero(start)
        pair = count == 2
        f2 = first[pair]
        out.append((np.stack([ids[f2], ids[f2 + 1]], 1), flag[f2] != flag[f2 + 1],
                    faces[first[~pair]], ids[first[~pair]]))
    return out


def conformity(points, blocks, on_boundary):
    """Each face is used at most twice, twice with opposite orientations; a face used
    once lies on the domain's boundary (so no quad meets two triangles). Returns the
    boundary faces (vertex ids) as one list per face size."""
    boundary = []
    for _, opposite, single, _ in face_pairs(blocks):
        check(opposite.all(), "%d interior faces with the same orientation on both sides" % np.sum(~opposite))
        off = ~on_boundary(points[single].mean(1))
        if off.any():
            raise CheckError("%d faces used once inside the domain (non-conforming), e.g. at %s" % (
                off.sum(), points[single[off][0]].mean(0)))
        boundary.append(single)
    return boundary


def untangle(points, blocks):
    """gmsh 4.8 makes every volume positive by reordering nodes (setAllVolumesPositive)
    while it builds its pyramids, so a tet that was inverted comes out with a positive
    volume, overlapping its neighbours: the faces it shares have the same orientation
    on both sides. Mirror those tets back (inverted, but consistent), then move free
    nodes (in tets only, not on a boundary face) to the centre of the largest ball in
    the kernel of their star, until every tet is positive. Returns points, blocks,
    (tets, nodes moved, largest move)."""
    pairs = face_pairs(blocks)
    types = np.concatenate([np.full(len(c), t) for t, c in blocks])
    bad = np.zeros(len(types), np.int64)
    good = np.zeros(len(types), np.int64)
    for cells, opposite, _, _ in pairs:
        np.add.at(bad, cells[~opposite].ravel(), 1)
        np.add.at(good, cells[opposite].ravel(), 1)
    if not bad.any():
        return points, blocks, (0, 0, 0.0)
    # An inverted tet shares more same-orientation faces than good ones.
    inverted = np.flatnonzero(bad > good)
    k = [t for t, _ in blocks].index(VTK_TETRA)
    first = sum(len(c) for _, c in blocks[:k])
    local = inverted - first
    check(np.all((local >= 0) & (local < len(blocks[k][1]))), "overlapping cells that are not tets")
    blocks = [(t, c.copy()) for t, c in blocks]
    tets = blocks[k][1]
    tets[local] = tets[local][:, MIRROR[VTK_TETRA]]
    for _, opposite, _, _ in face_pairs(blocks):
        check(opposite.all(), "overlapping cells that mirroring does not explain")

    free = np.ones(len(points), bool)
    for _, _, single, _ in pairs:
        free[single.ravel()] = False
    for t, c in blocks:
        if t != VTK_TETRA:
            free[c.ravel()] = False
    # The tets around each node (CSR).
    order = np.argsort(tets.ravel(), kind="stable")
    ptr = np.searchsorted(tets.ravel()[order], np.arange(len(points) + 1))
    points, start = points.copy(), points.copy()

    def heights(v):
        """Per tet around v: (gradient, offset) of v's signed height over its opposite face."""
        around = order[ptr[v]:ptr[v + 1]] // 4
        q = points[tets[around]]
        at = tets[around] == v

        def det(x):
            r = q.copy()
            r[at] = x
            return np.linalg.det(r[:, 1:] - r[:, :1])

        f0 = det(np.zeros(3))
        g = np.stack([det(e) - f0 for e in np.eye(3)], 1)
        norm = np.linalg.norm(g, axis=1)
        return around, g / norm[:, None], f0 / norm

    def centre(v):
        """Maximise t with g.x + f >= t over the star: the best of the LP's vertices."""
        _, g, f = heights(v)
        if len(f) < 4:
            return None, -np.inf
        rows = np.array(list(itertools.combinations(range(len(f)), 4)))
        A = np.concatenate([g[rows], -np.ones(rows.shape + (1,))], 2)
        ok = np.abs(np.linalg.det(A)) > 1e-12
        sol = np.linalg.solve(A[ok], -f[rows[ok]][..., None])[..., 0]
        x, t = sol[:, :3], sol[:, 3]
        feasible = np.all(x @ g.T + f >= t[:, None] - 1e-12, 1)
        if not feasible.any():
            return None, -np.inf
        best = np.argmax(np.where(feasible, t, -np.inf))
        return x[best], t[best]

    def volumes(ids):
        return np.linalg.det(points[tets[ids, 1:]] - points[tets[ids, :1]])

    def star(nodes):
        return np.unique(order[np.concatenate([np.arange(ptr[v], ptr[v + 1]) for v in nodes])] // 4)

    moved = set()
    negative = np.flatnonzero(volumes(slice(None)) <= 0)
    for attempt in range(20):
        if not len(negative):
            break
        # The negative tets' free nodes; where none of them can move alone, their free
        # neighbours make room first.
        nodes = np.unique(tets[negative])
        for candidates in (nodes, np.setdiff1d(np.unique(tets[star(nodes)]), nodes)):
            progress = False
            for v in candidates[free[candidates]]:
                _, g, f = heights(v)
                now = (g @ points[v] + f).min()
                x, t = centre(v)
                if t > now and (now <= 0 or candidates is not nodes):
                    points[v] = x
                    moved.add(int(v))
                    progress = True
            if progress:
                break
        around = star(nodes)
        negative = np.union1d(around[volumes(around) <= 0], negative[volumes(negative) <= 0])
    check(np.linalg.det(points[tets[:, 1:]] - points[tets[:, :1]]).min() > 0,
          "cannot untangle gmsh's overlapping tets")
    # Barely positive is not enough (the kernels can be thin): relax the moved nodes and
    # their free neighbours whose tets are poor (a face tet under 1e-3 of the bbox^3),
    # each to the centre of its star's kernel, a few times over.
    if moved:
        nodes = np.unique(tets[star(np.array(sorted(moved)))])
        for sweep in range(4):
            for v in nodes[free[nodes]]:
                around, g, f = heights(v)
                if face_tets(points, VTK_TETRA, tets[around]).min() >= 1e-3:
                    continue
                x, t = centre(v)
                if t > 1.01 * (g @ points[v] + f).min():
                    points[v] = x
                    moved.add(int(v))
    shift = np.linalg.norm(points - start, axis=1).max()
    return points, blocks, (len(inverted), len(moved), shift)


def vtk_volumes(grid):
    f = vtkCellSizeFilter()
    f.SetInputData(grid)
    f.ComputeVertexCountOff()
    f.ComputeLengthOff()
    f.ComputeAreaOff()
    f.ComputeVolumeOn()
    f.Update()
    return ns.vtk_to_numpy(f.GetOutput().GetCellData().GetArray("Volume"))


def interface(points, blocks, nsolid, boundary):
    """twobody: the solid's boundary faces all have an air face on them (same coordinates)
    and the bodies share no point. Returns (matched faces, duplicated points)."""
    solid = np.unique(np.concatenate([c.ravel() for _, c in blocks[:nsolid]]))
    air = np.unique(np.concatenate([c.ravel() for _, c in blocks[nsolid:]]))
    check(len(np.intersect1d(solid, air)) == 0, "the two bodies share points")
    # gmsh computes both copies from the same corners: they agree to rounding.
    grid = np.round(points * 1e9).astype(np.int64)

    def keys(faces):
        return set(tuple(sorted(map(tuple, f))) for f in grid[faces])

    in_solid = np.isin(boundary, solid).all(1)
    solid_faces, air_faces = keys(boundary[in_solid]), keys(boundary[~in_solid])
    check(solid_faces <= air_faces, "%d solid faces have no air face on them" % len(solid_faces - air_faces))
    on_air = set(map(tuple, grid[air]))
    surface = np.unique(boundary[in_solid])
    dup = sum(tuple(p) in on_air for p in grid[surface])
    check(dup == len(surface), "%d of the solid's surface points have no air twin" % (len(surface) - dup))
    return len(solid_faces), dup


def fields(points, blocks, width):
    """The point arrays and cellvalue, from closed forms over the bounding box."""
    lo, hi = points.min(0), points.max(0)

    def smooth(p):
        u = (p - lo) / (hi - lo)
        return (0.5 + 0.28 * np.sin(2.2 * np.pi * u[:, 0] + 0.7) * np.cos(1.3 * np.pi * u[:, 1] - 0.4)
                + 0.17 * np.sin(2.3 * np.pi * u[:, 2] + 0.9 * u[:, 0]))

    u = (points - lo) / (hi - lo)
    # A tilted plane through the centre, crossed in about 3 cells (width = 1.5 cells).
    normal = np.array([1.0, 0.35, 0.2]) / np.linalg.norm([1.0, 0.35, 0.2])
    dist = (points - 0.5 * (lo + hi)) @ normal
    pi = np.pi
    out = {
        "smooth": smooth(points),
        "steep": 0.5 * (1 + np.tanh(dist / width)),
        "velocity": np.stack([
            1 + 0.4 * np.sin(pi * u[:, 1]) * np.sin(pi * u[:, 2]) - 0.3 * np.cos(2 * pi * u[:, 0]),
            0.3 * np.sin(2 * pi * u[:, 0]) * np.cos(pi * u[:, 1]),
            0.2 * np.cos(1.5 * pi * u[:, 0] + 0.3) * np.sin(2 * pi * u[:, 1])], 1),
        "pressure": 1e5 + 2e3 * (0.6 * np.cos(2 * pi * u[:, 0] + 0.5) * np.sin(1.5 * pi * u[:, 1] + 0.2)
                                 + 0.4 * np.sin(2 * pi * u[:, 2] + 1.0) * np.cos(pi * u[:, 0])),
    }
    centroids = np.vstack([points[c].mean(1) for _, c in blocks])
    return out, {"cellvalue": smooth(centroids)}


def write(grid, path):
    # Inline binary, not appended: VTK 9.2's reader fails at random on appended data
    # with Debian 12's expat (Testing/Data/README.md).
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    w.SetDataModeToBinary()
    w.SetCompressorTypeToZLib()
    w.SetHeaderTypeToUInt64()
    check(w.Write() == 1, "cannot write %s" % path)


def read_back(path, grid, active):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    back = r.GetOutput()
    check(back.GetNumberOfCells() == grid.GetNumberOfCells() and
          back.GetNumberOfPoints() == grid.GetNumberOfPoints(), "%s reads back different" % path)
    scalars = back.GetPointData().GetScalars()
    if active is None:
        check(scalars is None, "%s has active point scalars '%s'" % (path, scalars and scalars.GetName()))
    else:
        check(scalars is not None and scalars.GetName() == active,
              "%s: active scalars are not '%s'" % (path, active))
    check(back.GetCellData().GetScalars() is None, "%s has active cell scalars" % path)
    for name in POINT_ARRAYS:
        check(back.GetPointData().GetArray(name) is not None, "%s lacks point array %s" % (path, name))
    check(back.GetCellData().GetArray("cellvalue") is not None, "%s lacks cellvalue" % path)


MAKERS = {"duct": make_duct, "delaunay": make_delaunay, "twobody": make_twobody}


def build(name, size, outdir, active):
    t0 = time.time()
    points, blocks, info = MAKERS[name](SIZES[size][name])
    t_gen = time.time() - t0
    points, blocks = compact(points, blocks)
    blocks, mirrored, _ = orient(points, blocks)
    points, blocks, tangles = untangle(points, blocks)
    worst = min(face_tets(points, t, c).min() for t, c in blocks)
    check(worst > 0, "a cell with a face tet <= 0 after untangling")
    boundary = conformity(points, blocks, info["on_boundary"])
    grid = make_grid(points, blocks)
    vol = vtk_volumes(grid)
    check(vol.min() > 0, "vtkCellSizeFilter: %d cells with volume <= 0" % np.sum(vol <= 0))
    total = vol.sum()
    check(abs(total / info["volume"] - 1) < info.get("volume_rtol", 0.01),
          "total volume %g, expected about %g" % (total, info["volume"]))
    notes = []
    if tangles[0]:
        notes.append("untangled %d overlapping gmsh tets by moving %d nodes (at most %.2g)" % tangles)
    if "solid_blocks" in info:
        quads = [b for b in boundary if b.shape[1] == 4][0]
        matched, dup = interface(points, blocks, info["solid_blocks"], quads)
        notes.append("interface %d quads matched, %d points duplicated" % (matched, dup))
    pdata, cdata = fields(points, blocks, info["width"])
    for arrays, attrs in ((pdata, grid.GetPointData()), (cdata, grid.GetCellData())):
        for key, values in arrays.items():
            values = np.asarray(values, np.float64)
            # No float32 denormals (steep's tails reach 1e-40 at the large size).
            values = np.where(np.abs(values) < 1e-30, 0.0, values)
            a = ns.numpy_to_vtk(np.ascontiguousarray(values, np.float32), deep=1)
            a.SetName(key)
            attrs.AddArray(a)
    # No active scalars unless asked: what the --array-by-name paths are tested on.
    grid.GetPointData().SetActiveScalars(active)
    grid.GetCellData().SetActiveScalars(None)
    path = os.path.join(outdir, name + ".vtu")
    write(grid, path)
    read_back(path, grid, active)
    t_all = time.time() - t0
    counts = ", ".join("%s %d" % (NAMES[t], len(c)) for t, c in blocks)
    flips = ", ".join("%s %d" % kv for kv in mirrored.items() if kv[1])
    print("%s: %s; %d cells, %d points; vtkCellSizeFilter volumes > 0 (min %.3g, total %.4g of %.4g); "
          "min face tet / bbox^3 %.2g; %s%s%s; %.1f s (mesher %.1f s)" % (
              name, counts, grid.GetNumberOfCells(), grid.GetNumberOfPoints(), vol.min(), total,
              info["volume"], worst, "mirrored " + flips if flips else "no cell mirrored",
              "; " + "; ".join(notes) if notes else "",
              "; active scalars '%s'" % active if active else "", t_all, t_gen))
    sys.stdout.flush()


def main():
    if sys.argv[1:2] == ["--gmsh-session"]:
        return gmsh_session(sys.argv[2], *map(ast.literal_eval, sys.argv[3:]))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--size", choices=sorted(SIZES), default="small")
    ap.add_argument("--only", nargs="+", choices=MESHES, metavar="NAME", help=" ".join(MESHES))
    ap.add_argument("--active", choices=POINT_ARRAYS, help="make this point array the active scalars")
    args = ap.parse_args()
    names = [m for m in MESHES if not args.only or m in args.only]
    if any(m in GMSH_MESHES for m in names):
        import_gmsh()  # exits 2 before anything is written
    os.makedirs(args.outdir, exist_ok=True)
    try:
        for name in names:
            build(name, args.size, args.outdir, args.active)
    except CheckError as e:
        sys.stderr.write("make_foreign_meshes.py: check failed: %s\n" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
