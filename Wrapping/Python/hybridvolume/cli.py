# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""hybridvolume: render and inspect mixed-cell unstructured grids.

Errors in the input (unreadable file, invalid mesh, unknown array, unknown JSON key,
bad range, an output that cannot be written) print one line and exit with status 2.
"""

import argparse
import json
import math
import os
import sys
import time

from .errors import UserError, ErrorCollector, first_line, silence_vtk_output
from .io import read_mesh
from .scene import QUALITY, SCHEMES, array_names, load_scene, make_reference_renderer

EXIT_USAGE = 2


class Progress:
    """A progress bar on stderr driven by VTK progress events (only on a terminal,
    unless HYBRIDVOLUME_PROGRESS=1)."""

    def __init__(self, label, quiet):
        self.label = label
        self.enabled = not quiet and (sys.stderr.isatty() or os.environ.get("HYBRIDVOLUME_PROGRESS") == "1")
        self.last = -1

    def __call__(self, obj, event):
        if not self.enabled:
            return
        pct = int(obj.GetProgress() * 100)
        if pct != self.last:
            self.last = pct
            sys.stderr.write("\r%-10s [%-25s] %3d%%" % (self.label, "#" * (pct // 4), pct))
            if pct >= 100:
                sys.stderr.write("\n")
            sys.stderr.flush()


def _stats(args, scene, renderer, t_read, t_render, ll, lc, converge):
    from . import __version__

    used = renderer.GetUsedCamera()
    camera = {"position": list(used.GetPosition()), "focal_point": list(used.GetFocalPoint()),
              "view_up": list(used.GetViewUp()), "view_angle": used.GetViewAngle(),
              "size": list(scene.GetSize())}
    return {
        "first_frame_ms": t_render * 1000.0,
        "frame_ms": t_render * 1000.0,
        "frames": 1,
        "prep_ms": {"read": t_read * 1000.0, "mesh": renderer.GetLastPrepareSeconds() * 1000.0,
                    "partition": 0.0, "classify": 0.0, "resample": 0.0, "upload": 0.0},
        "bricks": {"unstructured": 0, "structured": 0, "empty": 0, "culled": 0},
        "texture_bytes": 0,
        "texture_budget_bytes": 0,
        "quality": {"preset": args.quality, "ll": ll, "lc": lc, "converge": converge,
                    "scheme": args.scheme, "refinements": renderer.GetLastRefinements(),
                    "last_change": renderer.GetLastChange()},
        "camera": camera,
        "renderer": "HybridVolume CPU reference renderer (double precision, no OpenGL)",
        "backend": "reference",
        "rays": renderer.GetNumberOfRays(),
        "samples": renderer.GetNumberOfSamples(),
        "interpolated_samples": renderer.GetNumberOfInterpolatedSamples(),
        "lost_walks": renderer.GetNumberOfLostWalks(),
        "version": __version__,
    }


# vtkIdType's largest value: --bricks and --budget (in bytes) must fit in it.
ID_MAX = 2 ** 63 - 1


def _check_numbers(args):
    """The numeric options' ranges (argparse checks only their types): one-line errors."""
    # render --frames 0 still times one frame (max(1, frames)); bench needs one.
    least = 1 if args.command == "bench" else 0
    if getattr(args, "frames", None) is not None and args.frames < least:
        raise UserError("--frames must be at least %d, got %d" % (least, args.frames))
    if getattr(args, "bricks", None) is not None and not 0 <= args.bricks <= ID_MAX:
        raise UserError("--bricks must be a number of cells of at least 0 (0: one brick), got %d" % args.bricks)
    budget = getattr(args, "budget", None)
    if budget is not None and not (math.isfinite(budget) and 0 <= budget * 1024 * 1024 <= ID_MAX):
        raise UserError("--budget must be a finite number of MiB of at least 0, got %s" % args.budget)
    tolerance = getattr(args, "structured_tolerance", None)
    if tolerance is not None and not (math.isfinite(tolerance) and 0 <= tolerance <= 1):
        raise UserError("--structured-tolerance must be a number in [0, 1], got %s" % tolerance)
    if getattr(args, "time", None) is not None and not math.isfinite(args.time):
        raise UserError("--time must be a finite number, got %s" % args.time)


def _warn_no_cells(grid):
    """A mesh of points without cells renders a transparent image (exit 0), with a warning
    (also under --quiet, as every warning on what the image lacks)."""
    if grid.GetNumberOfCells() == 0:
        print("warning: the mesh has no cells: nothing to render", file=sys.stderr)


def _output(path):
    """An output file's missing folders are made; a path that cannot be written is a
    one-line error before anything is rendered (opened here for appending: some writers,
    the EXR one among them, do not report a failed open)."""
    if not path:
        return
    folder = os.path.dirname(os.path.abspath(path))
    above = folder
    while not os.path.exists(above):
        above = os.path.dirname(above)
    if not os.path.isdir(above):
        raise UserError("cannot write '%s': '%s' is a file, not a folder" % (path, above))
    if os.path.isdir(path):
        raise UserError("cannot write '%s': it is a folder" % path)
    existed = os.path.exists(path)
    try:
        os.makedirs(folder, exist_ok=True)
        open(path, "ab").close()
    except OSError as e:
        raise UserError("cannot write '%s': %s" % (path, e.strerror or e))
    if not existed:
        os.remove(path)


def cmd_render(args):
    if args.doi and args.brush:
        raise UserError("give either --doi or --brush, not both")
    _check_numbers(args)
    if args.progressive is not None and (args.progressive < 1 or args.backend == "reference"):
        raise UserError("--progressive needs a brick count of at least 1 and --backend opengl")
    if args.progressive is not None and args.quality == "interactive":
        raise UserError("--progressive is not for --quality interactive (which draws every brick in "
                        "each render): use still, presentation or reference")
    t0 = time.perf_counter()
    grid, _ = read_mesh(args.mesh, args.time, Progress("reading", args.quiet))
    t_read = time.perf_counter() - t0
    _warn_no_cells(grid)
    scene = load_scene(args.tf, args.camera, args.doi, args.brush, args.size)
    if args.doi and args.doi != "none" and args.doi not in array_names(grid):
        raise UserError("unknown DOI array '%s' (arrays: %s)" % (args.doi, ", ".join(array_names(grid))))
    # The same for the scene file's "doi" (an array name), before either backend is asked.
    scene_doi = json.loads(scene.GetDOIJSON()) if scene.GetDOIJSON() else None
    if isinstance(scene_doi, str) and scene_doi not in array_names(grid):
        raise UserError("unknown DOI array '%s' named by the scene's \"doi\" (arrays: %s; --doi none "
                        "renders a DOI of 1)" % (scene_doi, ", ".join(array_names(grid))))
    for path in (args.output, args.exr, args.stats):
        _output(path)
    if args.backend is None:
        # The default: the OpenGL mapper; the reference backend where no OpenGL 3.3
        # context can be made (one line on stderr, as ./hv demo does).
        args.backend = "opengl"
        try:
            stats = _render_opengl(args, grid, scene, t_read)
        except NoOpenGL as e:
            if args.progressive is not None:
                raise UserError("%s (--progressive needs it)" % e)
            if not args.quiet:
                print("hybridvolume: note: the OpenGL backend cannot run here (%s): using --backend reference"
                      % e.reason, file=sys.stderr)
            args.backend = "reference"
            stats = _render_reference(args, grid, scene, t_read)
    elif args.backend == "opengl":
        stats = _render_opengl(args, grid, scene, t_read)
    else:
        stats = _render_reference(args, grid, scene, t_read)
    if args.stats:
        with open(args.stats, "w") as f:
            json.dump(stats, f, indent=2)
    if not args.quiet:
        print("rendered %s (%s, %s backend) in %.2f s (read %.2f s): %s%s" % (
            args.mesh, args.array, args.backend, stats["frame_ms"] / 1000.0, t_read, args.output,
            (", " + args.exr) if args.exr else ""))
    return 0


def _render_reference(args, grid, scene, t_read):
    renderer = make_reference_renderer(grid, args.array, scene, args.quality, args.scheme,
                                       Progress("rendering", args.quiet), component=args.component)
    errors = ErrorCollector()
    errors.watch(renderer)
    t1 = time.perf_counter()
    renderer.Update()
    t_render = time.perf_counter() - t1
    if errors.errors:
        raise UserError(first_line(errors.errors[0]))
    errors.print_warnings()  # on the input: also under --quiet
    if not renderer.WritePNG(args.output):
        raise UserError("cannot write '%s'" % args.output)
    if args.exr and not renderer.WriteEXR(args.exr):
        raise UserError("cannot write '%s'" % args.exr)
    ll, lc, converge, _ = QUALITY[args.quality]
    return _stats(args, scene, renderer, t_read, t_render, ll, lc, converge)


class NoOpenGL(UserError):
    """No OpenGL 3.3 context here: an error with --backend opengl, the fallback by default."""

    def __init__(self, reason):
        UserError.__init__(self, "the OpenGL backend cannot run here: %s (use --backend reference)" % reason)
        self.reason = reason


def _opengl_unavailable():
    """Why no OpenGL context can be made before trying one (VTK's X window aborts the
    process without a display), or None."""
    from .display import shared_display
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

    if "X" in vtkRenderWindow().GetClassName() and shared_display() is None:
        return "no X display (DISPLAY=%s)" % (os.environ.get("DISPLAY") or "")
    return None


def _render_opengl(args, grid, scene, t_read):
    from .glrender import GLRenderer, write_exr, write_png

    reason = _opengl_unavailable()
    if reason:
        raise NoOpenGL(reason)
    budget = None if args.budget is None else int(args.budget * 1024 * 1024)
    gl = GLRenderer(grid, args.array, scene, args.quality, args.scheme, args.bricks, budget,
                    component=args.component,
                    structured_tolerance=getattr(args, "structured_tolerance", None))
    ok, message = gl.supported()
    if not ok:
        raise NoOpenGL(message)
    first = gl.first_seconds  # the frame that prepared the mesh
    timed = [gl.render() for _ in range(max(1, args.frames))]
    if args.progressive:
        # Progressive still rendering: renders of args.progressive bricks each, every
        # partial image written (OUT.part01.png, ...); the last is the full image.
        gl.mapper.SetProgressiveBricks(args.progressive)
        stem, ext = os.path.splitext(args.output)
        part = 0
        while True:
            gl.render()
            part += 1
            if not write_png(gl.image(), scene.GetBackground(), "%s.part%02d%s" % (stem, part, ext or ".png")):
                raise UserError("cannot write the partial images next to '%s'" % args.output)
            if gl.mapper.GetLastRenderComplete() or part >= 10000:
                break
        if not args.quiet:
            print("progressive: %d partial images of at most %d bricks (%s.partNN%s)"
                  % (part, args.progressive, stem, ext or ".png"))
    gl.errors.print_warnings()  # on the input: also under --quiet
    image = gl.image()
    if not write_png(image, scene.GetBackground(), args.output):
        raise UserError("cannot write '%s'" % args.output)
    if args.exr and not write_exr(image, args.exr):
        raise UserError("cannot write '%s'" % args.exr)
    from . import __version__

    cam = scene.GetCamera()
    m = gl.mapper
    st = m.GetLastRenderStatistics()
    return {
        "first_frame_ms": first * 1000.0,
        "frame_ms": sorted(timed)[len(timed) // 2] * 1000.0,
        "frames": len(timed),
        # The first frame's preparation (later frames reuse it).
        "prep_ms": {"read": t_read * 1000.0, "prepare": gl.first_prepare[0] * 1000.0,
                    "partition": gl.first_prepare[1] * 1000.0, "classify": gl.first_prepare[2] * 1000.0,
                    "resample": gl.first_prepare[3] * 1000.0, "upload": gl.first_prepare[4] * 1000.0},
        "bricks": {"unstructured": st.GetNumberOfUnstructuredBricks(), "structured": st.GetNumberOfStructuredBricks(),
                   "empty": st.GetNumberOfEmptyBricks(),
                   # Outside the view: not resident (under --progressive the last render
                   # draws only the last batch, so the rendered count says nothing of culling).
                   "culled": st.GetLastNumberOfBricks() - st.GetNumberOfResidentBricks(),
                   "box_marched": st.GetLastNumberOfBoxMarchedBricks(),
                   # Drawn cell by cell in the last render (interactive frames walk fewer).
                   "walked": st.GetLastNumberOfWalkedBricks(),
                   # Cells of the walked bricks without scheme samples (LinearCellTolerance).
                   "linear_cells": st.GetNumberOfLinearCells(),
                   "resampled": st.GetNumberOfResampledBricks(),
                   # Kept structured: their texture within StructuredErrorTolerance of the walk.
                   "accurate_structured": st.GetNumberOfAccurateStructuredBricks(),
                   "max_structured_error": st.GetMaxStructuredError(),
                   # The texture memory manager: bricks in view on the GPU, evictions so far.
                   "resident": st.GetNumberOfResidentBricks(), "evicted": st.GetNumberOfEvictedBricks()},
        # Brick textures (what the budget bounds); the screen targets and colour map apart.
        "texture_bytes": st.GetUnstructuredTextureBytes() + st.GetStructuredTextureBytes(),
        "screen_texture_bytes": st.GetTextureBytes() - st.GetUnstructuredTextureBytes() - st.GetStructuredTextureBytes(),
        "texture_budget_bytes": m.GetTextureBudget(),
        "quality": {"preset": args.quality, "scheme": args.scheme, "peels": st.GetLastNumberOfPeels()},
        "camera": {"position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
                   "view_up": list(cam.GetViewUp()), "view_angle": cam.GetViewAngle(),
                   "size": list(scene.GetSize())},
        "renderer": gl.renderer_string(),
        "backend": "opengl",
        "version": __version__,
    }


def cmd_info(args):
    from vtkmodules.vtkCommonDataModel import vtkCellTypes

    _check_numbers(args)
    grid, steps = read_mesh(args.mesh, args.time, Progress("reading", args.quiet))
    counts = {}
    for c in range(grid.GetNumberOfCells()):
        t = grid.GetCellType(c)
        counts[t] = counts.get(t, 0) + 1
    print("mesh: %s" % args.mesh)
    print("points: %d" % grid.GetNumberOfPoints())
    print("cells: %d" % grid.GetNumberOfCells())
    for t in sorted(counts):
        print("  %-22s %d" % (vtkCellTypes.GetClassNameFromTypeId(t), counts[t]))
    b = grid.GetBounds()
    print("bounds: x [%g, %g] y [%g, %g] z [%g, %g]" % b)
    for label, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData())):
        for i in range(data.GetNumberOfArrays()):
            a = data.GetArray(i)
            if a is None:
                continue
            nc = a.GetNumberOfComponents()
            rng = a.GetRange(-1) if nc > 1 else a.GetRange(0)
            print("%s array %-20s %d component%s, range [%g, %g]%s" % (
                label, "'%s'" % a.GetName(), nc, "s" if nc > 1 else "", rng[0], rng[1],
                " (magnitude)" if nc > 1 else ""))
    print("time steps: %s" % (", ".join("%g" % t for t in steps) if steps else "none (static)"))
    bricks = _partition_summary(grid)
    print("bricks: %s" % bricks)
    return 0


def _partition_summary(grid):
    """What the brick partition makes of the grid, when the partition filter exists."""
    from . import HybridVolumeFilters

    cls = getattr(HybridVolumeFilters, "vtkHybridVolumeBrickPartition", None)
    if cls is None:
        return "n/a (the brick partition filter is not built)"
    f = cls()
    f.SetInputData(grid)
    f.Update()
    out = f.GetOutput()
    n = out.GetNumberOfPartitions()
    sizes = [out.GetPartition(i).GetNumberOfCells() for i in range(n) if out.GetPartition(i)]
    if not sizes:
        return "0"
    return "%d (cells per brick: min %d, max %d)" % (n, min(sizes), max(sizes))


def cmd_bench(args):
    from . import bench

    _check_numbers(args)
    grid, _ = read_mesh(args.mesh, args.time, Progress("reading", args.quiet))
    _warn_no_cells(grid)
    scene = load_scene(args.tf, args.camera, args.doi, args.brush, args.size)
    for path in (args.table, args.plot):
        _output(path)
    if args.array not in array_names(grid):
        raise UserError("unknown array '%s' (arrays: %s)" % (args.array, ", ".join(array_names(grid))))
    log = (lambda *a: None) if args.quiet else (lambda m: print(m, file=sys.stderr))
    if not args.no_vtk:
        from vtkmodules.vtkRenderingCore import vtkVolumeProperty

        if not scene.FillVolumeProperty(vtkVolumeProperty(), [0.0, 1.0], args.array, False, 1.0):
            raise UserError("VTK's mappers need a DOI that is 1 or brushes on '%s' (try --doi none "
                            "or --brush %s:LO:HI), or --no-vtk" % (args.array, args.array))
    rows = bench.run(grid, args.array, scene, frames=args.frames, log=log,
                     vtk_mappers=[] if args.no_vtk else bench.VTK_MAPPERS)
    caption = bench.caption_text(args.mesh, grid, scene.GetSize())
    table = bench.markdown(rows, caption)
    print(table)
    if args.table:
        with open(args.table, "w") as f:
            f.write(table + "\n")
    if args.plot:
        bench.plot(rows, caption, args.plot)
    return 0


def build_parser():
    p = argparse.ArgumentParser(prog="hybridvolume", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("render", help="render a mesh to PNG (and EXR)")
    r.add_argument("mesh", help=".vtu, .pvtu, .vtm, .vtk, Exodus (.e/.ex2/.exo) or an OpenFOAM case")
    r.add_argument("--array", required=True, help="point or cell array to render")
    r.add_argument("--component", type=int, default=-1, metavar="N",
                   help="component N of a vector array (default -1: its magnitude)")
    r.add_argument("--doi", help="point or cell array used as degree of interest ('none': 1 everywhere)")
    r.add_argument("--brush", action="append", help="ARRAY:LO:HI[:SMOOTH], repeatable (fuzzy OR)")
    r.add_argument("--tf", help="tf.json")
    r.add_argument("--camera", help="camera.json")
    r.add_argument("--size", type=int, nargs=2, metavar=("W", "H"))
    r.add_argument("--quality", choices=sorted(QUALITY), default="still")
    r.add_argument("--scheme", choices=sorted(SCHEMES), default="mvc")
    r.add_argument("--backend", choices=["opengl", "reference"], default=None,
                   help="opengl: the hybrid mapper (default; the reference backend, with a note on "
                        "stderr, where no OpenGL 3.3 context can be made); reference: the CPU renderer")
    r.add_argument("--time", type=float, help="time value (nearest step at or before it)")
    r.add_argument("--frames", type=int, default=3, help="OpenGL backend: timed frames after the first, which prepares the mesh (median)")
    r.add_argument("--bricks", type=int, metavar="CELLS",
                   help="OpenGL backend: kD bricks of at most CELLS cells (default 65536; 0: one brick)")
    r.add_argument("--budget", type=float, metavar="MIB",
                   help="OpenGL backend: texture budget in MiB for all brick textures (default 128); "
                        "the least important bricks are resampled to 3D textures, the rest raycast cell by cell")
    r.add_argument("--structured-tolerance", type=float, metavar="E",
                   help="OpenGL backend: still renders raycast a brick cell by cell only where its "
                        "resampled texture differs from the field by more than E (colour and opacity, "
                        "RMS where visible; default 0.05; 0: every brick the budget fits)")
    r.add_argument("--progressive", type=int, metavar="N",
                   help="OpenGL backend, not interactive: also render progressively, N bricks per "
                        "render, writing each partial image as OUTPUT.partNN.png")
    r.add_argument("-o", "--output", required=True, help="PNG file")
    r.add_argument("--exr", help="OpenEXR file (float RGBA, premultiplied)")
    r.add_argument("--stats", help="stats JSON file")
    r.add_argument("--quiet", action="store_true")
    r.set_defaults(func=cmd_render)
    i = sub.add_parser("info", help="cells, points, arrays, bounds, time steps, bricks")
    i.add_argument("mesh")
    i.add_argument("--time", type=float)
    i.add_argument("--quiet", action="store_true")
    i.set_defaults(func=cmd_info)
    b = sub.add_parser("bench", help="frame time against error for every preset and VTK mapper")
    b.add_argument("mesh")
    b.add_argument("--array", required=True)
    b.add_argument("--doi")
    b.add_argument("--brush", action="append")
    b.add_argument("--tf")
    b.add_argument("--camera")
    b.add_argument("--size", type=int, nargs=2, metavar=("W", "H"))
    b.add_argument("--time", type=float)
    b.add_argument("--frames", type=int, default=3, help="timed frames per method (median)")
    b.add_argument("--no-vtk", action="store_true", help="skip VTK's mappers")
    b.add_argument("--table", help="write the Markdown table here too")
    b.add_argument("--plot", help="PNG plot of frame time against error (log axes)")
    b.add_argument("--quiet", action="store_true")
    b.set_defaults(func=cmd_bench)
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    output = silence_vtk_output()
    try:
        return args.func(args)
    except UserError as e:
        print("hybridvolume: error: %s" % e, file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # output piped into head and the like
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as e:  # a file that could not be written after all (disk full, ...)
        what = "cannot write '%s': %s" % (e.filename, e.strerror) if e.filename else str(e)
        print("hybridvolume: error: %s" % what, file=sys.stderr)
        return EXIT_USAGE
    finally:
        if os.environ.get("HYBRIDVOLUME_VTK_LOG") and output.GetOutput():
            sys.stderr.write(output.GetOutput())
