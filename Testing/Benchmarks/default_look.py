"""The first image a new user gets: mean alpha over the covered pixels of the default
scene (no tf.json: window = the array's range, unit distance from the mesh bounds) for
each mesh and point array, with DOI 1 (the command line's default) and with
ParaView's default opacity function as the DOI (tf.json "opacity" [[0, 0], [1, 1]]).
The issue's bound: between 0.2 and 0.8.

  PYTHONPATH=$(cat build/python_dir.txt) /usr/bin/python3 Testing/Benchmarks/default_look.py MESH.vtu ...
"""
import sys

import numpy as np

import hybridvolume

SIZE = 128


def mean_alpha(grid, array, tf):
    scene = hybridvolume.load_scene(tf, None, size=(SIZE, SIZE))
    rgba = hybridvolume.render_array(grid, array, scene, quality="still")
    alpha = rgba[..., 3]
    covered = alpha > 1.0 / 255
    return float(alpha[covered].mean()) if covered.any() else 0.0, float(covered.mean())


def point_arrays(grid):
    pd = grid.GetPointData()
    return [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]


print("| mesh | array | DOI 1: mean alpha (covered) | opacity ramp: mean alpha (covered) |")
print("|---|---|---|---|")
worst = [1.0, 0.0]
for path in sys.argv[1:]:
    grid, _ = hybridvolume.read_mesh(path)
    for array in point_arrays(grid):
        one = mean_alpha(grid, array, {})
        ramp = mean_alpha(grid, array, {"opacity": [[0.0, 0.0], [1.0, 1.0]]})
        for a in (one[0], ramp[0]):
            worst = [min(worst[0], a), max(worst[1], a)]
        print("| %s | %s | %.2f (%.0f%%) | %.2f (%.0f%%) |" % (
            path.split("/")[-1], array, one[0], 100 * one[1], ramp[0], 100 * ramp[1]))
print("range of mean alpha: %.2f - %.2f (bound 0.2 - 0.8)" % tuple(worst))
