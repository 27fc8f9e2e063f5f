# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""`import hybridvolume` works and every wrapped class instantiates."""
import sys

import hybridvolume

names = hybridvolume.wrapped_classes()
print("interpreter:", sys.executable, "| classes:", ", ".join(names))
expected = {"vtkHybridVolumeDOIFilter", "vtkHybridVolumeBrickPartition",
            "vtkHybridVolumeBrickClassifier", "vtkHybridVolumeBrickResampler", "vtkHybridVolumeScene", "vtkHybridVolumeEXRWriter",
            "vtkHybridVolumeMapper", "vtkOpenGLHybridVolumeMapper"}
# The object factory: importing hybridvolume registers the OpenGL implementation as
# the override of vtkHybridVolumeMapper.
overrides = {"vtkHybridVolumeMapper": "vtkOpenGLHybridVolumeMapper"}
missing = expected - set(names)
if missing:
    sys.exit("FAIL: missing wrapped classes: %s" % sorted(missing))
failures = 0
for name in names:
    cls = getattr(hybridvolume, name)
    try:
        obj = cls()
        assert obj.GetClassName() == overrides.get(name, name), obj.GetClassName()
        obj.Modified()
        print("OK  ", name)
    except Exception as exc:  # report every class, then fail
        failures += 1
        print("FAIL", name, exc)
sys.exit(1 if failures else 0)
