# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""Screenshots of one mesh through the "Hybrid Volume" representation, run by pvbatch
serially or under mpiexec (test_paraview_distributed.py drives it).

  pvbatch paraview_distributed_shot.py MESH ARRAY MODE OUT AZIMUTHS
  pvpython paraview_distributed_shot.py MESH ARRAY MODE OUT AZIMUTHS HOST:PORT   (a client)

MODE: how the data arrives on the ranks.
  plain         the reader (rank 0 holds the whole mesh);
  interleaved   every rank reads the mesh and keeps the cells id % ranks == rank
                (points renumbered), with point GlobalIds = the mesh's point ids;
  redistribute  ParaView's RedistributeDataSet filter after the reader;
  bounds        the reader, and the representation's Distribution "Pre-partitioned"
                (no data moves: the ranks other than 0 hold nothing).
AZIMUTHS: comma-separated camera azimuths in degrees; OUT.azNNN.png is written for
each, and OUT.json: per azimuth, rank 0's region box and the screen pixels of the cut
planes inside the mesh (for the seam check), and rank 0's mapper statistics.
"""
import json
import sys

from paraview import simple as pvs

# In a function: a programmable source's script runs in this module's globals (with
# numpy's names), which must not overwrite the script's own.
def main():
    mesh, array_name, mode, out = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    if len(sys.argv) > 6:
        # A client of pvserver at host:port (run by pvpython).
        host, port = sys.argv[6].rsplit(":", 1)
        pvs.Connect(host, int(port))
    azimuths = [float(a) for a in sys.argv[5].split(",")]
    W = H = 200

    if mode == "interleaved":
        source = pvs.ProgrammableSource(OutputDataSetType="vtkUnstructuredGrid")
        source.Script = """
from vtkmodules.vtkCommonCore import vtkIdList, vtkIdTypeArray
from vtkmodules.vtkFiltersCore import vtkExtractCells
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
ranks, rank = controller.GetNumberOfProcesses(), controller.GetLocalProcessId()
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(%r)
reader.Update()
grid = reader.GetOutput()
ids = vtkIdTypeArray()
ids.SetName("GlobalIds")
ids.SetNumberOfValues(grid.GetNumberOfPoints())
for i in range(grid.GetNumberOfPoints()):
    ids.SetValue(i, i)
grid.GetPointData().SetGlobalIds(ids)
cells = vtkIdList()
for c in range(rank, grid.GetNumberOfCells(), ranks):
    cells.InsertNextId(c)
extract = vtkExtractCells()
extract.SetInputData(grid)
extract.SetCellList(cells)
extract.Update()
self.GetOutput().ShallowCopy(extract.GetOutput())
""" % mesh
    else:
        source = pvs.OpenDataFile(mesh)
        if mode == "redistribute":
            source = pvs.RedistributeDataSet(Input=source)
    source.UpdatePipeline()

    view = pvs.CreateRenderView()
    view.ViewSize = [W, H]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    display = pvs.Show(source, view)
    display.SetRepresentationType("Hybrid Volume")
    pvs.ColorBy(display, ("POINTS", array_name))
    if mode == "bounds":
        display.Distribution = 1
    view.ResetCamera()
    camera = view.GetActiveCamera()
    camera.Elevation(25)

    import hybridvolume  # noqa: E402  (makes the mapper's Python class known)

    mapper = display.GetClientSideObject().GetActiveRepresentation().GetActor().GetMapper()
    renderer = view.GetRenderer()
    bounds = source.GetDataInformation().GetBounds()
    info = {"azimuths": {}}
    previous = 0.0
    for az in azimuths:
        camera.Azimuth(az - previous)
        previous = az
        view.ResetCamera()
        pvs.SaveScreenshot("%s.az%03d.png" % (out, int(az)), view, ImageResolution=[W, H])
        region = [0.0] * 6
        has_region = mapper.GetRegionBounds(region)
        # The cut planes of rank 0's box inside the mesh's bounds, as screen pixels.
        pixels = []
        for k in range(6):
            if not has_region or abs(region[k] - bounds[k]) <= 1e-9 * (1 + abs(bounds[k])):
                continue
            a = k // 2
            u, v = [b for b in range(3) if b != a]
            for i in range(41):
                for j in range(41):
                    p = [0.0, 0.0, 0.0]
                    p[a] = region[k]
                    p[u] = bounds[2 * u] + (bounds[2 * u + 1] - bounds[2 * u]) * i / 40.0
                    p[v] = bounds[2 * v] + (bounds[2 * v + 1] - bounds[2 * v]) * j / 40.0
                    renderer.SetWorldPoint(p[0], p[1], p[2], 1.0)
                    renderer.WorldToDisplay()
                    x, y, _ = renderer.GetDisplayPoint()
                    pixels.append([x, y])
        info["azimuths"]["%03d" % int(az)] = {"region": region if has_region else None, "cut_pixels": pixels}
    # Two interactive renders, then a still one: each rank logs the previous render's preset
    # (with PARAVIEW_LOG_RENDERING_VERBOSITY=INFO).
    view.InteractiveRender()
    view.InteractiveRender()
    view.StillRender()
    stats = mapper.GetLastRenderStatistics()
    info["rank0"] = {
        "cells": mapper.GetInput().GetNumberOfCells() if mapper.GetInput() else 0,
        "bricks": stats.GetLastNumberOfBricks(),
        "global_max_cell_diameter": mapper.GetGlobalMaxCellDiameter(),
        "render_seconds": stats.GetLastRenderSeconds(),
    }
    json.dump(info, open(out + ".json", "w"))


main()
