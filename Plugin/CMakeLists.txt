# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
paraview_add_plugin(HybridVolume
  VERSION "${PROJECT_VERSION}"
  MODULES HybridVolume::Filters HybridVolume::Rendering HybridVolume::RenderingOpenGL2
    HybridVolume::Representation
  SERVER_MANAGER_XML HybridVolume.xml
  XML_DOCUMENTATION OFF)
