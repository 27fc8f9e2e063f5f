# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""warped: a block of warped hexahedra (non-planar faces) with one layer of flat,
zero-thickness hexahedra across it, made with numpy (no mesher): the kind of mesh a
structured CFD code writes where a baffle or a collapsed block face leaves a layer of
cells without volume. Returns (points, blocks, info) as the other makers; the flat
layer is its own block (info["flat_block"]), exempt from the positive-volume checks."""
import numpy as np
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON

WARPED = dict(L=(2.0, 1.0, 0.8), flat_at=0.55)


def make_warped(nx):
    """nx cells along x (ny = nx * 5/8, nz = nx * 5/8 as the block's proportions), plus
    one flat layer at z = flat_at * Lz: about 0.39 nx^3 + 0.39 nx^2 cells."""
    d = WARPED
    ny = nz = max(2, int(round(nx * 0.625)))
    sx, sy, sz = (np.linspace(0.0, L, n + 1) for L, n in zip(d["L"], (nx, ny, nz)))
    # The flat layer: the z plane nearest flat_at, doubled (the copy has the same
    # coordinates, so the layer between the two has zero thickness).
    kf = int(np.argmin(np.abs(sz - d["flat_at"] * d["L"][2])))
    sz = np.concatenate([sz[:kf + 1], sz[kf:]])
    z, y, x = np.meshgrid(sz, sy, sx, indexing="ij")  # x fastest
    p = np.stack([x.ravel(), y.ravel(), z.ravel()], 1)
    # A smooth warp that keeps the outer faces planar where they are axis planes at x, y
    # (so the boundary check is simple) and bends the interior: sines vanishing there.
    u = p / np.array(d["L"])
    q = p.copy()
    q[:, 0] += 0.035 * np.sin(np.pi * u[:, 0]) * np.sin(2 * np.pi * u[:, 1]) * np.sin(1.5 * np.pi * u[:, 2] + 0.3)
    q[:, 1] += 0.03 * np.sin(np.pi * u[:, 1]) * np.sin(2.5 * np.pi * u[:, 0])
    q[:, 2] += 0.04 * np.sin(np.pi * u[:, 2]) * np.sin(1.7 * np.pi * u[:, 0] + 0.4) * np.cos(np.pi * u[:, 1])
    NX, NY = nx + 1, ny + 1

    def pid(i, j, k):
        return (k * NY + j) * NX + i

    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(len(sz) - 1), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()
    hexes = np.stack([pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k),
                      pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)], 1)
    flat = k == kf
    blocks = [(VTK_HEXAHEDRON, hexes[~flat]), (VTK_HEXAHEDRON, hexes[flat])]
    L = np.array(d["L"])
    # The warp moves the outer faces within them, except the z faces (which sines keep
    # at z = 0 and Lz): all six stay planes.

    def on_boundary(f):
        return np.any((np.abs(f) < 1e-9) | (np.abs(f - L) < 1e-9), 1)

    h = min(d["L"][0] / nx, d["L"][2] / nz)
    return q, blocks, dict(on_boundary=on_boundary, volume=float(np.prod(L)), width=1.5 * h, flat_block=1)
