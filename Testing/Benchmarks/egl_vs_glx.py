# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Frame times through the EGL window (no DISPLAY) against VTK's X window, one process
per mode and run, alternating: egl_vs_glx.py BUILD DISPLAY [RUNS]. Scenes: the built-in
demo (still, interactive) and, where /tmp/foreign holds it (Testing/Data/
make_foreign_meshes.py and bench_foreign.py write it), the gmsh duct of 150K cells."""
import json, os, subprocess, statistics, sys
build = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else "build"
display = sys.argv[2] if len(sys.argv) > 2 else os.environ.get("DISPLAY", ":0")
runs = int(sys.argv[3]) if len(sys.argv) > 3 else 4
source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scenes = [("demo still", ["data/demo.vtu", "--array", "Temperature", "--tf", source + "/Testing/Data/demo_tf.json", "--camera", source + "/Testing/Data/demo_camera.json", "--quality", "still"]),
          ("demo interactive", ["data/demo.vtu", "--array", "Temperature", "--tf", source + "/Testing/Data/demo_tf.json", "--camera", source + "/Testing/Data/demo_camera.json", "--quality", "interactive"]),
          ("duct150k still", ["/tmp/foreign/bench/duct.vtu", "--array", "smooth", "--tf", "/tmp/foreign/scenes/duct150k_smooth_tf.json", "--camera", "/tmp/foreign/scenes/duct150k_camera.json", "--quality", "still"])]
res = {}
if not os.path.exists("/tmp/foreign/bench/duct.vtu"):
    scenes = scenes[:2]
for rep in range(runs):
    for name, args in scenes:
        for mode in (("egl", "x") if rep % 2 == 0 else ("x", "egl")):
            env = dict(os.environ, HYBRIDVOLUME_OPENGL_WINDOW=mode)
            if mode == "egl":
                env.pop("DISPLAY", None)
            else:
                env["DISPLAY"] = display
            p = subprocess.run([build + "/bin/hybridvolume", "render"] + args + ["--size", "512", "512", "--frames", "5", "-o", "/tmp/eb.png", "--stats", "/tmp/eb.json", "--quiet"], cwd=build, env=env, capture_output=True, text=True)
            if p.returncode:
                print(name, mode, p.stderr[-300:]); continue
            d = json.load(open("/tmp/eb.json"))
            res.setdefault((name, mode), []).append((d["frame_ms"], d["first_frame_ms"]))
for name, _ in scenes:
    e = res.get((name, "egl"), []); x = res.get((name, "x"), [])
    if not e or not x: continue
    me = statistics.median(f for f, _ in e); mx = statistics.median(f for f, _ in x)
    fe = statistics.median(f for _, f in e); fx = statistics.median(f for _, f in x)
    print("%-18s frame EGL %7.1f ms  GLX %7.1f ms  ratio %.3f   first EGL %7.0f  GLX %7.0f ms  (%d runs each; per-run frame ms EGL %s GLX %s)" % (
        name, me, mx, me / mx, fe, fx, len(e), [round(f) for f, _ in e], [round(f) for f, _ in x]))
