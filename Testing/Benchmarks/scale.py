#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Scaling of the OpenGL mapper with mesh size (issue 19): first frame by stage, frame
time, peak host memory against the grid's own size, the cost of a field-only update, and
projected tetra on the same scene. Every measurement runs in a process of its own, so
that its peak memory (VmHWM) is its own. Run with Debian's /usr/bin/python3 and
PYTHONPATH=$(cat build/python_dir.txt):

  scale.py MESH... --tf TF --camera CAMERA [--array smooth] [--pt] [--reference NPY]
      [--kinds still,interactive] [--set NAME=VALUE ...] [--json OUT.json] [--table OUT.md]
      [--plot OUT.png]

Per mesh: `still` at 512x512 (first frame, median of 2 frames, a field-only update),
`interactive` at 256x256, and with --pt vtkProjectedTetrahedraMapper at 512x512 (its
tetrahedralization timed apart). --reference: a 512x512 RGB image (.npy, [0,1]) to take
the RMSE (0-255) against, e.g. the CPU reference backend's converged image of the
finest mesh of the same analytic field (levers.py caches one).

  scale.py --one still|interactive|pt MESH ...   (what each child process runs)
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np


def vm_status():
    """VmHWM and VmRSS of this process, bytes."""
    out = {}
    with open("/proc/self/status") as f:
        for line in f:
            key, _, value = line.partition(":")
            if key in ("VmHWM", "VmRSS"):
                out[key] = int(value.split()[0]) * 1024
    return out


def rmse(rgb, reference):
    if reference is None or rgb.shape != reference.shape:
        return None
    return 255.0 * float(np.sqrt(((rgb - reference) ** 2).mean()))


def one(kind, args):
    import hybridvolume
    from hybridvolume import bench
    from hybridvolume.glrender import GLRenderer
    from vtkmodules.util.numpy_support import vtk_to_numpy

    base = vm_status()["VmRSS"]
    t = time.perf_counter()
    grid, _ = hybridvolume.read_mesh(args.mesh[0])
    rec = dict(mesh=os.path.basename(args.mesh[0]), kind=kind, cells=grid.GetNumberOfCells(),
               points=grid.GetNumberOfPoints(), read_s=time.perf_counter() - t,
               grid_bytes=grid.GetActualMemorySize() * 1024, rss_before_read=base)
    rec.update({k + "_after_read": v for k, v in vm_status().items()})
    size = 256 if kind == "interactive" else 512
    scene = hybridvolume.load_scene(args.tf, args.camera, size=(size, size))
    scene.SetBoundaryMode(scene.BOUNDARY_NONE)  # projected tetra draws no boundary
    reference = np.load(args.reference) if args.reference and size == 512 else None
    if kind == "pt":
        image, times, prep = bench._vtk_mapper_frames(grid, args.array, scene, "projected-tetra", 2)
        rec.update(tetrahedralize_s=prep, frame_s=statistics.median(times), rmse=rmse(image, reference))
    else:
        gl = GLRenderer(grid, args.array, scene, kind)
        for setting in args.set:
            name, value = setting.split("=")
            getattr(gl.mapper, "Set" + name)(float(value) if "." in value or "e" in value else int(value))
        rec["settings"] = args.set
        cpu = os.times()
        rec["first_frame_s"] = gl.render()
        # CPU seconds of all threads over the wall seconds: how parallel the preparation was.
        rec["first_frame_cpu_s"] = sum(os.times()[:2]) - sum(cpu[:2])
        rec["first_prepare_s"] = dict(zip(("prepare", "partition", "classify", "resample", "upload"),
                                          gl.last_prepare()))
        rec.update({k + "_after_first": v for k, v in vm_status().items()})
        rec["frame_s"] = statistics.median(gl.render() for _ in range(2))
        s = gl.mapper.GetLastRenderStatistics()
        rec["bricks"] = dict(total=s.GetLastNumberOfBricks(), walked=s.GetLastNumberOfWalkedBricks(),
                             structured=s.GetNumberOfStructuredBricks(), empty=s.GetNumberOfEmptyBricks(),
                             unstructured=s.GetNumberOfUnstructuredBricks())
        rec["texture_bytes"] = s.GetTextureBytes()
        rec["texture_budget_bytes"] = gl.mapper.GetEffectiveTextureBudget()
        rec["texture_budget_exceeded"] = bool(s.GetTextureBudgetExceeded())
        w, h = scene.GetSize()
        rgba = vtk_to_numpy(gl.image().GetPointData().GetScalars()).reshape(h, w, 4).astype(float)
        rec["rmse"] = rmse(bench._composite(rgba, scene.GetBackground()), reference)
        if kind == "still":
            # A field-only update, as a new time step's scalars: new values in the same array.
            values = vtk_to_numpy(grid.GetPointData().GetArray(args.array))
            values *= np.float32(0.999)
            grid.GetPointData().GetArray(args.array).Modified()
            rec["field_update_frame_s"] = gl.render()
            rec["field_update_prepare_s"] = gl.last_prepare()[0]
            rec["field_update_stages_s"] = dict(zip(("prepare", "partition", "classify", "resample", "upload"),
                                                    gl.last_prepare()))
            rec["mesh_builds"] = s.GetNumberOfMeshBuilds()
    rec.update({k + "_end": v for k, v in vm_status().items()})
    json.dump(rec, sys.stdout)
    return 0


def table(records):
    rows = ["| cells | grid | peak RSS (x grid) | first frame: partition + meshes / resample / total | "
            "still 512^2 | interactive 256^2 | field update | PT tetrahedralize / frame | RMSE still / PT | bricks walked |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    by_mesh = {}
    for r in records:
        by_mesh.setdefault((r["cells"], r["mesh"]), {})[r["kind"]] = r
    for (_, mesh), kinds in sorted(by_mesh.items()):
        st, it, pt = kinds.get("still"), kinds.get("interactive"), kinds.get("pt")
        any_ = st or it or pt
        mb = 1 << 20
        cells = "%.2fM (%s)" % (any_["cells"] / 1e6, mesh)
        grid = "%.0f MB" % (any_["grid_bytes"] / mb)
        if st:
            peak = st["VmHWM_end"]
            mem = "%.0f MB (%.1fx; %.1fx over the process before reading)" % (
                peak / mb, peak / st["grid_bytes"], (peak - st["rss_before_read"]) / st["grid_bytes"])
            p = st["first_prepare_s"]
            first = "%.1f / %.1f / %.1f s (CPU %.1f s)" % (p["partition"], p["resample"], st["first_frame_s"],
                                                           st["first_frame_cpu_s"])
            still = "%.2f s" % st["frame_s"]
            update = "%.0f ms (%.0f ms per 1M cells)" % (1e3 * st["field_update_prepare_s"],
                                                         1e3 * st["field_update_prepare_s"] / (st["cells"] / 1e6))
            walked = "%d of %d (budget %.0f MiB%s)" % (st["bricks"]["walked"], st["bricks"]["total"],
                                                     st["texture_budget_bytes"] / mb,
                                                     ", exceeded" if st["texture_budget_exceeded"] else "")
        else:
            mem = first = still = update = walked = "–"
        inter = "%.2f s (%.1f fps)" % (it["frame_s"], 1 / it["frame_s"]) if it else "–"
        ptc = "%.1f s / %.2f s (peak %.0f MB)" % (pt["tetrahedralize_s"], pt["frame_s"], pt["VmHWM_end"] / mb) if pt else "–"
        err = "%s / %s" % ("%.2f" % st["rmse"] if st and st["rmse"] is not None else "–",
                           "%.2f" % pt["rmse"] if pt and pt["rmse"] is not None else "–")
        rows.append("| %s |" % " | ".join((cells, grid, mem, first, still, inter, update, ptc, err, walked)))
    return "\n".join(rows) + "\n"


def plot(records, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    st = sorted((r for r in records if r["kind"] == "still"), key=lambda r: r["cells"])
    it = sorted((r for r in records if r["kind"] == "interactive"), key=lambda r: r["cells"])
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    x = [r["cells"] / 1e6 for r in st]
    axes[0].loglog(x, [r["frame_s"] for r in st], "o-", label="still 512^2")
    axes[0].loglog([r["cells"] / 1e6 for r in it], [r["frame_s"] for r in it], "s-", label="interactive 256^2")
    axes[0].set_title("frame (s)")
    axes[1].loglog(x, [r["first_frame_s"] for r in st], "o-", label="first frame")
    axes[1].loglog(x, [r["first_prepare_s"]["partition"] for r in st], ".--", label="partition + meshes")
    axes[1].loglog(x, [r["first_prepare_s"]["resample"] for r in st], ".--", label="resample")
    axes[1].set_title("first frame (s)")
    axes[2].loglog(x, [r["VmHWM_end"] / 2 ** 20 for r in st], "o-", label="peak RSS")
    axes[2].loglog(x, [r["grid_bytes"] / 2 ** 20 for r in st], ".--", label="vtkUnstructuredGrid")
    axes[2].set_title("host memory (MB)")
    for ax in axes:
        ax.set_xlabel("cells (millions)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh", nargs="+")
    ap.add_argument("--tf", required=True)
    ap.add_argument("--camera", required=True)
    ap.add_argument("--array", default="smooth")
    ap.add_argument("--reference")
    ap.add_argument("--pt", action="store_true", help="also projected tetra (tetrahedralizes: slow past 1M cells)")
    ap.add_argument("--kinds", default="still,interactive", help="the hybrid mapper's runs per mesh")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a mapper setting for the hybrid runs (mapper.SetNAME(VALUE)), repeatable")
    ap.add_argument("--one", choices=("still", "interactive", "pt"), help=argparse.SUPPRESS)
    ap.add_argument("--json")
    ap.add_argument("--table")
    ap.add_argument("--plot")
    args = ap.parse_args()
    if args.one:
        return one(args.one, args)
    records = []
    for mesh in args.mesh:
        for kind in args.kinds.split(",") + (["pt"] if args.pt else []):
            cmd = [sys.executable, os.path.abspath(__file__), "--one", kind, mesh, "--tf", args.tf,
                   "--camera", args.camera, "--array", args.array]
            if args.reference:
                cmd += ["--reference", args.reference]
            for setting in args.set:
                cmd += ["--set", setting]
            done = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
            if done.returncode != 0:
                sys.stderr.write("scale.py: %s %s failed (exit %d)\n" % (kind, mesh, done.returncode))
                continue
            rec = json.loads(done.stdout.strip().splitlines()[-1])
            records.append(rec)
            sys.stderr.write("%s %s: %s\n" % (kind, os.path.basename(mesh), json.dumps(rec)))
    text = table(records)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
    if args.table:
        with open(args.table, "w") as f:
            f.write(text)
    if args.plot:
        plot(records, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
