# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# With the EGL window (HybridVolume::RenderingEGL), pvbatch and pvpython render without
# X once the plugin is loaded: its auto-initialization selects the window.
set(hybridvolume_plugin_window_modules)
if (HYBRIDVOLUME_EGL_WINDOW)
  set(hybridvolume_plugin_window_modules HybridVolume::RenderingEGL)
endif ()
paraview_add_plugin(HybridVolume
  VERSION "${PROJECT_VERSION}"
  MODULES ${hybridvolume_plugin_window_modules} HybridVolume::Filters HybridVolume::Rendering
    HybridVolume::RenderingOpenGL2 HybridVolume::Representation
  SERVER_MANAGER_XML HybridVolume.xml
  XML_DOCUMENTATION OFF)
