# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Refinement interfaces of snappyHexMesh (split-hex polyhedra with hanging points
next to hexahedra) are interior faces, in both backends (8-bit images; the OpenGL
backend in one brick and in kD bricks).

The mesh: a block of 4^3 hexahedra whose corner octant (2^3 cells) is refined 2 x 2 x
2. Its coarse neighbours are VTK_POLYHEDRON cells as snappyHexMesh makes them: the
face towards the fine cells is split into the four fine faces, and the faces that
meet the fine cells along an edge only carry the hanging mid-edge point (the cells
along the octant's edges have no split face at all). Point ids are coarse points
first, then the refinement's, as refinement appends them. The points inside the
block are jittered by up to 0.1 cell (the snapped mesh's hanging points are off the
chords of their edges); those on the block's sides stay where they are.

With a constant field and transfer function the image depends on the block's outer
surface only, so each variant must render as the unrefined block (the same jittered
coarse points, hexahedra only): RMSE within 0.5/255 and no pixel off by more than
2.5/255 (rays that graze the block left out; measured: at most 1/255), with no "more
than two cells" warning. A variant with shuffled point ids gives other fans. Real
non-manifold input (an inner cell twice, as a hexahedron and as a polyhedron) is still
reported by both backends.

Before the fix, a face with a hanging point, fanned from an end of that point's edge,
had the triangle (edge end, hanging point, other end); the two faces of a cell along
that edge had it twice, in opposite orientations (a fold), and the face neighbours
across them once each: four cells, taken for a non-manifold face and made boundary.
Here the warning counted 12 triangles (6 with shuffled ids), and the boundary surface
showed the inner walls (53 pixels off, by up to 0.09; 8 by up to 0.016 with shuffled
ids); on the benchmark's snappy mesh 1,881 triangles were such folds."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from hvtest import camera_rays, check, finish, grid_from

tmp = tempfile.mkdtemp(prefix="hv_refine_")
N = 4            # coarse cells per side of the block
REFINED = 2      # the refined octant: coarse cells [0, REFINED)^3
M = 2 * N        # fine lattice: a point every 1 / M; coarse points at even indices
HEX = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def jitter(key):
    """A fixed offset per lattice point (the same in both meshes). None on the block's
    sides: there a hanging point moved along the side would make its coarse face
    non-convex, and a fan of a non-convex face overlaps itself (another matter)."""
    if min(key) == 0 or max(key) == M:
        return np.zeros(3)
    rng = np.random.default_rng(key[0] + (M + 1) * (key[1] + (M + 1) * key[2]))
    return rng.uniform(-0.1, 0.1, 3) * (2.0 / M)


def refined(c):
    return all(v < REFINED for v in c)


def used_fine_point(key):
    """Whether a fine-lattice point off the coarse lattice is a point of the mesh."""
    return all(v <= 2 * REFINED for v in key)


def block(refine, shuffle=False):
    ids, points, order = {}, [], []

    def pid(key):
        if key not in ids:
            ids[key] = len(points)
            points.append(tuple(np.array(key, float) / M + jitter(key)))
        return ids[key]

    # Coarse points first: refinement appends its points.
    for k in range(0, M + 1, 2):
        for j in range(0, M + 1, 2):
            for i in range(0, M + 1, 2):
                pid((i, j, k))
    cells = []
    coarse = [(i, j, k) for k in range(N) for j in range(N) for i in range(N)]
    for c in coarse:
        base = tuple(2 * v for v in c)
        if refine and refined(c):
            for f in [(a, b, d) for d in range(2) for b in range(2) for a in range(2)]:
                o = tuple(base[t] + f[t] for t in range(3))
                cells.append((12, [pid(tuple(o[t] + h[t] for t in range(3))) for h in HEX]))
            continue
        if not refine:
            cells.append((12, [pid(tuple(base[t] + 2 * h[t] for t in range(3))) for h in HEX]))
            continue
        faces, hanging = [], False
        for axis in range(3):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            for side in (0, 1):
                other = list(c)
                other[axis] += 1 if side else -1
                # Corners of the face, counterclockwise seen from outside.
                square = [(0, 0), (2, 0), (2, 2), (0, 2)]
                if not side:
                    square.reverse()

                def key(p, q):
                    k = list(base)
                    k[axis] += 2 * side
                    k[u] += p
                    k[v] += q
                    return tuple(k)

                if 0 <= min(other) and max(other) < N and refined(other):
                    # Split into the four fine faces across it.
                    for p0, q0 in [(0, 0), (1, 0), (1, 1), (0, 1)]:
                        quad = [(p0 + p // 2, q0 + q // 2) for p, q in square]
                        faces.append([pid(key(p, q)) for p, q in quad])
                    hanging = True
                    continue
                loop = []
                for n in range(4):
                    (p, q), (p1, q1) = square[n], square[(n + 1) % 4]
                    loop.append(pid(key(p, q)))
                    mid = key((p + p1) // 2, (q + q1) // 2)
                    if used_fine_point(mid):
                        loop.append(pid(mid))  # a hanging point on this edge
                        hanging = True
                faces.append(loop)
        if hanging:
            cells.append((42, faces))
        else:
            cells.append((12, [pid(tuple(base[t] + 2 * h[t] for t in range(3))) for h in HEX]))
    if refine:
        # Every fine point (ids: after the coarse ones, in the order first met).
        for key in [(i, j, k) for k in range(M + 1) for j in range(M + 1) for i in range(M + 1)]:
            if used_fine_point(key):
                pid(key)
    if shuffle:
        perm = np.random.default_rng(3).permutation(len(points))  # old id -> new id
        new_points = [None] * len(points)
        for old, new in enumerate(perm):
            new_points[new] = points[old]
        points = new_points
        cells = [(t, [[int(perm[i]) for i in f] for f in data] if t == 42 else [int(perm[i]) for i in data])
                 for t, data in cells]
    types = {}
    for t, _ in cells:
        types[t] = types.get(t, 0) + 1
    return grid_from(points, cells, point_arrays={"T": [1.0] * len(points)}), types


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


camera = {"position": [2.4, -1.7, 1.9], "focal_point": [0.5, 0.5, 0.5], "view_up": [0, 0, 1],
          "view_angle": 30.0}
json.dump(camera, open(os.path.join(tmp, "camera.json"), "w"))


SIZE = 128


def grazing():
    """Pixels whose ray crosses the block (the unit cube) along less than 1/50 of its
    side: at such a ray the kD bricks of two different meshes may differ by a brick
    seam (0.1 at one pixel on the block's far edge, before the fix and after), which
    is not the matter here."""
    eye, d = camera_rays(camera, SIZE, SIZE)
    with np.errstate(divide="ignore", invalid="ignore"):
        ta, tb = (0.0 - eye) / d, (1.0 - eye) / d
    t0 = np.minimum(ta, tb).max(axis=2)
    t1 = np.maximum(ta, tb).min(axis=2)
    return (t1 - t0 < 0.02) & (t1 > t0 - 0.02)


GRAZING = grazing().reshape(-1)


def render(mesh, boundary, out, *options):
    tf = {"colormap": [[0.0, 0.9, 0.6, 0.2], [1.0, 0.9, 0.6, 0.2]], "window": [0.0, 2.0],
          "focus_opacity": 0.8, "context_opacity": 0.8, "boundary": boundary, "unit_distance": 0.6}
    tf_path = os.path.join(tmp, "tf_%s.json" % boundary)
    json.dump(tf, open(tf_path, "w"))
    p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "T",
                        "--tf", tf_path, "--camera", os.path.join(tmp, "camera.json"),
                        "--size", str(SIZE), str(SIZE), "--doi", "none", "-o", out, *options],
                       capture_output=True, text=True)
    return p.returncode, p.stderr


plain_grid, _ = block(False)
plain = write(plain_grid, "plain")
variants = {}
for name, shuffle in (("refined octant", False), ("refined octant, shuffled ids", True)):
    grid, types = block(True, shuffle)
    print("%s: %s cells by VTK type" % (name, types))
    variants[name] = write(grid, name.replace(" ", "_").replace(",", ""))

for boundary in ("none", "surface"):
    for backend, options in (("reference", []), ("opengl", []), ("opengl", ["--bricks", "40"])):
        expected = os.path.join(tmp, "plain.png")
        c0, e0 = render(plain, boundary, expected, "--backend", backend, *options)
        for name, path in variants.items():
            what = "%s, boundary %s, %s %s" % (name, boundary, backend, " ".join(options))
            out = os.path.join(tmp, "refined.png")
            c1, e1 = render(path, boundary, out, "--backend", backend, *options)
            if c0 or c1:
                check(False, "%s renders (%s %s)" % (what, e0.strip(), e1.strip()))
                continue
            check("more than two cells" not in e1, "%s: no non-manifold faces reported (%s)" % (
                what, e1.strip().replace("\n", " ") or "no warning"))
            d = (load(out) - load(expected))[~GRAZING]
            rmse, worst = float(np.sqrt((d ** 2).mean())), float(abs(d).max())
            check(rmse <= 0.5 / 255 and worst <= 2.5 / 255,
                  "%s: as the unrefined block (RMSE %.5f, max %.3f, %d pixels off by more than 1/255)" % (
                      what, rmse, worst, int((abs(d).max(axis=1) > 1.5 / 255).sum())))

# Real non-manifold input is still reported: the unrefined block with one inner cell
# twice (its faces' triangles in three cells each), as a hexahedron and as a
# polyhedron over the same points.
points = [plain_grid.GetPoint(i) for i in range(plain_grid.GetNumberOfPoints())]
cells = []
for c in range(plain_grid.GetNumberOfCells()):
    cell = plain_grid.GetCell(c)
    cells.append((12, [cell.GetPointId(k) for k in range(8)]))
inner = cells[N * N + N + 1][1]  # the cell at (1, 1, 1)
faces = [[inner[v] for v in f] for f in
         ([0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2], [0, 3, 2, 1], [4, 5, 6, 7])]
ones = {"T": [1.0] * len(points)}
for name, extra in (("a hexahedron twice", (12, inner)), ("a polyhedron over a hexahedron", (42, faces))):
    path = write(grid_from(points, cells + [extra], point_arrays=ones), "nonmanifold")
    for backend in ("reference", "opengl"):
        code, err = render(path, "none", os.path.join(tmp, "nonmanifold.png"), "--backend", backend)
        check(code == 0 and "more than two cells" in err, "%s, %s: reported (%s)" % (
            name, backend, err.strip().replace("\n", " ")))
finish()
