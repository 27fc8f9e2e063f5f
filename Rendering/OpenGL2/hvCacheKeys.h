// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The identities the OpenGL mapper caches by, as typed keys: work is redone only when
// its key changes. A default key equals no key of real data (whose scalars exist), so
// clearing a key (`key = {}`) forces the work. Private to HybridVolume::RenderingOpenGL2.
#ifndef hvCacheKeys_h
#define hvCacheKeys_h

#include "vtkType.h"

#include <array>
#include <tuple>
#include <utility>
#include <vector>

namespace hv
{
// The fields a frame renders: the arrays (by identity and modification time), the
// component, the DOI filter's generation, the geometry and the DOI function.
struct FieldsKey
{
  const void* Scalars = nullptr;
  vtkMTimeType ScalarsTime = 0;
  int Component = -1;
  const void* DOI = nullptr;
  vtkMTimeType DOITime = 0;
  unsigned long DOIGeneration = 0;
  vtkMTimeType MeshTime = 0, InputTime = 0;
  const void* DOIFunction = nullptr;
  vtkMTimeType DOIFunctionTime = 0;

  auto Tie() const
  {
    return std::tie(Scalars, ScalarsTime, Component, DOI, DOITime, DOIGeneration, MeshTime,
      InputTime, DOIFunction, DOIFunctionTime);
  }
};

// The field values a brick holds: of which fields, with which linear-cell tolerances
// (hvBrickUpload.h BrickValues), and whether as the walk's buffers (unstructured) or not.
struct BrickValuesKey
{
  FieldsKey Fields;
  double LinearTolerance[2] = { 0.0, 0.0 };
  bool Buffers = false;

  auto Tie() const
  {
    return std::tuple_cat(Fields.Tie(), std::tie(LinearTolerance[0], LinearTolerance[1], Buffers));
  }
};

// A classification and its resampling: the fields, whether the bricks are classified,
// the budget, the resolution and the interpolation scheme of the resampling.
struct ClassKey
{
  FieldsKey Fields;
  bool Classify = false;
  vtkIdType Budget = 0;
  double ResolutionScale = 0.0;
  bool Isoparametric = false;

  auto Tie() const
  {
    return std::tuple_cat(Fields.Tie(), std::tie(Classify, Budget, ResolutionScale, Isoparametric));
  }
};

// A residency (hvResidencyManager.h): the visible bricks, the classification, the
// brick around the eye and the interactive preset's share.
struct ResidencyKey
{
  std::vector<char> Visible;
  ClassKey Classes;
  int EyeBrick = -1;
  double InteractiveShare = -1.0;
  std::vector<char> Promotable; // hv::AssignResidency's (empty: every brick)

  auto Tie() const
  {
    return std::tuple_cat(
      std::tie(Visible), Classes.Tie(), std::tie(EyeBrick, InteractiveShare, Promotable));
  }
};

// A progressive render's view and scene: an unchanged key goes on where the last
// render stopped. (The classes' key holds the fields'.)
struct ProgressKey
{
  std::array<double, 16> WorldToClip{};
  int Size[2] = { 0, 0 };
  int Preset = -1;
  vtkMTimeType MapperTime = 0, PropertyTime = 0, InputTime = 0;
  ClassKey Classes;

  auto Tie() const
  {
    return std::tuple_cat(
      std::tie(WorldToClip, Size[0], Size[1], Preset, MapperTime, PropertyTime, InputTime),
      Classes.Tie());
  }
};

template <typename Key, typename = decltype(std::declval<const Key&>().Tie())>
bool operator==(const Key& a, const Key& b)
{
  return a.Tie() == b.Tie();
}
template <typename Key, typename = decltype(std::declval<const Key&>().Tie())>
bool operator!=(const Key& a, const Key& b)
{
  return !(a == b);
}
}

#endif
