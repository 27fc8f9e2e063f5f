# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Bricked OpenGL renders of demo-mesh variants against the reference backend, in
the configurations where Testing/Benchmarks/sweep_presets.py found errors: small
bricks far from the origin (a ray from a fallback entry ended at mesh boundary
before reaching its brick box: 4 pixels off by 0.19), and every brick structured
(box march) with walls drawn as surfaces. Bounds: RMSE 1/255 (structured: 0.01),
and no pixel off by more than 0.05 (unstructured; measured at most 0.008 here) or
0.15 (structured; measured at most 0.075)."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

from hvtest import check, finish

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
tmp = tempfile.mkdtemp(prefix="hv_variants_")


def load(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(float)[:, :3] / 255.0


def render(mesh, tf, out, *options):
    p = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "Temperature",
                        "--tf", tf, "--size", "128", "128", "--quiet", "-o", out, *options],
                       capture_output=True, text=True)
    return p.returncode, p.stderr.strip()


tf = json.load(open(os.path.join(src, "Testing/Data/demo_tf.json")))
tf["boundary"] = "surface"
tf_path = os.path.join(tmp, "tf.json")
json.dump(tf, open(tf_path, "w"))
variants = {"offset 1e6": ["--offset", "1e6", "1e6", "1e6"], "flat layer 1e-3": ["--aspect", "1e-3"]}
for name, options in variants.items():
    mesh = os.path.join(tmp, name.replace(" ", "_") + ".vtu")
    subprocess.run([sys.executable, os.path.join(src, "Testing/Data/make_demo_mesh.py"), mesh,
                    "--resolution", "10", "--no-vtk-check"] + options, check=True, capture_output=True)
    for quality, budget, rmse_bound, max_bound in (("presentation", "128", 1 / 255, 0.05),
                                                   ("still", "128", 1 / 255, 0.05),
                                                   ("still", "0", 0.01, 0.15)):
        ref, out = os.path.join(tmp, "ref.png"), os.path.join(tmp, "gl.png")
        c1, e1 = render(mesh, tf_path, ref, "--backend", "reference", "--quality", quality)
        c2, e2 = render(mesh, tf_path, out, "--backend", "opengl", "--quality", quality, "--bricks", "2000",
                        "--budget", budget, "--frames", "0")
        what = "%s, %s, 2000-cell bricks, budget %s MiB, surface" % (name, quality, budget)
        if c1 or c2:
            check(False, "%s renders (%s %s)" % (what, e1, e2))
            continue
        expected = load(ref)
        d = load(out) - expected
        rmse, worst = float(np.sqrt((d ** 2).mean())), float(np.abs(d).max())
        drawn = float((np.abs(expected - expected[0]).max(axis=1) > 0.02).mean())
        check(drawn > 0.05, "%s: the scene is drawn (%.0f%% of the pixels)" % (what, 100 * drawn))
        check(rmse <= rmse_bound and worst <= max_bound,
              "%s: RMSE %.5f (bound %.5f), max %.3f (bound %.2f)" % (what, rmse, rmse_bound, worst, max_bound))
finish()
