# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Reading meshes: whatever VTK's readers of this build handle, as one
vtkUnstructuredGrid, at a chosen time step."""

import os

from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkUnstructuredGrid, vtkDataSet
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

from .errors import UserError, ErrorCollector, first_line


def _make_reader(path):
    """The VTK reader for a path (file or OpenFOAM case directory)."""
    ext = os.path.splitext(path)[1].lower()
    if os.path.isdir(path) or ext == ".foam" or os.path.basename(path) == "controlDict":
        from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader

        case = path
        if os.path.isdir(path):
            # vtkOpenFOAMReader wants a file inside the case: controlDict serves.
            case = os.path.join(path, "system", "controlDict")
            if not os.path.isfile(case):
                raise UserError("cannot read '%s': a directory that is not an OpenFOAM case" % path)
        r = vtkOpenFOAMReader()
        r.SetFileName(case)
        return r
    if ext == ".vtu":
        from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

        r = vtkXMLUnstructuredGridReader()
    elif ext == ".pvtu":
        from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader

        r = vtkXMLPUnstructuredGridReader()
    elif ext == ".vtm":
        from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader

        r = vtkXMLMultiBlockDataReader()
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkDataSetReader

        r = vtkDataSetReader()
    elif ext in (".e", ".ex2", ".exo", ".exii", ".g", ".gen"):
        from vtkmodules.vtkIOExodus import vtkExodusIIReader

        r = vtkExodusIIReader()
        r.SetFileName(path)
        r.UpdateInformation()
        # Every nodal and element variable, so any array can be rendered.
        for kind in (vtkExodusIIReader.NODAL, vtkExodusIIReader.ELEM_BLOCK):
            for i in range(r.GetNumberOfObjectArrays(kind)):
                r.SetObjectArrayStatus(kind, r.GetObjectArrayName(kind, i), 1)
        return r
    else:
        raise UserError("cannot read '%s': unsupported file type '%s' (.vtu, .pvtu, .vtm, .vtk, "
                        "Exodus .e/.ex2/.exo, OpenFOAM case)" % (path, ext or "(none)"))
    r.SetFileName(path)
    return r


def time_steps(reader):
    """Time values the reader offers (empty for static data)."""
    reader.UpdateInformation()
    info = reader.GetOutputInformation(0)
    key = vtkStreamingDemandDrivenPipeline.TIME_STEPS()
    return list(info.Get(key)) if info.Has(key) else []


def _to_unstructured(data):
    """One vtkUnstructuredGrid from any dataset or composite dataset."""
    if isinstance(data, vtkUnstructuredGrid):
        return data
    from vtkmodules.vtkFiltersCore import vtkAppendFilter

    append = vtkAppendFilter()
    if isinstance(data, vtkCompositeDataSet):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            block = it.GetCurrentDataObject()
            if isinstance(block, vtkDataSet) and block.GetNumberOfCells() > 0:
                append.AddInputData(block)
            it.GoToNextItem()
    elif isinstance(data, vtkDataSet):
        append.AddInputData(data)
    if append.GetNumberOfInputConnections(0) == 0:
        return vtkUnstructuredGrid()
    append.Update()
    return append.GetOutput()


def read_mesh(path, time=None, progress=None):
    """Reads `path` into a vtkUnstructuredGrid, at time `time` (nearest step at or
    before it) when given. Returns (grid, time steps). Raises UserError."""
    if not os.path.exists(path):
        raise UserError("cannot read '%s': no such file" % path)
    reader = _make_reader(path)
    errors = ErrorCollector()
    errors.watch(reader)
    if progress:
        reader.AddObserver("ProgressEvent", progress)
    steps = time_steps(reader)
    if time is not None:
        if not steps:
            raise UserError("'%s' has no time steps; drop --time" % path)
        if time < steps[0] or time > steps[-1]:
            raise UserError("time %g is outside the time steps of '%s' [%g, %g]" % (time, path, steps[0], steps[-1]))
        reader.UpdateTimeStep(time)
    else:
        reader.Update()
    if errors.errors:
        raise UserError("cannot read '%s': %s" % (path, first_line(errors.errors[0])))
    grid = _to_unstructured(reader.GetOutputDataObject(0))
    if grid.GetNumberOfCells() == 0 and grid.GetNumberOfPoints() == 0:
        raise UserError("cannot read '%s': no cells (not a mesh, or an unreadable file)" % path)
    return grid, steps
