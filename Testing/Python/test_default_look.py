# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A readable first image from the command line's defaults (no tf.json: the window is
the array's range and the unit distance comes from the mesh): on the demo and on the
foreign-mesh suite (Testing/Data/make_foreign_meshes.py), for every point array, with
DOI 1 and with ParaView's default opacity function as the DOI, the mean alpha over the
covered pixels lies in [0.2, 0.8] (neither an opaque box nor an empty view); also with
the meshes in millimetres and in kilometres (x 1000, x 0.001), where unit distance 1
(the old default) gives an opaque box or an empty view, as this test checks too, so
that it can fail."""

import os
import subprocess
import sys
import tempfile

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
sys.path.insert(0, os.path.join(src, "Testing/Benchmarks"))
import default_look  # noqa: E402
import hybridvolume  # noqa: E402

failures = []


def check(ok, what):
    print(("OK   " if ok else "FAIL ") + what)
    sys.stdout.flush()
    if not ok:
        failures.append(what)


tmp = tempfile.mkdtemp(prefix="hv_look_")
r = subprocess.run(["/usr/bin/python3", os.path.join(src, "Testing/Data/make_foreign_meshes.py"), tmp],
                   capture_output=True, text=True)
check(r.returncode == 0, "foreign meshes generated " + r.stderr.strip())
meshes = [os.environ["HYBRIDVOLUME_DEMO_MESH"]] + [os.path.join(tmp, m + ".vtu") for m in ("duct", "delaunay", "twobody")]
def scaled(grid, factor):
    """The mesh in other units (millimetres of a metre mesh, or kilometres)."""
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformFilter

    t = vtkTransform()
    t.Scale(factor, factor, factor)
    f = vtkTransformFilter()
    f.SetTransform(t)
    f.SetInputData(grid)
    f.Update()
    return f.GetOutput()


old_default_outside = 0
for path in meshes:
    if not os.path.exists(path):
        continue
    for mesh, array, scene, alpha, covered in default_look.measure(path, size=96):
        check(covered > 0.02 and 0.2 <= alpha <= 0.8, "%s %s, %s: mean alpha %.2f over %.0f%% covered (bound 0.2-0.8)"
              % (mesh, array, scene, alpha, 100 * covered))
    grid, _ = hybridvolume.read_mesh(path)
    array = default_look.point_arrays(grid)[0]
    for factor in (1000.0, 0.001):
        g = scaled(grid, factor)
        for name, tf in default_look.SCENES:
            alpha, covered = default_look.mean_alpha(g, array, tf, size=96)
            check(0.2 <= alpha <= 0.8, "%s x %g %s, %s: mean alpha %.2f (bound 0.2-0.8)"
                  % (os.path.basename(path), factor, array, name, alpha))
        # The old default, unit distance 1 whatever the units: an opaque box or nothing.
        alpha, _ = default_look.mean_alpha(g, array, {"unit_distance": 1.0}, size=96)
        old_default_outside += not (0.2 <= alpha <= 0.8)
        print("     %s x %g with unit distance 1: mean alpha %.2f" % (os.path.basename(path), factor, alpha))
check(old_default_outside == 2 * len(meshes), "unit distance 1 leaves the bound on %d of %d scaled meshes "
      "(the test can fail)" % (old_default_outside, 2 * len(meshes)))
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
