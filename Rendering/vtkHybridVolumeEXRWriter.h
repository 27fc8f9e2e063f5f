// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeEXRWriter
 * @brief Writes a float RGBA vtkImageData to an OpenEXR file (32-bit float channels).
 *
 * The renderers produce linear, premultiplied RGBA; EXR keeps it without
 * quantisation, so error measurements can be made on the written files. VTK has
 * no EXR writer, hence this small class over OpenEXR's library. The image's first
 * row (VTK's bottom row) becomes the last line of the file (EXR is top-down).
 * Images with 3 components are written with A = 1.
 */
#ifndef vtkHybridVolumeEXRWriter_h
#define vtkHybridVolumeEXRWriter_h

#include "HybridVolumeRenderingModule.h" // for export macro
#include "vtkWriter.h"

class vtkImageData;

class HYBRIDVOLUMERENDERING_EXPORT vtkHybridVolumeEXRWriter : public vtkWriter
{
public:
  static vtkHybridVolumeEXRWriter* New();
  vtkTypeMacro(vtkHybridVolumeEXRWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Output file name. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkHybridVolumeEXRWriter();
  ~vtkHybridVolumeEXRWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkHybridVolumeEXRWriter(const vtkHybridVolumeEXRWriter&) = delete;
  void operator=(const vtkHybridVolumeEXRWriter&) = delete;
};

#endif
