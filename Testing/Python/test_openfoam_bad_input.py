# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Broken OpenFOAM cases and time choices through the command line (render with both
backends and as a series, info): each ends with exit 2 and one error line with the
expected words, never a signal, a traceback or an empty image (as
test_malformed_inputs.py for VTK files). The cases are copies of the committed one
(Testing/Data/openfoam/sphere, written at 0, 0.8 and 2.4), broken here:

- a case folder with no mesh (constant/polyMesh removed), and one decomposed into
  processor*/ folders only;
- a field missing at the chosen time (2.4/p removed; p is written at 0 and 0.8);
- a truncated points file;
- a field file the reader cannot read (an #includeEtc it does not expand): an error when
  that field is rendered, a warning (the field left out) when another one is;
- times outside the written ones: before the first or after the last is an error (a
  time between two written ones renders the one at or before it: test_openfoam.py);
  a range with no written time in it; a malformed --time; a series of a static mesh."""

import os
import shutil
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import hvtest
from hvtest import check, finish

here = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(here, "..", "Data", "openfoam", "sphere")
tmp = tempfile.mkdtemp(prefix="hv_openfoam_bad_")


def copy(name, change):
    path = os.path.join(tmp, name)
    shutil.copytree(CASE, path)
    change(path)
    return path


def truncate(path):
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text[: len(text) // 2])


def decompose(path):
    # What decomposePar leaves once the undecomposed mesh is gone: processor folders.
    os.makedirs(os.path.join(path, "processor0", "constant"))
    shutil.move(os.path.join(path, "constant", "polyMesh"), os.path.join(path, "processor0", "constant", "polyMesh"))


no_mesh = copy("no_mesh", lambda p: shutil.rmtree(os.path.join(p, "constant", "polyMesh")))
decomposed = copy("decomposed", decompose)
no_p = copy("no_p", lambda p: os.remove(os.path.join(p, "2.4", "p")))


def include_etc(path):
    # An #includeEtc the reader does not expand: it fails on the file.
    field = os.path.join(path, "0", "T")
    with open(field) as f:
        text = f.read()
    with open(field, "w") as f:
        f.write(text.replace("boundaryField\n{", 'boundaryField\n{\n    #includeEtc "caseDicts/setConstraintTypes"', 1))


unreadable = copy("unreadable", include_etc)
short_points = copy("short_points", lambda p: truncate(os.path.join(p, "constant", "polyMesh", "points")))
# A static mesh (VTK's XML reader gives no time steps; the legacy reader reports one).
static = os.path.join(tmp, "static.vtu")
tet = hvtest.grid_from([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [(10, [0, 1, 2, 3])],
                       point_arrays={"T": [0, 1, 2, 3]})
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(static)
writer.SetInputData(tet)
writer.Write()

# (label, mesh, array, --time or None, the error's words)
CASES = [
    ("no mesh", no_mesh, "T", None, "an OpenFOAM case without a mesh (no constant/polyMesh/points)"),
    ("decomposed only", decomposed, "T", None, "it is decomposed: run reconstructPar first"),
    ("missing field at the time", no_p, "p", "2.4", "field 'p' is not written at time 2.4"),
    ("missing field in a series", no_p, "p", "all", "field 'p' is not written at time 2.4"),
    ("truncated points", short_points, "T", None, "cannot read"),
    ("a field the reader cannot read", unreadable, "T", "0", "field 'T' at time 0 of '%s' cannot be read: Error "
     "reading line" % unreadable),
    ("before the first time", CASE, "T", "-0.5", "time -0.5 is outside the time steps"),
    ("after the last time", CASE, "T", "2.5", "time 2.5 is outside the time steps"),
    ("a range without written times", CASE, "T", "1:2", "no time step"),
    ("a range past the last", CASE, "T", "3:", "no time step"),
    ("a malformed --time", CASE, "T", "0.1:x", "--time must be a finite number, all, or A:B"),
    ("a reversed range", CASE, "T", "2:1", "--time must be a finite number, all, or A:B"),
    ("a series of a static mesh", static, "T", "all", "has no time steps"),
]


def run(*args, timeout=300):
    try:
        p = subprocess.run([sys.executable, "-m", "hybridvolume"] + [str(a) for a in args],
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "", "(hang: killed after %d s)" % timeout
    return p.returncode, p.stdout, p.stderr


def expect(label, result, words):
    code, _, err = result
    lines = [l for l in err.splitlines() if l.strip()]
    ok = (code == 2 and "Traceback" not in err and len(lines) == 1
          and lines[0].startswith("hybridvolume: error: ") and words in lines[0])
    check(ok, "%s: exit %s, %r" % (label, code, err.strip()[-300:]))


out = os.path.join(tmp, "out.png")
for label, mesh, array, when, words in CASES:
    time = ["--time", when] if when is not None else []
    for backend in ("reference", "opengl"):
        expect("render, %s, --backend %s" % (label, backend),
               run("render", mesh, "--array", array, "--backend", backend, "--size", "16", "16", "--quiet",
                   "-o", out, *time), words)
    # info reads no array, and takes one time.
    if array == "T" and (when is None or (":" not in when and when != "all")) and mesh != unreadable:
        expect("info, %s" % label, run("info", mesh, *time), words)
# The other fields of a step with an unreadable one still render, with a warning on the
# one left out; info names it.
code, _, err = run("render", unreadable, "--array", "p", "--time", "0", "--size", "16", "16", "--quiet", "-o", out)
lines = [l for l in err.splitlines() if l.strip()]
check(code == 0 and len(lines) == 1 and lines[0].startswith("warning: field 'T' at time 0 cannot be read, left out:")
      and "includeEtc" in lines[0], "p beside the unreadable T renders, T left out with one warning (%r)" % err.strip())
code, text, err = run("info", unreadable)
check(code == 0 and any(l.split()[:1] == ["0"] and "(on disk, not read: T)" in l for l in text.splitlines()),
      "info names the field the reader could not read (%s)" % (err.strip() or text[-300:]))
# The truncated file's line names the file.
code, _, err = run("info", short_points)
check(code == 2 and "points" in err, "the truncated points file is named (%r)" % err.strip())
# The same case untouched renders (the cases above fail for what was broken).
code, _, err = run("render", no_p, "--array", "p", "--time", "0.8", "--size", "16", "16", "--quiet", "-o", out)
check(code == 0 and os.path.getsize(out) > 0, "the case without 2.4/p renders p at 0.8 (%s)" % err.strip())
shutil.rmtree(tmp, ignore_errors=True)
finish()
