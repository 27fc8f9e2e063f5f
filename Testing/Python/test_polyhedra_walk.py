# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Long walks through polyhedra of many faces: the OpenGL backend against the
reference backend (8-bit images, RMSE within 1/255 and no pixel off by more than
0.05), mean value scheme, presentation and still (every brick walked) presets.

The mesh: a box of N^3 cubes, each a polyhedron whose six faces are split into 3 x 3
quads (56 points, 54 faces); the points inside the faces are moved off the face
planes and the other points are jittered, so that the shared faces are not planar
(as in an OpenFOAM polyDualMesh). A ray crosses up to about 2N such cells, with some
5 mean value samples in each, and each sample loops over the cell's 56 points, 162
edges and 108 triangles.

Mesa's llvmpipe (the test display's OpenGL) ends every loop of a shader invocation
after one trip once the invocation has made 65535 loop trips in all: such a walk got
there part of the way through the mesh and from then on left cells by the wrong faces
and sampled them outside (presentation RMSE 0.078, max 0.235; still RMSE 0.047, max
0.184). The walk now hands the ray on to the next peel from the last cell it entered
(hvWalkFS.glsl LoopsSpent): on llvmpipe the convex mesh then takes more than one peel
per brick."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from hvtest import check, finish, grid_from

tmp = tempfile.mkdtemp(prefix="hv_polywalk_")
N = 12  # cubes per side
S = 3   # quads per cube face side


def split_cube_lattice():
    rng = np.random.default_rng(7)
    m = N * S  # a fine lattice, a point every 1/m; cube corners at multiples of S
    h = 1.0 / m
    ids = {}
    points = []

    def pid(key):
        if key not in ids:
            on = [c % S == 0 for c in key]
            x = np.array(key, float) * h
            if sum(on) == 1:
                # Inside a cube face: off its plane, so that the face is not planar.
                x[on.index(True)] += rng.uniform(-0.25, 0.25) * h
            else:
                x += rng.uniform(-0.12, 0.12, 3) * h
            for a in range(3):
                if key[a] in (0, m):
                    x[a] = key[a] * h  # flat box sides
            ids[key] = len(points)
            points.append(tuple(x))
        return ids[key]

    def quad(lo, axis, side, a, b):
        """Quad (a, b) of the cube face at lo[axis] + side, outward."""
        u, v = (axis + 1) % 3, (axis + 2) % 3
        loop = []
        for da, db in ((0, 0), (1, 0), (1, 1), (0, 1)):
            c = list(lo)
            c[axis] += side
            c[u] += a + da
            c[v] += b + db
            loop.append(pid(tuple(c)))
        # (u, v, axis) is right-handed: the loop runs counterclockwise seen from +axis.
        return loop if side else loop[::-1]

    cells = []
    for k in range(N):
        for j in range(N):
            for i in range(N):
                lo = (S * i, S * j, S * k)
                cells.append((42, [quad(lo, axis, side, a, b) for axis in range(3) for side in (0, S)
                                   for a in range(S) for b in range(S)]))
    field = [np.sin(3.1 * x) * np.cos(2.3 * y) + 0.6 * np.sin(2.7 * z + 1.3 * x) for x, y, z in points]
    return grid_from(points, cells, point_arrays={"T": field})


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float)[:, :3] / 255.0


mesh = os.path.join(tmp, "polyhedra.vtu")
w = vtkXMLUnstructuredGridWriter()
w.SetFileName(mesh)
w.SetInputData(split_cube_lattice())
w.Write()
camera = {"position": [2.9, -1.9, 2.4], "focal_point": [0.5, 0.5, 0.5], "view_up": [0, 0, 1],
          "view_angle": 30.0}
tf = {"colormap": [[0.0, 0.23, 0.3, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, 0.15]],
      "window": [-1.4, 1.4], "focus_opacity": 0.25, "context_opacity": 0.3, "boundary": "surface",
      "unit_distance": 1.0}
json.dump(camera, open(os.path.join(tmp, "camera.json"), "w"))
json.dump(tf, open(os.path.join(tmp, "tf.json"), "w"))


def render(out, *options):
    p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "T",
                        "--tf", os.path.join(tmp, "tf.json"), "--camera", os.path.join(tmp, "camera.json"),
                        "--size", "64", "64", "--doi", "none", "-o", out, "--stats", out + ".json",
                        *options], capture_output=True, text=True)
    return p.returncode, p.stderr


for quality, options in (("presentation", []), ("still", ["--structured-tolerance", "0"])):
    ref, gl = os.path.join(tmp, "ref.png"), os.path.join(tmp, "gl.png")
    c0, e0 = render(ref, "--quality", quality, "--backend", "reference")
    c1, e1 = render(gl, "--quality", quality, "--backend", "opengl", *options)
    what = "polyhedra of 54 faces, %s" % quality
    if c0 or c1:
        check(False, "%s renders (%s %s)" % (what, e0.strip(), e1.strip()))
        continue
    stats = json.load(open(gl + ".json"))
    d = load(gl) - load(ref)
    rmse, worst = float(np.sqrt((d ** 2).mean())), float(abs(d).max())
    check(rmse <= 1 / 255 and worst <= 0.05,
          "%s: OpenGL as the reference (RMSE %.5f, max %.3f, %d peels)"
          % (what, rmse, worst, stats["quality"]["peels"]))
    if "llvmpipe" in stats.get("renderer", ""):
        # One convex brick: one peel, unless the walk ran out of loop trips (the point of
        # this mesh; if it no longer does, the test no longer tests that).
        check(stats["bricks"]["walked"] >= 1 and stats["quality"]["peels"] > stats["bricks"]["walked"],
              "%s: the walk went on in a later peel on llvmpipe" % what)
finish()
