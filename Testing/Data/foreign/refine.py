# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Uniform refinement of a conforming linear mesh (make_foreign_meshes.py --refine): every
tetrahedron, hexahedron and wedge into 8 of its kind, every pyramid into 6 pyramids and
4 tetrahedra. It scales a gmsh mesh past what gmsh meshes in minutes here (the 6.7M-cell
duct of the scale issue) while keeping its mix of cell types and its grading.

A new node is the mean of a subset of its parent's corners (an edge's 2, a quadrilateral
face's 4, a hexahedron's 8), keyed by the sorted global ids of that subset, so two cells
that share an edge or a face share its new nodes and the result stays conforming."""
import numpy as np

# Child cells per parent type, each child a list of corner subsets of the parent (VTK's
# corner order). Corner children are the parent scaled by 1/2 about the corner, which keeps
# the orientation; the tetrahedra of a tet's inner octahedron and a pyramid's 4 tetrahedra
# come either way round, and common.orient mirrors the reversed ones afterwards.
E = lambda *c: tuple(c)  # noqa: E731

TET_CORNERS = [
    [E(0), E(0, 1), E(0, 2), E(0, 3)],
    [E(0, 1), E(1), E(1, 2), E(1, 3)],
    [E(0, 2), E(1, 2), E(2), E(2, 3)],
    [E(0, 3), E(1, 3), E(2, 3), E(3)],
]
# The inner octahedron, split along one of its three diagonals (the shortest, per cell):
# the diagonal and its ring of four midpoints in cyclic order.
TET_DIAGONALS = [
    ((E(0, 2), E(1, 3)), [E(0, 1), E(0, 3), E(2, 3), E(1, 2)]),
    ((E(0, 1), E(2, 3)), [E(0, 2), E(0, 3), E(1, 3), E(1, 2)]),
    ((E(0, 3), E(1, 2)), [E(0, 1), E(0, 2), E(2, 3), E(1, 3)]),
]


def _hex_children():
    corner = {(0, 0, 0): 0, (2, 0, 0): 1, (2, 2, 0): 2, (0, 2, 0): 3,
              (0, 0, 2): 4, (2, 0, 2): 5, (2, 2, 2): 6, (0, 2, 2): 7}
    order = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]

    def node(a, b, c):
        # The corners whose lattice coordinate agrees wherever the node's is not the middle.
        return tuple(sorted(v for k, v in corner.items()
                            if all(x == 1 or x == y for x, y in zip((a, b, c), k))))

    return [[node(i + di, j + dj, k + dk) for di, dj, dk in order]
            for k in (0, 1) for j in (0, 1) for i in (0, 1)]


def _wedge_children():
    tri = [[E(0), E(0, 1), E(0, 2)], [E(0, 1), E(1), E(1, 2)], [E(0, 2), E(1, 2), E(2)],
           [E(0, 1), E(1, 2), E(0, 2)]]

    def at(node, level):  # level 0 bottom, 1 middle, 2 top
        top = tuple(c + 3 for c in node)
        return node if level == 0 else top if level == 2 else tuple(sorted(node + top))

    return [[at(n, lv) for n in t] + [at(n, lv + 1) for n in t] for lv in (0, 1) for t in tri]


PYRAMID_PYRAMIDS = [
    [E(0), E(0, 1), E(0, 1, 2, 3), E(0, 3), E(0, 4)],
    [E(0, 1), E(1), E(1, 2), E(0, 1, 2, 3), E(1, 4)],
    [E(0, 1, 2, 3), E(1, 2), E(2), E(2, 3), E(2, 4)],
    [E(0, 3), E(0, 1, 2, 3), E(2, 3), E(3), E(3, 4)],
    [E(0, 4), E(1, 4), E(2, 4), E(3, 4), E(4)],
    # upside down: its base is the middle section, its apex the base's centre
    [E(0, 4), E(3, 4), E(2, 4), E(1, 4), E(0, 1, 2, 3)],
]
PYRAMID_TETS = [[E(a, b), E(0, 1, 2, 3), E(a, 4), E(b, 4)] for a, b in ((0, 1), (1, 2), (2, 3), (3, 0))]

VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID = 10, 12, 13, 14


class _Nodes:
    """New node ids by corner subset, deduplicated across all cells and types."""

    def __init__(self, npoints):
        self.npoints = npoints
        self.keys = {}  # subset size -> list of (sorted global ids) arrays

    def request(self, conn, subset):
        ids = np.sort(conn[:, list(subset)], axis=1) if len(subset) > 1 else conn[:, subset[0]]
        self.keys.setdefault(len(subset), []).append(ids)
        return len(subset), len(self.keys[len(subset)]) - 1

    def resolve(self, points):
        """Assigns ids (originals keep theirs) and returns the refined points."""
        self.ids, new_points, next_id = {}, [points], self.npoints
        for size, chunks in sorted(self.keys.items()):
            if size == 1:
                self.ids[size] = chunks
                continue
            stacked = np.vstack(chunks)
            unique, inverse = np.unique(stacked, axis=0, return_inverse=True)
            new_points.append(points[unique].mean(1))
            inverse = inverse.ravel() + next_id
            next_id += len(unique)
            bounds = np.cumsum([0] + [len(c) for c in chunks])
            self.ids[size] = [inverse[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
        return np.vstack(new_points)

    def lookup(self, handle):
        size, index = handle
        return self.ids[size][index]


def refine(points, blocks):
    """One level of refinement: (points, [(vtk type, connectivity)]) of the same form."""
    nodes = _Nodes(len(points))
    plans = []  # (child type, [node handles per child corner] per child, cell mask or None)
    for vtype, conn in blocks:
        conn = np.asarray(conn)
        if vtype == VTK_TETRA:
            children = [(VTK_TETRA, c, None) for c in TET_CORNERS]
            p = points[conn]
            lengths = [np.linalg.norm(p[:, a].mean(1) - p[:, b].mean(1), axis=1)
                       for (a, b), _ in TET_DIAGONALS]
            shortest = np.argmin(np.stack(lengths, 1), 1)
            for k, ((a, b), ring) in enumerate(TET_DIAGONALS):
                for i in range(4):
                    children.append((VTK_TETRA, [a, b, ring[i], ring[(i + 1) % 4]], shortest == k))
        elif vtype == VTK_HEXAHEDRON:
            children = [(VTK_HEXAHEDRON, c, None) for c in _hex_children()]
        elif vtype == VTK_WEDGE:
            children = [(VTK_WEDGE, c, None) for c in _wedge_children()]
        elif vtype == VTK_PYRAMID:
            children = ([(VTK_PYRAMID, c, None) for c in PYRAMID_PYRAMIDS]
                        + [(VTK_TETRA, c, None) for c in PYRAMID_TETS])
        else:
            raise ValueError("refine: no rule for VTK cell type %d" % vtype)
        for ctype, subsets, mask in children:
            sub = conn if mask is None else conn[mask]
            plans.append((ctype, [nodes.request(sub, s) for s in subsets]))
    refined = nodes.resolve(np.asarray(points, np.float64))
    out = {}
    for ctype, handles in plans:
        cells = np.stack([nodes.lookup(h) for h in handles], 1)
        out.setdefault(ctype, []).append(cells)
    blocks_out = []
    for ctype in (VTK_TETRA, VTK_PYRAMID, VTK_WEDGE, VTK_HEXAHEDRON):
        if ctype not in out:
            continue
        blocks_out.append((ctype, np.vstack(out[ctype])))
    return refined, blocks_out
