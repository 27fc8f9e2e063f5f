# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Meshes from a real solver's mesh tools, OpenFOAM v1912 (Debian's openfoam package:
`source /usr/share/openfoam/etc/bashrc`), read back with vtkOpenFOAMReader with
DecomposePolyhedra off, so that the cells stay VTK_POLYHEDRON:

  polydual  gmsh's tets of a box around a sphere (gmshToFoam), then polyDualMesh: one
            polyhedron per point of the tet mesh (faces from the tets' edges)
  snappy    the tutorial incompressible/simpleFoam/windAroundBuildings:
            surfaceFeatureExtract, blockMesh, snappyHexMesh -overwrite (hexahedra and the
            polyhedra snappy leaves where it refines and snaps); the solver is not run

The case folders stay in OUTDIR/openfoam/ (a rerun with the same parameter reuses the
mesh; the logs are there too). Each maker returns the internal mesh as a
vtkUnstructuredGrid without arrays, and the info the checks need."""
import gzip
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util import numpy_support as ns
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

from .common import CheckError, check

BASHRC = "/usr/share/openfoam/etc/bashrc"
TUTORIALS = "/usr/share/doc/openfoam-examples/examples"
CAVITY = os.path.join(TUTORIALS, "incompressible/icoFoam/cavity/cavity")
WIND = os.path.join(TUTORIALS, "incompressible/simpleFoam/windAroundBuildings")
POLYDUAL = dict(lo=(0.0, 0.0, 0.0), hi=(2.0, 1.0, 1.0), centre=(0.8, 0.5, 0.5), radius=0.3, feature_angle=75)


def have_openfoam():
    return os.path.exists(BASHRC) and os.path.isdir(TUTORIALS)


def foam(case, *commands):
    """Runs OpenFOAM commands in the case folder, one log per command; fails on the
    first that fails."""
    for cmd in commands:
        log = os.path.join(case, "log." + cmd.split()[0])
        run = subprocess.run(["bash", "-c", "source %s >/dev/null 2>&1; cd '%s' && %s > '%s' 2>&1"
                              % (BASHRC, case, cmd, log)])
        if run.returncode != 0:
            with open(log, errors="replace") as f:
                tail = f.read()[-600:]
            raise CheckError("OpenFOAM '%s' failed in %s: %s" % (cmd, case, tail.strip().replace("\n", " | ")))


def read_case(case):
    """The internal mesh of the case's latest time (or constant/polyMesh), polyhedra kept."""
    from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader

    marker = os.path.join(case, "case.foam")
    open(marker, "w").close()
    r = vtkOpenFOAMReader()
    r.SetFileName(marker)
    r.DecomposePolyhedraOff()
    r.CreateCellToPointOff()
    r.ReadZonesOff()
    r.UpdateInformation()
    for i in range(r.GetNumberOfPatchArrays()):
        name = r.GetPatchArrayName(i)
        r.SetPatchArrayStatus(name, 1 if name == "internalMesh" else 0)
    r.Update()
    out = r.GetOutput()
    block = out.GetBlock(0)
    check(isinstance(block, vtkUnstructuredGrid) and block.GetNumberOfCells() > 0,
          "vtkOpenFOAMReader read no internal mesh from %s" % case)
    grid = vtkUnstructuredGrid()
    grid.ShallowCopy(block)
    for data in (grid.GetPointData(), grid.GetCellData()):
        while data.GetNumberOfArrays():
            data.RemoveArray(0)
    return grid


def tet_mesh_msh(path, h):
    """gmsh (in a child, one session): tets of the box minus the sphere, as an MSH 2.2
    file for gmshToFoam, with physical groups walls (the box), sphere and fluid."""
    d = POLYDUAL
    code = """
import gmsh, sys
gmsh.initialize([], readConfigFiles=False)
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("General.NumThreads", 1)
gmsh.option.setNumber("Mesh.MaxNumThreads3D", 1)
gmsh.model.add("polydual")
occ = gmsh.model.occ
lo, hi, c, r, h = %r, %r, %r, %r, %r
box = occ.addBox(lo[0], lo[1], lo[2], hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2])
ball = occ.addSphere(c[0], c[1], c[2], r)
vol = occ.cut([(3, box)], [(3, ball)])[0]
occ.synchronize()
surfs = [t for _, t in gmsh.model.getBoundary(vol, oriented=False)]
def is_sphere(s):
    b = gmsh.model.getBoundingBox(2, s)
    return b[3] - b[0] < 2 * r + 1e-6 and b[0] > lo[0] + 1e-6
gmsh.model.addPhysicalGroup(2, [s for s in surfs if not is_sphere(s)], 1)
gmsh.model.setPhysicalName(2, 1, "walls")
gmsh.model.addPhysicalGroup(2, [s for s in surfs if is_sphere(s)], 2)
gmsh.model.setPhysicalName(2, 2, "sphere")
gmsh.model.addPhysicalGroup(3, [t for _, t in vol], 3)
gmsh.model.setPhysicalName(3, 3, "fluid")
gmsh.option.setNumber("Mesh.CharacteristicLengthMin", h)
gmsh.option.setNumber("Mesh.CharacteristicLengthMax", h)
gmsh.model.mesh.generate(3)
gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
gmsh.option.setNumber("Mesh.Binary", 0)
gmsh.write(sys.argv[1])
gmsh.finalize()
""" % (d["lo"], d["hi"], d["centre"], d["radius"], h)
    run = subprocess.run([sys.executable, "-I", "-c", code, path], env={"PATH": "/usr/bin:/bin", "LC_ALL": "C"})
    check(run.returncode == 0 and os.path.exists(path), "gmsh failed on the polydual tet mesh")


def case_from(template, case):
    """A fresh case folder from a tutorial's, with its gzipped files unpacked."""
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(template, case)
    for root, _, files in os.walk(case):
        for name in files:
            if name.endswith(".gz"):
                src = os.path.join(root, name)
                with gzip.open(src, "rb") as f, open(src[:-3], "wb") as g:
                    shutil.copyfileobj(f, g)
                os.remove(src)


def cached(case, key):
    """Whether the case folder already holds a finished mesh made with this key."""
    stamp = os.path.join(case, "hv_done")
    return os.path.exists(stamp) and open(stamp).read() == key


def check_mesh(case):
    """(whether checkMesh said 'Mesh OK', its total volume) from the case's log."""
    import re

    text = open(os.path.join(case, "log.checkMesh"), errors="replace").read()
    m = re.search(r"Total volume = ([0-9.eE+-]+)", text)
    return "Mesh OK." in text, float(m.group(1).rstrip(".")) if m else float("nan")


def done(case, key):
    with open(os.path.join(case, "hv_done"), "w") as f:
        f.write(key)


def make_polydual(h, workdir):
    d = POLYDUAL
    case = os.path.join(workdir, "openfoam", "polydual")
    key = "h=%r angle=%r" % (h, d["feature_angle"])
    if not cached(case, key):
        case_from(CAVITY, case)
        for sub in ("0", "0.orig"):
            shutil.rmtree(os.path.join(case, sub), ignore_errors=True)
        tet_mesh_msh(os.path.join(case, "tets.msh"), h)
        foam(case, "gmshToFoam tets.msh", "polyDualMesh -overwrite %d" % d["feature_angle"], "checkMesh")
        done(case, key)
    grid = read_case(case)
    volume = np.prod(np.subtract(d["hi"], d["lo"])) - 4 / 3 * np.pi * d["radius"] ** 3
    c, lo, hi = np.array(d["centre"]), np.array(d["lo"]), np.array(d["hi"])

    def on_boundary(p):
        return (np.any((np.abs(p - lo) < 1e-6) | (np.abs(p - hi) < 1e-6), 1) |
                (np.linalg.norm(p - c, axis=1) < d["radius"] * 1.001))

    ok, total = check_mesh(case)
    # The sphere is faceted: its volume is the exact one's within 1 %.
    return grid, dict(volume=volume, volume_rtol=0.01, on_boundary=on_boundary, case=case,
                      mesh_ok=ok, foam_volume=total)


def make_snappy(level, workdir):
    """level 0: the tutorial's mesh; level k > 0: the background mesh refined k times
    (2^k cells per axis more), for a larger mesh."""
    case = os.path.join(workdir, "openfoam", "snappy")
    key = "level=%d" % level
    if not cached(case, key):
        case_from(WIND, case)
        if level:
            path = os.path.join(case, "system", "blockMeshDict")
            text = open(path).read()
            for axis, n in (("xCells", 25), ("yCells", 20), ("zCells", 10)):
                text = text.replace("%s  %d;" % (axis, n), "%s  %d;" % (axis, n * 2 ** level))
            open(path, "w").write(text)
        foam(case, "surfaceFeatureExtract", "blockMesh", "snappyHexMesh -overwrite", "checkMesh")
        done(case, key)
    grid = read_case(case)
    ok, total = check_mesh(case)
    return grid, dict(volume=None, case=case, mesh_ok=ok, foam_volume=total)


MAKERS = {"polydual": make_polydual, "snappy": make_snappy}
