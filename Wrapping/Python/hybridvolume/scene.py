# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Scenes (Documentation/scene-files.md) and rendering to numpy arrays."""

import json

from .errors import UserError, ErrorCollector, first_line

from .HybridVolumeRendering import vtkHybridVolumeMapper as _Mapper

SCHEMES = {"mvc": _Mapper.MEAN_VALUE, "isoparametric": _Mapper.ISOPARAMETRIC, "linear": _Mapper.LINEAR}
PRESETS = {"interactive": _Mapper.INTERACTIVE, "still": _Mapper.STILL, "presentation": _Mapper.PRESENTATION,
           "reference": _Mapper.REFERENCE}


def _reference_settings(name):
    """(ll, lc, converge, linear scheme) of the reference renderer for a preset: the mapper's
    table (hvQualityPresets.h); "reference" starts from the still spacings and refines
    them until the image converges."""
    preset = PRESETS["still" if name == "reference" else name]
    return (_Mapper.GetPresetMeanValueSpacing(preset), _Mapper.GetPresetLinearSpacing(preset),
            name == "reference", _Mapper.GetPresetUsesLinearScheme(preset))


QUALITY = {name: _reference_settings(name) for name in PRESETS}

# Filters/Core/hvMeshCheck.h's MaxImageSide (the core is not wrapped): larger images
# abort in the allocation or exceed the GL viewport.
MAX_IMAGE_SIDE = 16384


def parse_brush(text):
    """'ARRAY:LO:HI[:SMOOTH]' -> a brush of scene-files.md."""
    parts = text.split(":")
    if len(parts) not in (3, 4) or not parts[0]:
        raise UserError("bad brush '%s': expected ARRAY:LO:HI[:SMOOTH]" % text)
    try:
        lo, hi = float(parts[1]), float(parts[2])
        smooth = float(parts[3]) if len(parts) == 4 else 0.0
    except ValueError:
        raise UserError("bad brush '%s': LO, HI and SMOOTH must be numbers" % text)
    if not lo <= hi or not smooth >= 0:
        raise UserError("bad brush '%s': need LO <= HI and SMOOTH >= 0" % text)
    return {"array": parts[0], "range": [lo, hi], "smooth": smooth}


def load_scene(tf=None, camera=None, doi=None, brushes=None, size=None):
    """A vtkHybridVolumeScene from tf.json / camera.json paths (or dicts) and overrides.

    doi: the name of a DOI array ("none": DOI = 1 everywhere); brushes: a list of brush dicts or 'ARRAY:LO:HI[:S]'
    strings (combined by fuzzy OR); size: (width, height). Raises UserError on bad input.
    """
    from . import vtkHybridVolumeScene

    scene = vtkHybridVolumeScene()
    errors = ErrorCollector()
    errors.watch(scene)
    for value, load, parse in ((tf, scene.LoadTransferFunction, scene.ParseTransferFunction),
                               (camera, scene.LoadCamera, scene.ParseCamera)):
        if value is None:
            continue
        ok = parse(json.dumps(value)) if isinstance(value, dict) else load(str(value))
        if not ok:
            where = "" if isinstance(value, dict) else "%s: " % value
            raise UserError(where + first_line(errors.errors[-1]))
    if doi and brushes:
        raise UserError("give either a DOI array or brushes, not both")
    if doi or brushes:
        scene.SetOpacityDOI(False)  # a DOI given on the command line rules over tf.json's opacity
    if doi == "none":
        scene.SetDOIJSON("")  # DOI = 1 everywhere, whatever tf.json says
    elif doi:
        scene.SetDOIJSON(json.dumps(doi))
    if brushes:
        brushes = [parse_brush(b) if isinstance(b, str) else b for b in brushes]
        scene.SetDOIJSON(json.dumps({"combine": "or", "brushes": brushes}))
    if size:
        if not (1 <= size[0] <= MAX_IMAGE_SIDE and 1 <= size[1] <= MAX_IMAGE_SIDE):
            raise UserError("image size must be 1 to %d pixels a side, got %s" % (MAX_IMAGE_SIDE, list(size)))
        scene.SetSize(int(size[0]), int(size[1]))
    return scene


def array_names(grid):
    pd, cd = grid.GetPointData(), grid.GetCellData()
    return ([pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())] +
            [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())])


def check_component(grid, array, component):
    """component (-1: the magnitude), or UserError when the array has no such component."""
    a = grid.GetPointData().GetArray(array) or grid.GetCellData().GetArray(array)
    if a is not None and component >= a.GetNumberOfComponents():
        raise UserError("array '%s' has %d component%s; there is no component %d" % (
            array, a.GetNumberOfComponents(), "" if a.GetNumberOfComponents() == 1 else "s", component))
    return component


def make_reference_renderer(grid, array, scene, quality="still", scheme="mvc", progress=None, component=-1):
    """A configured vtkHybridVolumeReferenceRenderer (not yet updated)."""
    from . import vtkHybridVolumeReferenceRenderer

    if array not in array_names(grid):
        raise UserError("unknown array '%s' (arrays: %s)" % (array, ", ".join(array_names(grid))))
    if quality not in QUALITY:
        raise UserError("unknown quality '%s' (%s)" % (quality, ", ".join(sorted(QUALITY))))
    if scheme not in SCHEMES:
        raise UserError("unknown scheme '%s' (%s)" % (scheme, ", ".join(sorted(SCHEMES))))
    r = vtkHybridVolumeReferenceRenderer()
    r.SetScene(scene)
    r.SetScalarArrayName(array)
    r.SetScalarComponent(check_component(grid, array, component))
    ll, lc, converge, linear = QUALITY[quality]
    r.SetInterpolationScheme(SCHEMES["linear" if linear else scheme])
    r.SetMeanValueSpacing(ll)
    r.SetLinearSpacing(lc)
    r.SetConverge(converge)
    r.SetInputData(grid)
    if progress:
        r.AddObserver("ProgressEvent", progress)
    return r


def render_array(grid, array, scene=None, quality="still", scheme="mvc"):
    """Renders with the reference renderer; returns premultiplied float RGBA as a
    numpy array of shape (height, width, 4), row 0 at the top."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    scene = scene if scene is not None else load_scene()
    r = make_reference_renderer(grid, array, scene, quality, scheme)
    errors = ErrorCollector()
    errors.watch(r)
    r.Update()
    if errors.errors:
        raise UserError(first_line(errors.errors[0]))
    w, h = scene.GetSize()
    img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(h, w, 4)
    return img[::-1].copy()
