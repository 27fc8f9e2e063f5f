# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Steps of the GUI smoke test that run inside ParaView's GUI, in its Python shell
(test_paraview_gui.xml types `exec(open(HV_GUI_STEPS).read())` and then
`hv_gui_step(NAME)` into the shell). They act on the GUI's own session: the active
source, view and display are those the playback created through the widgets. Each step
records what it sees in $HV_GUI_OUT/steps.json (errors as tracebacks: an exception in the
shell does not stop the playback) and saves its screenshots there; test_paraview_gui.py
checks them. Not a test on its own."""

import json as _hv_json
import os as _hv_os
import traceback as _hv_traceback

_hv_out = _hv_os.environ["HV_GUI_OUT"]
_hv_steps = {}
_hv_renders = []  # one entry per render of the GUI's render window: the mapper's FocusOpacity
HV_GUI_WIDTH = 400  # screenshots: this wide, with the aspect of the GUI's view


def _hv_save():
    text = _hv_json.dumps(_hv_steps, indent=1, default=repr)
    with open(_hv_os.path.join(_hv_out, "steps.json"), "w") as f:
        f.write(text)


def _hv_mapper(display):
    import hybridvolume  # noqa: F401  (makes the mapper's Python class known)

    rep = display.GetClientSideObject().GetActiveRepresentation()
    return rep.GetActor().GetMapper()


def _hv_state(display):
    mapper = _hv_mapper(display)
    state = {
        "representation": display.SMProxy.GetProperty("Representation").GetElement(0),
        "color_array": list(display.ColorArrayName),
        "focus_opacity": display.FocusOpacity,
        "boundary_mode": display.SMProxy.GetProperty("BoundaryMode").GetElement(0),
        "doi_array": display.SMProxy.GetProperty("DOIArray").GetElement(0),
        "mapper_class": mapper.GetClassName(),
        "mapper_focus_opacity": mapper.GetFocusOpacity(),
    }
    data = mapper.GetDataSetInput()
    array = mapper.FindScalarArray(data) if data is not None else None
    state["mapper_array"] = array.GetName() if array is not None else None
    return state


def _hv_screenshot(view, name):
    from paraview import simple

    w, h = view.ViewSize
    size = [HV_GUI_WIDTH, max(1, int(round(HV_GUI_WIDTH * h / float(w))))]
    simple.SaveScreenshot(_hv_os.path.join(_hv_out, name + ".png"), view, ImageResolution=size)


def _hv_first(view, display):
    mapper = _hv_mapper(display)

    def on_render(caller, event):
        _hv_renders.append(mapper.GetFocusOpacity())

    view.GetRenderWindow().AddObserver("EndEvent", on_render)
    state = _hv_state(display)
    state["view_size"] = list(view.ViewSize)
    _hv_screenshot(view, "first")
    # The same scene again: the noise floor of the image difference.
    _hv_screenshot(view, "first_again")
    state["last_render_seconds"] = mapper.GetLastRenderStatistics().GetLastRenderSeconds()
    state["renders_so_far"] = len(_hv_renders)
    return state


def _hv_second(view, display):
    first = _hv_steps.get("first", {}).get("renders_so_far", 0)
    # Renders of the GUI's window after the first screenshots and before this step asks
    # for one: the widget change re-rendered the view by itself.
    state = {"renders_after_change": _hv_renders[first:]}
    state.update(_hv_state(display))
    _hv_screenshot(view, "second")
    return state


def hv_gui_step(name):
    """Run step `name` and record its result (or its traceback) in steps.json."""
    try:
        from paraview import servermanager, simple

        if name == "loaded":
            pxm = servermanager.ProxyManager()
            result = {"prototype": pxm.GetPrototypeProxy("representations", "HybridVolumeRepresentation") is not None}
        else:
            view = simple.GetActiveView()
            source = simple.GetActiveSource()
            display = simple.GetDisplayProperties(source, view)
            result = (_hv_first if name == "first" else _hv_second)(view, display)
    except Exception:
        result = {"error": _hv_traceback.format_exc()}
    _hv_steps[name] = result
    _hv_save()
