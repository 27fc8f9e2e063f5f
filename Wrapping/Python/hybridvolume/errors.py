# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Error reporting shared by the command line and the helpers."""

import re
import sys


class UserError(Exception):
    """An error in what the user asked for: reported in one line, exit status 2."""


def first_line(message):
    """The text of a VTK message without its location line."""
    lines = [l.strip() for l in str(message).strip().splitlines() if l.strip()]
    text = lines[-1] if lines else str(message)
    # Drop VTK's "vtkClassName (0x55d0...): " prefix: the user needs the message.
    return re.sub(r"^\w+ \(0x[0-9a-fA-F]+\): ", "", text)


class ErrorCollector:
    """Collects the VTK error and warning messages of the objects it watches (an
    observed object does not print them itself)."""

    def __init__(self):
        self.errors = []
        self.warnings = []

    def watch(self, obj):
        obj.AddObserver("ErrorEvent", self._on_error)
        obj.AddObserver("WarningEvent", self._on_warning)
        return obj

    def _on_error(self, obj, event, calldata=None):
        self.errors.append(calldata or "error")

    def _on_warning(self, obj, event, calldata=None):
        self.warnings.append(calldata or "warning")

    _on_error.CallDataType = "string0"
    _on_warning.CallDataType = "string0"

    def print_warnings(self, stream=sys.stderr):
        for w in self.warnings:
            print("warning: " + first_line(w), file=stream)


def silence_vtk_output():
    """Route VTK's own messages (from objects nobody observes, such as a reader's
    XML parser) into a string instead of stderr; returns that output window."""
    from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow

    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    # VTK also logs errors through loguru to stderr; the command line says it in one line.
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    return window
