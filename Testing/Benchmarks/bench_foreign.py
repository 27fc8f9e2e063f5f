#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The foreign-mesh benchmark (issue 20, section 2): every preset of the OpenGL hybrid
mapper and VTK's mappers on meshes the demo generator did not make, one process per
mesh, frame time and RMSE (0-255) against the converged reference image. Run with
Debian's /usr/bin/python3 and a DISPLAY:

  /usr/bin/python3 Testing/Benchmarks/bench_foreign.py BUILD_DIR [--out /tmp/foreign]
      [--only NAME ...] [--size W H] [--frames N] [--scenes smooth,steep] [--table FILE]

The meshes (Testing/Data/make_foreign_meshes.py; made once, then reused from OUT):

  duct150k   gmsh duct: Delaunay tets, graded wedge boundary layer, pyramids, hex block
  duct1m     the same at about 1M cells (rendered at 512x512)
  warped     warped hexahedral block with a layer of flat (zero-thickness) hexahedra
  twobody    gmsh: two touching bodies with duplicated interface points
  comb       gmsh: tets of a comb of 8 teeth (16 boundary crossings along x)
  polydual   OpenFOAM polyDualMesh of gmsh tets (gmshToFoam): polyhedra
  snappy     OpenFOAM snappyHexMesh, windAroundBuildings: hexahedra and polyhedra

Scenes (tf.json and camera.json written to OUT/scenes/): the point field `smooth`
with a smooth brush on it, and the steep layer `steep` with a brush on its middle;
brushes on the rendered array, so that VTK's mappers render the same image (their
transfer function is the brush of the interpolated scalar). The reference image is the
CPU reference backend at its `reference` quality (the converged image of the
interpolated point field, brushes evaluated per sample), not the analytic field.
Frame times are medians of --frames frames after one warm-up frame; ratios are to
vtkProjectedTetrahedraMapper's frame time in the same process (the machine is
shared and noisy).
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
GENERATOR = os.path.join(SRC, "Testing", "Data", "make_foreign_meshes.py")

# name: (make_foreign_meshes --size, mesh, image size, camera direction (from the focal
# point), VTK mappers).
SUITE = {
    "duct150k": ("bench", "duct", 256, (0.55, -0.9, 0.75), ("projected-tetra", "zsweep", "resample-gpu")),
    "duct1m": ("large", "duct", 512, (0.55, -0.9, 0.75), ("projected-tetra", "resample-gpu")),
    "warped": ("bench", "warped", 256, (0.6, -1.0, 0.7), ("projected-tetra", "zsweep", "resample-gpu")),
    "twobody": ("bench", "twobody", 256, (0.5, -1.0, 0.6), ("projected-tetra", "zsweep", "resample-gpu")),
    # Mostly along x, through all 8 teeth.
    "comb": ("bench", "comb", 256, (-1.0, 0.12, 0.25), ("projected-tetra", "zsweep", "resample-gpu")),
    "polydual": ("bench", "polydual", 256, (0.6, -1.0, 0.7), ("projected-tetra", "resample-gpu")),
    "snappy": ("bench", "snappy", 256, (-0.5, -1.0, 0.8), ("projected-tetra", "resample-gpu")),
}
PRESETS = ("interactive", "still", "presentation")
COLORMAP = [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, 0.15]]
# Brushes on the rendered array (window positions of the field's range).
SCENES = {
    "smooth": dict(array="smooth", brush=(0.55, 0.75, 0.08)),
    "steep": dict(array="steep", brush=(0.35, 0.65, 0.1)),
}


def mesh_path(out, name):
    size, mesh = SUITE[name][:2]
    return os.path.join(out, size, mesh + ".vtu")


def ensure_mesh(out, name):
    """Makes the mesh once (the generator's cache: OUT/SIZE/MESH.vtu)."""
    path = mesh_path(out, name)
    if os.path.exists(path):
        return path, 0.0
    size, mesh = SUITE[name][:2]
    t = time.time()
    r = subprocess.run(["/usr/bin/python3", GENERATOR, os.path.dirname(path), "--size", size, "--only", mesh],
                       stdout=subprocess.PIPE, text=True)
    sys.stderr.write(r.stdout)
    if r.returncode != 0 or not os.path.exists(path):
        raise SystemExit("bench_foreign.py: cannot make %s (exit %d)" % (name, r.returncode))
    return path, time.time() - t


def scene_files(out, name, scene, grid_bounds, size):
    """tf.json and camera.json of one scene, in OUT/scenes/ (as the command line takes them)."""
    import numpy as np

    d = os.path.join(out, "scenes")
    os.makedirs(d, exist_ok=True)
    lo, hi = np.array(grid_bounds[0::2]), np.array(grid_bounds[1::2])
    centre = 0.5 * (lo + hi)
    direction = np.array(SUITE[name][3], float)
    direction /= np.linalg.norm(direction)
    camera = {"position": list(centre + 1.9 * np.linalg.norm(hi - lo) * direction), "focal_point": list(centre),
              "view_up": [0, 0, 1] if abs(direction[2]) < 0.9 else [0, 1, 0], "view_angle": 30.0,
              "size": [size, size]}
    s = SCENES[scene]
    tf = {"colormap": COLORMAP, "focus_opacity": 0.8, "context_opacity": 0.3, "boundary": "none",
          "background": [0.1, 0.1, 0.15],
          "doi": {"combine": "or", "brushes": [{"array": s["array"], "range": [None, None], "smooth": None}]}}
    paths = os.path.join(d, "%s_%s_tf.json" % (name, scene)), os.path.join(d, "%s_camera.json" % name)
    return tf, camera, paths


def run_scene(bench, grid, array, scene, vtk_mappers, frames, log):
    """hybridvolume.bench.run without the reference backend's presets: the converged
    reference image, the OpenGL mapper's presets, VTK's mappers. Rows of (method,
    prep s, frame s, RMSE on 0-1)."""
    import statistics

    import numpy as np

    scene.SetBoundaryMode(scene.BOUNDARY_NONE)  # VTK's mappers draw no boundary
    bg = scene.GetBackground()
    ref, ref_time = bench._reference_image(grid, array, scene, "reference")
    ref_rgb = bench._composite(ref, bg)
    log("  reference: %.1f s" % ref_time)
    rows = [("reference renderer: reference", 0.0, ref_time, 0.0)]

    def rmse(img):
        return float(np.sqrt(((img - ref_rgb) ** 2).mean()))

    for preset in PRESETS:
        img, times, first = bench._mapper_frames(grid, array, scene, preset, frames)
        rows.append(("hybrid mapper (OpenGL): %s" % preset, first, statistics.median(times), rmse(img)))
        log("  %s: %.3f s, RMSE %.2f" % (preset, rows[-1][2], 255 * rows[-1][3]))
    for method in vtk_mappers:
        try:
            img, times, prep = bench._vtk_mapper_frames(grid, array, scene, method, frames if method != "zsweep" else 1)
        except Exception as e:  # a VTK mapper that cannot run here is reported
            log("  %s: failed (%s)" % (method, e))
            continue
        rows.append(("VTK %s" % method, prep, statistics.median(times), rmse(img)))
        log("  %s: %.3f s (prep %.1f s), RMSE %.2f" % (method, rows[-1][2], prep, 255 * rows[-1][3]))
    return rows


def child(args):
    """One mesh, every scene: JSON rows on stdout."""
    import numpy as np

    import hybridvolume
    from hybridvolume import bench
    from hybridvolume.glrender import finite_range, scalar_values

    t = time.time()
    grid, _ = hybridvolume.read_mesh(args.mesh_file)
    t_read = time.time() - t
    size = args.size[0] if args.size else SUITE[args.child][2]
    rows = []
    for scene in args.scenes.split(","):
        s = SCENES[scene]
        lo, hi, _ = finite_range(scalar_values(grid, s["array"]))
        tf, camera, (tf_path, cam_path) = scene_files(args.out, args.child, scene, grid.GetBounds(), size)
        b0, b1, sm = s["brush"]
        tf["doi"]["brushes"][0].update(range=[lo + b0 * (hi - lo), lo + b1 * (hi - lo)], smooth=sm * (hi - lo))
        with open(tf_path, "w") as f:
            json.dump(tf, f, indent=1)
        with open(cam_path, "w") as f:
            json.dump(camera, f, indent=1)
        sc = hybridvolume.load_scene(tf_path, cam_path, size=(size, size))
        log = (lambda m: print(m, file=sys.stderr, flush=True))
        log("%s %s: %d cells, %dx%d, read %.1f s" % (args.child, scene, grid.GetNumberOfCells(), size, size, t_read))
        vtk = [m for m in SUITE[args.child][4] if m in args.vtk.split(",")]
        result = run_scene(bench, grid, s["array"], sc, vtk, args.frames, log)
        for method, prep, frame, err in result:
            rows.append(dict(mesh=args.child, cells=grid.GetNumberOfCells(), scene=scene, size=size, method=method,
                             prep=prep, frame=frame, rmse255=255.0 * err, tf=tf_path, camera=cam_path))
    print(json.dumps(rows))
    return 0


SHORT = {"reference renderer: reference": "reference", "hybrid mapper (OpenGL): interactive": "interactive",
         "hybrid mapper (OpenGL): still": "still", "hybrid mapper (OpenGL): presentation": "presentation",
         "VTK projected-tetra": "projected tetra", "VTK zsweep": "zsweep", "VTK bunyk": "bunyk",
         "VTK resample-gpu": "resample 128^3 + GPU"}


def table(rows):
    """One line per mesh and scene: frame s / RMSE per method, ratios to projected tetra."""
    out = ["| mesh (cells), scene, size | interactive | still | presentation | projected tetra | zsweep | "
           "resample 128^3 + GPU | still / PT | reference (s) |", "|---|---|---|---|---|---|---|---|---|"]
    keys = []
    for r in rows:
        if (r["mesh"], r["scene"]) not in keys:
            keys.append((r["mesh"], r["scene"]))
    for mesh, scene in keys:
        m = {SHORT.get(r["method"], r["method"]): r for r in rows if r["mesh"] == mesh and r["scene"] == scene}
        any_row = next(iter(m.values()))
        pt = m.get("projected tetra")

        def cell(k):
            if k not in m:
                return "-"
            r = m[k]
            ratio = " (%.2fx)" % (r["frame"] / pt["frame"]) if pt and k in PRESETS else ""
            return "%.3g s, %.2f%s" % (r["frame"], r["rmse255"], ratio)

        still = m.get("still")
        out.append("| %s (%dK), %s, %d^2 | %s | %s | %s | %s | %s | %s | %s | %.1f |" % (
            mesh, round(any_row["cells"] / 1000.0), scene, any_row["size"], cell("interactive"), cell("still"),
            cell("presentation"), cell("projected tetra"), cell("zsweep"), cell("resample 128^3 + GPU"),
            "%.2f" % (still["frame"] / pt["frame"]) if still and pt else "-",
            m["reference"]["frame"] if "reference" in m else float("nan")))
    return "\n".join(out)


def targets(rows):
    """Issue 20's targets, per mesh and scene: met or missed, by how much."""
    out = []
    keys = sorted(set((r["mesh"], r["scene"]) for r in rows), key=lambda k: [x["mesh"] for x in rows].index(k[0]))
    for mesh, scene in keys:
        m = {SHORT.get(r["method"], r["method"]): r for r in rows if r["mesh"] == mesh and r["scene"] == scene}
        cells, pt = next(iter(m.values()))["cells"], m.get("projected tetra")
        notes = []
        if "still" in m and pt and cells >= 50000:
            bound = 0.25 if cells >= 1000000 else 0.5
            ratio = m["still"]["frame"] / pt["frame"]
            notes.append("still/PT %.2f (<= %.2f: %s)" % (ratio, bound, "met" if ratio <= bound else "missed"))
            e, ept = m["still"]["rmse255"], pt["rmse255"]
            notes.append("still RMSE %.2f vs PT %.2f (%s)" % (e, ept, "met" if e <= ept else "missed"))
        if "interactive" in m and (cells <= 250000 or cells >= 900000):
            fps, bound = 1.0 / m["interactive"]["frame"], (10 if cells <= 250000 else 5)
            notes.append("interactive %.1f fps (>= %d: %s)" % (fps, bound, "met" if fps >= bound else "missed"))
        vtk = [r for k, r in m.items() if k in ("projected tetra", "zsweep", "bunyk", "resample 128^3 + GPU")]
        if "presentation" in m and vtk:
            best = min(vtk, key=lambda r: r["rmse255"])
            e = m["presentation"]["rmse255"]
            notes.append("presentation RMSE %.2f vs best VTK %.2f (%s; %s)" % (
                e, best["rmse255"], SHORT.get(best["method"]), "met" if e < best["rmse255"] else "missed"))
        out.append("- %s, %s: %s" % (mesh, scene, "; ".join(notes)))
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build", nargs="?", help="build folder (its python_dir.txt)")
    ap.add_argument("--out", default="/tmp/foreign", help="meshes, scenes and results (default /tmp/foreign)")
    ap.add_argument("--only", nargs="+", choices=list(SUITE), metavar="NAME", help=" ".join(SUITE))
    ap.add_argument("--size", type=int, nargs=2, metavar=("W", "H"),
                    help="image size (square: W is used; default 256, duct1m 512)")
    ap.add_argument("--frames", type=int, default=3, help="timed frames per method (median)")
    ap.add_argument("--scenes", default="smooth,steep", help="comma-separated: %s" % ",".join(SCENES))
    ap.add_argument("--vtk", default="projected-tetra,zsweep,resample-gpu",
                    help="VTK mappers (projected-tetra, zsweep, bunyk, resample-gpu; zsweep only on the "
                         "meshes that list it, where it finishes in reasonable time)")
    ap.add_argument("--table", help="also write the Markdown table and the targets here")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    ap.add_argument("--mesh-file", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        return child(args)
    if not args.build:
        ap.error("the build folder is needed")
    pydir = open(os.path.join(args.build, "python_dir.txt")).read().strip()
    env = dict(os.environ, PYTHONPATH=pydir, VTK_SMP_BACKEND_IN_USE="STDThread")
    env.setdefault("DISPLAY", ":55")
    rows = []
    t_all = time.time()
    for name in args.only or list(SUITE):
        path, t_make = ensure_mesh(args.out, name)
        t = time.time()
        cmd = ["/usr/bin/python3", os.path.abspath(__file__), "--child", name, "--mesh-file", path, "--out", args.out,
               "--frames", str(args.frames), "--scenes", args.scenes, "--vtk", args.vtk]
        if args.size:
            cmd += ["--size"] + [str(v) for v in args.size]
        r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True)
        if r.returncode != 0 or not r.stdout.strip():
            sys.stderr.write("bench_foreign.py: %s failed (exit %d)\n" % (name, r.returncode))
            continue
        mine = json.loads(r.stdout.strip().splitlines()[-1])
        rows += mine
        sys.stderr.write("%s: %.0f s (mesh made in %.0f s)\n" % (name, time.time() - t, t_make))
        print(table(mine), flush=True)
    text = "%s\n\nTargets (issue 20):\n%s\n\ntotal %.0f s" % (table(rows), targets(rows), time.time() - t_all)
    print("\n" + text)
    if args.table:
        with open(args.table, "w") as f:
            f.write(text + "\n")
        with open(os.path.splitext(args.table)[0] + ".json", "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
