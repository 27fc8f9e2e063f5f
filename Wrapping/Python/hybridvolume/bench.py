# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""`hybridvolume bench`: the speed-accuracy trade of every backend and preset
against VTK's own unstructured volume mappers on the same scene.

Each method renders the same view (with VTK's mappers in the comparison, the
boundary mode is set to none, since they draw no boundary samples); the error is the RMSE (over RGB in [0,1],
composited on the background) against the converged CPU reference image. Times are
medians of the timed frames after one warm-up frame, all in one process, so that
ratios are meaningful on a shared, noisy machine.
"""

import math
import os
import platform
import statistics
import time

import numpy as np

from .display import new_render_window
from .errors import UserError
from .scene import make_reference_renderer

VTK_MAPPERS = ("projected-tetra", "bunyk", "zsweep", "resample-gpu")


def _unit_distance(grid, array, scene):
    """The unit distance the hybrid renderers use for this scene (tf.json's, or the mesh's default)."""
    if scene.GetUnitDistanceSet():
        return scene.GetUnitDistance()
    from vtkmodules.vtkRenderingCore import vtkVolumeProperty

    from . import vtkHybridVolumeMapper

    helper = vtkHybridVolumeMapper()
    helper.SetInputData(grid)
    helper.SetScalarArrayName(array)
    prop = vtkVolumeProperty()
    if not helper.ApplyScene(scene, prop, None):
        return scene.GetUnitDistance()
    return prop.GetScalarOpacityUnitDistance()

def _composite(rgba, background):
    rgb = rgba[..., :3] + (1.0 - rgba[..., 3:4]) * np.asarray(background)[None, None, :]
    return np.clip(rgb, 0.0, 1.0)


def _reference_image(grid, array, scene, quality, scheme="mvc"):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    r = make_reference_renderer(grid, array, scene, quality, scheme)
    t = time.perf_counter()
    r.Update()
    dt = time.perf_counter() - t
    w, h = scene.GetSize()
    img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(h, w, 4).astype(float)
    return img, dt


def _has_polyhedra(grid):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import VTK_POLYHEDRON

    types = grid.GetCellTypesArray()
    return types is not None and bool((vtk_to_numpy(types) == VTK_POLYHEDRON).any())


def _vtk_mapper_frames(grid, array, scene, method, frames):
    """Renders with one of VTK's mappers; returns (RGB image, frame times, prep seconds)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    from vtkmodules.vtkRenderingVolume import (vtkProjectedTetrahedraMapper, vtkUnstructuredGridVolumeRayCastMapper,
                                               vtkUnstructuredGridVolumeZSweepMapper)

    pd = grid.GetPointData()
    data = pd.GetArray(array) or grid.GetCellData().GetArray(array)
    rng = data.GetRange(-1 if data.GetNumberOfComponents() > 1 else 0)
    prop = vtkVolumeProperty()
    cpu = method in ("bunyk", "zsweep", "projected-tetra")
    if not scene.FillVolumeProperty(prop, rng, array, cpu, _unit_distance(grid, array, scene)):
        raise UserError("VTK's mappers cannot render this scene (DOI or optical model)")
    t = time.perf_counter()
    source = grid
    if method in ("projected-tetra", "bunyk"):
        tets = vtkDataSetTriangleFilter()
        tets.SetInputData(grid)
        tets.TetrahedraOnlyOn()
        tets.Update()
        source = tets.GetOutput()
    if method == "resample-gpu":
        from vtkmodules.vtkFiltersCore import vtkResampleToImage
        from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper

        from vtkmodules.vtkCommonCore import vtkSMPTools

        resample = vtkResampleToImage()
        resample.SetInputDataObject(grid)
        resample.SetSamplingDimensions(128, 128, 128)
        # vtkPolyhedron::IsInside draws from vtkMath::Random, which is not thread safe:
        # probing polyhedra on several threads aborts on VTK's assertion (VTK 9.2).
        # Resample such grids on one thread.
        backend = vtkSMPTools.GetBackend()
        polyhedra = _has_polyhedra(grid)
        if polyhedra:
            vtkSMPTools.SetBackend("Sequential")
        try:
            resample.Update()
        finally:
            if polyhedra:
                vtkSMPTools.SetBackend(backend)
        source = resample.GetOutput()
        source.GetPointData().SetActiveScalars(array)
        mapper = vtkSmartVolumeMapper()
        mapper.SetRequestedRenderModeToGPU()
    elif method == "projected-tetra":
        mapper = vtkProjectedTetrahedraMapper()
    elif method == "bunyk":
        mapper = vtkUnstructuredGridVolumeRayCastMapper()
    else:
        mapper = vtkUnstructuredGridVolumeZSweepMapper()
    prep = time.perf_counter() - t
    mapper.SetInputData(source)
    if method != "resample-gpu":
        mapper.SetScalarModeToUsePointFieldData() if pd.GetArray(array) else mapper.SetScalarModeToUseCellFieldData()
        mapper.SelectScalarArray(array)
    w, h = scene.GetSize()
    window = new_render_window(w, h)
    ren = vtkRenderer()
    ren.SetBackground(*scene.GetBackground())
    window.AddRenderer(ren)
    cam = scene.GetCamera()
    c = ren.GetActiveCamera()
    c.SetPosition(cam.GetPosition())
    c.SetFocalPoint(cam.GetFocalPoint())
    c.SetViewUp(cam.GetViewUp())
    c.SetViewAngle(cam.GetViewAngle())
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    ren.AddVolume(vol)
    ren.ResetCameraClippingRange()
    window.Render()
    times = []
    for k in range(frames):
        c.Azimuth(0.0)  # same view; the mapper still renders a full frame
        c.Modified()
        t = time.perf_counter()
        window.Render()
        times.append(time.perf_counter() - t)
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    img = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(h, w, 3).astype(float) / 255.0
    return img, times, prep


def _mapper_frames(grid, array, scene, preset, frames):
    """The OpenGL hybrid mapper at a preset: (RGB image, frame times, first frame s)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    from .glrender import GLRenderer

    gl = GLRenderer(grid, array, scene, preset)
    first = gl.render()
    times = [gl.render() for _ in range(frames)]
    image = gl.image()
    w, h = scene.GetSize()
    rgba = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 4).astype(float)
    return _composite(rgba, scene.GetBackground()), times, first


def run(grid, array, scene, presets=("interactive", "still", "presentation", "reference"),
        vtk_mappers=VTK_MAPPERS, frames=3, log=print, mapper=True):
    """Rows of (method, prep s, frame s, RMSE vs reference)."""
    if vtk_mappers:
        # VTK's mappers draw no boundary samples: compare the volume alone.
        scene.SetBoundaryMode(scene.BOUNDARY_NONE)
    if not scene.GetCameraSet():
        scene.ResetCamera(grid.GetBounds())
        scene.SetCameraSet(True)
    bg = scene.GetBackground()
    log("reference image (converged)...")
    ref, ref_time = _reference_image(grid, array, scene, "reference")
    ref_rgb = _composite(ref, bg)
    rows = [("reference renderer: reference", 0.0, ref_time, 0.0)]
    for preset in presets[:-1] if presets and presets[-1] == "reference" else presets:
        img, dt = _reference_image(grid, array, scene, preset)
        rows.append(("reference renderer: %s" % preset, 0.0, dt,
                     float(np.sqrt(((_composite(img, bg) - ref_rgb) ** 2).mean()))))
        log("  %s: %.2f s" % (rows[-1][0], dt))
    for preset in presets if mapper else ():
        img, times, first = _mapper_frames(grid, array, scene, preset, frames)
        rows.append(("hybrid mapper (OpenGL): %s" % preset, first, statistics.median(times),
                     float(np.sqrt(((img - ref_rgb) ** 2).mean()))))
        log("  %s: %.3f s" % (rows[-1][0], rows[-1][2]))
    for method in vtk_mappers:
        try:
            img, times, prep = _vtk_mapper_frames(grid, array, scene, method, frames)
        except UserError:
            raise
        except Exception as e:  # a VTK mapper that cannot run here is reported, not fatal
            log("  %s: failed (%s)" % (method, e))
            continue
        # Both images have VTK's row order (row 0 at the bottom).
        err = float(np.sqrt(((img - ref_rgb) ** 2).mean()))
        rows.append(("VTK %s" % method, prep, statistics.median(times), err))
        log("  %s: %.2f s" % (rows[-1][0], rows[-1][2]))
    return rows


def gl_renderer_string():
    w = new_render_window(8, 8)
    w.Render()
    caps = w.ReportCapabilities() or ""
    lines = [l.split(":", 1)[1].strip() for l in caps.splitlines()
             if l.startswith("OpenGL renderer string") or l.startswith("OpenGL version string")]
    return " / ".join(lines) or "unknown"


def markdown(rows, caption):
    out = ["| method | preparation / first frame s | frame s | RMSE vs reference |", "|---|---|---|---|"]
    for name, prep, frame, err in rows:
        out.append("| %s | %.2f | %.3f | %.2e |" % (name, prep, frame, err))
    out.append("")
    out.append(caption)
    return "\n".join(out)


def plot(rows, caption, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for name, prep, frame, err in rows:
        if err <= 0:
            continue
        ax.scatter(frame, err)
        ax.annotate(name, (frame, err), fontsize=7, xytext=(4, 2), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("frame time (s)")
    ax.set_ylabel("RMSE against the converged reference")
    ax.set_title("Speed against accuracy", fontsize=10)
    fig.text(0.01, 0.01, caption, fontsize=6, wrap=True)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def caption_text(mesh, grid, size):
    return "%s: %d cells, %dx%d; OpenGL: %s; machine: %s, %d cores" % (
        os.path.basename(mesh), grid.GetNumberOfCells(), size[0], size[1], gl_renderer_string(),
        platform.platform(), os.cpu_count() or 0)
