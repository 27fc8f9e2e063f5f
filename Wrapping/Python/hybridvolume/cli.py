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
from .io import MeshSeries, openfoam_disk_fields, openfoam_structure, read_mesh, update_step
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
    args.time_spec = _time_spec(getattr(args, "time", None), args.command == "render")


def _time_spec(text, series):
    """--time: None, a number (the step at or before it), and for render also "all" or
    "A:B" (the written times in [A, B]; an end may be left out), as MeshSeries.select
    takes them."""
    if text is None:
        return None
    words = "a finite number" + (", all, or A:B (e.g. 0.1:0.5)" if series else "")
    if series and text == "all":
        return "all"
    try:
        if series and ":" in text:
            lo, hi = ((float(v) if v.strip() else None) for v in text.split(":", 1))
            if all(v is None or math.isfinite(v) for v in (lo, hi)) and (lo is None or hi is None or lo <= hi):
                return (lo, hi)
        else:
            value = float(text)
            if math.isfinite(value):
                return value
    except ValueError:
        pass
    raise UserError("--time must be %s, got %s" % (words, text))


def _require_array(series, grid, time, array):
    """A one-line error for an array the step at `time` lacks, saying where it is (the
    backends would only list the arrays present)."""
    names = array_names(grid)
    if array in names or array == "none":
        return
    if (time, array) in series.unreadable:
        raise UserError("field '%s' at time %s of '%s' cannot be read: %s" % (
            array, "%g" % time if time is not None else "(first)", series.path, series.unreadable[(time, array)]))
    if series.reader is not None and series.reader.IsA("vtkOpenFOAMReader") and time is not None:
        written = [t for t in series.steps if array in openfoam_disk_fields(series, t)]
        if written:
            raise UserError("field '%s' is not written at time %g of '%s' (written at %s; fields at %g: %s)"
                            % (array, time, series.path, ", ".join("%g" % t for t in written), time,
                               ", ".join(sorted(set(names))) or "none"))
    if time is not None and series.steps:
        raise UserError("unknown array '%s' at time %g (arrays: %s)" % (array, time, ", ".join(sorted(set(names)))))


def _warn_unreadable(series):
    """OpenFOAM field files the reader failed on, left out (once each; also under --quiet,
    as every warning on what the image lacks)."""
    for t, field, message in series.new_unreadable():
        print("warning: field '%s' at time %s cannot be read, left out: %s"
              % (field, "%g" % t if t is not None else "(first)", message), file=sys.stderr)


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
    series = MeshSeries(args.mesh, args.cell_data, Progress("reading", args.quiet))
    times = series.select(args.time_spec)
    if isinstance(args.time_spec, (str, tuple)):
        return _render_series(args, series, times)
    grid = series.read(times[0])
    _require_array(series, grid, times[0], args.array)
    _warn_unreadable(series)
    t_read = time.perf_counter() - t0
    _warn_no_cells(grid)
    scene = _render_scene(args, grid)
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


def _render_scene(args, grid):
    """The scene of the render options, its DOI arrays checked against the grid."""
    scene = load_scene(args.tf, args.camera, args.doi, args.brush, args.size)
    if args.doi and args.doi != "none" and args.doi not in array_names(grid):
        raise UserError("unknown DOI array '%s' (arrays: %s)" % (args.doi, ", ".join(array_names(grid))))
    # The same for the scene file's "doi" (an array name), before either backend is asked.
    scene_doi = json.loads(scene.GetDOIJSON()) if scene.GetDOIJSON() else None
    if isinstance(scene_doi, str) and scene_doi not in array_names(grid):
        raise UserError("unknown DOI array '%s' named by the scene's \"doi\" (arrays: %s; --doi none "
                        "renders a DOI of 1)" % (scene_doi, ", ".join(array_names(grid))))
    return scene


def _numbered(path, i):
    """OUT.png -> OUT.0003.png: the image of the series' step i."""
    stem, ext = os.path.splitext(path)
    return "%s.%04d%s" % (stem, i, ext or ".png")


def _render_series(args, series, times):
    """--time all or A:B: one image per step (OUT.0000.png, ...). The OpenGL backend
    keeps one window and mapper: a step with the mesh of the step before swaps the
    arrays of one grid (the mapper keeps its bricks and uploads only values), moved
    points partition again, other cells prepare everything. Each image is the one a
    render of that step alone gives (the scene's defaults are taken per step)."""
    if args.progressive is not None:
        raise UserError("--progressive renders one step: give --time a number")
    outputs = [_numbered(args.output, i) for i in range(len(times))]
    exrs = [_numbered(args.exr, i) for i in range(len(times))] if args.exr else []
    for path in outputs[:1] + exrs[:1] + [args.stats]:
        _output(path)
    steps = []  # per step: time, output, change, read_ms, step_ms, prep_ms, mesh_builds
    defaulted = args.backend is None
    if defaulted:
        args.backend = "opengl"
    stats = None
    if args.backend == "opengl":
        try:
            stats = _series_opengl(args, series, times, outputs, exrs, steps)
        except NoOpenGL as e:
            # The default falls back as a single render does (no image is written before
            # the first step's frame tells whether OpenGL runs).
            if not defaulted:
                raise
            if not args.quiet:
                print("hybridvolume: note: the OpenGL backend cannot run here (%s): using --backend reference"
                      % e.reason, file=sys.stderr)
            args.backend = "reference"
            del steps[:]
    if stats is None:
        stats = _series_reference(args, series, times, outputs, exrs, steps)
    stats["steps"] = steps
    for change in ("fields", "points", "mesh"):
        ms = [s["step_ms"] for s in steps[1:] if s["change"] == change]
        if ms:
            stats["%s_step_ms" % change] = sorted(ms)[len(ms) // 2]  # median over the later steps
    if args.stats:
        with open(args.stats, "w") as f:
            json.dump(stats, f, indent=2)
    if not args.quiet:
        words = {"fields": "field-only steps", "points": "moved-points steps", "mesh": "new-mesh steps"}
        summary = ", ".join("%s %.1f ms" % (words[c], stats["%s_step_ms" % c]) for c in words
                            if "%s_step_ms" % c in stats)
        if args.backend == "reference" and len(steps) > 1:  # it renders every step alone
            summary = "later steps %.1f ms" % sorted(s["step_ms"] for s in steps[1:])[(len(steps) - 1) // 2]
        rebuild = stats.get("rebuild_ms")
        print("rendered %d steps of %s (%s, %s backend): first %.1f ms%s%s: %s ... %s" % (
            len(steps), args.mesh, args.array, args.backend, steps[0]["step_ms"],
            ", " + summary if summary else "", ", full rebuild %.1f ms" % rebuild["step_ms"] if rebuild else "",
            outputs[0], outputs[-1]))
    return 0


def _series_step(args, series, t, current):
    """Reads step t into the grid `current` (update_step); (grid, change, read seconds)."""
    t0 = time.perf_counter()
    new = series.read(t)
    _require_array(series, new, t, args.array)
    _warn_unreadable(series)
    read_s = time.perf_counter() - t0
    _warn_no_cells(new)
    if current is None:
        return new, "mesh", read_s
    grid, change = update_step(current, new)
    return grid, change, read_s


def _series_opengl(args, series, times, outputs, exrs, steps):
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

    from .glrender import GLRenderer, write_exr, write_png

    reason = _opengl_unavailable()
    if reason:
        raise NoOpenGL(reason)
    budget = None if args.budget is None else int(args.budget * 1024 * 1024)
    gl, grid, scene = None, None, None
    for i, t in enumerate(times):
        grid, change, read_s = _series_step(args, series, t, grid)
        if gl is None:
            scene = _render_scene(args, grid)
            gl = GLRenderer(grid, args.array, scene, args.quality, args.scheme, args.bricks, budget,
                            component=args.component, structured_tolerance=args.structured_tolerance)
            ok, message = gl.supported()
            if not ok:
                raise NoOpenGL(message)
            step_s = gl.first_seconds
        else:
            gl.set_grid(grid)
            step_s = gl.render()
        gl.errors.print_warnings()
        gl.errors.warnings = []
        image = gl.image()
        if not write_png(image, scene.GetBackground(), outputs[i]):
            raise UserError("cannot write '%s'" % outputs[i])
        if exrs and not write_exr(image, exrs[i]):
            raise UserError("cannot write '%s'" % exrs[i])
        steps.append(_step_record(t, outputs[i], change, read_s, step_s, gl))
    stats = {"backend": "opengl", "renderer": gl.renderer_string(), "quality": args.quality}
    if args.stats:
        # What a step costs without the reuse: the last step again as a new grid (a deep
        # copy: new points and cells), so that the mapper prepares its mesh again.
        copy = vtkUnstructuredGrid()
        copy.DeepCopy(grid)
        gl.set_grid(copy)
        stats["rebuild_ms"] = _step_record(times[-1], None, "mesh", 0.0, gl.render(), gl)
    from . import __version__

    stats["version"] = __version__
    return stats


def _step_record(t, output, change, read_s, step_s, gl=None):
    record = {"time": t, "output": output, "change": change, "read_ms": read_s * 1000.0, "step_ms": step_s * 1000.0}
    if gl is not None:
        p = gl.last_prepare()
        record["prep_ms"] = dict(zip(("prepare", "partition", "classify", "resample", "upload"),
                                     (v * 1000.0 for v in p)))
        record["mesh_builds"] = gl.mapper.GetLastRenderStatistics().GetNumberOfMeshBuilds()
    return record


def _series_reference(args, series, times, outputs, exrs, steps):
    """The CPU renderer keeps nothing between renders: each step is rendered alone."""
    from . import __version__

    grid = None
    for i, t in enumerate(times):
        grid, change, read_s = _series_step(args, series, t, grid)
        scene = _render_scene(args, grid)
        _, step_s = _reference_frame(args, grid, scene, outputs[i], exrs[i] if exrs else None)
        steps.append(_step_record(t, outputs[i], change, read_s, step_s))
    return {"backend": "reference", "quality": args.quality, "version": __version__}


def _reference_frame(args, grid, scene, png, exr):
    """Renders one frame with the reference renderer into png (and exr): (renderer, seconds)."""
    renderer = make_reference_renderer(grid, args.array, scene, args.quality, args.scheme,
                                       Progress("rendering", args.quiet), component=args.component)
    errors = ErrorCollector()
    errors.watch(renderer)
    t1 = time.perf_counter()
    renderer.Update()
    seconds = time.perf_counter() - t1
    if errors.errors:
        raise UserError(first_line(errors.errors[0]))
    errors.print_warnings()  # on the input: also under --quiet
    if not renderer.WritePNG(png):
        raise UserError("cannot write '%s'" % png)
    if exr and not renderer.WriteEXR(exr):
        raise UserError("cannot write '%s'" % exr)
    return renderer, seconds


def _render_reference(args, grid, scene, t_read):
    renderer, t_render = _reference_frame(args, grid, scene, args.output, args.exr)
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
        "texture_budget_bytes": m.GetEffectiveTextureBudget(),
        "texture_budget_automatic": bool(m.GetAutomaticTextureBudget()),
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
    series = MeshSeries(args.mesh, args.cell_data, Progress("reading", args.quiet))
    chosen = series.select(args.time_spec)[0]
    grid, steps = series.read(chosen), series.steps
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
    foam = series.reader is not None and series.reader.IsA("vtkOpenFOAMReader")
    if foam:
        patches, zones = openfoam_structure(args.mesh)
        print("patches: %d" % len(patches))
        for name, faces in patches:
            print("  %-22s %d faces" % (name, faces))
        print("zones: %d" % len(zones))
        for name, n in zones:
            kind = "cells" if name.startswith("cellZones/") else "faces" if name.startswith("faceZones/") else "points"
            print("  %-22s %d %s" % (name, n, kind))
    if len(steps) > 1 or series.files is not None:
        # The arrays as the reader delivers each step (OpenFOAM's reader drops, at time
        # 0, fields that use $macros or #include: their files are named).
        print("fields at each time:")
        for t in steps:
            step = grid if t == chosen else series.read(t)
            names = sorted(set(array_names(step)))
            dropped = [f for f in openfoam_disk_fields(series, t) if f not in names] if foam else []
            print("  %-10s %s%s" % ("%g" % t, " ".join(names) or "(none)",
                                    "  (on disk, not read: %s)" % " ".join(dropped) if dropped else ""))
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
    grid, _ = read_mesh(args.mesh, args.time_spec, Progress("reading", args.quiet), args.cell_data)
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
    r.add_argument("mesh", help=".vtu, .pvtu, .vtm, .vtk, Exodus (.e/.ex2/.exo), an OpenFOAM case (its folder, "
                                  ".foam file or controlDict), or a time series (.pvd, .vtm.series)")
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
    r.add_argument("--time", metavar="T|all|A:B",
                   help="time value (the written step at or before it); all: every step, A:B: the steps "
                        "in [A, B], one image each (OUTPUT.0000.png, ...)")
    r.add_argument("--cell-data", action="store_true",
                   help="cell arrays only (OpenFOAM: the cell values, without the reader's interpolation "
                        "to the points)")
    r.add_argument("--frames", type=int, default=3, help="OpenGL backend: timed frames after the first, which prepares the mesh (median)")
    r.add_argument("--bricks", type=int, metavar="CELLS",
                   help="OpenGL backend: kD bricks of at most CELLS cells (default 65536; 0: one brick)")
    r.add_argument("--budget", type=float, metavar="MIB",
                   help="OpenGL backend: texture budget in MiB for all brick textures (default: a quarter "
                        "of the GPU memory the driver reports, the host's for llvmpipe, else 128); "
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
    i.add_argument("--time", help="time value (the written step at or before it)")
    i.add_argument("--cell-data", action="store_true", help="cell arrays only")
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
    b.add_argument("--time", help="time value (the written step at or before it)")
    b.add_argument("--cell-data", action="store_true", help="cell arrays only")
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
