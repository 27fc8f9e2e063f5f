# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Cell shapes that CFD meshes have and the demo mesh lacks, with both backends
(8-bit images, surfaces and silhouettes; the OpenGL backend in one brick and in kD
bricks).

Flat cells: zero-thickness cells with their own point ids (a layer whose two sides
are separate points at the same positions) are part of the mesh, not a wall. Their
faces are matched to their neighbours by id, so a ray crosses them without a
boundary sample, and a zero-thickness layer on the mesh's floor leaves one floor.
Each such mesh renders as the same mesh without the layer: RMSE within 1/255 and no
pixel off by more than 0.05. Before, the layer's points were merged with the other
side's by position, which made its faces boundary: the images differed by up to 0.19
in one brick and 0.54 in bricks (an inner surface).

Non-convex polyhedra: L-shaped cells (three cubes) around a hexahedron. In bricks,
the OpenGL backend against the reference backend: RMSE within 1/255, no pixel off by
more than 0.05. Before, a hexahedron's boundary triangle whose three corners the L
holds (on three different faces) was taken for a face shared with it and dropped
from the boundary in bricks (RMSE 0.0097, max 0.125)."""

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

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
tmp = tempfile.mkdtemp(prefix="hv_flat_")
N = 5


def lattice(zs, wedges_below=None):
    """Hexahedra on an N x N x (len(zs)-1) lattice with heights zs; the layers whose
    index is in wedges_below are split into two wedges per cube instead."""
    xs = np.linspace(0.0, 1.0, N + 1)
    points = [(x, y, z) for z in zs for y in xs for x in xs]

    def idx(i, j, k):
        return i + (N + 1) * (j + (N + 1) * k)

    cells = []
    for k in range(len(zs) - 1):
        for j in range(N):
            for i in range(N):
                a, b, c, d = idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k)
                A, B, C, D = (idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1),
                              idx(i, j + 1, k + 1))
                if wedges_below and k in wedges_below:
                    cells += [(13, [a, c, b, A, C, B]), (13, [a, d, c, A, D, C])]
                else:
                    cells.append((12, [a, b, c, d, A, B, C, D]))
    field = [300.0 + 60.0 * x + 30.0 * np.sin(3.0 * y) + 20.0 * z for x, y, z in points]
    return grid_from(points, cells, point_arrays={"T": field})


def write(grid, name):
    path = os.path.join(tmp, name + ".vtu")
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    w.Write()
    return path


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float)[:, :3] / 255.0


def match(what, image, expected):
    """The bound of this file: RMSE within 1/255 and no pixel off by more than 0.05."""
    d = load(image) - load(expected)
    rmse, worst = float(np.sqrt((d ** 2).mean())), float(abs(d).max())
    check(rmse <= 1 / 255 and worst <= 0.05, "%s (RMSE %.5f, max %.3f)" % (what, rmse, worst))


camera = {"position": [2.6, -2.0, 1.9], "focal_point": [0.5, 0.5, 0.45], "view_up": [0, 0, 1],
          "view_angle": 30.0}
json.dump(camera, open(os.path.join(tmp, "camera.json"), "w"))


def render(mesh, boundary, out, *options):
    tf = {"colormap": [[0.0, 0.23, 0.3, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, 0.15]],
          "window": [300.0, 380.0], "focus_opacity": 0.8, "context_opacity": 0.3,
          "boundary": boundary, "unit_distance": 0.5}
    tf_path = os.path.join(tmp, "tf_%s.json" % boundary)
    json.dump(tf, open(tf_path, "w"))
    p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "T",
                        "--tf", tf_path, "--camera", os.path.join(tmp, "camera.json"),
                        "--size", "96", "96", "--doi", "none", "-o", out, *options],
                       capture_output=True, text=True)
    return p.returncode, p.stderr


heights = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
meshes = {
    # The layer between z = 0.4 and a second copy of z = 0.4.
    "inner zero-thickness layer": (lattice(heights[:3] + [0.4] + heights[3:]), lattice(heights)),
    # Zero-thickness wedges under the floor.
    "zero-thickness wedges on the floor": (lattice([0.0] + heights, wedges_below={0}),
                                           lattice(heights)),
}
for name, (flat, plain) in meshes.items():
    flat_path, plain_path = write(flat, "flat"), write(plain, "plain")
    for boundary in ("surface", "silhouette"):
        for backend, options in (("reference", []), ("opengl", []),
                                 ("opengl", ["--bricks", "60"])):
            what = "%s, %s, %s %s" % (name, boundary, backend, " ".join(options))
            a, b = os.path.join(tmp, "a.png"), os.path.join(tmp, "b.png")
            c1, e1 = render(flat_path, boundary, a, "--backend", backend, *options)
            c2, e2 = render(plain_path, boundary, b, "--backend", backend, *options)
            if c1 or c2:
                check(False, "%s renders (%s %s)" % (what, e1.strip(), e2.strip()))
                continue
            match(what + ": as without the layer", a, b)
            check("more than two cells" not in e1, "%s: no non-manifold faces reported" % what)

# Non-convex polyhedra: blocks of 2 x 2 cubes (one high), three merged into an L
# (its outer faces: squares), the fourth a hexahedron; the notch turns from block to
# block.
HEX_FACES = [[0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2], [0, 3, 2, 1], [4, 5, 6, 7]]


def l_blocks(blocks):
    n = 2 * blocks
    xs = np.linspace(0.0, 2.0, n + 1)
    zs = np.linspace(0.0, 1.0, blocks + 1)
    points = [(x, y, z) for z in zs for y in xs for x in xs]

    def cube(i, j, k):
        def idx(a, b, c):
            return a + (n + 1) * (b + (n + 1) * c)
        return [idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]

    cells = []
    for k in range(blocks):
        for bj in range(blocks):
            for bi in range(blocks):
                cubes = [(2 * bi + a, 2 * bj + b, k) for b in range(2) for a in range(2)]
                notch = cubes[(bi + 2 * bj + k) % 4]
                faces = {}
                for c in cubes:
                    if c != notch:
                        ids = cube(*c)
                        for f in HEX_FACES:
                            loop = [ids[v] for v in f]
                            faces.setdefault(frozenset(loop), []).append(loop)
                cells.append((42, [v[0] for v in faces.values() if len(v) == 1]))
                cells.append((12, cube(*notch)))
    field = [300.0 + 30.0 * x + 25.0 * np.sin(3.0 * y) + 20.0 * z for x, y, z in points]
    return grid_from(points, cells, point_arrays={"T": field})


l_path = write(l_blocks(3), "l_blocks")
for boundary in ("surface", "silhouette"):
    ref = os.path.join(tmp, "ref.png")
    c0, e0 = render(l_path, boundary, ref, "--backend", "reference")
    for options in ([], ["--bricks", "10"], ["--bricks", "40"]):
        what = "L-shaped polyhedra, %s, opengl %s" % (boundary, " ".join(options))
        out = os.path.join(tmp, "gl.png")
        c1, e1 = render(l_path, boundary, out, "--backend", "opengl", *options)
        if c0 or c1:
            check(False, "%s renders (%s %s)" % (what, e0.strip(), e1.strip()))
            continue
        match(what + ": as the reference", out, ref)
finish()
