# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Readers beyond VTK XML: an Exodus II file and an OpenFOAM case (with two time steps)
go through `hybridvolume info` and `render`; Exodus gives the image of the same grid as
.vtu, OpenFOAM selects its time steps (the step at or before --time)."""

import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid
from vtkmodules.vtkFiltersCore import vtkElevationFilter
from vtkmodules.vtkFiltersSources import vtkCellTypeSource
from vtkmodules.vtkIOExodus import vtkExodusIIWriter
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
from vtkmodules.util.numpy_support import vtk_to_numpy

from hvtest import check, finish

tmp = tempfile.mkdtemp(prefix="hv_readers_")
small = ["--size", "48", "48", "--quiet"]


def run(*args):
    p = subprocess.run([sys.executable, "-m", "hybridvolume"] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def load(path):
    rd = vtkPNGReader()
    rd.SetFileName(path)
    rd.Update()
    return vtk_to_numpy(rd.GetOutput().GetPointData().GetScalars()).astype(int)


def write_foam_case(root, n=(4, 3, 2), fields=None):
    """A block of nx x ny x nz unit hexahedra as an ASCII OpenFOAM case; fields maps a
    time name to a function of the cell centre giving T."""
    nx, ny, nz = n
    P = lambda i, j, k: i + (nx + 1) * (j + (ny + 1) * k)
    C = lambda i, j, k: i + nx * (j + ny * k)
    pts = [(i, j, k) for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1)]
    xface = lambda i, j, k: [P(i, j, k), P(i, j + 1, k), P(i, j + 1, k + 1), P(i, j, k + 1)]
    yface = lambda i, j, k: [P(i, j, k), P(i, j, k + 1), P(i + 1, j, k + 1), P(i + 1, j, k)]
    zface = lambda i, j, k: [P(i, j, k), P(i + 1, j, k), P(i + 1, j + 1, k), P(i, j + 1, k)]
    faces, owner, neigh = [], [], []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                c = C(i, j, k)
                if i + 1 < nx: faces.append(xface(i + 1, j, k)); owner.append(c); neigh.append(C(i + 1, j, k))
                if j + 1 < ny: faces.append(yface(i, j + 1, k)); owner.append(c); neigh.append(C(i, j + 1, k))
                if k + 1 < nz: faces.append(zface(i, j, k + 1)); owner.append(c); neigh.append(C(i, j, k + 1))
    nint = len(faces)
    for k in range(nz):
        for j in range(ny):
            faces.append(xface(0, j, k)[::-1]); owner.append(C(0, j, k))
            faces.append(xface(nx, j, k)); owner.append(C(nx - 1, j, k))
    for k in range(nz):
        for i in range(nx):
            faces.append(yface(i, 0, k)[::-1]); owner.append(C(i, 0, k))
            faces.append(yface(i, ny, k)); owner.append(C(i, ny - 1, k))
    for j in range(ny):
        for i in range(nx):
            faces.append(zface(i, j, 0)[::-1]); owner.append(C(i, j, 0))
            faces.append(zface(i, j, nz)); owner.append(C(i, j, nz - 1))
    def header(cls, obj, loc):
        return ('FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    location "%s";\n'
                '    object %s;\n}\n' % (cls, loc, obj))
    def put(rel, text):
        path = os.path.join(root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
    pm = "constant/polyMesh"
    put(pm + "/points", header("vectorField", "points", pm) + "%d\n(\n%s\n)\n" % (
        len(pts), "\n".join("(%g %g %g)" % p for p in pts)))
    put(pm + "/faces", header("faceList", "faces", pm) + "%d\n(\n%s\n)\n" % (
        len(faces), "\n".join("4(%s)" % " ".join(map(str, f)) for f in faces)))
    put(pm + "/owner", header("labelList", "owner", pm) + "%d\n(\n%s\n)\n" % (len(owner), "\n".join(map(str, owner))))
    put(pm + "/neighbour", header("labelList", "neighbour", pm) + "%d\n(\n%s\n)\n" % (len(neigh), "\n".join(map(str, neigh))))
    put(pm + "/boundary", header("polyBoundaryMesh", "boundary", pm) +
        "1\n(\nwalls\n{\n    type wall;\n    nFaces %d;\n    startFace %d;\n}\n)\n" % (len(faces) - nint, nint))
    put("system/controlDict", header("dictionary", "controlDict", "system") +
        "application icoFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\n"
        "deltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n")
    centres = [(i + 0.5, j + 0.5, k + 0.5) for k in range(nz) for j in range(ny) for i in range(nx)]
    for time, fn in (fields or {}).items():
        put(time + "/T", header("volScalarField", "T", time) +
            "dimensions [0 0 0 1 0 0 0];\ninternalField nonuniform List<scalar>\n%d\n(\n%s\n);\n"
            "boundaryField\n{\n    walls\n    {\n        type zeroGradient;\n    }\n}\n" % (
                len(centres), "\n".join("%.9g" % fn(*c) for c in centres)))
    return os.path.join(root, "system", "controlDict")

# Exodus II: a block of 4 x 3 x 2 hexahedra with a nodal field, written by VTK's own
# writer (which needs element block ids and global ids).
src = vtkCellTypeSource()
src.SetCellType(VTK_HEXAHEDRON)
src.SetBlocksDimensions(4, 3, 2)
elevation = vtkElevationFilter()
elevation.SetInputConnection(src.GetOutputPort())
elevation.SetLowPoint(0, 0, 0)
elevation.SetHighPoint(4, 3, 2)
elevation.Update()
grid = vtkUnstructuredGrid()
grid.DeepCopy(elevation.GetOutput())
for name, n, data in (("ObjectId", grid.GetNumberOfCells(), grid.GetCellData()),
                      ("GlobalElementId", grid.GetNumberOfCells(), grid.GetCellData()),
                      ("GlobalNodeId", grid.GetNumberOfPoints(), grid.GetPointData())):
    a = vtkIntArray()
    a.SetName(name)
    a.SetNumberOfTuples(n)
    for i in range(n):
        a.SetValue(i, 1 if name == "ObjectId" else i + 1)
    if name == "ObjectId":
        data.AddArray(a)
    else:
        data.SetGlobalIds(a)
exodus = os.path.join(tmp, "box.e")
w = vtkExodusIIWriter()
w.SetFileName(exodus)
w.SetInputData(grid)
w.WriteAllTimeStepsOff()
w.Write()
vtu = os.path.join(tmp, "box.vtu")
xw = vtkXMLUnstructuredGridWriter()
xw.SetFileName(vtu)
xw.SetInputData(grid)
xw.Write()

code, out, err = run("info", exodus)
check(code == 0 and "cells: 24" in out and "vtkHexahedron          24" in out and "'Elevation'" in out,
      "info on Exodus: 24 hexahedra and the nodal field (%s)" % (err.strip() or out.splitlines()[:4]))
images = {}
for label, path in (("exodus", exodus), ("vtu", vtu)):
    png = os.path.join(tmp, label + ".png")
    code, _, err = run("render", path, "--array", "Elevation", "-o", png, *small)
    check(code == 0, "render the %s file (%s)" % (label, err.strip()))
    images[label] = load(png) if code == 0 else None
if images["exodus"] is not None and images["vtu"] is not None:
    diff = int(np.abs(images["exodus"] - images["vtu"]).max())
    lit = int((images["vtu"].max(axis=1) > 0).sum())
    check(diff <= 1 and lit > 100, "Exodus gives the .vtu image (max diff %d/255, %d lit pixels)" % (diff, lit))

# OpenFOAM: T = x + 2y + 3z at time 0, 10 - x at time 1 (cell centres; the reader
# interpolates to points).
case = os.path.join(tmp, "foam")
write_foam_case(case, fields={"0": lambda x, y, z: x + 2 * y + 3 * z, "1": lambda x, y, z: 10 - x})
code, out, err = run("info", case)
check(code == 0 and "cells: 24" in out and "vtkHexahedron          24" in out and "time steps: 0, 1" in out,
      "info on an OpenFOAM case: 24 hexahedra, time steps 0 and 1 (%s)" % (err.strip() or out))
code, out, err = run("info", case, "--time", "1")
check(code == 0 and "cell array 'T'" in out and "range [6.5, 9.5]" in out,
      "info --time 1 reads the second step (cell T in [6.5, 9.5]) (%s)" % (err.strip() or out))
tf = os.path.join(tmp, "tf.json")
with open(tf, "w") as f:
    f.write('{"window": [0, 14]}')
frames = {}
for t in ("0", "0.5", "1"):
    png = os.path.join(tmp, "foam_%s.png" % t)
    code, _, err = run("render", case, "--array", "T", "--tf", tf, "--time", t, "-o", png, *small)
    check(code == 0, "render the OpenFOAM case at time %s (%s)" % (t, err.strip()))
    frames[t] = load(png) if code == 0 else None
if all(v is not None for v in frames.values()):
    check(np.array_equal(frames["0"], frames["0.5"]), "--time 0.5 renders the step at or before it (0)")
    changed = int(np.abs(frames["0"] - frames["1"]).max())
    check(changed > 10, "time steps 0 and 1 render different fields (max diff %d/255)" % changed)
code, _, err = run("render", case, "--array", "T", "--time", "2", "-o", os.path.join(tmp, "x.png"), *small)
check(code == 2 and "outside the time steps" in err, "--time beyond the last step: exit 2 (%s)" % err.strip())
finish()
