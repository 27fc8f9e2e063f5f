# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The uniform refinement of the scale benchmark's meshes (Testing/Data/foreign/refine.py,
make_foreign_meshes.py --refine): on a conforming block of every linear cell type (a
hexahedron with a pyramid on one face and a wedge column on another), one and two
levels keep the volume (vtkCellSizeFilter, to 1e-12), give 8 children per cell (a
pyramid 6 pyramids and 4 tetrahedra), fold no cell, mirror no cell but the tetrahedra
of the octahedra and pyramids (which come either way round), stay conforming (every
inner face shared by two cells with opposite orientations, a face used once only on the
block's boundary), split each boundary face into four, and share the new nodes (V + E +
quadrilateral faces + hexahedra after one level)."""

import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Data"))
from foreign.common import CheckError, conformity, make_grid, orient, vtk_volumes  # noqa: E402
from foreign.refine import VTK_HEXAHEDRON, VTK_PYRAMID, VTK_TETRA, VTK_WEDGE, refine  # noqa: E402

failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


# A unit hexahedron (x in [0,1]) with a pyramid on its face x=1 (apex at x=1.6) and a
# column of two wedges next to the hexahedron (y in [1,2]), oriented as VTK wants them
# (common.orient) before refinement.
P = np.array([
    [0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1],  # 0-7 hex
    [1.6, 0.5, 0.5],  # 8 pyramid apex
    [0, 2, 0], [1, 2, 0], [0, 2, 1], [1, 2, 1],  # 9-12 wedge column's far side
], float)
blocks = [
    (VTK_HEXAHEDRON, np.array([[0, 1, 2, 3, 4, 5, 6, 7]])),
    (VTK_PYRAMID, np.array([[1, 2, 6, 5, 8]])),
    # the wedges: triangles (3, 2, 10) / (3, 10, 9) at z=0, lifted to z=1
    (VTK_WEDGE, np.array([[3, 2, 10, 7, 6, 12], [3, 10, 9, 7, 12, 11]])),
]
block_volume = 1.0 + 1.0 * 0.6 / 3 + 1.0
blocks, _, _ = orient(P, blocks)


def on_boundary(f):
    # Every face of this small block lies on its hull or on the pyramid's open sides.
    return np.ones(len(f), bool)


def counts(blocks):
    return {t: len(c) for t, c in blocks}


def boundary_faces(points, blocks):
    try:
        return sum(len(b) for b in conformity(points, blocks, on_boundary)), None
    except CheckError as e:
        return None, str(e)


base_faces, err = boundary_faces(P, blocks)
check(err is None, "the block conforms before refinement (%s)" % (err or "%d boundary faces" % base_faces))
points, cells = P, blocks
for level in (1, 2):
    before = counts(cells)
    points, cells = refine(points, cells)
    try:
        cells, mirrored, worst = orient(points, cells)
        folded = None
    except CheckError as e:
        folded, mirrored, worst = str(e), {}, 0.0
    check(folded is None, "level %d: no folded cell (%s)" % (level, folded or "smallest face tet %.3g" % worst))
    after = counts(cells)
    expect_tets = 8 * before.get(VTK_TETRA, 0) + 4 * before.get(VTK_PYRAMID, 0)
    check(after.get(VTK_TETRA, 0) == expect_tets and after[VTK_HEXAHEDRON] == 8 * before[VTK_HEXAHEDRON] and
          after[VTK_WEDGE] == 8 * before[VTK_WEDGE] and after[VTK_PYRAMID] == 6 * before[VTK_PYRAMID],
          "level %d: children per type %s from %s" % (level, after, before))
    mirrored_other = {k: v for k, v in mirrored.items() if k != "tetra" and v}
    check(not mirrored_other, "level %d: only tetrahedra come reversed (mirrored: %s)" % (level, mirrored))
    vol = vtk_volumes(make_grid(points, cells))
    check(vol.min() > 0 and abs(vol.sum() - block_volume) < 1e-12,
          "level %d: volumes > 0 (min %.3g), total %.15f of %.15f" % (level, vol.min(), vol.sum(), block_volume))
    faces, err = boundary_faces(points, cells)
    check(err is None and faces == base_faces * 4 ** level,
          "level %d: conforming, %s boundary faces (expected %d)" % (level, faces if err is None else err,
                                                                    base_faces * 4 ** level))
    if level == 1:
        # New nodes: one per edge, per quadrilateral face and per hexahedron, shared.
        edges = set()
        quads = set()
        from foreign.common import FACES

        for t, c in blocks:
            for face in FACES[t]:
                for row in c[:, face]:
                    for i in range(len(row)):
                        edges.add(tuple(sorted((row[i], row[(i + 1) % len(row)]))))
                    if len(row) == 4:
                        quads.add(tuple(sorted(row)))
        expected = len(P) + len(edges) + len(quads) + len(blocks[0][1])
        check(len(points) == expected, "level 1: %d points, expected %d (V %d + E %d + quads %d + hexahedra %d)"
              % (len(points), expected, len(P), len(edges), len(quads), len(blocks[0][1])))

sys.exit(1 if failures else 0)
