# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The DOI as a function of the rendered scalar, evaluated at every sample
(Documentation/optical-model.md): tf.json's "opacity" rows (ParaView's opacity editor)
and brushes on the rendered array.

- Against the continuous image, integrated independently along each ray (s = x in a
  unit cube of hexahedra, tf(v) = v, no boundary): the reference renderer within 2e-5
  (the quadrature's and the renderer's convergence).
  A narrow brush between the cube's vertices' values shows only when it is evaluated per
  sample (interpolated from the vertices, where it is 0, the image would be empty).
- The OpenGL mapper against the reference renderer on a mixed mesh (hexahedra, wedges,
  tetrahedra), still preset: RMSE at most 1/255 (the mapper's float and sampling).
- Bad "opacity" rows are errors.
Run with /usr/bin/python3 (PYTHONPATH: the build's wrapping directory)."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np

import hvtest
from hvtest import check

GRAY = [[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0]]
SIZE = [40, 36]
CAM = {"position": [2.9, -2.1, 2.4], "focal_point": [0.45, 0.4, 0.45], "view_up": [0, 0, 1],
       "view_angle": 28.0, "size": SIZE}
F_ALPHA, U = 0.8, 0.6
BRUSH = (0.42, 0.58, 0.08)  # range and smooth of the brush on s


def brush(v):
    lo, hi, s = BRUSH
    t = np.clip(np.maximum(np.maximum(lo - v, v - hi), 0.0) / s, 0.0, 1.0)
    return 1.0 - (3 * t * t - 2 * t ** 3)


def expected(doi, n=4000):
    """Premultiplied RGB (grey) and alpha of s = x through the unit cube, tf(v) = v:
    C = int T sigma d v dt (context luminance 0), midpoint rule."""
    eye, dirs = hvtest.camera_rays(CAM, *SIZE)
    planes = [((-1, 0, 0), 0), ((1, 0, 0), 1), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), 0), ((0, 0, 1), 1)]
    t0, t1, _, _ = hvtest.convex_chords(planes, eye, dirs)
    hit = t1 > t0
    L = np.where(hit, t1 - t0, 0.0)
    f = (np.arange(n) + 0.5) / n
    t = np.where(hit, t0, 0.0)[..., None] + L[..., None] * f
    x = np.clip(eye[0] + t * dirs[..., 0:1], 0.0, 1.0)
    d = doi(x)
    sigma = -np.log(1 - np.minimum(d * F_ALPHA, 1 - 1e-6)) / U
    dt = (L / n)[..., None]
    tau = np.cumsum(sigma * dt, axis=-1) - 0.5 * sigma * dt  # optical depth at each midpoint
    C = (np.exp(-tau) * sigma * d * x * dt).sum(axis=-1)
    A = 1 - np.exp(-(sigma * dt).sum(axis=-1))
    return C, A, hit


pts, cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (2, 2, 2))
cube = hvtest.grid_from(pts, cells, point_arrays={"s": [p[0] for p in pts]})
base = {"colormap": GRAY, "window": [0, 1], "boundary": "none", "focus_opacity": F_ALPHA, "unit_distance": U}
ROWS = [[k / 16, (k / 16) ** 2] for k in range(17)]  # d = x^2, piecewise linear through them
cases = [("opacity rows (d ~ x^2 on the window axis)", dict(base, opacity=ROWS),
          lambda x: np.interp(x, [r[0] for r in ROWS], [r[1] for r in ROWS])),
         ("brush on the rendered array", dict(base, doi={"combine": "or", "brushes": [
             {"array": "s", "range": list(BRUSH[:2]), "smooth": BRUSH[2]}]}), brush)]
for name, tf, doi in cases:
    img, _ = hvtest.render(cube, "s", tf, CAM, scheme=2)
    C, A, hit = expected(doi)
    err = max(np.abs(img[..., 0] - C).max(), np.abs(img[..., 3] - A).max())
    check(err <= 2e-5 and hit.sum() > 200 and A.max() > 0.05,
          "%s: reference renderer vs the integrated continuous image: worst %.2e (bound 2e-5), max alpha %.2f"
          % (name, err, A.max()))
# The brush lies between the vertices' values (0, 0.5, 1 along x: 0.5 is inside it, so use
# one cell across): interpolated from the vertices it would be 0 everywhere.
pts1, cells1 = hvtest.box_grid((0, 0, 0), (1, 1, 1), (1, 1, 1))
one = hvtest.grid_from(pts1, cells1, point_arrays={"s": [p[0] for p in pts1]})
img, _ = hvtest.render(one, "s", cases[1][1], CAM, scheme=2)
C, A, hit = expected(brush)
err = max(np.abs(img[..., 0] - C).max(), np.abs(img[..., 3] - A).max())
check(err <= 2e-5 and img[..., 3].max() > 0.05,
      "brush inside one cell (its vertices' DOI is 0): per sample, worst %.2e (bound 2e-5), max alpha %.2f"
      % (err, img[..., 3].max()))

# The mapper against the reference renderer, through the command line.
tmp = tempfile.mkdtemp(prefix="hv_doifn_")
split = lambda i, j, k: ("hex", "wedge", "tet")[(i + 2 * j + k) % 3]
pts, cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (6, 6, 6), split)
mixed = hvtest.grid_from(pts, cells, point_arrays={
    "s": [0.5 + 0.45 * np.sin(2.5 * p[0] + 1.3 * p[1]) * np.cos(1.7 * p[2]) for p in pts]})
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter  # noqa: E402

mesh = os.path.join(tmp, "mixed.vtu")
w = vtkXMLUnstructuredGridWriter()
w.SetFileName(mesh)
w.SetInputData(mixed)
w.Write()
json.dump(dict(CAM, size=[96, 96]), open(os.path.join(tmp, "cam.json"), "w"))
silhouette = dict(base, boundary="silhouette", colormap=[[0.0, 0.23, 0.3, 0.75], [0.5, 0.87, 0.87, 0.87],
                                                          [1.0, 0.71, 0.02, 0.15]])
for name, tf in (("opacity rows", dict(silhouette, opacity=[[0.2, 0.0], [0.5, 1.0], [0.8, 0.1]])),
                 ("brush on the rendered array", dict(silhouette, doi=cases[1][1]["doi"]))):
    json.dump(tf, open(os.path.join(tmp, "tf.json"), "w"))
    images = []
    for backend in ("reference", "opengl"):
        out = os.path.join(tmp, backend + ".exr")
        r = subprocess.run([sys.executable, "-m", "hybridvolume", "render", mesh, "--array", "s", "--tf",
                            os.path.join(tmp, "tf.json"), "--camera", os.path.join(tmp, "cam.json"),
                            "--backend", backend, "-o", os.path.join(tmp, backend + ".png"), "--exr", out,
                            "--quiet"], capture_output=True, text=True)
        check(r.returncode == 0, "%s, %s backend renders %s" % (name, backend, r.stderr.strip()))
        images.append(hvtest.read_png(os.path.join(tmp, backend + ".png")) if r.returncode == 0 else None)
    if images[0] is not None and images[1] is not None:
        rmse = float(np.sqrt(((images[0] - images[1]) ** 2).mean()))
        lit = float((images[0].max(axis=2) > 0.05).mean())
        check(rmse <= 1 / 255 and lit > 0.05, "%s: OpenGL vs reference RMSE %.4f (bound %.4f), %.0f%% lit"
              % (name, rmse, 1 / 255, 100 * lit))

# Bad rows are errors, as every scene-file key.
from hybridvolume import vtkHybridVolumeScene  # noqa: E402

for rows, what in (([[0.0, 0.0], [0.0, 1.0]], "positions must increase"), ([[0.0, 1.5]], "d in [0, 1]"),
                   ([], "non-empty"), ([[0.0]], "[x, d]")):
    scene = vtkHybridVolumeScene()
    scene.GlobalWarningDisplayOff()
    check(not scene.ParseTransferFunction(json.dumps({"opacity": rows})), "opacity %s: an error (%s)" % (rows, what))
scene = vtkHybridVolumeScene()
scene.GlobalWarningDisplayOff()
check(not scene.ParseTransferFunction(json.dumps({"opacity": [[0, 1]], "doi": "d"})), "opacity and doi together: an error")
# The default unit distance's rule (Documentation/scene-files.md): the box's mean chord
# 2abc / (ab + bc + ca) times the mean extinction; a flat box its largest side.
for bounds, ext, want in (([0, 2, 0, 2, 0, 2], 1.0, 4.0 / 3), ([0, 4, 0, 1, 0, 1], 2.0, 2 * 8.0 / 9),
                          ([0, 2, 0, 3, 5, 5], 1.0, 3.0), ([1, -1, 1, -1, 1, -1], 1.0, 1.0), ([0, 1, 0, 1, 0, 1], 0.0, 1.0)):
    got = vtkHybridVolumeScene.DefaultUnitDistance(bounds, ext)
    check(abs(got - want) < 1e-12, "default unit distance of box %s, mean extinction %g: %.6f (%.6f)" % (bounds, ext, got, want))
hvtest.finish()
