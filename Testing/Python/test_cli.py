# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The hybridvolume command line: every error path gives one line and exit code 2
(no traceback); `info` on the demo mesh; readers for .vtk, .pvtu and .vtm."""

import json
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOLegacy import vtkUnstructuredGridWriter
from vtkmodules.vtkIOParallelXML import vtkXMLPUnstructuredGridWriter
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter, vtkXMLUnstructuredGridReader
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet

from hvtest import check, finish

mesh = os.environ["HYBRIDVOLUME_DEMO_MESH"]
src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
tmp = tempfile.mkdtemp(prefix="hv_cli_")


def run(*args):
    p = subprocess.run([sys.executable, "-m", "hybridvolume"] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def write(name, text):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text)
    return path


png = os.path.join(tmp, "out.png")
small = ["--size", "32", "32", "--quiet"]
garbage = write("garbage.vtu", "this is not a VTK file\n")
errors = [
    ("missing file", ["render", os.path.join(tmp, "none.vtu"), "--array", "Temperature", "-o", png], "no such file"),
    ("unreadable file", ["render", garbage, "--array", "Temperature", "-o", png], "cannot read"),
    ("unsupported type", ["render", write("mesh.xyz", "1 2 3"), "--array", "T", "-o", png], "unsupported file type"),
    ("unknown array", ["render", mesh, "--array", "Temperatur", "-o", png], "unknown array 'Temperatur'"),
    ("unknown DOI array", ["render", mesh, "--array", "Temperature", "--doi", "DIO", "-o", png], "unknown DOI array"),
    ("unknown DOI array in the scene", ["render", mesh, "--array", "Temperature", "--tf",
                                        write("tf6.json", '{"doi": "DIO"}'), "-o", png], "unknown DOI array 'DIO'"),
    ("unknown tf key", ["render", mesh, "--array", "Temperature", "--tf", write("tf1.json", '{"focus_opacty": 0.5}'), "-o", png],
     'unknown key "focus_opacty"'),
    ("unknown camera key", ["render", mesh, "--array", "Temperature", "--camera", write("c.json", '{"positon": [0, 0, 1]}'), "-o", png],
     'unknown key "positon"'),
    ("bad window range", ["render", mesh, "--array", "Temperature", "--tf", write("tf2.json", '{"window": [5, 1]}'), "-o", png],
     "window"),
    ("bad opacity", ["render", mesh, "--array", "Temperature", "--tf", write("tf3.json", '{"focus_opacity": 2}'), "-o", png],
     "focus_opacity"),
    ("bad brush range", ["render", mesh, "--array", "Temperature", "--brush", "Temperature:400:300", "-o", png], "LO <= HI"),
    ("malformed brush", ["render", mesh, "--array", "Temperature", "--brush", "Temperature:x:300", "-o", png], "must be numbers"),
    ("bad JSON", ["render", mesh, "--array", "Temperature", "--tf", write("tf4.json", '{"window": [1, 2],'), "-o", png], "JSON"),
    ("unknown brush key in tf", ["render", mesh, "--array", "Temperature",
                                 "--tf", write("tf5.json", json.dumps({"doi": {"brushes": [{"array": "T", "range": [0, 1], "smoth": 1}]}})), "-o", png],
     "doi"),
    ("time on static data", ["render", mesh, "--array", "Temperature", "--time", "1", "-o", png], "no time steps"),
    ("missing vector component", ["render", mesh, "--array", "Velocity", "--component", "3", "-o", png],
     "no component 3"),
    ("component of a scalar", ["render", mesh, "--array", "Temperature", "--component", "1", "--backend", "reference",
                               "-o", png], "no component 1"),
    ("opacity with doi", ["render", mesh, "--array", "Temperature", "--tf",
                          write("tf7.json", '{"opacity": [[0, 0], [1, 1]], "doi": "DOI"}'), "-o", png], "not both"),
    ("bad opacity rows", ["render", mesh, "--array", "Temperature", "--tf",
                          write("tf8.json", '{"opacity": [[0.5, 0], [0.2, 1]]}'), "-o", png], "increase"),
    ("bad size", ["render", mesh, "--array", "Temperature", "--size", "0", "10", "-o", png], "size"),
    ("negative size", ["render", mesh, "--array", "Temperature", "--size", "-5", "5", "-o", png], "size"),
    # Numeric options out of range: one line, not a traceback or a silent default.
    ("budget nan", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--budget", "nan", "-o", png], "--budget"),
    ("budget inf", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--budget", "inf", "-o", png], "--budget"),
    ("budget too large", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--budget", "1e30", "-o", png], "--budget"),
    ("negative budget", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--budget", "-1", "-o", png], "--budget"),
    ("structured tolerance nan", ["render", mesh, "--array", "Temperature", "--backend", "opengl",
                                  "--structured-tolerance", "nan", "-o", png], "--structured-tolerance"),
    ("structured tolerance above 1", ["render", mesh, "--array", "Temperature", "--backend", "opengl",
                                      "--structured-tolerance", "2", "-o", png], "--structured-tolerance"),
    ("negative bricks", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--bricks", "-5", "-o", png], "--bricks"),
    ("too many bricks", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--bricks", "1" + "0" * 25, "-o", png],
     "--bricks"),
    ("negative frames", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--frames", "-1", "-o", png], "--frames"),
    ("bench zero frames", ["bench", mesh, "--array", "Temperature", "--doi", "none", "--no-vtk", "--frames", "0"], "--frames"),
    ("time nan", ["render", mesh, "--array", "Temperature", "--time", "nan", "-o", png], "finite"),
    ("progressive interactive", ["render", mesh, "--array", "Temperature", "--backend", "opengl", "--progressive", "2",
                                 "--quality", "interactive", "-o", png], "interactive"),
]
for label, args, text in errors:
    code, out, err = run(*args)
    lines = [l for l in err.splitlines() if l.strip()]
    ok = code == 2 and len(lines) == 1 and text in lines[0] and "Traceback" not in err
    check(ok, "%s: exit %d, %r" % (label, code, lines[0] if lines else err))

# info on the demo mesh: the counts VTK itself reports.
code, out, err = run("info", mesh)
r = vtkXMLUnstructuredGridReader()
r.SetFileName(mesh)
r.Update()
g = r.GetOutput()
check(code == 0 and ("cells: %d" % g.GetNumberOfCells()) in out and ("points: %d" % g.GetNumberOfPoints()) in out,
      "info prints the cell and point counts")
for name in ("vtkTetra", "vtkHexahedron", "vtkWedge", "vtkPyramid", "vtkPolyhedron", "'Temperature'", "'DOI'",
             "time steps: none"):
    check(name in out, "info lists %s" % name)
check("bricks:" in out, "info reports the bricks")

# Other readers give the same image as the .vtu.
code, _, err = run("render", mesh, "--array", "Temperature", "-o", os.path.join(tmp, "vtu.png"), *small)
check(code == 0, "render the .vtu (%s)" % err.strip())
w = vtkUnstructuredGridWriter()
w.SetFileName(os.path.join(tmp, "mesh.vtk"))
w.SetFileTypeToBinary()
w.SetInputData(g)
w.Write()
pw = vtkXMLPUnstructuredGridWriter()
pw.SetFileName(os.path.join(tmp, "mesh.pvtu"))
pw.SetNumberOfPieces(2)
pw.SetDataModeToBinary()
pw.SetInputData(g)
pw.Write()
mb = vtkMultiBlockDataSet()
mb.SetBlock(0, g)
mw = vtkXMLMultiBlockDataWriter()
mw.SetFileName(os.path.join(tmp, "mesh.vtm"))
mw.SetDataModeToBinary()
mw.SetInputData(mb)
mw.Write()
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402
import hybridvolume  # noqa: E402


def load(path):
    rd = vtkPNGReader()
    rd.SetFileName(path)
    rd.Update()
    return vtk_to_numpy(rd.GetOutput().GetPointData().GetScalars()).astype(int)


base = load(os.path.join(tmp, "vtu.png"))
for ext in ("vtk", "pvtu", "vtm"):
    out_png = os.path.join(tmp, ext + ".png")
    code, _, err = run("render", os.path.join(tmp, "mesh." + ext), "--array", "Temperature", "-o", out_png, *small)
    diff = np.abs(load(out_png) - base).max() if code == 0 else -1
    # .pvtu pieces duplicate their shared points: the image may differ by rounding.
    check(code == 0 and 0 <= diff <= 1, ".%s reader gives the .vtu image (max diff %d/255) %s" % (ext, diff, err.strip()))
# A progress bar on stderr (forced on without a terminal), silent with --quiet (the
# reference backend's render has one; the OpenGL backend's frames have none).
env = dict(os.environ, HYBRIDVOLUME_PROGRESS="1")
p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "Temperature", "--size", "48", "48",
                    "--backend", "reference", "-o", os.path.join(tmp, "p.png")], capture_output=True, text=True, env=env)
check(p.returncode == 0 and "rendering" in p.stderr and "100%" in p.stderr and "reading" in p.stderr,
      "progress bars for reading and rendering on stderr")
p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "Temperature", "--size", "48", "48",
                    "--backend", "reference", "--quiet", "-o", os.path.join(tmp, "q.png")], capture_output=True, text=True,
                   env=env)
check(p.returncode == 0 and p.stderr.strip() == "" and p.stdout.strip() == "", "--quiet prints nothing")

# The OpenGL backend draws the image of the reference backend (still preset, 8-bit).
ref_png, gl_png = os.path.join(tmp, "ref.png"), os.path.join(tmp, "gl.png")
scene_args = ["--tf", os.path.join(src, "Testing/Data/demo_tf.json"), "--camera", os.path.join(src, "Testing/Data/demo_camera.json"),
              "--size", "96", "96", "--quiet"]
c1, _, e1 = run("render", mesh, "--array", "Temperature", "--backend", "reference", "-o", ref_png, *scene_args)
stats = os.path.join(tmp, "gl.json")
c2, _, e2 = run("render", mesh, "--array", "Temperature", "--backend", "opengl", "-o", gl_png, "--exr",
                os.path.join(tmp, "gl.exr"), "--stats", stats, *scene_args)
check(c1 == 0 and c2 == 0, "both backends render (%s %s)" % (e1.strip(), e2.strip()))
if c1 == 0 and c2 == 0:
    a, b = load(ref_png) / 255.0, load(gl_png) / 255.0
    rmse = float(np.sqrt(((a - b) ** 2).mean()))
    check(rmse <= 2 / 255, "OpenGL backend vs reference backend: RMSE %.5f (bound %.5f)" % (rmse, 2 / 255))
    st = json.load(open(stats))
    keys = {"first_frame_ms", "frame_ms", "frames", "prep_ms", "bricks", "texture_bytes", "texture_budget_bytes",
            "quality", "camera", "renderer", "version"}
    check(keys <= set(st) and "llvmpipe" in st["renderer"].lower() or "mesa" in st["renderer"].lower(),
          "stats file has the keys of scene-files.md and the GL renderer (%s)" % st.get("renderer"))
    b = st.get("bricks", {})
    check(b.get("resident", 0) >= 1 and b.get("evicted", -1) == 0,
          "stats: the bricks in view are resident, none evicted in one view (%s)" % b)
# --structured-tolerance reaches the mapper: 0 walks every brick the budget fits, 1 none.
tol_stats = {}
for tol in ("0", "1"):
    path = os.path.join(tmp, "tol%s.json" % tol)
    c, _, e = run("render", mesh, "--array", "Temperature", "--backend", "opengl", "--bricks", "4000",
                  "--structured-tolerance", tol, "-o", os.path.join(tmp, "tol%s.png" % tol), "--stats", path,
                  *scene_args)
    tol_stats[tol] = json.load(open(path))["bricks"] if c == 0 else {}
b0, b1 = tol_stats["0"], tol_stats["1"]
check(b0.get("walked", 0) > 0 and b0.get("accurate_structured", -1) == 0 and b1.get("walked", -1) == 0 and
      b1.get("accurate_structured", 0) == b1.get("resident", -1) - b1.get("empty", 0),
      "--structured-tolerance 0 walks the bricks, 1 keeps every brick in view structured (%s / %s)" % (b0, b1))
# Progressive rendering: partial images of 2 bricks each, the last one the full image.
prog_png = os.path.join(tmp, "prog.png")
prog_stats, single_stats = os.path.join(tmp, "prog.json"), os.path.join(tmp, "single.json")
c3, _, e3 = run("render", mesh, "--array", "Temperature", "--backend", "opengl", "--bricks", "4000",
                "--progressive", "2", "-o", prog_png, "--stats", prog_stats, *scene_args)
parts = sorted(f for f in os.listdir(tmp) if f.startswith("prog.part"))
if c3 == 0 and len(parts) > 1:
    last, full, first = (load(os.path.join(tmp, n)) for n in (parts[-1], "prog.png", parts[0]))
    check(np.abs(last - full).max() == 0 and np.abs(first - full).max() > 0,
          "--progressive 2: %d partial images, the first partial, the last the full image" % len(parts))
    # The stats' culled bricks are those outside the view, as without --progressive (not
    # the bricks left out of the last batch).
    c4, _, e4 = run("render", mesh, "--array", "Temperature", "--backend", "opengl", "--bricks", "4000",
                    "-o", os.path.join(tmp, "single.png"), "--stats", single_stats, *scene_args)
    bp = json.load(open(prog_stats))["bricks"]
    bs = json.load(open(single_stats))["bricks"] if c4 == 0 else {}
    total = bs.get("unstructured", 0) + bs.get("structured", 0) + bs.get("empty", 0)
    check(c4 == 0 and bp["culled"] == bs["culled"] and bs["culled"] + bs["resident"] == total,
          "--progressive: culled bricks as a single render's (%s vs %s)" % (bp, bs))
else:
    check(False, "--progressive 2 writes partial images (%d, %s)" % (len(parts), e3.strip()))
code, _, err = run("render", mesh, "--array", "Temperature", "--backend", "reference", "--progressive", "2", "-o", png,
                   *small)
check(code == 2 and "--backend opengl" in err, "--progressive with the reference backend: exit 2 (%s)" % err.strip())

# Bad input that renders, with a warning where the reference renderer gives one: both
# backends exit 0 and draw the same image.
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter  # noqa: E402
import hvtest  # noqa: E402


def write_grid(name, grid):
    path = os.path.join(tmp, name)
    wr = vtkXMLUnstructuredGridWriter()
    wr.SetFileName(path)
    wr.SetInputData(grid)
    wr.Write()
    return path


def both_backends(path, *extra, label):
    """Renders with both backends; returns ((rc, stderr, image) reference, (...) OpenGL)."""
    out = []
    for backend in ("reference", "opengl"):
        o = os.path.join(tmp, "%s_%s.png" % (label, backend))
        code, _, err = run("render", path, "--array", "s", "--doi", "none", "--backend", backend, "--size", "32", "32",
                           "-o", o, *extra)
        out.append((code, err, load(o) / 255.0 if code == 0 else None))
    return out


def rmse(a, b):
    return float(np.sqrt(((a - b) ** 2).mean())) if a is not None and b is not None else float("inf")


box_pts, box_cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (4, 4, 4))
ramp = [(x + y + z) / 3.0 for x, y, z in box_pts]
NAN_WARNING = "NaN or Inf values of 's' are rendered transparent"

# One Inf value: the default window is the finite values' range (not up to Inf, which
# made the OpenGL image one colour), and both backends warn.
inf_vals = list(ramp)
inf_vals[len(ramp) // 2] = float("inf")
(rc_r, err_r, img_r), (rc_g, err_g, img_g) = both_backends(
    write_grid("inf.vtu", hvtest.grid_from(box_pts, box_cells, point_arrays={"s": inf_vals})), label="inf")
check(rc_r == 0 and rc_g == 0 and rmse(img_r, img_g) < 0.02,
      "one Inf scalar: the OpenGL image is the reference's (RMSE %.4f; %s)" % (rmse(img_r, img_g), err_g.strip()))
check("1 " + NAN_WARNING in err_r and "1 " + NAN_WARNING in err_g,
      "one Inf scalar: both backends warn (%r / %r)" % (err_r.strip(), err_g.strip()))
# NaN values: the same warning from both backends.
nan_vals = [float("nan") if i % 7 == 0 else v for i, v in enumerate(ramp)]
n_nan = sum(1 for v in nan_vals if v != v)
(rc_r, err_r, img_r), (rc_g, err_g, img_g) = both_backends(
    write_grid("nan.vtu", hvtest.grid_from(box_pts, box_cells, point_arrays={"s": nan_vals})), label="nan")
check(rc_r == 0 and rc_g == 0 and ("%d %s" % (n_nan, NAN_WARNING)) in err_g and ("%d %s" % (n_nan, NAN_WARNING)) in err_r,
      "NaN scalars: both backends warn (%r / %r)" % (err_r.strip(), err_g.strip()))
# No finite value at all: no window from the data (the reference's dummy window), exit 0,
# the reference's image (the boundary only) and the warning; no internal sentinel.
(rc_r, err_r, img_r), (rc_g, err_g, img_g) = both_backends(
    write_grid("allnan.vtu", hvtest.grid_from(box_pts, box_cells, point_arrays={"s": [float("nan")] * len(ramp)})),
    label="allnan")
check(rc_r == 0 and rc_g == 0 and rmse(img_r, img_g) < 0.02 and ("%d %s" % (len(ramp), NAN_WARNING)) in err_g,
      "all scalars NaN: OpenGL exit 0, the reference image (RMSE %.4f), the warning (%r)"
      % (rmse(img_r, img_g), err_g.strip()))

# Points without cells: a background image, exit 0, and a warning (both backends).
(rc_r, err_r, img_r), (rc_g, err_g, img_g) = both_backends(
    write_grid("points.vtu", hvtest.grid_from(box_pts, [], point_arrays={"s": ramp})), label="points")
check(rc_r == 0 and rc_g == 0 and img_r.max() == 0 and img_g.max() == 0 and
      all("warning: the mesh has no cells: nothing to render" in e for e in (err_r, err_g)),
      "points without cells: background image, exit 0, a warning (%r / %r)" % (err_r.strip(), err_g.strip()))

# The mesh behind the camera: VTK culls the volume; still a background image (exit 0),
# the EXR and a valid stats file, as the reference backend; bench too.
box = write_grid("box.vtu", hvtest.grid_from(box_pts, box_cells, point_arrays={"s": ramp}))
away = write("away.json", json.dumps({"position": [0.5, 0.5, 3.0], "focal_point": [0.5, 0.5, 6.0],
                                      "view_up": [0, 1, 0], "view_angle": 30.0}))
away_stats, away_exr = os.path.join(tmp, "away.json.stats"), os.path.join(tmp, "away.exr")
(rc_r, err_r, img_r), (rc_g, err_g, img_g) = both_backends(box, "--camera", away, "--stats", away_stats,
                                                           "--exr", away_exr, label="away")
try:
    away_ok = json.load(open(away_stats))["backend"] == "opengl"
except (OSError, ValueError, KeyError):
    away_ok = False
check(rc_r == 0 and rc_g == 0 and img_r.max() == 0 and img_g.max() == 0 and away_ok and os.path.getsize(away_exr) > 0,
      "mesh behind the camera: OpenGL background image, EXR, stats (%d, %s)" % (rc_g, err_g.strip()[-200:]))
code, _, err = run("bench", box, "--array", "s", "--doi", "none", "--camera", away, "--size", "16", "16", "--frames", "1",
                   "--no-vtk", "--quiet")
check(code == 0 and "Traceback" not in err, "bench with the mesh behind the camera: exit %d (%s)" % (code, err.strip()[-200:]))

# bench's VTK resample-gpu row on polyhedra with threads: VTK 9.2's vtkPolyhedron::IsInside
# is not thread safe (vtkMath::Random) and aborted; the bench resamples polyhedra on one thread.
faces = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
p_pts, p_cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (8, 8, 8))
p_cells = [(42, [[c[i] for i in f] for f in faces]) if k % 16 == 0 else (t, c) for k, (t, c) in enumerate(p_cells)]
poly = write_grid("poly.vtu", hvtest.grid_from(p_pts, p_cells, point_arrays={"s": [x for x, _, _ in p_pts]}))
p = subprocess.run([sys.executable, "-m", "hybridvolume", "bench", poly, "--array", "s", "--doi", "none", "--size", "16", "16",
                    "--frames", "1", "--quiet"], capture_output=True, text=True,
                   env=dict(os.environ, VTK_SMP_BACKEND_IN_USE="STDThread"))
check(p.returncode == 0 and "VTK resample-gpu" in p.stdout,
      "bench on polyhedra with threads: exit 0, a resample-gpu row (%d, %s)" % (p.returncode, p.stderr.strip()[-200:]))

# Without OpenGL 3.3 (Mesa told to offer 3.1) the OpenGL backend says so and exits 2:
# vtkHybridVolumeMapper::IsSupported is false with its message.
env = dict(os.environ, MESA_GL_VERSION_OVERRIDE="3.1", MESA_GLSL_VERSION_OVERRIDE="140")
p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "Temperature", "--backend", "opengl",
                    "--size", "32", "32", "--quiet", "-o", os.path.join(tmp, "gl31.png")], capture_output=True, text=True, env=env)
lines = [l for l in p.stderr.splitlines() if l.strip()]
check(p.returncode == 2 and len(lines) == 1 and "needs OpenGL 3.3" in lines[0] and "--backend reference" in lines[0],
      "no OpenGL 3.3: one clear line, exit 2 (%d, %r)" % (p.returncode, lines))


# The default backend is the OpenGL mapper; without OpenGL 3.3 (Mesa told to offer 3.1,
# or no X display) the reference backend renders, after one note on stderr; an explicit
# --backend reference renders with the reference backend, without the note.
def render_default(name, *extra, env=None):
    out, st = os.path.join(tmp, name + ".png"), os.path.join(tmp, name + ".json")
    p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "Temperature", "--size", "32", "32",
                        "-o", out, "--stats", st, *extra], capture_output=True, text=True, env=env or os.environ)
    try:
        backend = json.load(open(st))["backend"]
    except (OSError, ValueError, KeyError):
        backend = None
    return p.returncode, [l for l in p.stderr.splitlines() if l.strip()], backend, (load(out) if p.returncode == 0 else None)


NOTE = "the OpenGL backend cannot run here"
code, lines, backend, img_default = render_default("default")
check(code == 0 and backend == "opengl" and not any(NOTE in l for l in lines),
      "no --backend: the OpenGL backend renders (exit %d, stats backend %r, %r)" % (code, backend, lines))
code, lines, backend, img_ref = render_default("explicit_ref", "--backend", "reference")
check(code == 0 and backend == "reference" and not any(NOTE in l for l in lines),
      "--backend reference: the reference backend renders, no note (exit %d, %r, %r)" % (code, backend, lines))
code, lines, backend, img_gl31 = render_default("fallback31", env=env)
check(code == 0 and backend == "reference" and len(lines) == 1 and NOTE in lines[0] and "needs OpenGL 3.3" in lines[0]
      and "--backend reference" in lines[0],
      "no --backend, no OpenGL 3.3: one note, then the reference backend (exit %d, %r, %r)" % (code, backend, lines))
check(img_gl31 is not None and img_ref is not None and np.abs(img_gl31 - img_ref).max() == 0,
      "the fallback's image is the reference backend's")
# No X display and VTK's X window (HYBRIDVOLUME_OPENGL_WINDOW=x): the reference backend.
no_x = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
no_x["HYBRIDVOLUME_OPENGL_WINDOW"] = "x"
code, lines, backend, _ = render_default("fallback_nox", env=no_x)
check(code == 0 and backend == "reference" and len(lines) == 1 and NOTE in lines[0] and "no X display" in lines[0],
      "no --backend, no X display: one note, then the reference backend (exit %d, %r, %r)" % (code, backend, lines))
code, lines, _, _ = render_default("nox_opengl", "--backend", "opengl", env=no_x)
check(code == 2 and len(lines) == 1 and NOTE in lines[0],
      "--backend opengl without an X display: one line, exit 2 (%d, %r)" % (code, lines))
code, lines, _, _ = render_default("fallback_quiet", "--quiet", env=env)
check(code == 0 and lines == [], "the fallback with --quiet prints nothing (%d, %r)" % (code, lines))

# Without X through EGL (Rendering/EGL, where built): no DISPLAY selects the EGL window,
# the OpenGL backend renders, and its image is the one rendered through X (same Mesa
# rasterizer: the bound is 1/255 per channel; 0 measured). A device that does not exist,
# or a device index that is none, is one line and exit 2.
if hasattr(hybridvolume, "vtkHybridVolumeEGLRenderWindow"):
    egl = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "HYBRIDVOLUME_OPENGL_WINDOW")}
    code, lines, backend, img_egl = render_default("egl", env=egl)
    check(code == 0 and backend == "opengl" and lines == [],
          "no DISPLAY: the OpenGL backend renders through EGL (exit %d, %r, %r)" % (code, backend, lines))
    if os.environ.get("DISPLAY") and img_egl is not None and img_default is not None:
        diff = np.abs(img_egl.astype(float) - img_default.astype(float)).max()
        check(diff <= 1.0, "EGL and GLX give the same image: max difference %.1f/255 (bound 1)" % diff)
    for device, expected in (("7", "EGL device 7 does not exist"), ("abc", "not a device index")):
        code, lines, _, _ = render_default("egl_device_" + device, "--backend", "opengl",
                                           env=dict(egl, HYBRIDVOLUME_EGL_DEVICE=device))
        check(code == 2 and len(lines) == 1 and expected in lines[0],
              "HYBRIDVOLUME_EGL_DEVICE=%s: one line, exit 2 (%d, %r)" % (device, code, lines))
    # No EGL library (named by HYBRIDVOLUME_EGL_LIBRARY, as a machine without libEGL has
    # none): one line, exit 2; without --backend, the reference backend after its note.
    no_lib = dict(egl, HYBRIDVOLUME_EGL_LIBRARY=os.path.join(tmp, "missing", "libEGL.so.1"))
    code, lines, _, _ = render_default("egl_nolib", "--backend", "opengl", env=no_lib)
    check(code == 2 and len(lines) == 1 and "could not be loaded" in lines[0] and "needs OpenGL 3.3" in lines[0],
          "no EGL library: one line with the reason, exit 2 (%d, %r)" % (code, lines))
    code, lines, backend, _ = render_default("egl_nolib_default", env=no_lib)
    check(code == 0 and backend == "reference" and len(lines) == 1 and "could not be loaded" in lines[0],
          "no EGL library, no --backend: one note, the reference backend (%d, %r, %r)" % (code, backend, lines))
finish()
