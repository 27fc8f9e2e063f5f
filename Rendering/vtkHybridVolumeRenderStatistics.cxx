// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeRenderStatistics.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkHybridVolumeRenderStatistics);

void vtkHybridVolumeRenderStatistics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const hv::RenderStatistics& v = this->Values;
  os << indent << "LastRenderSeconds: " << v.LastRenderSeconds << "\n";
  os << indent << "LastPrepareSeconds: " << v.LastPrepareSeconds << "\n";
  os << indent << "Bricks (empty, unstructured, structured): " << v.NumberOfEmptyBricks << ", "
     << v.NumberOfUnstructuredBricks << ", " << v.NumberOfStructuredBricks << "\n";
  os << indent << "Texture bytes (unstructured, structured, total): " << v.UnstructuredTextureBytes
     << ", " << v.StructuredTextureBytes << ", " << v.TextureBytes << "\n";
  os << indent << "LastOpenGLError: " << v.LastOpenGLError << "\n";
}
