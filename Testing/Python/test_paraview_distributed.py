# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Distributed rendering: `mpiexec -n 2` and `-n 3` pvbatch give the serial image.

The "Hybrid Volume" representation lets ParaView cut the mesh into one box per rank
and move every cell that reaches into a box to its rank whole; each rank's mapper clips
its rays to its box and samples with the whole mesh's cell diameter, scalar range and
unit distance, and IceT composites the ranks' images in visibility order.

Meshes from other generators (Testing/Data/make_foreign_meshes.py): the non-convex comb,
the two-body mesh (two meshes that touch, with duplicated interface points), the warped
hexahedral block, and the demo mesh. The data arrives as the plain reader gives it
(rank 0 holds everything), as interleaved pieces (cells id % n == rank, points renumbered,
with point GlobalIds), through ParaView's RedistributeDataSet filter, and pre-partitioned
(no data moves; the ranks other than 0 are empty). Each screenshot (200x200, at two
opposite azimuths: the compositing order flips) is compared with the serial pvbatch
screenshot of the same scene: RMSE at most 2/255 over RGB. The log must show ordered
compositing and the redistribution, and that every rank renders ParaView's interactive
renders with the interactive preset. Across the warped mesh's cut, the difference in a
band of pixels along the cut plane's projection is at most 2/255 in mean (no seam). A
pvpython client of `mpiexec -n 2 pvserver` gives the serial image too.

The two-body mesh through RedistributeDataSet comes from two ranks without point global
ids: the representation numbers the ranks' points apart and welds the copies of the
points on the filter's cut, not the duplicated interface points (the interface stays a
boundary, also where it crosses the cut).

Runs under X only: ParaView 5.11's parallel capability check opens an X display (exit
77, skipped, without DISPLAY). Run with /usr/bin/python3; MESH_DIR (optional argument)
holds pre-generated meshes.
"""
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hvtest import check, finish, read_png  # noqa: E402

if not os.environ.get("DISPLAY"):
    print("SKIP: needs an X display (ParaView's parallel rendering check opens one)")
    sys.exit(77)

src = os.environ["HYBRIDVOLUME_SOURCE_DIR"]
build = os.environ["HYBRIDVOLUME_BINARY_DIR"]
pvbatch = os.path.join(build, "bin", "hv-pvbatch")
shot_script = os.path.join(src, "Testing", "Python", "paraview_distributed_shot.py")
tmp = tempfile.mkdtemp(prefix="hv_distributed_")
mesh_dir = sys.argv[1] if len(sys.argv) > 1 else tmp
BOUND = 2.0 / 255.0


SHOT_SECONDS = 300


def run_bounded(cmd, env=None):
    """(exit status or None past SHOT_SECONDS, output)."""
    # In its own process group, so that a run past the limit goes with all its ranks.
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=SHOT_SECONDS)
        return p.returncode, out
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        return None, out or ""


def shoot(mesh, array, mode, ranks, name, azimuths="30,210"):
    out = os.path.join(tmp, name)
    cmd = [pvbatch, shot_script, mesh, array, mode, out, azimuths]
    if ranks > 1:
        cmd = ["mpiexec", "--oversubscribe", "-n", str(ranks)] + cmd
        if os.geteuid() == 0:
            cmd.insert(1, "--allow-run-as-root")
    env = dict(os.environ, PARAVIEW_LOG_DATA_MOVEMENT_VERBOSITY="INFO",
               PARAVIEW_LOG_RENDERING_VERBOSITY="INFO")
    for attempt in range(4):
        returncode, log = run_bounded(cmd, env)
        # The shared Xvfb refuses about 1 in 100 connections (retry_on_x_refusal.sh):
        # that run says nothing about the code; one mpiexec run opens several. A refusal
        # during ParaView's capability check on one rank can leave the ranks waiting on
        # each other (seen once in 30 runs): a run past the time limit is run again too.
        if "bad X server connection" not in log and returncode is not None:
            break
        print("INFO %s: %s, running it again" % (
            name, "the run did not finish in %d s" % SHOT_SECONDS if returncode is None
            else "the X server refused a connection"))
        time.sleep(2 + 3 * attempt)
    r = subprocess.CompletedProcess(cmd, -1 if returncode is None else returncode)
    errors = [l for l in log.splitlines() if " ERR| " in l or "Traceback" in l]
    check(r.returncode == 0 and not errors,
          "%s: pvbatch (%d rank%s) ran without errors%s" % (name, ranks, "s" if ranks > 1 else "",
                                                          "" if not errors else ": " + errors[0][-200:]))
    info = json.load(open(out + ".json")) if os.path.exists(out + ".json") else {"azimuths": {}}
    images = {}
    for az in azimuths.split(","):
        path = "%s.az%03d.png" % (out, int(float(az)))
        images["%03d" % int(float(az))] = read_png(path) if os.path.exists(path) else None
    return images, info, log


def compare(serial, dist, label):
    for az, a in serial.items():
        b = dist.get(az)
        if a is None or b is None or a.shape != b.shape:
            check(False, "%s az %s: both screenshots exist" % (label, az))
            continue
        d = np.abs(a - b)
        rmse = float(np.sqrt((d ** 2).mean()))
        text = "%s az %s: RMSE %.4f (%.2f/255), max %d/255 (bound RMSE %.4f)" % (
            label, az, rmse, rmse * 255, round(d.max() * 255), BOUND)
        check(rmse <= BOUND, text)


def seam(serial, dist, info, label):
    # The mean difference on the pixels along the cut plane against the bound.
    for az, a in serial.items():
        b = dist.get(az)
        cut = info["azimuths"].get(az, {}).get("cut_pixels", [])
        if a is None or b is None or not cut:
            check(False, "%s az %s: a cut plane inside the mesh (rank 0's box)" % (label, az))
            continue
        h, w = a.shape[:2]
        band = np.zeros((h, w), bool)
        for x, y in cut:
            # Display y is from the bottom; the PNG rows from the top.
            i, j = int(round(h - 1 - y)), int(round(x))
            band[max(0, i - 1):i + 2, max(0, j - 1):j + 2] = True
        covered = np.abs(a - np.array([0.1, 0.1, 0.15])).max(axis=2) > 2.0 / 255
        band &= covered
        d = np.abs(a - b).max(axis=2)
        check(band.sum() > 50 and float(d[band].mean()) <= BOUND,
              "%s az %s: no seam along the cut (%d pixels, mean difference %.2f/255, max %d/255)" % (
                  label, az, band.sum(), float(d[band].mean()) * 255 if band.any() else -1,
                  round(d[band].max() * 255) if band.any() else -1))


# The meshes: small variants of the foreign meshes, and the demo mesh.
names = ["comb", "twobody", "warped"]
if not all(os.path.exists(os.path.join(mesh_dir, n + ".vtu")) for n in names):
    r = subprocess.run(["/usr/bin/python3", os.path.join(src, "Testing/Data/make_foreign_meshes.py"),
                        mesh_dir, "--only"] + names, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("FAIL: mesh generation: " + r.stdout + r.stderr)
demo = os.environ["HYBRIDVOLUME_DEMO_MESH"]
meshes = {n: (os.path.join(mesh_dir, n + ".vtu"), "smooth") for n in names}
meshes["demo"] = (demo, "Temperature")

cases = [  # mesh, mode, ranks
    ("demo", "plain", 2), ("demo", "interleaved", 3), ("demo", "redistribute", 2),
    ("comb", "plain", 2), ("comb", "interleaved", 2), ("comb", "redistribute", 3),
    ("twobody", "plain", 3), ("twobody", "interleaved", 2), ("twobody", "redistribute", 2),
    ("twobody", "bounds", 2),
    ("warped", "plain", 2),
]
serial = {}
for name, (path, array) in meshes.items():
    serial[name], _, _ = shoot(path, array, "plain", 1, name + ".serial")
for name, mode, ranks in cases:
    path, array = meshes[name]
    label = "%s, %s, %d ranks" % (name, mode, ranks)
    images, info, log = shoot(path, array, mode, ranks, "%s.%s.%d" % (name, mode, ranks))
    compare(serial[name], images, label)
    if mode != "bounds":
        check("Using ordered compositing w/ data redistribution" in log and "redistribute: " in log,
              "%s: the log shows ordered compositing with redistribution" % label)
        interactive = set(re.findall(r"HybridVolume rank (\d+): .*preset 0\)", log))
        check(len(interactive) == ranks,
              "%s: interactive renders use the interactive preset on every rank (%d of %d)" % (
                  label, len(interactive), ranks))
        check(info.get("rank0", {}).get("global_max_cell_diameter", 0) > 0,
              "%s: rank 0 samples with the whole mesh's cell diameter (%.4g)" % (
                  label, info.get("rank0", {}).get("global_max_cell_diameter", 0)))
    if name == "warped":
        seam(serial[name], images, info, label)
    print("INFO %s: rank 0 holds %s cells in %s bricks" % (
        label, info.get("rank0", {}).get("cells"), info.get("rank0", {}).get("bricks")))

# pvserver under mpiexec and a pvpython client: the plugin loads on both sides (the
# hv- wrappers' PV_PLUGIN_PATH) and the server's ranks render the representation.
def free_port():
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        return sock.getsockname()[1]


def client_shot(mesh, array, name, ranks=2):
    for attempt in range(3):
        port = free_port()
        server_cmd = ["mpiexec", "--oversubscribe", "-n", str(ranks), os.path.join(build, "bin", "hv-pvserver"),
                      "--server-port=%d" % port]
        if os.geteuid() == 0:
            server_cmd.insert(1, "--allow-run-as-root")
        server = subprocess.Popen(server_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        server_log = []
        start = time.time()
        while time.time() - start < 120:
            line = server.stdout.readline()
            if not line:
                break
            server_log.append(line)
            if "Accepting connection" in line:
                break
        out = os.path.join(tmp, name)
        returncode, client_log = run_bounded([os.path.join(build, "bin", "hv-pvpython"), shot_script, mesh, array,
                                              "plain", out, "30,210", "localhost:%d" % port])
        server.terminate()
        try:
            rest, _ = server.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
            rest, _ = server.communicate()
        log = "".join(server_log) + (rest or "") + client_log
        if "bad X server connection" not in log and returncode is not None:
            break
        print("INFO %s: the X server refused a connection or the run did not finish, running it again" % name)
    errors = [l for l in log.splitlines() if " ERR| " in l or "Traceback" in l]
    check(returncode == 0 and not errors,
          "%s: pvserver (%d ranks) and a pvpython client ran without errors%s" % (
              name, ranks, "" if not errors else ": " + errors[0][-200:]))
    images = {}
    for az in ("030", "210"):
        path = "%s.az%s.png" % (out, az)
        images[az] = read_png(path) if os.path.exists(path) else None
    return images


compare(serial["comb"], client_shot(meshes["comb"][0], "smooth", "comb.pvserver.2"), "comb, pvserver, 2 ranks")

finish()
