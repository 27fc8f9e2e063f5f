#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Accuracy sweep: the OpenGL backend at every preset, bricking and budget against the
CPU reference backend, on demo meshes generated with different options (a table, not
a test; run with Debian's /usr/bin/python3 and a DISPLAY).

  /usr/bin/python3 Testing/Benchmarks/sweep_presets.py BUILD_DIR [--resolution N] [--size S]
      [--presets interactive,still,...] [--boundaries none,silhouette,surface]

Each row: mesh variant, boundary mode, preset, bricks, budget; RMSE and max of the
8-bit images against the reference backend's image of the same preset.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))

VARIANTS = {
    "demo": [],
    "no obstacle": ["--no-obstacle"],
    "flat layer 1e-3": ["--aspect", "1e-3"],
    "untwisted": ["--twist", "0"],
    "offset 1e6": ["--offset", "1e6", "1e6", "1e6"],
    "scale 1e-3": ["--scale", "1e-3"],
}


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float) / 255.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build")
    ap.add_argument("--resolution", type=int, default=10)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--presets", default="interactive,still,presentation,reference",
                    help="comma-separated presets to sweep")
    ap.add_argument("--boundaries", default="none,silhouette,surface",
                    help="comma-separated boundary modes to sweep")
    args = ap.parse_args()
    presets = args.presets.split(",")
    boundaries = args.boundaries.split(",")
    for p in presets:
        if p not in ("interactive", "still", "presentation", "reference"):
            ap.error("unknown preset '%s'" % p)
    for b in boundaries:
        if b not in ("none", "silhouette", "surface"):
            ap.error("unknown boundary mode '%s'" % b)
    cli = os.path.join(args.build, "bin", "hybridvolume")
    tmp = tempfile.mkdtemp(prefix="hv_sweep_")
    rows = []
    for name, options in VARIANTS.items():
        mesh = os.path.join(tmp, name.replace(" ", "_") + ".vtu")
        subprocess.run([sys.executable, os.path.join(SRC, "Testing/Data/make_demo_mesh.py"), mesh,
                        "--resolution", str(args.resolution), "--no-vtk-check"] + options,
                       check=True, capture_output=True)
        for boundary in boundaries:
            tf = json.load(open(os.path.join(SRC, "Testing/Data/demo_tf.json")))
            tf["boundary"] = boundary
            tf_path = os.path.join(tmp, "tf_%s.json" % boundary)
            json.dump(tf, open(tf_path, "w"))
            common = [mesh, "--array", "Temperature", "--tf", tf_path, "--size", str(args.size), str(args.size),
                      "--quiet"]
            for preset in presets:
                ref = os.path.join(tmp, "ref.png")
                subprocess.run([cli, "render", *common, "--backend", "reference", "--quality", preset, "-o", ref],
                               check=True)
                expected = load(ref)
                for bricks, budget in (("65536", "128"), ("2000", "128"), ("2000", "0")):
                    if preset in ("presentation", "reference") and budget == "0":
                        continue  # these presets resample nothing
                    out = os.path.join(tmp, "gl.png")
                    p = subprocess.run([cli, "render", *common, "--backend", "opengl", "--quality", preset,
                                        "--bricks", bricks, "--budget", budget, "--frames", "0", "-o", out],
                                       capture_output=True, text=True)
                    if p.returncode != 0:
                        rows.append((name, boundary, preset, bricks, budget, float("nan"), float("nan")))
                        print("FAILED", name, boundary, preset, bricks, budget, p.stderr.strip())
                        continue
                    d = load(out)[:, :3] - expected[:, :3]
                    rows.append((name, boundary, preset, bricks, budget, float(np.sqrt((d ** 2).mean())),
                                 float(np.abs(d).max())))
                    print("%-16s %-10s %-12s %6s %4s  RMSE %.5f  max %.3f" % rows[-1], flush=True)
    worst = max(rows, key=lambda r: r[5] if r[5] == r[5] else 1e9)
    print("\nworst RMSE: %s" % (worst,))


if __name__ == "__main__":
    main()
