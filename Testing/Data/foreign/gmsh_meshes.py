# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The gmsh meshes: duct (tets, a wedge boundary layer, pyramids, a hex block) and
twobody (two touching bodies with duplicated interface points). Each gmsh session runs
in its own isolated child (gmsh_session.py; foreign_meshes.md says why)."""
import os
import pickle
import subprocess
import sys

import numpy as np

from .common import check, face_pairs
from .gmsh_session import COMB, DUCT, TWOBODY, comb_boxes, comb_mesh, duct_mesh, twobody_mesh  # noqa: F401 (names for the child)


def in_child(mesher, *args):
    """Run one gmsh session in a fresh interpreter and return its (points, blocks).
    At the large size gmsh 4.8's output depends on the process's heap layout (it breaks
    ties by address): the child is isolated (-I, a fixed environment, gmsh_session.py on
    stdin, no path in its arguments), so that its output depends on the arguments only,
    not on what ran before (--only), the checkout's path or the caller's environment. A
    child also keeps gmsh 4.8's extrudeBoundaryLayer alive, which aborts (an Eigen
    assertion) in every gmsh session of a process but the first."""
    sys.stdout.flush()
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "gmsh_session.py"), "rb") as f:
        source = f.read()
    run = subprocess.run([sys.executable, "-I", "-c", "import sys; exec(sys.stdin.read())",
                          "--gmsh-session", mesher.__name__] + [repr(a) for a in args],
                         input=source, stdout=subprocess.PIPE, env={"PATH": "/usr/bin:/bin", "LC_ALL": "C"})
    ok, result = (pickle.loads(run.stdout) if run.stdout else
                  (False, "gmsh died (exit status %d)" % run.returncode))
    check(ok, "%s in gmsh (%s)" % (result, mesher.__name__))
    return result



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




def make_comb(h):
    """comb: gmsh's tets in a comb (gmsh_session.COMB), strongly non-convex."""
    points, blocks = in_child(comb_mesh, h)
    boxes = [(np.array(lo), np.array(hi)) for lo, hi in comb_boxes()]

    def inside(p):
        return np.logical_or.reduce([np.all((p >= lo - 1e-9) & (p <= hi + 1e-9), 1) for lo, hi in boxes])

    def on_boundary(f):
        # A boundary face's centroid has a point just outside the comb along its normal.
        eps = 1e-4 * h
        return np.logical_or.reduce([~inside(f + s * eps * e) for e in np.eye(3) for s in (-1, 1)])

    volume = sum(np.prod(hi - lo) for lo, hi in boxes)
    return points, blocks, dict(on_boundary=on_boundary, volume=volume, width=1.5 * h)
