#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Distributed rendering's work balance: each rank's cells, bricks and frame time, and
IceT's render and composite times, for 1, 2 and 4 ranks of `mpiexec pvbatch`.

  /usr/bin/python3 distributed_ranks.py BUILD MESH ARRAY [--ranks 1 2 4] [--size 512]

Renders MESH with the "Hybrid Volume" representation (plain reader: ParaView moves the
cells to the ranks' boxes), four still frames at one camera; the figures are those of
the last frame (the first one prepares the bricks, and its preparation is printed). On
a machine with fewer cores than ranks the wall time does not scale; the per-rank work
does. Needs an X display (ParaView 5.11's parallel capability check opens one).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

SHOT = r'''
import sys
from paraview import simple as pvs
mesh, array_name, size = sys.argv[1], sys.argv[2], int(sys.argv[3])
reader = pvs.OpenDataFile(mesh)
view = pvs.CreateRenderView()
view.ViewSize = [size, size]
view.OrientationAxesVisibility = 0
display = pvs.Show(reader, view)
display.SetRepresentationType("Hybrid Volume")
pvs.ColorBy(display, ("POINTS", array_name))
view.ResetCamera()
view.GetActiveCamera().Azimuth(30)
view.GetActiveCamera().Elevation(20)
for frame in range(5):
    pvs.Render(view)
'''


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("mesh")
    ap.add_argument("array")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    ap.add_argument("--size", type=int, default=512)
    args = ap.parse_args()
    script = os.path.join(tempfile.mkdtemp(prefix="hv_dist_bench_"), "shot.py")
    open(script, "w").write(SHOT)
    pvbatch = os.path.join(args.build, "bin", "hv-pvbatch")
    env = dict(os.environ, PARAVIEW_LOG_RENDERING_VERBOSITY="INFO")
    line = re.compile(r"HybridVolume rank (\d+): (\d+) cells, (\d+) bricks, previous render ([0-9.]+) s "
                      r"\(prepare ([0-9.]+) s, preset (\d+)\)")
    print("mesh %s, %dx%d, still preset" % (args.mesh, args.size, args.size))
    print("%5s %5s %10s %7s %9s %11s %9s %9s %7s" % ("ranks", "rank", "cells", "bricks", "frame s",
                                                    "1st prep s", "IceT rnd", "IceT cmp", "wall s"))
    for n in args.ranks:
        cmd = [pvbatch, script, args.mesh, args.array, str(args.size)]
        if n > 1:
            cmd = ["mpiexec", "--oversubscribe", "-n", str(n)] + (["--allow-run-as-root"] if os.geteuid() == 0 else []) + cmd
        t0 = time.time()
        r = subprocess.run(cmd, capture_output=True, text=True, env=env)
        wall = time.time() - t0
        log = r.stdout + r.stderr
        if r.returncode != 0:
            print("ranks %d: failed (exit %d): %s" % (n, r.returncode, log[-500:]))
            continue
        per_rank = {}
        first_prepare = {}
        for m in line.finditer(log):
            rank = int(m.group(1))
            per_rank[rank] = m.groups()
            if float(m.group(5)) > 0 and rank not in first_prepare:
                first_prepare[rank] = float(m.group(5))
        icet_render = re.findall(r"ICET_RENDER_TIME: ([0-9.]+)", log)
        icet_composite = re.findall(r"ICET_COMPOSITE_TIME: ([0-9.]+)", log)
        for rank in sorted(per_rank):
            _, cells, bricks, frame, _, _ = per_rank[rank]
            print("%5d %5d %10s %7s %9.3f %11.3f %9s %9s %7.1f" % (
                n, rank, cells, bricks, float(frame), first_prepare.get(rank, 0.0),
                icet_render[-1] if icet_render and rank == 0 else "-",
                icet_composite[-1] if icet_composite and rank == 0 else "-", wall))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
