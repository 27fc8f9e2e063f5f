# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Malformed input through the command line (render with both backends, info, bench)
and the Python API: each case ends with exit 2 and one error line with the expected
words, or with its documented fallback (exit 0, a warning that --quiet keeps); never a
signal, a traceback or a hang (Documentation/limitations.md, "Malformed input").

The files are written by VTK's XML writer in ASCII and then corrupted as text."""

import os
import re
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import hvtest
from hvtest import check, finish

tmp = tempfile.mkdtemp(prefix="hv_malformed_")
HEX = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
POINTS = HEX + [(x + 1, y, z) for x, y, z in HEX]
# A hexahedron and a hexahedral polyhedron (points 8-15) side by side.
FACES = [[8, 11, 10, 9], [12, 13, 14, 15], [8, 9, 13, 12], [9, 10, 14, 13], [10, 11, 15, 14], [11, 8, 12, 15]]
grid = hvtest.grid_from(POINTS, [(12, list(range(8))), (42, FACES)],
                        point_arrays={"s": [i / 16.0 for i in range(16)]}, cell_arrays={"c": [0.2, 0.8]})
base_path = os.path.join(tmp, "base.vtu")
w = vtkXMLUnstructuredGridWriter()
w.SetFileName(base_path)
w.SetInputData(grid)
w.SetDataModeToAscii()
w.Write()
with open(base_path) as f:
    base = f.read()


def with_array(name, values):
    """The base file with the values of DataArray `name` replaced."""
    text, n = re.subn(r'(Name="%s"[^>]*>)(.*?)(</DataArray>|<InformationKey)' % name,
                      lambda m: m.group(1) + "\n" + values + "\n" + m.group(3), base, count=1, flags=re.S)
    assert n == 1, name
    return text


def stream(faces, count=None):
    """A polyhedron face stream (VTK's XML "faces": face count, then size + ids per face)."""
    out = [len(faces) if count is None else count]
    for f in faces:
        out += [len(f)] + f
    return " ".join(str(v) for v in out)


def coords(change):
    return " ".join(change(i, "%g" % v) for i, v in enumerate(c for p in POINTS for c in p))


ids = list(range(16))
TOO_MANY = 2 ** 40 + 5  # past 2^31, and past any machine's memory as points or ids
files = {
    "truncated": base[: len(base) // 2],
    "garbage": "\x00\xff not a VTK file \x13" * 40,
    "empty": "",
    "short_point_array": with_array("s", "0 0.1 0.2"),
    "long_point_array": with_array("s", " ".join(["0.5"] * 20)),
    "short_cell_array": with_array("c", "0.2"),
    "short_points": with_array("Points", "0 0 0 1 0 0 1 1 0"),
    "connectivity_past_points": with_array("connectivity", " ".join(str(i) for i in ids[:7] + [99] + ids[8:])),
    "connectivity_negative": with_array("connectivity", " ".join(str(i) for i in ids[:7] + [-7] + ids[8:])),
    "id_past_2_31": with_array("connectivity", " ".join(str(i) for i in ids[:7] + [2 ** 31 + 5] + ids[8:])),
    "offsets_past_connectivity": with_array("offsets", "8 40"),
    "offsets_decreasing": with_array("offsets", "16 8"),
    "offsets_past_memory": with_array("offsets", "8 %d" % TOO_MANY),
    "points_past_memory": base.replace('NumberOfPoints="16"', 'NumberOfPoints="%d"' % TOO_MANY),
    "unknown_cell_type": with_array("types", "12 99"),
    "faces_short": with_array("faceoffsets", "-1 50"),
    "faces_count_too_big": with_array("faces", stream(FACES, count=9)),
    "face_size_too_big": with_array("faces", stream(FACES).replace(" 4 11 8 12 15", " 40 11 8 12 15")),
    "face_point_past_points": with_array("faces", stream([[8, 11, 10, 99]] + FACES[1:])),
    "face_point_not_in_cell": with_array("faces", stream([[8, 11, 10, 3]] + FACES[1:])),
    "nan_coordinate": with_array("Points", coords(lambda i, v: "nan" if i == 20 else v)),
    "inf_coordinate": with_array("Points", coords(lambda i, v: "inf" if i == 20 else v)),
    "far_coordinate": with_array("Points", coords(lambda i, v: "1e30" if i == 20 else v)),
    "scaled_1e30": with_array("Points", coords(lambda i, v: v + "e30")),
    "one_position": with_array("Points", " ".join(["0.5"] * 48)),
}
# The open polyhedron's record ends earlier (5 faces of 4 points).
files["faces_open"] = re.sub(r'(Name="faceoffsets"[^>]*>)(.*?)(</DataArray>)', r"\1\n-1 26\n\3",
                             with_array("faces", stream(FACES[:5])), flags=re.S)
paths = {}
for name, text in files.items():
    paths[name] = os.path.join(tmp, name + ".vtu")
    with open(paths[name], "w") as f:
        f.write(text)
# The polyhedron case that crashed inside the .pvtu and .vtm readers (their piece
# readers' errors reach no observer, and VTK's face reader writes past its arrays).
for ext, body in (("pvtu", '<VTKFile type="PUnstructuredGrid" version="0.1" byte_order="LittleEndian">'
                           '<PUnstructuredGrid GhostLevel="0"><PPointData><PDataArray type="Float64" Name="s"/>'
                           '</PPointData><PCellData><PDataArray type="Float64" Name="c"/></PCellData>'
                           '<PPoints><PDataArray type="Float64" Name="Points" NumberOfComponents="3"/>'
                           '</PPoints><Piece Source="faces_count_too_big.vtu"/></PUnstructuredGrid></VTKFile>'),
                  ("vtm", '<VTKFile type="vtkMultiBlockDataSet" version="1.0" byte_order="LittleEndian">'
                          '<vtkMultiBlockDataSet><DataSet index="0" file="faces_count_too_big.vtu"/>'
                          '</vtkMultiBlockDataSet></VTKFile>')):
    paths["faces_count_too_big." + ext] = os.path.join(tmp, "faces_count_too_big_index." + ext)
    with open(paths["faces_count_too_big." + ext], "w") as f:
        f.write(body)

READ = "cannot read"
FACES_BAD = "the face stream of polyhedron cell 1 disagrees with its face offsets"
MEMORY = "more than this machine's memory"
# name -> (render's words, info's words): a string is an error (exit 2) with those
# words; ("warning", words) a fallback (exit 0) with that warning; None exit 0, no words.
CASES = {
    "truncated": (READ, READ),
    "garbage": (READ, READ),
    "empty": (READ, READ),
    "short_point_array": ('point data array "s"', 'point data array "s"'),
    "long_point_array": (None, None),  # the reader reads NumberOfPoints values
    "short_cell_array": ('cell data array "c"', 'cell data array "c"'),
    "short_points": ("points array", "points array"),
    "connectivity_past_points": ("invalid mesh: cell 0 refers to point 99, past the 16 points",) * 2,
    "connectivity_negative": ("invalid mesh: cell 0 refers to point -7",) * 2,
    "id_past_2_31": ("invalid mesh: cell 0 refers to point 2147483653, past the 16 points",) * 2,
    "offsets_past_connectivity": ('"connectivity" array is not long enough',) * 2,
    "offsets_decreasing": ("not monotonically increasing",) * 2,
    "offsets_past_memory": (MEMORY, MEMORY),
    "points_past_memory": (MEMORY, MEMORY),
    "unknown_cell_type": (("warning", "1 cells are not linear 3D cells"), None),
    "faces_short": ('"faces" array is not long enough',) * 2,
    "faces_count_too_big": (FACES_BAD, FACES_BAD),
    "face_size_too_big": (FACES_BAD, FACES_BAD),
    "face_point_past_points": ("invalid mesh: polyhedron cell 1's face 0 refers to point 99, past the 16 points", None),
    "face_point_not_in_cell": ("polyhedron cell 1 has a face point that is not a cell point", None),
    "faces_open": (("warning", "1 polyhedra are not closed surfaces and were ignored"), None),
    "nan_coordinate": ("invalid mesh: point 6 has the coordinate nan",) * 2,
    "inf_coordinate": ("invalid mesh: point 6 has the coordinate inf",) * 2,
    "far_coordinate": ("invalid mesh: point 6 has the coordinate 1e+30 (beyond +-1e18: rescale the mesh)",) * 2,
    "scaled_1e30": ("beyond +-1e18: rescale the mesh",) * 2,
    "one_position": ("invalid mesh: all 16 points are at one position (zero extent)",) * 2,
    "faces_count_too_big.pvtu": (FACES_BAD, FACES_BAD),
    "faces_count_too_big.vtm": (FACES_BAD, FACES_BAD),
}


def run(*args, timeout=300):
    try:
        p = subprocess.run([sys.executable, "-m", "hybridvolume"] + [str(a) for a in args],
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "", "(hang: killed after %d s)" % timeout
    return p.returncode, p.stdout, p.stderr


def expect(label, result, words):
    """words: an error's words, ("warning", words), or None (exit 0, silent)."""
    code, _, err = result
    lines = [l for l in err.splitlines() if l.strip()]
    clean = code is not None and code >= 0 and "Traceback" not in err
    if words is None:
        ok = clean and code == 0 and not lines
    elif isinstance(words, tuple):
        ok = clean and code == 0 and len(lines) == 1 and lines[0].startswith("warning: ") and words[1] in lines[0]
    else:
        ok = (clean and code == 2 and len(lines) == 1 and lines[0].startswith("hybridvolume: error: ")
              and words in lines[0])
    check(ok, "%s: exit %s, %r" % (label, code, err.strip()[-300:]))


out = os.path.join(tmp, "out.png")
for name, (render_words, info_words) in CASES.items():
    for backend in ("reference", "opengl"):
        expect("render %s --backend %s" % (name, backend),
               run("render", paths[name], "--array", "s", "--backend", backend, "--size", "24", "24", "--quiet",
                   "-o", out), render_words)
    expect("info %s" % name, run("info", paths[name]), info_words)
# bench reads the mesh as render does (and runs VTK's mappers on it).
for name in ("connectivity_past_points", "faces_count_too_big", "nan_coordinate", "points_past_memory", "garbage"):
    expect("bench %s" % name, run("bench", paths[name], "--array", "s", "--doi", "none", "--size", "16", "16",
                                  "--frames", "1", "--no-vtk", "--quiet"), CASES[name][0])

# Image sizes and output paths, both backends.
SIZE = "image size must be 1 to 16384 pixels a side"
a_file = os.path.join(tmp, "a_file")
open(a_file, "w").close()
good = paths["long_point_array"]
for backend in ("reference", "opengl"):
    common = ["render", good, "--array", "s", "--backend", backend, "--quiet"]
    for size in (("0", "0"), ("100000", "100000"), ("16385", "8"), ("-4", "8")):
        expect("--size %s %s --backend %s" % (size + (backend,)), run(*common, "--size", *size, "-o", out), SIZE)
    small = common + ["--size", "16", "16"]
    deep = os.path.join(tmp, "missing_" + backend, "folder", "out.png")
    r = run(*small, "-o", deep)
    expect("-o in a missing folder --backend %s (made)" % backend, r, None)
    check(os.path.getsize(deep) > 0 if os.path.exists(deep) else False, "the missing folder and the PNG are made")
    expect("-o under a file --backend %s" % backend, run(*small, "-o", os.path.join(a_file, "out.png")),
           "is a file, not a folder")
    expect("-o a folder --backend %s" % backend, run(*small, "-o", tmp), "it is a folder")
    # Unwritable also for root: /proc takes no new files.
    for option in ("-o", "--exr", "--stats"):
        args = (["-o", "/proc/hv_out.png"] if option == "-o" else ["-o", out, option, "/proc/hv_out"])
        expect("%s unwritable --backend %s" % (option, backend), run(*small, *args), "cannot write '/proc/hv_out")
expect("bench --table unwritable", run("bench", good, "--array", "s", "--doi", "none", "--size", "16", "16",
                                       "--frames", "1", "--no-vtk", "--quiet", "--table", "/proc/hv.md"),
       "cannot write '/proc/hv.md'")

# The Python API: read_mesh raises UserError; grids made in memory with a broken face
# stream or short arrays are refused by both backends themselves (hvVTKMesh CheckGrid).
# Each in its own process, so that a crash is a failure here, not the end of the test.
API = r'''
import sys
sys.path.insert(0, %r)
import hybridvolume, hvtest
case = sys.argv[1]
try:
    if case == "read_mesh":
        hybridvolume.read_mesh(sys.argv[2])
    else:
        g = hvtest.grid_from(%r, [(12, list(range(8))), (42, %r)], point_arrays={"s": [0.5] * 16})
        if case == "short_array":
            g.GetPointData().GetArray("s").SetNumberOfTuples(5)
        else:  # the polyhedron's record says 9 faces: it runs past the face array
            faces = g.GetFaces()
            faces.SetValue(g.GetFaceLocations().GetValue(1), 9)
        scene = hybridvolume.load_scene(size=(16, 16))
        if sys.argv[2] == "reference":
            hybridvolume.render_array(g, "s", scene)
        else:
            from hybridvolume.glrender import GLRenderer
            gl = GLRenderer(g, "s", scene)
            gl.supported()
            gl.render()
    print("no error")
except hybridvolume.UserError as e:
    print("UserError: %%s" %% e)
''' % (os.path.dirname(os.path.abspath(__file__)), POINTS, FACES)


def api(*args):
    p = subprocess.run([sys.executable, "-c", API] + list(args), capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout.strip(), p.stderr


for label, args, words in (
        ("read_mesh of the broken face stream", ("read_mesh", paths["faces_count_too_big"]), FACES_BAD),
        ("read_mesh of the broken face stream in a .pvtu", ("read_mesh", paths["faces_count_too_big.pvtu"]), FACES_BAD),
        ("read_mesh of a NaN coordinate", ("read_mesh", paths["nan_coordinate"]), "coordinate nan"),
        ("render_array of a short point array", ("short_array", "reference"),
         "invalid mesh: point array 's' has 5 values for 16 points"),
        ("GLRenderer of a short point array", ("short_array", "opengl"),
         "invalid mesh: point array 's' has 5 values for 16 points"),
        ("render_array of a face stream past its array", ("faces", "reference"),
         "invalid mesh: polyhedron cell 1's face 6 runs past the face array"),
        ("GLRenderer of a face stream past its array", ("faces", "opengl"),
         "invalid mesh: polyhedron cell 1's face 6 runs past the face array")):
    code, stdout, err = api(*args)
    check(code == 0 and stdout.startswith("UserError:") and words in stdout and "Traceback" not in err,
          "Python API, %s: exit %s, %r %r" % (label, code, stdout, err.strip()[-200:]))

finish()
