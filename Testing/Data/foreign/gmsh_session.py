# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The gmsh sessions (duct, twobody), self-contained: gmsh_meshes.in_child runs this
file's source in an isolated interpreter (python3 -I, the source on stdin), one
session per child, and reads the pickled (points, blocks) back. It imports nothing
of the package, so that the child's state depends on its arguments only."""
import ast
import os
import pickle
import sys

import numpy as np

VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID = 10, 12, 13, 14
# gmsh element type -> (VTK type, VTK node i = gmsh node GMSH_TO_VTK[i]). Tet, pyramid and
# hex orders are the same; the wedge's triangles are reversed (see FACES).
GMSH_TO_VTK = {4: (VTK_TETRA, [0, 1, 2, 3]), 7: (VTK_PYRAMID, [0, 1, 2, 3, 4]),
               6: (VTK_WEDGE, [0, 2, 1, 3, 5, 4]), 5: (VTK_HEXAHEDRON, list(range(8)))}


class CheckError(Exception):
    pass


def check(ok, message):
    if not ok:
        raise CheckError(message)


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




# The comb: a base slab and TEETH teeth across x; a ray along x through the teeth
# crosses the boundary 2 * TEETH times.
COMB = dict(L=3.0, base=0.25, H=1.0, D=1.0, teeth=8, width=0.2)


def comb_boxes():
    d = COMB
    pitch = d["L"] / d["teeth"]
    boxes = [((0.0, 0.0, 0.0), (d["L"], d["base"], d["D"]))]
    for i in range(d["teeth"]):
        x0 = (i + 0.5) * pitch - 0.5 * d["width"]
        boxes.append(((x0, d["base"], 0.0), (x0 + d["width"], d["H"], d["D"])))
    return boxes


def comb_mesh(h):
    gmsh = import_gmsh()
    gmsh_start(gmsh, "comb")
    try:
        occ = gmsh.model.occ
        tags = [occ.addBox(lo[0], lo[1], lo[2], hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2])
                for lo, hi in comb_boxes()]
        occ.fuse([(3, tags[0])], [(3, t) for t in tags[1:]])
        occ.synchronize()
        gmsh.option.setNumber("Mesh.CharacteristicLengthMin", h)
        gmsh.option.setNumber("Mesh.CharacteristicLengthMax", h)
        gmsh.model.mesh.generate(3)
        return gmsh_cells(gmsh)
    finally:
        gmsh.finalize()


if __name__ == "__main__" and sys.argv[1:2] == ["--gmsh-session"]:
    sys.exit(gmsh_session(sys.argv[2], *map(ast.literal_eval, sys.argv[3:])))
