# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Rendering with the OpenGL hybrid mapper (vtkHybridVolumeMapper) off screen, and
writing float RGBA images (ours or the reference renderer's) to PNG and EXR."""

import time

from .display import new_render_window
from .errors import UserError, ErrorCollector, first_line

from .scene import PRESETS as QUALITY_PRESETS


def scalar_values(grid, array, component=-1):
    """The values the renderers map of a point (else cell) array, as a float64 numpy
    array: one component, or the magnitude for component -1 (hv::TupleValue)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    a = grid.GetPointData().GetArray(array) or grid.GetCellData().GetArray(array)
    if a is None or a.GetNumberOfTuples() == 0:
        return np.zeros(0)
    v = vtk_to_numpy(a).astype(float).reshape(a.GetNumberOfTuples(), -1)
    if component >= 0:
        return v[:, min(component, v.shape[1] - 1)]
    if v.shape[1] == 1:
        return v[:, 0]
    with np.errstate(all="ignore"):
        return np.sqrt((v * v).sum(axis=1))


def finite_range(values):
    """(lo, hi, count of NaN or Inf values): the range of the finite values, (0, 0) when
    there is none, as the reference renderer's."""
    import numpy as np

    finite = np.isfinite(values)
    bad = int(values.size - np.count_nonzero(finite))
    if bad == values.size:
        return 0.0, 0.0, bad
    good = values[finite] if bad else values
    return float(good.min()), float(good.max()), bad


class GLRenderer:
    """An off-screen window with one vtkVolume drawn by vtkHybridVolumeMapper."""

    def __init__(self, grid, array, scene, quality="still", scheme="mvc", cells_per_brick=None,
                 budget_bytes=None, component=-1, structured_tolerance=None):
        from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume, vtkVolumeProperty
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
        from . import vtkHybridVolumeMapper
        from .scene import SCHEMES, array_names

        if array not in array_names(grid):
            raise UserError("unknown array '%s' (arrays: %s)" % (array, ", ".join(array_names(grid))))
        if quality not in QUALITY_PRESETS:
            raise UserError("unknown quality '%s' (%s)" % (quality, ", ".join(sorted(QUALITY_PRESETS))))
        self.scene, self.array, self.component = scene, array, component
        # Without a camera of the scene's, each grid (time step) is viewed as a render
        # of it alone would view it: the reference renderer's view of its bounds.
        self.camera_from_bounds = not scene.GetCameraSet()
        w, h = self.size = scene.GetSize()
        self.window = new_render_window(w, h)
        self.renderer = vtkRenderer()
        self.window.AddRenderer(self.renderer)
        self.mapper = vtkHybridVolumeMapper()
        self.first_prepare = None  # the first frame's (prepare, partition, classify, resample, upload) s
        self.first_seconds = None
        self.errors = ErrorCollector()
        self.errors.watch(self.mapper)
        self.mapper.SetScalarArrayName(array)
        self.mapper.SetInterpolationScheme(SCHEMES[scheme])
        self.mapper.SetQualityPreset(QUALITY_PRESETS[quality])
        self.mapper.SetAutoInteractive(False)
        self.mapper.SetCaptureImage(True)
        # One image, not an interaction: the interactive preset's structured forms are all
        # made in the first frame (its preparation), so that the image is the steady
        # interactive one whatever the number of frames.
        self.mapper.SetInteractiveResampleLimit(2 ** 31 - 1)
        if cells_per_brick is not None:
            self.mapper.SetMaxCellsPerBrick(int(cells_per_brick))
        if budget_bytes is not None:
            self.mapper.SetTextureBudget(int(budget_bytes))
        if structured_tolerance is not None:
            self.mapper.SetStructuredErrorTolerance(float(structured_tolerance))
        self.property = vtkVolumeProperty()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer.AddVolume(self.volume)
        # VTK's frustum culler skips the mapper's Render for a volume out of view, which
        # then leaves no image: the mapper culls its bricks itself and draws a
        # transparent image.
        self.renderer.GetCullers().RemoveAllItems()
        self.grid = None
        self.set_grid(grid)

    def set_grid(self, grid):
        """Renders `grid` from the next frame on (a time step: the same grid object with
        new arrays keeps the mapper's bricks, moved points partition again, another grid
        prepares everything), with the scene's defaults taken from it as a render of it
        alone would take them (camera, window, unit distance)."""
        from .scene import array_names, check_component

        if self.array not in array_names(grid):
            raise UserError("unknown array '%s' (arrays: %s)" % (self.array, ", ".join(array_names(grid))))
        if grid is not self.grid:
            self.mapper.SetInputData(grid)
            self.grid = grid
        array, scene = self.array, self.scene
        self.mapper.SetScalarComponent(check_component(grid, array, self.component))
        if self.camera_from_bounds:
            scene.ResetCamera(grid.GetBounds())
            scene.SetCameraSet(True)
        # The window from the finite values, as the reference renderer's: NaN and Inf
        # values are rendered transparent (vtkDataArray::GetRange keeps Inf, so the
        # mapper's own default window would span it, and has none without finite values).
        lo, hi, self.nan_scalars = finite_range(scalar_values(grid, array, self.mapper.GetScalarComponent()))
        if self.nan_scalars:
            self.errors.warnings.append("%d NaN or Inf values of '%s' are rendered transparent"
                                        % (self.nan_scalars, array))
        window_set, saved = scene.GetWindowSet(), scene.GetWindow()
        if not window_set:
            window = [0.0, 1.0]
            scene.GetEffectiveWindow([lo, hi], window)
            scene.SetWindow(window)
            scene.SetWindowSet(True)
        try:
            applied = self.mapper.ApplyScene(scene, self.property, self.renderer)
        finally:
            if not window_set:  # the caller's scene as it was
                scene.SetWindow(saved)
                scene.SetWindowSet(False)
        if not applied:
            raise UserError(first_line(self.errors.errors[-1]) if self.errors.errors else "cannot apply the scene")
        self.renderer.ResetCameraClippingRange()

    def render(self):
        """One frame; returns its wall-clock seconds."""
        self.renderer.GetActiveCamera().Modified()
        t = time.perf_counter()
        self.window.Render()
        dt = time.perf_counter() - t
        self._record_prepare()
        if self.errors.errors:
            raise UserError(first_line(self.errors.errors[0]))
        return dt

    def supported(self):
        """Renders the first frame (OpenGL is known only then); (supported, message)."""
        t = time.perf_counter()
        self.window.Render()
        self.first_seconds = time.perf_counter() - t
        self._record_prepare()
        ok, message = self.mapper.IsSupported(self.window), self.mapper.GetSupportMessage()
        window_error = self.window.GetLastError() if hasattr(self.window, "GetLastError") else ""
        if not ok and window_error:
            # The EGL window's own line says why there is no context (device, library).
            message = "%s; EGL: %s" % (message, window_error)
        return ok, message

    def last_prepare(self):
        """The last frame's (prepare, partition, classify, resample, upload) seconds."""
        s = self.mapper.GetLastRenderStatistics()
        return (s.GetLastPrepareSeconds(), s.GetLastPartitionSeconds(), s.GetLastClassifySeconds(),
                s.GetLastResampleSeconds(), s.GetLastUploadSeconds())

    def _record_prepare(self):
        if self.first_prepare is None:
            self.first_prepare = self.last_prepare()

    def image(self):
        """The last frame as a vtkImageData of premultiplied float RGBA (transparent when
        the mapper drew nothing, e.g. a grid without cells)."""
        image = self.mapper.GetLastImage()
        w, h = self.size
        if image is not None and image.GetPointData().GetScalars() is not None:
            return image
        import numpy as np
        from vtkmodules.util.numpy_support import numpy_to_vtk
        from vtkmodules.vtkCommonDataModel import vtkImageData

        empty = vtkImageData()
        empty.SetDimensions(w, h, 1)
        rgba = numpy_to_vtk(np.zeros((w * h, 4), np.float32), deep=1)
        rgba.SetName("RGBA")
        empty.GetPointData().SetScalars(rgba)
        return empty

    def renderer_string(self):
        caps = self.window.ReportCapabilities() or ""
        lines = [l.split(":", 1)[1].strip() for l in caps.splitlines()
                 if l.startswith("OpenGL renderer string") or l.startswith("OpenGL version string")]
        return " / ".join(lines) or "unknown"


def write_png(image, background, path):
    """Composites premultiplied RGBA over the background into an 8-bit PNG (no gamma)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

    rgba = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    rgb = rgba[:, :3] + (1.0 - rgba[:, 3:4]) * np.asarray(background, float)[None, :]
    out = vtkImageData()
    out.SetExtent(image.GetExtent())
    out.GetPointData().SetScalars(numpy_to_vtk(np.rint(np.clip(rgb, 0, 1) * 255).astype(np.uint8), deep=1))
    w = vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputData(out)
    w.Write()
    return w.GetErrorCode() == 0


def write_exr(image, path):
    from . import vtkHybridVolumeEXRWriter

    w = vtkHybridVolumeEXRWriter()
    w.SetFileName(path)
    w.SetInputData(image)
    return w.Write() == 1
