#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpora of the fuzz targets (corpus/TARGET/seed-*): valid small
meshes of every cell type in the byte format of hvFuzzMesh.h, and scene files. Run it
after a change of that format; regression inputs (corpus/TARGET/crash-*) are kept."""
import itertools
import json
import os
import sys

TYPE = {"tetra": 0, "voxel": 2, "hex": 3, "wedge": 5, "pyramid": 6, "penta": 7, "hexa": 8,
        "poly": 9, "triangle": 12}


def coord(v):
    """The byte of lattice value v in {-1, -0.75, ..., 2.75} (hvFuzzMesh.h Coordinate)."""
    i = round((v + 1.0) * 4.0)
    assert 0 <= i < 16
    return i


def mesh_bytes(points, cells, flags=0):
    out = [len(points), len(cells), flags]
    for p in points:
        out += [coord(x) for x in p]
    for cell in cells:
        kind, ids = cell[0], cell[1]
        out.append(TYPE[kind])
        out.append(len(ids) - 4 if kind == "poly" else 0)  # the type's own point count
        out += ids
        if kind == "poly":
            faces = cell[2]
            out.append(len(faces))
            for face in faces:
                out.append(len(face) - 3)
                out += [ids.index(g) for g in face]  # the cell's local points
    return bytes(out + [0, 0])  # no corruption


def grid(nx, ny, nz):
    pts = [(0.5 * i, 0.5 * j, 0.5 * k) for k in range(nz + 1) for j in range(ny + 1)
           for i in range(nx + 1)]
    pid = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    hexes = []
    for k, j, i in itertools.product(range(nz), range(ny), range(nx)):
        hexes.append([pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                      pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1),
                      pid(i, j + 1, k + 1)])
    return pts, hexes


def meshes():
    cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    yield "tetra", [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [("tetra", [0, 1, 2, 3])]
    yield "hex", cube, [("hex", list(range(8)))]
    yield "voxel", cube, [("voxel", [0, 1, 3, 2, 4, 5, 7, 6])]
    yield "mixed", cube + [(0.5, 0.5, 1.5)], [
        ("wedge", [0, 1, 2, 4, 5, 6]), ("tetra", [0, 2, 3, 7]), ("pyramid", [4, 5, 6, 7, 8])]
    poly_faces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    yield "polycube", cube, [("poly", list(range(8)), poly_faces)]
    octa = [(1, 0.5, 0.5), (0, 0.5, 0.5), (0.5, 1, 0.5), (0.5, 0, 0.5), (0.5, 0.5, 1), (0.5, 0.5, 0)]
    octa_faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5],
                  [0, 3, 5]]
    yield "octahedron", octa, [("poly", list(range(6)), octa_faces)]
    penta = [(1, 0.5, 0), (0.75, 1, 0), (0.25, 1, 0), (0, 0.5, 0), (0.5, 0, 0)]
    penta = penta + [(x, y, 1) for x, y, _ in penta]
    yield "pentaprism", penta, [("penta", list(range(10)))]
    hexa = [(1, 0.5, 0), (0.75, 1, 0), (0.25, 1, 0), (0, 0.5, 0), (0.25, 0, 0), (0.75, 0, 0)]
    hexa = hexa + [(x, y, 1) for x, y, _ in hexa]
    yield "hexprism", hexa, [("hexa", list(range(12)))]
    pts, hexes = grid(2, 2, 2)
    yield "grid222", pts, [("hex", h) for h in hexes]
    pts, hexes = grid(3, 2, 1)
    tets = []
    for h in hexes:  # six Kuhn tetrahedra per cube, around the 0-6 diagonal
        for a, b in [(1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)]:
            tets.append(("tetra", [h[0], h[a], h[b], h[6]]))
    yield "tets321", pts, tets
    yield "hex_and_triangle", cube, [("hex", list(range(8))), ("triangle", [0, 1, 2])]


def scenes():
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
    for name in ["demo_tf.json", "demo_camera.json", "warped_hex_tf.json",
                 "warped_hex_camera.json"]:
        with open(os.path.join(data, name), "rb") as f:
            yield name[:-5], f.read()
    yield "tf_opacity", json.dumps({"window": [0, 1], "opacity": [[0, 0], [0.5, 1], [1, 0.2]],
                                    "boundary": "surface", "background": [0.1, 0.2, 0.3],
                                    "optical_model": "iso"}).encode()
    yield "tf_brushes", json.dumps({"doi": {"combine": "and", "brushes": [
        {"array": "s", "range": [0.2, 0.4], "smooth": 0.1},
        {"array": "t", "range": [-1, 1], "not": True}]}, "unit_distance": 0.5}).encode()
    yield "doi_brushes", json.dumps({"brushes": [{"array": "s", "range": [0, 1]}]}).encode()
    yield "doi_array", b'"Temperature"'
    yield "camera_full", json.dumps({"position": [1, 2, 3], "focal_point": [0, 0, 0],
                                     "view_up": [0, 0, 1], "view_angle": 40,
                                     "size": [64, 48]}).encode()


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
    for name, pts, cells in meshes():
        data = mesh_bytes(pts, cells)
        with open(os.path.join(root, "MeshPreparation", "seed-" + name), "wb") as f:
            f.write(data)
        # Partition: limits first (cells 1 + b % 16, points 4 + b % 64, depth b % 16).
        with open(os.path.join(root, "Partition", "seed-" + name), "wb") as f:
            f.write(bytes([1, 8, 8]) + data)
    for name, text in scenes():
        with open(os.path.join(root, "SceneFiles", "seed-" + name), "wb") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
