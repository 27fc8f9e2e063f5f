// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeBrickClassifier.h"

#include "hvBrickClassify.h"
#include "hvBrickSet.h"
#include "hvBrickSetArrays.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "hvVTKArrays.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkHybridVolumeBrickClassifier);

struct vtkHybridVolumeBrickClassifier::vtkInternals
{
  struct Key
  {
    vtkDataArray* Array = nullptr;
    vtkMTimeType MTime = 0;
    int Bins = 0;
    double Lo = 0, Hi = 0;
    bool operator==(const Key& o) const
    {
      return Array == o.Array && MTime == o.MTime && Bins == o.Bins && Lo == o.Lo && Hi == o.Hi;
    }
  };
  std::vector<Key> DOIKeys, ScalarKeys;
  hv::BrickClassification Result;
};

vtkHybridVolumeBrickClassifier::vtkHybridVolumeBrickClassifier()
  : Internals(new vtkInternals)
{
  this->SetDOIArrayName(hv::BrickArrays::DOI);
}

vtkHybridVolumeBrickClassifier::~vtkHybridVolumeBrickClassifier()
{
  this->SetScalarArrayName(nullptr);
  this->SetDOIArrayName(nullptr);
}

int vtkHybridVolumeBrickClassifier::GetNumberOfBricks() const
{
  return static_cast<int>(this->Internals->Result.Classes.size());
}
int vtkHybridVolumeBrickClassifier::GetBrickClass(int b) const
{
  return b >= 0 && b < this->GetNumberOfBricks() ? static_cast<int>(this->Internals->Result.Classes[b]) : -1;
}
double vtkHybridVolumeBrickClassifier::GetBrickImportance(int b) const
{
  return b >= 0 && b < this->GetNumberOfBricks() ? this->Internals->Result.Statistics[b].Importance() : 0.0;
}
vtkIdType vtkHybridVolumeBrickClassifier::GetBrickBytes(int b) const
{
  return b >= 0 && b < this->GetNumberOfBricks() ? this->Internals->Result.Bytes[b] : 0;
}

namespace
{
namespace names = hv::BrickArrays;

template <typename T>
vtkSmartPointer<T> Named(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<T>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

/// The values the statistics read: the scalar, or the magnitude of a vector (as ParaView colours).
void Values(vtkDataArray* a, std::vector<double>& v)
{
  v.resize(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    v[i] = hv::TupleValue(a, i);
  }
}
}

int vtkHybridVolumeBrickClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPartitionedDataSet* input = vtkPartitionedDataSet::GetData(inputVector[0], 0);
  vtkPartitionedDataSet* output = vtkPartitionedDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input);
  vtkInternals& in = *this->Internals;
  hv::BrickSet set;
  vtkHybridVolumeBrickPartition::GetBrickSet(input, set);
  const int nb = set.NumberOfBricks();
  in.DOIKeys.resize(nb);
  in.ScalarKeys.resize(nb);
  this->NumberOfStatisticsUpdates = 0;

  std::vector<vtkDataArray*> doi(nb, nullptr), scalar(nb, nullptr);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  int missingDOI = 0, missingTopology = 0;
  for (int b = 0; b < nb; ++b)
  {
    auto* g = vtkUnstructuredGrid::SafeDownCast(input->GetPartition(b));
    if (!g)
    {
      continue;
    }
    vtkPointData* pd = g->GetPointData();
    doi[b] = this->DOIArrayName ? pd->GetArray(this->DOIArrayName) : nullptr;
    scalar[b] = this->ScalarArrayName && *this->ScalarArrayName ? pd->GetArray(this->ScalarArrayName)
                                                                : pd->GetScalars();
    missingDOI += doi[b] ? 0 : 1;
    missingTopology += set.Bricks[b].HasTopology ? 0 : 1;
    if (scalar[b] && scalar[b]->GetNumberOfTuples() > 0)
    {
      double r[2];
      scalar[b]->GetRange(r, scalar[b]->GetNumberOfComponents() == 1 ? 0 : -1);
      lo = std::min(lo, r[0]);
      hi = std::max(hi, r[1]);
    }
  }
  if (missingDOI > 0)
  {
    vtkWarningMacro(<< missingDOI << " bricks have no point array '"
                    << (this->DOIArrayName ? this->DOIArrayName : "") << "': their DOI is 0 (empty).");
  }
  if (missingTopology > 0)
  {
    vtkWarningMacro(<< missingTopology
                    << " bricks have no hvBrickTopology (not from vtkHybridVolumeBrickPartition): "
                       "their bytes are estimated as tetrahedra.");
  }
  if (!(lo <= hi))
  {
    lo = hi = 0;
  }

  // Statistics, only where the arrays (or bins / range) changed.
  hv::ClassifyOptions options;
  options.Bins = this->NumberOfBins;
  options.Budget = this->ByteBudget;
  options.ScalarRange[0] = lo;
  options.ScalarRange[1] = hi;
  std::vector<char> redoDOI(nb, 0), redoScalar(nb, 0);
  for (int b = 0; b < nb; ++b)
  {
    vtkInternals::Key kd{ doi[b], doi[b] ? doi[b]->GetMTime() : 0, options.Bins, 0, 1 };
    vtkInternals::Key ks{ scalar[b], scalar[b] ? scalar[b]->GetMTime() : 0, options.Bins, lo, hi };
    redoDOI[b] = !(kd == in.DOIKeys[b]) || b >= static_cast<int>(in.Result.Statistics.size());
    redoScalar[b] = !(ks == in.ScalarKeys[b]) || b >= static_cast<int>(in.Result.Statistics.size());
    in.DOIKeys[b] = kd;
    in.ScalarKeys[b] = ks;
    this->NumberOfStatisticsUpdates += redoDOI[b] + redoScalar[b];
  }
  options.RedoDOI = &redoDOI;
  options.RedoScalar = &redoScalar;
  options.Parallel = [](long long n, const std::function<void(long long, long long)>& body)
  { vtkSMPTools::For(0, static_cast<vtkIdType>(n), 1, [&](vtkIdType b, vtkIdType e) { body(b, e); }); };
  auto reader = [](const std::vector<vtkDataArray*>& arrays) -> hv::BrickPointValues
  {
    return [&arrays](int b, std::vector<double>& v)
    {
      if (arrays[b])
      {
        Values(arrays[b], v);
      }
    };
  };
  hv::ClassifyBrickSet(set, reader(scalar), reader(doi), options, in.Result);
  this->UnstructuredBytes = in.Result.UnstructuredBytes;
  this->BytesPerCell = in.Result.BytesPerCell;

  auto cls = Named<vtkIntArray>(names::BrickClass, nb);
  auto imp = Named<vtkDoubleArray>(names::BrickImportance, nb);
  auto mean = Named<vtkDoubleArray>(names::BrickMeanDOI, nb);
  auto de = Named<vtkDoubleArray>(names::BrickDOIEntropy, nb);
  auto se = Named<vtkDoubleArray>(names::BrickScalarEntropy, nb);
  auto bytes = Named<vtkIdTypeArray>(names::BrickBytes, nb);
  auto bpc = Named<vtkDoubleArray>(names::BrickBytesPerCell, nb);
  for (int b = 0; b < nb; ++b)
  {
    const hv::BrickStatistics& s = in.Result.Statistics[b];
    cls->SetValue(b, static_cast<int>(in.Result.Classes[b]));
    imp->SetValue(b, s.Importance());
    mean->SetValue(b, s.meanDOI);
    de->SetValue(b, s.doiEntropy);
    se->SetValue(b, s.scalarEntropy);
    bytes->SetValue(b, in.Result.Bytes[b]);
    const long long nc = set.Bricks[b].NumberOfCells;
    bpc->SetValue(b, nc > 0 ? static_cast<double>(in.Result.Bytes[b]) / nc : 0.0);
  }
  vtkFieldData* fd = output->GetFieldData();
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(cls), static_cast<vtkAbstractArray*>(imp),
         static_cast<vtkAbstractArray*>(mean), static_cast<vtkAbstractArray*>(de),
         static_cast<vtkAbstractArray*>(se), static_cast<vtkAbstractArray*>(bytes),
         static_cast<vtkAbstractArray*>(bpc) })
  {
    fd->AddArray(a);
  }
  return 1;
}

void vtkHybridVolumeBrickClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarArrayName: " << (this->ScalarArrayName ? this->ScalarArrayName : "(active scalars)")
     << "\n";
  os << indent << "DOIArrayName: " << (this->DOIArrayName ? this->DOIArrayName : "(none)") << "\n";
  os << indent << "ByteBudget: " << this->ByteBudget << "\n";
  os << indent << "NumberOfBins: " << this->NumberOfBins << "\n";
  os << indent << "UnstructuredBytes: " << this->UnstructuredBytes << "\n";
  os << indent << "BytesPerCell: " << this->BytesPerCell << "\n";
}
