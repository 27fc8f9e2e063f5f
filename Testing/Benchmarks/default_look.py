# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The first image a new user gets: mean alpha over the covered pixels of the default
scene (no tf.json: window = the array's range, unit distance from the mesh) for each
mesh and point array, with DOI 1 (the command line's default) and with ParaView's
default opacity function as the DOI (tf.json "opacity" [[0, 0], [1, 1]]).
The bound of the ParaView coloring issue: between 0.2 and 0.8.

  PYTHONPATH=$(cat build/python_dir.txt) /usr/bin/python3 Testing/Benchmarks/default_look.py MESH.vtu ...
"""
import sys

import hybridvolume

SIZE = 128
SCENES = (("DOI 1", {}), ("opacity ramp", {"opacity": [[0.0, 0.0], [1.0, 1.0]]}))


def mean_alpha(grid, array, tf, size=SIZE):
    """(mean alpha over the covered pixels, covered fraction) of the still preset's image."""
    scene = hybridvolume.load_scene(tf, None, size=(size, size))
    rgba = hybridvolume.render_array(grid, array, scene, quality="still")
    alpha = rgba[..., 3]
    covered = alpha > 1.0 / 255
    return (float(alpha[covered].mean()) if covered.any() else 0.0), float(covered.mean())


def point_arrays(grid):
    pd = grid.GetPointData()
    return [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]


def measure(path, size=SIZE):
    """Rows (mesh, array, scene name, mean alpha, covered fraction)."""
    grid, _ = hybridvolume.read_mesh(path)
    return [(path.split("/")[-1], array, name) + mean_alpha(grid, array, tf, size)
            for array in point_arrays(grid) for name, tf in SCENES]


if __name__ == "__main__":
    print("| mesh | array | scene | mean alpha over covered pixels | covered |")
    print("|---|---|---|---|---|")
    alphas = []
    for path in sys.argv[1:]:
        for mesh, array, name, alpha, covered in measure(path):
            alphas.append(alpha)
            print("| %s | %s | %s | %.2f | %.0f%% |" % (mesh, array, name, alpha, 100 * covered))
    print("range of mean alpha: %.2f - %.2f (bound 0.2 - 0.8)" % (min(alphas), max(alphas)))
