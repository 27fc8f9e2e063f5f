// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The EXR writer keeps float RGBA exactly (32-bit channels) and flips rows to EXR's
// top-down order; read back with OpenEXR's own reader.
#include "hvTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkHybridVolumeEXRWriter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <ImfArray.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <cmath>
#include <cstdio>
#include <string>

using hvtest::Check;

int main()
{
  const int w = 7, h = 5;
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(w * h);
  for (int i = 0; i < w * h; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      rgba->SetComponent(i, c, 1e-7f * (i + 1) * (c + 1) + 0.1f * c); // not representable in half
    }
  }
  image->GetPointData()->SetScalars(rgba);
  const std::string path = "TestEXRWriter.exr";
  vtkNew<vtkHybridVolumeEXRWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  Check(writer->Write() == 1, "write");

  Imf::InputFile file(path.c_str());
  const Imath::Box2i dw = file.header().dataWindow();
  Check(dw.max.x - dw.min.x + 1 == w && dw.max.y - dw.min.y + 1 == h, "dimensions");
  const char* names[4] = { "R", "G", "B", "A" };
  bool allFloat = true;
  for (const char* n : names)
  {
    const Imf::Channel* ch = file.header().channels().findChannel(n);
    allFloat = allFloat && ch && ch->type == Imf::FLOAT;
  }
  Check(allFloat, "four FLOAT channels R, G, B, A");
  std::vector<float> data(static_cast<size_t>(w) * h * 4);
  Imf::FrameBuffer fb;
  for (int c = 0; c < 4; ++c)
  {
    fb.insert(names[c],
      Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(data.data() + c), sizeof(float) * 4,
        sizeof(float) * 4 * w));
  }
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  double worst = 0.0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int c = 0; c < 4; ++c)
      {
        const float expected = rgba->GetComponent(y * w + x, c);
        const float got = data[(static_cast<size_t>(h - 1 - y) * w + x) * 4 + c];
        worst = std::max(worst, static_cast<double>(std::abs(expected - got)));
      }
    }
  }
  std::printf("round trip: worst %.3g (bound 0: float channels are exact)\n", worst);
  Check(worst == 0.0, "values round-trip exactly, bottom row of VTK = last EXR line");
  std::printf("%d failures\n", hvtest::Failures());
  return hvtest::Failures() == 0 ? 0 : 1;
}
