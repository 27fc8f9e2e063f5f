# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""GUI smoke test of the ParaView plugin: the real `paraview` client (not pvpython), with
`--dr` (no user settings), under the test display ($DISPLAY), plays
test_paraview_gui.xml (ParaView's QtTesting XML playback, `--test-script ... --exit`):

- the plugin is loaded by the GUI (`--plugin-search-paths` + `--plugins=HybridVolume`);
- File > Open the demo mesh, Apply; the Hybrid Volume group is hidden for Surface;
- the properties panel's Representation combo box -> "Hybrid Volume" (the toolbar's
  combo box follows); colour by Pressure in the colour toolbar (the file's active point
  scalars are Temperature);
- the panel's Hybrid Volume widgets exist and are shown (DOIArray, FocusOpacity,
  ContextOpacity, BoundaryMode, BoundaryColor, Quality; pqcheck on their Qt properties);
- the camera toolbar's isometric view, the colour legend off (toolbar buttons);
- a first screenshot (in the GUI's Python shell, of the GUI's view); FocusOpacity 0.8 ->
  0.2 in its line edit (a display property: applied at once, Apply stays disabled, which
  is checked; Apply is pressed anyway); a second screenshot.

Playback exits non-zero when a widget is missing or a pqcheck fails. The Python steps
(test_paraview_gui_steps.py, run in the GUI's shell) record the GUI proxies' and the
mapper's state; this script checks them and the screenshots: the first shows the volume
(more than 5% of the pixels off the background), re-rendering the same scene changes
nothing, and the widget change re-rendered the GUI's view by itself with the new value and
changed the image (mean absolute RGB difference above 0.003; about 0.009 seen).

    test_paraview_gui.py [PARAVIEW] [--expect-failure no-plugin|wrong-representation|no-change]

With --expect-failure the scenario is broken on purpose (no plugin; a representation name
the GUI does not offer; FocusOpacity "changed" to its own value) and the script exits 0
only when the test then fails, non-zero when it would pass."""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

HERE = os.path.dirname(os.path.abspath(__file__))
LIT_FRACTION = 0.05  # of the first screenshot's pixels off the background (> 0.05 in a channel)
CHANGE_MAD = 0.003  # mean absolute RGB difference (0..1) between the two screenshots
NOISE_MAD = 0.0005  # most mean absolute difference between two renders of one scene
TIMEOUT = 100  # seconds for the GUI run

parser = argparse.ArgumentParser()
parser.add_argument("paraview", nargs="?", default=shutil.which("paraview") or "paraview")
parser.add_argument("--expect-failure", choices=["no-plugin", "wrong-representation", "no-change"])
parser.add_argument("--keep", action="store_true", help="keep the output folder")
args = parser.parse_args()

if not os.environ.get("DISPLAY"):
    # The Qt client needs a display: the suite's pass without X (EGL) skips it (ctest's
    # SKIP_RETURN_CODE); the pass under Xvfb runs it.
    print("SKIP: the ParaView GUI needs an X display (DISPLAY is unset)")
    sys.exit(77)

mesh = os.environ["HYBRIDVOLUME_DEMO_MESH"]
plugin = os.environ["HYBRIDVOLUME_PLUGIN"]
out = tempfile.mkdtemp(prefix="hv_pvgui_")
failures = []


def check(ok, what):
    print(("OK   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)
    return ok


def finish():
    print("%d failures" % len(failures))
    ok = not failures
    if args.expect_failure:
        ok = bool(failures)
        print(("OK   " if ok else "FAIL ") + "--expect-failure %s: the test %s" % (
            args.expect_failure, "fails, as it must" if ok else "passes although the scenario is broken"))
    if ok and not args.keep:
        shutil.rmtree(out, ignore_errors=True)
    else:
        print("output kept in " + out)
    sys.exit(0 if ok else 1)


if not check(os.path.isfile(plugin), "plugin file exists: " + plugin) or \
        not check(os.path.isfile(mesh), "demo mesh exists: " + mesh):
    finish()

# The playback, with the mesh's own file name; broken on purpose for --expect-failure.
xml = open(os.path.join(HERE, "test_paraview_gui.xml")).read()
xml = xml.replace("$PARAVIEW_DATA_ROOT/demo.vtu", "$PARAVIEW_DATA_ROOT/" + os.path.basename(mesh))
if args.expect_failure == "wrong-representation":
    xml = xml.replace('command="set_string" arguments="Hybrid Volume"', 'command="set_string" arguments="Hybrid Volumes"')
if args.expect_failure == "no-change":
    xml = xml.replace('command="set_string" arguments="0.2"', 'command="set_string" arguments="0.8"')
script = os.path.join(out, "test_paraview_gui.xml")
with open(script, "w") as f:
    f.write(xml)

env = dict(os.environ)
env["HV_GUI_OUT"] = out
env["HV_GUI_STEPS"] = os.path.join(HERE, "test_paraview_gui_steps.py")
# Nothing of the user's: --dr skips the settings, and the settings file the run writes
# (ParaView5.11.0-dr.ini) and Qt's runtime folder go to the output folder too.
for var, sub in (("XDG_RUNTIME_DIR", "runtime"), ("XDG_CONFIG_HOME", "config")):
    env[var] = os.path.join(out, sub)
    os.mkdir(env[var], 0o700)
env.setdefault("PQOBJECTNAMING_MATCH_LIMIT", "20")  # names listed when a widget is missing
cmd = [args.paraview, "--dr", "--data-directory=" + os.path.dirname(os.path.abspath(mesh))]
if args.expect_failure != "no-plugin":
    cmd += ["--plugin-search-paths=" + os.path.dirname(os.path.abspath(plugin)),
            "--plugins=" + os.path.splitext(os.path.basename(plugin))[0]]
cmd += ["--test-script=" + script, "--exit"]
print("running: " + " ".join(cmd))
sys.stdout.flush()
t0 = time.time()
try:
    run = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=TIMEOUT)
    log, rc = run.stdout.decode(errors="replace"), run.returncode
except subprocess.TimeoutExpired as e:
    log, rc = (e.stdout or b"").decode(errors="replace"), None
print(log.rstrip())
print("paraview ran %.1f s" % (time.time() - t0))
check(rc == 0, "GUI playback succeeded (every widget found, every pqcheck held): exit status %s" % (
    "timeout after %d s" % TIMEOUT if rc is None else rc))
check("Success =  true" in log or "Success = true" in log, "playback reports success")

try:
    steps = json.load(open(os.path.join(out, "steps.json")))
except (OSError, ValueError) as e:
    steps = {}
    check(False, "the GUI's Python steps recorded their results (%s)" % e)
for name in ("loaded", "first", "second"):
    step = steps.get(name)
    if not check(step is not None and "error" not in step, "GUI Python step '%s' ran" % name) and step:
        print(step["error"])
loaded, first, second = (steps.get(n) or {} for n in ("loaded", "first", "second"))
if loaded:
    check(loaded.get("prototype") is True, "the GUI's session knows the plugin's HybridVolumeRepresentation")
for name, s in (("first", first), ("second", second)):
    if "representation" not in s:
        continue
    check(s["representation"] == "Hybrid Volume", "%s: display representation %r" % (name, s["representation"]))
    check(s["color_array"] == ["POINTS", "Pressure"], "%s: coloured by %r" % (name, s["color_array"]))
    check(s["mapper_array"] == "Pressure", "%s: the mapper renders array %r" % (name, s["mapper_array"]))
    check(s["mapper_class"] == "vtkOpenGLHybridVolumeMapper", "%s: mapper %s" % (name, s["mapper_class"]))
    check(s.get("doi_array") == "None (opacity editor)",
          "%s: DOIArray %r by default (the opacity editor rules), BoundaryMode %s" % (
              name, s.get("doi_array"), s.get("boundary_mode")))
if "focus_opacity" in first:
    check(abs(first["focus_opacity"] - 0.8) < 1e-9 and abs(first["mapper_focus_opacity"] - 0.8) < 1e-9,
          "first: FocusOpacity 0.8 (default) on the proxy and the mapper")
if "focus_opacity" in second:
    check(abs(second["focus_opacity"] - 0.2) < 1e-9 and abs(second["mapper_focus_opacity"] - 0.2) < 1e-9,
          "second: FocusOpacity %g on the proxy, %g on the mapper (0.2 typed into the panel)" % (
              second["focus_opacity"], second["mapper_focus_opacity"]))
    renders = second.get("renders_after_change", [])
    check(any(abs(v - 0.2) < 1e-9 for v in renders),
          "the widget change re-rendered the GUI's view by itself (FocusOpacity at its renders: %s)" % renders)


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)[..., :3].astype(float) / 255


shots = {n: os.path.join(out, n + ".png") for n in ("first", "first_again", "second")}
if all(os.path.isfile(p) for p in shots.values()):
    a, again, b = (load(shots[n]) for n in ("first", "first_again", "second"))
    corners = np.array([a[0, 0], a[0, -1], a[-1, 0], a[-1, -1]])
    background = corners[0]
    check(np.abs(corners - background).max() < 1.5 / 255, "screenshot %dx%d, background %s in every corner" % (
        a.shape[1], a.shape[0], np.round(background * 255).astype(int).tolist()))
    lit = float((np.abs(a - background).max(axis=2) > 0.05).mean())
    check(lit > LIT_FRACTION, "the first screenshot shows the volume: %.1f%% of pixels off the background (> %.0f%%)" % (
        100 * lit, 100 * LIT_FRACTION))
    if check(a.shape == again.shape == b.shape, "screenshots of one size"):
        noise = float(np.abs(a - again).mean())
        change = float(np.abs(a - b).mean())
        check(noise <= NOISE_MAD, "the same scene renders the same image: mean abs difference %.5f (<= %.4f)" % (
            noise, NOISE_MAD))
        check(change > CHANGE_MAD, "FocusOpacity 0.8 -> 0.2 changes the image: mean abs difference %.5f (> %.3f)" % (
            change, CHANGE_MAD))
else:
    check(False, "the GUI saved the screenshots (%s)" % ", ".join(n for n, p in shots.items() if not os.path.isfile(p)))
finish()
