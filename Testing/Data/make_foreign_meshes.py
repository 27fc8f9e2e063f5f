#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Deterministic generator of test and benchmark meshes made by generators other than
make_demo_mesh.py (gmsh, VTK's own Delaunay, numpy and OpenFOAM), with point arrays and
no active scalars. The makers are the package foreign/ next to this file (one module per
kind); this is their entry point.

  duct      gmsh: channel around a cylinder; Delaunay tets in the bulk, an extruded
            boundary layer of wedges on the cylinder, a transfinite hex block downstream,
            joined to the tets by gmsh's pyramids
  delaunay  vtkDelaunay3D of a jittered point cloud in a torus (alpha, then the tets
            inside the torus; exposed slivers peeled)
  twobody   gmsh: a tilted hexahedral block and the tetrahedral air around it, meshed as
            two models, so the interface points are duplicated (the faces match)
  warped    a warped hexahedral block with one layer of flat (zero-thickness) hexahedra
  comb      gmsh: tets in a comb of 8 teeth on a base (a ray across the teeth crosses the
            boundary 16 times)
  polydual  OpenFOAM: polyDualMesh of a gmsh tet mesh (gmshToFoam) of a box around a
            sphere: polyhedra, read with vtkOpenFOAMReader (polyhedra kept)
  snappy    OpenFOAM: snappyHexMesh of the windAroundBuildings tutorial (hexahedra and
            polyhedra)

Without --only: duct, delaunay and twobody (the test meshes). Point arrays smooth, steep,
velocity (3 components), pressure; cell array cellvalue; no active scalars unless
--active names one. Run with Debian's /usr/bin/python3:

  /usr/bin/python3 make_foreign_meshes.py OUTDIR [--size small|medium|large] [--only NAME ...]
      [--active ARRAY] [--cells N]

Writes OUTDIR/NAME.vtu and prints one line per mesh. Exits 2 if gmsh's Python API
(python3-gmsh) is missing (or OpenFOAM, for polydual and snappy), 1 if a check fails.
See foreign_meshes.md.
"""
import argparse
import os
import sys
import time

import numpy as np
from vtkmodules.util import numpy_support as ns
from vtkmodules.vtkFiltersCore import vtkCellCenters

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foreign import blocks as blockmeshes, openfoam  # noqa: E402
from foreign.common import (NAMES, POINT_ARRAYS, CheckError, check, compact, conformity, face_tets,  # noqa: E402
                            fields, fields_at, make_grid, orient, read_back, untangle, vtk_volumes, write)
from foreign.delaunay import make_delaunay  # noqa: E402
from foreign.gmsh_meshes import interface, make_comb, make_duct, make_twobody  # noqa: E402
from foreign.gmsh_session import import_gmsh  # noqa: E402
from foreign.refine import refine  # noqa: E402

MESHES = ("duct", "delaunay", "twobody", "warped", "comb", "polydual", "snappy")
DEFAULT_MESHES = ("duct", "delaunay", "twobody")
GMSH_MESHES = ("duct", "twobody", "comb", "polydual")
OPENFOAM_MESHES = ("polydual", "snappy")

# Per size and mesh, the maker's size parameter: duct bulk size h, delaunay lattice
# spacing s, twobody air size h, warped cells along x, comb tet size h, polydual tet
# size h, snappy's refinement (0: the tutorial's). Calibrated for cell counts of about
# 30K / 125K / 1M per mesh for the first three (foreign_meshes.md has the others').
SIZES = {
    "small": {"duct": 0.068, "delaunay": 0.082, "twobody": 0.115, "warped": 32, "comb": 0.11,
              "polydual": 0.16, "snappy": 0},
    "medium": {"duct": 0.042, "delaunay": 0.053, "twobody": 0.072, "warped": 50, "comb": 0.045,
               "polydual": 0.05, "snappy": 0},
    "large": {"duct": 0.021, "delaunay": 0.0265, "twobody": 0.033, "warped": 96, "comb": 0.03,
              "polydual": 0.025, "snappy": 1},
    # The benchmark suite's duct of about 150K cells (bench_foreign.py).
    "bench": {"duct": 0.0395, "twobody": 0.072, "warped": 50, "comb": 0.045, "polydual": 0.035, "snappy": 0},
}
MAKERS = {"duct": make_duct, "delaunay": make_delaunay, "twobody": make_twobody,
          "warped": blockmeshes.make_warped, "comb": make_comb}


def add_fields(grid, pdata, cdata, active):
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


def cell_counts(grid):
    from vtkmodules.vtkCommonDataModel import vtkCellTypes

    types = ns.vtk_to_numpy(grid.GetCellTypesArray())
    return ", ".join("%s %d" % (vtkCellTypes.GetClassNameFromTypeId(int(t))[3:].lower(), np.sum(types == t))
                     for t in np.unique(types))


def build_polyhedral(name, param, outdir, active):
    """The OpenFOAM meshes: checked by volumes (every cell > 0, the total)."""
    t0 = time.time()
    grid, info = openfoam.MAKERS[name](param, outdir)
    t_gen = time.time() - t0
    # OpenFOAM's checkMesh is the check (vtkCellSizeFilter's polyhedron volumes are wrong
    # for non-convex cells: it overestimates polydual's total by 10 %).
    check(info["mesh_ok"], "checkMesh does not say 'Mesh OK' (%s/log.checkMesh)" % info["case"])
    total = info["foam_volume"]
    if info["volume"] is not None:
        check(abs(total / info["volume"] - 1) < info.get("volume_rtol", 0.01),
              "checkMesh's total volume %g, expected about %g" % (total, info["volume"]))
    vol = vtk_volumes(grid)
    points = ns.vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    cc = vtkCellCenters()
    cc.SetInputData(grid)
    cc.VertexCellsOff()
    cc.Update()
    centroids = ns.vtk_to_numpy(cc.GetOutput().GetPoints().GetData()).astype(np.float64)
    width = 1.5 * (total / grid.GetNumberOfCells()) ** (1 / 3)
    add_fields(grid, *fields_at(points, centroids, width), active)
    path = os.path.join(outdir, name + ".vtu")
    write(grid, path)
    read_back(path, grid, active)
    print("%s: %s; %d cells, %d points; checkMesh: Mesh OK, total volume %.4g%s (vtkCellSizeFilter: %.4g, "
          "min %.3g); OpenFOAM case %s%s; %.1f s (meshing %.1f s)" % (
              name, cell_counts(grid), grid.GetNumberOfCells(), grid.GetNumberOfPoints(), total,
              " of %.4g" % info["volume"] if info["volume"] else "", vol.sum(), vol.min(), info["case"],
              "; active scalars '%s'" % active if active else "", time.time() - t0, t_gen))
    sys.stdout.flush()


def build(name, size, outdir, active, param=None, refinements=0, filename=None):
    param = SIZES[size][name] if param is None else param
    if name in OPENFOAM_MESHES:
        return build_polyhedral(name, param, outdir, active)
    t0 = time.time()
    points, blocks, info = MAKERS[name](param)
    t_gen = time.time() - t0
    points, blocks = compact(points, blocks)
    # A flat layer (warped) has no volume: it is exempt from the orientation and volume
    # checks, not from conformity.
    flat = info.get("flat_block")
    solid = [b for k, b in enumerate(blocks) if k != flat]
    solid, mirrored, _ = orient(points, solid)
    if flat is not None:
        blocks = solid[:flat] + [blocks[flat]] + solid[flat:]
    else:
        points, solid, tangles = untangle(points, solid)
        blocks = solid
    if refinements:
        check(flat is None, "--refine: not for meshes with a flat layer")
        for _ in range(refinements):
            points, blocks = refine(points, blocks)
            blocks, _, _ = orient(points, blocks)
        solid = blocks
        info["width"] /= 2 ** refinements  # the steep layer stays about 3 cells wide
    worst = min(face_tets(points, t, c).min() for t, c in solid)
    check(worst > 0, "a cell with a face tet <= 0 after untangling")
    boundary = conformity(points, blocks, info["on_boundary"])
    grid = make_grid(points, blocks)
    vol = vtk_volumes(grid)
    nflat = len(blocks[flat][1]) if flat is not None else 0
    first_flat = sum(len(c) for _, c in blocks[:flat]) if flat is not None else 0
    keep = np.ones(len(vol), bool)
    keep[first_flat:first_flat + nflat] = False
    check(vol[keep].min() > 0, "vtkCellSizeFilter: %d cells with volume <= 0" % np.sum(vol[keep] <= 0))
    if nflat:
        # Zero up to vtkCellSizeFilter's triangulation of the layer's non-planar faces.
        check(np.abs(vol[~keep]).max() < 0.01 * np.median(vol[keep]), "the flat layer has volume")
    total = vol.sum()
    check(abs(total / info["volume"] - 1) < info.get("volume_rtol", 0.01),
          "total volume %g, expected about %g" % (total, info["volume"]))
    notes = []
    if flat is None and tangles[0]:
        notes.append("untangled %d overlapping gmsh tets by moving %d nodes (at most %.2g)" % tangles)
    if nflat:
        notes.append("%d flat hexahedra (zero thickness)" % nflat)
    if refinements:
        notes.append("refined uniformly %d time%s" % (refinements, "s" if refinements > 1 else ""))
    if "solid_blocks" in info:
        quads = [b for b in boundary if b.shape[1] == 4][0]
        matched, dup = interface(points, blocks, info["solid_blocks"], quads)
        notes.append("interface %d quads matched, %d points duplicated" % (matched, dup))
    add_fields(grid, *fields(points, blocks, info["width"]), active)
    path = os.path.join(outdir, (filename or name) + ".vtu")
    write(grid, path)
    read_back(path, grid, active)
    t_all = time.time() - t0
    counts = ", ".join("%s %d" % (NAMES[t], len(c)) for t, c in blocks)
    flips = ", ".join("%s %d" % kv for kv in mirrored.items() if kv[1])
    print("%s: %s; %d cells, %d points; vtkCellSizeFilter volumes > 0 (min %.3g, total %.4g of %.4g); "
          "min face tet / bbox^3 %.2g; %s%s%s; %.1f s (mesher %.1f s)" % (
              name, counts, grid.GetNumberOfCells(), grid.GetNumberOfPoints(), vol[keep].min(), total,
              info["volume"], worst, "mirrored " + flips if flips else "no cell mirrored",
              "; " + "; ".join(notes) if notes else "",
              "; active scalars '%s'" % active if active else "", t_all, t_gen))
    sys.stdout.flush()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--size", choices=sorted(SIZES), default="small")
    ap.add_argument("--only", nargs="+", choices=MESHES, metavar="NAME", help=" ".join(MESHES))
    ap.add_argument("--active", choices=POINT_ARRAYS, help="make this point array the active scalars")
    ap.add_argument("--param", type=float, help="the maker's size parameter instead of --size's (see SIZES)")
    ap.add_argument("--refine", type=int, default=0, metavar="K",
                    help="refine K times uniformly (x8 cells each; gmsh meshes and comb only)")
    ap.add_argument("--name", help="write OUTDIR/NAME.vtu (one mesh only)")
    args = ap.parse_args()
    names = [m for m in MESHES if (m in args.only if args.only else m in DEFAULT_MESHES)]
    if args.name and len(names) != 1:
        sys.stderr.write("make_foreign_meshes.py: --name needs exactly one mesh in --only\n")
        return 2
    missing = [m for m in names if m not in SIZES[args.size]]
    if missing:
        sys.stderr.write("make_foreign_meshes.py: no %s mesh at --size %s\n" % (", ".join(missing), args.size))
        return 2
    if any(m in GMSH_MESHES for m in names):
        import_gmsh()  # exits 2 before anything is written
    if any(m in OPENFOAM_MESHES for m in names) and not openfoam.have_openfoam():
        sys.stderr.write("make_foreign_meshes.py: OpenFOAM (%s and its tutorials) is missing\n" % openfoam.BASHRC)
        return 2
    os.makedirs(args.outdir, exist_ok=True)
    try:
        for name in names:
            build(name, args.size, args.outdir, args.active, args.param, args.refine, args.name)
    except CheckError as e:
        sys.stderr.write("make_foreign_meshes.py: check failed: %s\n" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
