# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A real OpenFOAM case end to end (Testing/Data/openfoam/sphere, made by icoFoam on a
snappyHexMesh mesh with split-hex polyhedra and prisms: make_case.sh), without OpenFOAM:

- `info` on the case folder, its .foam file and its controlDict gives vtkOpenFOAMReader's
  own counts (points, cells by type, patches, zones, times, the fields of each time),
  read here with the reader itself;
- `render --time all` writes one image per step; the steps after the first change only
  the fields and keep the mapper's bricks (one mesh preparation in all), and each image
  equals a fresh render of that step (max difference 0, OpenGL backend; one brick and
  several classified ones); the two backends agree within the bounds of
  test_polyhedra_walk.py (RMSE 1/255, no pixel off by more than 0.05) on every step;
- the same steps as a .pvd and as a .vtm.series of files give the same images, also
  found to be field-only steps (by value: every file has its own points);
- --time picks the written step at or before it; A:B the steps in the range;
- --cell-data renders the cell values (no point arrays), in both backends alike."""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkCellTypes, vtkMultiBlockDataSet
from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter, vtkXMLUnstructuredGridWriter

from hvtest import check, finish

here = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(here, "..", "Data", "openfoam", "sphere")
tmp = tempfile.mkdtemp(prefix="hv_openfoam_")
SIZE = ["--size", "64", "64"]


def run(*args):
    p = subprocess.run([sys.executable, "-m", "hybridvolume"] + [str(a) for a in args], capture_output=True,
                       text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float) / 255.0


def block_named(data, name):
    for i in range(data.GetNumberOfBlocks()):
        if data.HasMetaData(i) and data.GetMetaData(i).Get(data.NAME()) == name:
            return data.GetBlock(i)
    return None


# What the reader itself says, with the settings the command line documents.
reader = vtkOpenFOAMReader()
reader.SetFileName(os.path.join(CASE, "system", "controlDict"))
reader.DecomposePolyhedraOff()
reader.ReadZonesOn()
reader.UpdateInformation()
for i in range(reader.GetNumberOfPatchArrays()):
    name = reader.GetPatchArrayName(i)
    reader.SetPatchArrayStatus(name, 1 if name.startswith("patch/") or name == "internalMesh" else 0)
times = [reader.GetTimeValues().GetValue(i) for i in range(reader.GetTimeValues().GetNumberOfValues())]
fields = {}
for t in times:
    reader.UpdateTimeStep(t)
    mesh = block_named(reader.GetOutput(), "internalMesh")
    fields[t] = sorted({mesh.GetPointData().GetArrayName(i) for i in range(mesh.GetPointData().GetNumberOfArrays())} |
                       {mesh.GetCellData().GetArrayName(i) for i in range(mesh.GetCellData().GetNumberOfArrays())})
reader.UpdateTimeStep(times[0])
out = reader.GetOutput()
mesh = block_named(out, "internalMesh")
types = {}
for t in vtk_to_numpy(mesh.GetCellTypesArray()):
    types[vtkCellTypes.GetClassNameFromTypeId(int(t))] = types.get(vtkCellTypes.GetClassNameFromTypeId(int(t)), 0) + 1
boundary = block_named(out, "boundary")
patches = {boundary.GetMetaData(i).Get(vtkMultiBlockDataSet.NAME()): boundary.GetBlock(i).GetNumberOfCells()
           for i in range(boundary.GetNumberOfBlocks())}
cell_zones = block_named(block_named(out, "zones"), "cellZones")
zones = {cell_zones.GetMetaData(i).Get(vtkMultiBlockDataSet.NAME()): cell_zones.GetBlock(i).GetNumberOfCells()
         for i in range(cell_zones.GetNumberOfBlocks())}
# The case is what the tests need: polyhedra and prisms, several times, a zone.
check(types.get("vtkPolyhedron", 0) > 100 and types.get("vtkWedge", 0) > 0 and types.get("vtkHexahedron", 0) > 100
      and len(times) >= 3 and zones, "the committed case: %s, times %s, zones %s" % (types, times, zones))


def parse_info(text):
    """The counts `info` prints, as the dictionaries above."""
    got = {"types": {}, "patches": {}, "zones": {}, "fields": {}}
    section = None
    for line in text.splitlines():
        m = re.match(r"(points|cells): (\d+)$", line)
        if m:
            got[m.group(1)] = int(m.group(2))
            section = "types" if m.group(1) == "cells" else None
            continue
        m = re.match(r"time steps: (.*)$", line)
        if m:
            got["times"] = [float(v) for v in m.group(1).split(",")]
            continue
        m = re.match(r"(patches|zones): \d+$", line)
        if m:
            section = m.group(1)
            continue
        if line.startswith("fields at each time:"):
            section = "fields"
            continue
        m = re.match(r"  (\S+)\s+(.*)$", line)
        if m and section == "types":
            got["types"][m.group(1)] = int(m.group(2))
        elif m and section in ("patches", "zones"):
            got[section][m.group(1).split("/")[-1]] = int(m.group(2).split()[0])
        elif m and section == "fields":
            got["fields"][float(m.group(1))] = sorted(m.group(2).split("  (")[0].split())
        elif not line.startswith("  "):
            section = None
    return got


expected = {"points": mesh.GetNumberOfPoints(), "cells": mesh.GetNumberOfCells(), "types": types,
            "times": times, "patches": patches, "zones": zones, "fields": fields}
for label, path in (("folder", CASE), (".foam file", os.path.join(CASE, "sphere.foam")),
                    ("controlDict", os.path.join(CASE, "system", "controlDict"))):
    code, text, err = run("info", path)
    got = parse_info(text) if code == 0 else {}
    diff = {k: (got.get(k), v) for k, v in expected.items() if got.get(k) != v}
    check(code == 0 and not diff, "info on the case's %s: the reader's counts (%s)" % (label, err.strip() or diff))
code, text, err = run("info", CASE, "--cell-data")
check(code == 0 and "point array" not in text and "cell array 'T'" in text,
      "info --cell-data: cell arrays only (%s)" % (err.strip() or text[:200]))


def series(path, prefix, *options):
    """render --time all (or options' --time); the images and the stats."""
    png = os.path.join(tmp, prefix + ".png")
    code, _, err = run("render", path, "--array", "T", *SIZE, "-o", png, "--stats", png + ".json", "--quiet",
                       *(options if "--time" in options else options + ("--time", "all")))
    if code != 0:
        return None, None, err
    stats = json.load(open(png + ".json"))
    return [load(s["output"]) for s in stats["steps"]], stats, err


# Field-only steps against fresh renders of each step, with one brick and with several
# (classified and partly resampled under the still preset).
gl_images = [np.full((64 * 64, 3), -1.0)] * len(times)  # replaced by the one-brick series' images
for label, options in (("one brick", ()), ("bricks of at most 400 cells", ("--bricks", "400"))):
    images, stats, err = series(CASE, "gl_" + label[0], "--backend", "opengl", *options)
    if images is None:
        check(False, "render --time all, %s (%s)" % (label, err.strip()))
        continue
    steps = stats["steps"]
    check([s["time"] for s in steps] == times and all(os.path.exists(s["output"]) for s in steps)
          and steps[0]["output"].endswith("gl_%s.0000.png" % label[0]),
          "%s: one image per written time, OUT.0000.png ... (%s)" % (label, [s["output"] for s in steps]))
    check([s["change"] for s in steps[1:]] == ["fields"] * (len(times) - 1)
          and [s["mesh_builds"] for s in steps] == [1] * len(times) and all(s["prep_ms"]["partition"] == 0
                                                                         for s in steps[1:]),
          "%s: later steps change only fields: one mesh preparation, no partition (%s)"
          % (label, [(s["change"], s["mesh_builds"], round(s["prep_ms"]["partition"], 2)) for s in steps]))
    rebuild = stats.get("rebuild_ms", {})
    check(rebuild.get("mesh_builds") == 2 and rebuild.get("prep_ms", {}).get("partition", 0) > 0,
          "%s: the stats' full rebuild prepares the mesh again (%s)" % (label, rebuild))
    for k, t in enumerate(times):
        fresh = os.path.join(tmp, "fresh_%s_%d.png" % (label[0], k))
        code, _, err = run("render", CASE, "--array", "T", "--time", "%r" % t, *SIZE, "--backend", "opengl",
                           *options, "-o", fresh, "--quiet")
        if code != 0:
            check(False, "%s: fresh render at %g (%s)" % (label, t, err.strip()))
            continue
        img = load(fresh)
        diff = float(np.abs(images[k] - img).max()) * 255
        lit = int((img.max(axis=1) > 0.05).sum())
        check(diff == 0 and lit > 500, "%s, time %g: the field-only step is the fresh render's image (max "
                                       "difference %g/255, bound 0; %d lit pixels)" % (label, t, diff, lit))
    change = [float(np.abs(images[k + 1] - images[k]).max()) * 255 for k in range(len(times) - 1)]
    check(min(change) > 20, "%s: the steps' images differ (max differences %s/255): the fields did change"
          % (label, [round(c) for c in change]))
    if label == "one brick":
        gl_images = images

# Both backends on every step (every brick walked: presentation), as the polyhedra test.
presentation_gl = None
for quality in ("presentation",):
    ref, _, err_r = series(CASE, "ref_" + quality, "--backend", "reference", "--quality", quality)
    gl, _, err_g = series(CASE, "glq_" + quality, "--backend", "opengl", "--quality", quality)
    if ref is None or gl is None:
        check(False, "%s series in both backends (%s %s)" % (quality, err_r.strip(), err_g.strip()))
        continue
    for k, t in enumerate(times):
        d = gl[k] - ref[k]
        rmse, worst = float(np.sqrt((d ** 2).mean())), float(np.abs(d).max())
        lit = int((ref[k].max(axis=1) > 0.05).sum())
        check(rmse <= 1 / 255 and worst <= 0.05 and lit > 500, "%s, time %g: OpenGL as the reference (RMSE %.5f, "
              "bound %.5f; max %.3f, bound 0.05; %d lit pixels)" % (quality, t, rmse, 1 / 255, worst, lit))
    presentation_gl = gl

# The same steps as time series files: a .pvd of .vtu files and a .vtm.series of .vtm
# files, written from the reader's internal mesh (the point and cell fields).
pvd_rows, series_rows = [], []
plain = vtkOpenFOAMReader()
plain.SetFileName(os.path.join(CASE, "system", "controlDict"))
plain.DecomposePolyhedraOff()
plain.UpdateInformation()
for k, t in enumerate(times):
    plain.UpdateTimeStep(t)
    step = block_named(plain.GetOutput(), "internalMesh")
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(os.path.join(tmp, "step_%d.vtu" % k))
    w.SetInputData(step)
    w.Write()
    blocks = vtkMultiBlockDataSet()
    blocks.SetBlock(0, step)
    mw = vtkXMLMultiBlockDataWriter()
    mw.SetFileName(os.path.join(tmp, "step_%d.vtm" % k))
    mw.SetInputData(blocks)
    mw.Write()
    pvd_rows.append('<DataSet timestep="%r" part="0" file="step_%d.vtu"/>' % (t, k))
    series_rows.append({"name": "step_%d.vtm" % k, "time": t})
with open(os.path.join(tmp, "steps.pvd"), "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1"><Collection>\n%s\n'
            '</Collection></VTKFile>\n' % "\n".join(pvd_rows))
with open(os.path.join(tmp, "steps.vtm.series"), "w") as f:
    json.dump({"file-series-version": "1.0", "files": series_rows}, f)
for label in ("steps.pvd", "steps.vtm.series"):
    images, stats, err = series(os.path.join(tmp, label), label.replace(".", "_"), "--backend", "opengl")
    if images is None:
        check(False, "render %s --time all (%s)" % (label, err.strip()))
        continue
    diff = max(float(np.abs(a - b).max()) * 255 for a, b in zip(images, gl_images))
    check(len(images) == len(times) and diff == 0 and [s["change"] for s in stats["steps"][1:]] ==
          ["fields"] * (len(times) - 1), "%s: the case's images (max difference %g/255, bound 0), field-only "
                                         "steps (%s)" % (label, diff, [s["change"] for s in stats["steps"]]))
    code, text, err = run("info", os.path.join(tmp, label))
    got = parse_info(text) if code == 0 else {}
    check(code == 0 and got.get("times") == times and got.get("cells") == mesh.GetNumberOfCells(),
          "info %s: the times and cells (%s)" % (label, err.strip() or got.get("times")))

# --time: the step at or before a value; a range of steps.
between = (times[1] + times[2]) / 2
images, stats, err = series(CASE, "range", "--backend", "opengl", "--time", "%r:%r" % (times[1], between * 1.01 + 1))
check(images is not None and [s["time"] for s in stats["steps"]] == times[1:]
      and float(np.abs(images[0] - gl_images[1]).max()) == 0,
      "--time %g:%g: the steps %s, the first as in the full series (%s)"
      % (times[1], between * 1.01 + 1, times[1:], err.strip() or [s["time"] for s in stats["steps"]]))
png = os.path.join(tmp, "between.png")
code, _, err = run("render", CASE, "--array", "T", "--time", "%r" % between, *SIZE, "--backend", "opengl", "-o",
                   png, "--quiet")
check(code == 0 and float(np.abs(load(png) - gl_images[1]).max()) == 0,
      "--time %g (between the written %g and %g) renders %g (%s)" % (between, times[1], times[2], times[1],
                                                                  err.strip()))

# Cell data: both backends on the cell values of the last step.
imgs = {}
for backend in ("reference", "opengl"):
    png = os.path.join(tmp, "cells_%s.png" % backend)
    code, _, err = run("render", CASE, "--array", "T", "--cell-data", "--time", "%r" % times[-1], *SIZE,
                       "--quality", "presentation", "--backend", backend, "-o", png, "--quiet")
    imgs[backend] = load(png) if code == 0 else None
    check(code == 0, "--cell-data --backend %s renders (%s)" % (backend, err.strip()))
if all(v is not None for v in imgs.values()) and presentation_gl is not None:
    d = imgs["opengl"] - imgs["reference"]
    rmse, worst = float(np.sqrt((d ** 2).mean())), float(np.abs(d).max())
    point_diff = float(np.abs(imgs["opengl"] - presentation_gl[-1]).max()) * 255
    check(rmse <= 1 / 255 and worst <= 0.05 and point_diff > 5,
          "--cell-data: OpenGL as the reference (RMSE %.5f, max %.3f), not the point data's image (max "
          "difference %g/255)" % (rmse, worst, point_diff))
shutil.rmtree(tmp, ignore_errors=True)
finish()
