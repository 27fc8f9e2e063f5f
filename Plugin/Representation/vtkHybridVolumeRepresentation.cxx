// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeRepresentation.h"

#include "vtkAppendFilter.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVProcessWindow.h"
#include "vtkPVRenderView.h"
#include "vtkProcessModule.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkHybridVolumeRepresentation);

vtkHybridVolumeRepresentation::vtkHybridVolumeRepresentation()
  : Mapper(vtkHybridVolumeMapper::New())
{
  this->Actor->SetProperty(this->Property);
  this->Actor->SetMapper(this->Mapper);
  // ParaView's interactive renders raise the window's desired update rate: the mapper
  // then takes its interactive preset, and still renders the chosen quality.
  this->Mapper->SetAutoInteractive(true);
  // The opacity editor shapes the image: its function of the coloured array is the DOI
  // wherever no DOI array is chosen.
  this->Mapper->SetScalarOpacityDOI(true);
  vtkMath::UninitializeBounds(this->DataBounds);
}

vtkHybridVolumeRepresentation::~vtkHybridVolumeRepresentation()
{
  this->Mapper->Delete();
}

int vtkHybridVolumeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkHybridVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  this->Cache = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
    if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
    {
      this->Cache->ShallowCopy(grid);
    }
    else if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
    {
      // The blocks become one grid (cells never tetrahedralized): the mapper bricks it.
      vtkNew<vtkAppendFilter> append;
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(composite->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        if (auto* block = vtkUnstructuredGrid::SafeDownCast(it->GetCurrentDataObject()))
        {
          append->AddInputData(block);
        }
      }
      if (append->GetNumberOfInputConnections(0) > 0)
      {
        append->Update();
        this->Cache->ShallowCopy(append->GetOutput());
      }
    }
    if (this->Cache->GetNumberOfPoints() > 0)
    {
      this->Cache->GetBounds(this->DataBounds);
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

namespace
{
// Whether the view draws through HybridVolume's EGL window (pvpython) or into the
// context of a process window that is one (pvbatch).
bool DrawsThroughEGL(vtkRenderWindow* window)
{
  if (!window)
  {
    return false;
  }
  if (window->IsA("vtkHybridVolumeEGLRenderWindow"))
  {
    return true;
  }
  vtkRenderWindow* process =
    window->IsA("vtkGenericOpenGLRenderWindow") ? vtkPVProcessWindow::GetRenderWindow() : nullptr;
  return process && process->IsA("vtkHybridVolumeEGLRenderWindow");
}
}

bool vtkHybridVolumeRepresentation::NeedsDistributedRendering()
{
  // ParaView 5.11 judges whether a view can render where its data is by opening an X
  // display (vtkPVRenderingCapabilitiesInformation); through the EGL window there is
  // none, and the view, told that this representation needs distributed rendering,
  // would report on every frame that it is unavailable. In one process there is
  // nothing to distribute: the request is left out there. Across ranks it stays, and
  // so does ParaView's report (the ranks would composite nothing).
  auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
  auto* pm = vtkProcessModule::GetProcessModule();
  const bool oneProcess = pm && pm->GetNumberOfLocalPartitions() <= 1 &&
    pm->GetProcessType() != vtkProcessModule::PROCESS_SERVER;
  return !(view && !view->GetRemoteRenderingAvailable() && oneProcess &&
    DrawsThroughEGL(view->GetRenderWindow()));
}

int vtkHybridVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    vtkPVRenderView::SetPiece(inInfo, this, this->Cache);
    outInfo->Set(vtkPVRenderView::NEED_ORDERED_COMPOSITING(), 1);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds);
    vtkPVRenderView::SetOrderedCompositingConfiguration(
      inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION);
    if (this->NeedsDistributedRendering())
    {
      vtkPVRenderView::SetRequiresDistributedRendering(inInfo, this, true);
    }
  }
  else if (request_type == vtkPVView::REQUEST_UPDATE_LOD())
  {
    if (this->NeedsDistributedRendering())
    {
      vtkPVRenderView::SetRequiresDistributedRenderingLOD(inInfo, this, true);
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    this->Mapper->SetInputDataObject(vtkPVView::GetDeliveredPiece(inInfo, this));
    this->UpdateMapperParameters();
    this->Actor->SetMapper(this->Mapper);
  }
  return 1;
}

void vtkHybridVolumeRepresentation::UpdateMapperParameters()
{
  // A vector array is rendered as the colour map's vector mode says: one component or
  // the magnitude, as ParaView colours it.
  vtkColorTransferFunction* ctf = this->Property->GetRGBTransferFunction(0);
  this->Mapper->SetScalarComponent(
    ctf && ctf->GetVectorMode() == vtkScalarsToColors::COMPONENT ? ctf->GetVectorComponent() : -1);
  double u = this->OpacityUnitDistance;
  if (!(u > 0.0))
  {
    vtkDataSet* input = this->Mapper->GetDataSetInput();
    vtkDataArray* scalars = this->Mapper->FindScalarArray(input);
    std::ostringstream key;
    key << input << ':' << (input ? input->GetMTime() : 0) << ':' << scalars << ':'
        << (scalars ? scalars->GetMTime() : 0) << ':' << this->Mapper->GetScalarComponent() << ':'
        << (this->Mapper->GetDOIArrayName() ? this->Mapper->GetDOIArrayName() : "");
    if (key.str() != this->AutoUnitDistanceKey)
    {
      this->AutoUnitDistanceKey = key.str();
      this->AutoUnitDistance = this->Mapper->ComputeUnitDistance(this->Property);
    }
    u = this->AutoUnitDistance;
  }
  this->EffectiveUnitDistance = u;
  this->Property->SetScalarOpacityUnitDistance(u);
}

void vtkHybridVolumeRepresentation::SetOpacityUnitDistance(double u)
{
  if (u != this->OpacityUnitDistance)
  {
    this->OpacityUnitDistance = u;
    this->MarkModified();
  }
}

bool vtkHybridVolumeRepresentation::AddToView(vtkView* view)
{
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    rview->GetRenderer()->AddActor(this->Actor);
    return this->Superclass::AddToView(view);
  }
  return false;
}

bool vtkHybridVolumeRepresentation::RemoveFromView(vtkView* view)
{
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    rview->GetRenderer()->RemoveActor(this->Actor);
    return this->Superclass::RemoveFromView(view);
  }
  return false;
}

void vtkHybridVolumeRepresentation::SetInputArrayToProcess(
  int idx, int port, int connection, int fieldAssociation, const char* name)
{
  this->Superclass::SetInputArrayToProcess(idx, port, connection, fieldAssociation, name);
  // By name and association: ParaView colours by arrays that are not the active
  // scalars, and vtkPVLODVolume renders nothing unless the mapper's own selection
  // finds the array.
  this->Mapper->SetScalarArray(fieldAssociation, name);
}

void vtkHybridVolumeRepresentation::SetDOIArrayName(const char* name)
{
  // The panel's "none" entry arrives as its text (the XML's none_string).
  const bool none = !name || !*name || std::strcmp(name, NoDOIArray) == 0;
  this->Mapper->SetDOIArrayName(none ? nullptr : name);
}

void vtkHybridVolumeRepresentation::SetFocusOpacity(double value)
{
  this->Mapper->SetFocusOpacity(value);
}

void vtkHybridVolumeRepresentation::SetContextOpacity(double value)
{
  this->Mapper->SetContextOpacity(value);
}

void vtkHybridVolumeRepresentation::SetContextLuminance(double value)
{
  this->Mapper->SetContextLuminance(value);
}

void vtkHybridVolumeRepresentation::SetBoundaryMode(int mode)
{
  this->Mapper->SetBoundaryMode(mode);
}

void vtkHybridVolumeRepresentation::SetBoundaryColor(double r, double g, double b)
{
  this->Mapper->SetBoundaryColor(r, g, b);
}

void vtkHybridVolumeRepresentation::SetOpticalModel(int model)
{
  this->Mapper->SetOpticalModel(model);
}

void vtkHybridVolumeRepresentation::SetInterpolationScheme(int scheme)
{
  this->Mapper->SetInterpolationScheme(scheme);
}

void vtkHybridVolumeRepresentation::SetQualityPreset(int preset)
{
  this->Mapper->SetQualityPreset(preset);
}

void vtkHybridVolumeRepresentation::SetInteractiveSinglePeel(int single)
{
  this->Mapper->SetInteractiveSinglePeel(single != 0);
}

void vtkHybridVolumeRepresentation::SetInteractiveSubsampling(int subsampling)
{
  this->Mapper->SetInteractiveSubsampling(subsampling);
}

void vtkHybridVolumeRepresentation::SetInteractiveUnstructuredShare(double share)
{
  this->Mapper->SetInteractiveUnstructuredShare(share);
}

void vtkHybridVolumeRepresentation::SetLinearCellTolerance(double tolerance)
{
  this->Mapper->SetLinearCellTolerance(tolerance);
}

void vtkHybridVolumeRepresentation::SetMaxCellsPerBrick(int cells)
{
  this->Mapper->SetMaxCellsPerBrick(cells);
}

void vtkHybridVolumeRepresentation::SetTextureBudgetMiB(double mib)
{
  this->Mapper->SetTextureBudget(static_cast<vtkIdType>(std::max(0.0, mib) * 1024.0 * 1024.0));
}

void vtkHybridVolumeRepresentation::SetStructuredErrorTolerance(double tolerance)
{
  this->Mapper->SetStructuredErrorTolerance(tolerance);
}

void vtkHybridVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mapper: " << this->Mapper << "\n";
}
