// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeEXRWriter.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <vector>

vtkStandardNewMacro(vtkHybridVolumeEXRWriter);

vtkHybridVolumeEXRWriter::vtkHybridVolumeEXRWriter() = default;

vtkHybridVolumeEXRWriter::~vtkHybridVolumeEXRWriter()
{
  this->SetFileName(nullptr);
}

int vtkHybridVolumeEXRWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkHybridVolumeEXRWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image || !this->FileName)
  {
    vtkErrorMacro("EXR writer needs an input image and a file name");
    return;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  if (!scalars || dims[2] != 1 || dims[0] < 1 || dims[1] < 1 ||
    (scalars->GetNumberOfComponents() != 3 && scalars->GetNumberOfComponents() != 4))
  {
    vtkErrorMacro("EXR writer needs a 2D image with RGB or RGBA point scalars");
    return;
  }
  const int w = dims[0], h = dims[1];
  const int nc = scalars->GetNumberOfComponents();
  std::vector<float> pixels(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const vtkIdType src = static_cast<vtkIdType>(y) * w + x;
      float* dst = &pixels[(static_cast<size_t>(h - 1 - y) * w + x) * 4];
      for (int c = 0; c < 4; ++c)
      {
        dst[c] = c < nc ? static_cast<float>(scalars->GetComponent(src, c)) : 1.0f;
      }
    }
  }
  try
  {
    Imf::Header header(w, h);
    const char* names[4] = { "R", "G", "B", "A" };
    Imf::FrameBuffer fb;
    for (int c = 0; c < 4; ++c)
    {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(names[c],
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data() + c), sizeof(float) * 4,
          sizeof(float) * 4 * w));
    }
    Imf::OutputFile file(this->FileName, header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot write EXR file '" << this->FileName << "': " << e.what());
  }
}

void vtkHybridVolumeEXRWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
