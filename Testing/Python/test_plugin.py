# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView plugin loads in pvpython/pvbatch and its proxies exist."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

plugin = os.environ["HYBRIDVOLUME_PLUGIN"]
if not os.path.exists(plugin):
    sys.exit("FAIL: plugin file not found: " + plugin)
LoadPlugin(plugin, ns=globals())

pxm = servermanager.ProxyManager()
expected = [("filters", "HybridVolumeDegreeOfInterest"), ("filters", "HybridVolumeBrickPartition"),
            ("representations", "HybridVolumeRepresentation")]
failures = 0
for group, name in expected:
    proto = pxm.GetPrototypeProxy(group, name)
    ok = proto is not None
    failures += not ok
    print("OK  " if ok else "FAIL", group, name)

# The filter also runs through the proxy (server side), on a dataset with an array.
from paraview.simple import Elevation, Sphere  # noqa: E402
from paraview.servermanager import Fetch  # noqa: E402

src = Elevation(Input=Sphere())
# LoadPlugin(ns=globals()) defines one function per proxy, named after its label.
doi = DegreeOfInterest(Input=src)  # noqa: F821
doi.Brushes = '{"brushes": [{"array": "Elevation", "range": [0.4, 0.6], "smooth": 0.1}]}'
doi.UpdatePipeline()
arr = Fetch(doi).GetPointData().GetArray("DOI")
ok = arr is not None and 0.0 <= arr.GetRange()[0] and arr.GetRange()[1] <= 1.0 and arr.GetRange()[1] > 0.5
print("OK  " if ok else "FAIL", "DOI array from the proxy:", arr.GetRange() if arr else None)
failures += not ok
sys.exit(1 if failures else 0)
