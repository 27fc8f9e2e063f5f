// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHybridVolumeRepresentation.h"

#include "vtkAppendFilter.h"
#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtractCells.h"
#include "vtkHybridVolumeBrickPartition.h"
#include "vtkHybridVolumeMapper.h"
#include "vtkHybridVolumeRenderStatistics.h"
#include "vtkHybridVolumeScene.h"
#include "vtkInformation.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVLogger.h"
#include "vtkPVProcessWindow.h"
#include "vtkPVRenderView.h"
#include "vtkPVRenderViewDataDeliveryManager.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkProcessModule.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <sstream>
#include <vector>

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
    this->DropGhostCells();
    this->AddGlobalPointIds();
    if (this->Cache->GetNumberOfPoints() > 0)
    {
      this->Cache->GetBounds(this->DataBounds);
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

void vtkHybridVolumeRepresentation::DropGhostCells()
{
  // Upstream pieces may mark the cells they share with other ranks' pieces: those are
  // another rank's to render (the view moves the cells it needs itself).
  vtkUnsignedCharArray* ghosts = this->Cache->GetCellGhostArray();
  if (!ghosts)
  {
    return;
  }
  const unsigned char others = vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;
  vtkNew<vtkIdList> kept;
  for (vtkIdType c = 0; c < ghosts->GetNumberOfValues(); ++c)
  {
    if (!(ghosts->GetValue(c) & others))
    {
      kept->InsertNextId(c);
    }
  }
  if (kept->GetNumberOfIds() == ghosts->GetNumberOfValues())
  {
    return;
  }
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(this->Cache);
  extract->SetCellList(kept);
  extract->Update();
  this->Cache = vtkSmartPointer<vtkUnstructuredGrid>::New();
  this->Cache->ShallowCopy(extract->GetOutput());
  this->Cache->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
}

void vtkHybridVolumeRepresentation::AddGlobalPointIds()
{
  // ParaView's redistribution merges the points that arrive on a rank from several
  // ranks: by global ids when the points have them, else by position, which would also
  // merge the coincident points of distinct cells (two meshes that touch), whose faces
  // the serial image keeps as boundary. Where no rank has ids, each rank's points are
  // numbered after those of the ranks before it (one rank holding the mesh: its point
  // indices), so nothing is merged there; the copies of a point that pieces split
  // upstream share are welded in the delivered piece (InGlobalPointOrder). Called on
  // every rank: collective, and every rank takes the same branch after the all-gather.
  this->SourcePointOffsets.clear();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() <= 1)
  {
    return;
  }
  const int ranks = controller->GetNumberOfProcesses();
  const vtkIdType np = this->Cache->GetNumberOfPoints();
  const vtkIdType local[2] = { np, np > 0 && this->Cache->GetPointData()->GetGlobalIds() ? 1 : 0 };
  std::vector<vtkIdType> all(2 * static_cast<std::size_t>(ranks));
  controller->AllGather(local, all.data(), 2);
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(ranks) + 1, 0);
  int holders = 0;
  for (int r = 0; r < ranks; ++r)
  {
    if (all[2 * r + 1] != 0)
    {
      return; // the data's own ids
    }
    offsets[r + 1] = offsets[r] + all[2 * r];
    holders += all[2 * r] > 0 ? 1 : 0;
  }
  if (holders > 1)
  {
    this->SourcePointOffsets = offsets;
  }
  if (np == 0)
  {
    return;
  }
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  ids->SetNumberOfValues(np);
  std::iota(ids->GetPointer(0), ids->GetPointer(0) + np, offsets[controller->GetLocalProcessId()]);
  this->Cache->GetPointData()->SetGlobalIds(ids);
}

namespace
{
// Whether the point data of points a and b are equal (the global ids aside).
bool SamePointData(vtkPointData* pd, vtkIdType a, vtkIdType b)
{
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* array = pd->GetArray(k);
    if (!array || array == pd->GetGlobalIds())
    {
      continue;
    }
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      const double va = array->GetComponent(a, c);
      const double vb = array->GetComponent(b, c);
      if (va != vb && !(std::isnan(va) && std::isnan(vb)))
      {
        return false;
      }
    }
  }
  return true;
}

// The root of i's set (a union-find forest with path halving).
vtkIdType Root(std::vector<vtkIdType>& parent, vtkIdType i)
{
  while (parent[i] != i)
  {
    i = parent[i] = parent[parent[i]];
  }
  return i;
}

// For each point, the point it is welded to (itself if none). Pieces that an upstream
// filter split without global ids (ParaView's RedistributeDataSet) each hold a copy of
// the points on their cuts, and the delivered piece holds coincident points from
// several source ranks (sourceOffsets: the first global id of each rank's points, see
// AddGlobalPointIds). Coincident points from one source are distinct points (two
// meshes that touch), and so can be coincident points from two sources where such an
// interface crosses the upstream cut. A cut seam joins a body's cells of one source to
// the same body's cells of another over many positions; an interface that crosses
// the cut, only along that crossing. So the points' connected sets of cells (each of
// one source) are linked by how many positions they share, and coincident points with
// equal values are welded where their sets' link is the strongest of either set to the
// other's source; a weld never joins two points of one source. The smallest id stays.
std::vector<vtkIdType> WeldedSourceSeams(
  vtkUnstructuredGrid* grid, vtkDataArray* gids, const std::vector<vtkIdType>& sourceOffsets)
{
  const vtkIdType np = grid->GetNumberOfPoints();
  std::vector<vtkIdType> rep(static_cast<std::size_t>(np));
  std::iota(rep.begin(), rep.end(), vtkIdType(0));
  if (sourceOffsets.size() < 2)
  {
    return rep;
  }
  std::vector<vtkIdType> source(static_cast<std::size_t>(np));
  std::vector<std::array<double, 3>> x(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    const auto id = static_cast<vtkIdType>(gids->GetTuple1(i));
    source[i] =
      std::upper_bound(sourceOffsets.begin(), sourceOffsets.end(), id) - sourceOffsets.begin();
    grid->GetPoint(i, x[i].data());
  }
  // Connected sets of cells: a cell's points all come from the cell's source.
  std::vector<vtkIdType> set(rep);
  auto it = vtk::TakeSmartPointer(grid->GetCells()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    for (vtkIdType j = 1; j < n; ++j)
    {
      set[Root(set, ids[j])] = Root(set, ids[0]);
    }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    set[i] = Root(set, i);
  }
  // Runs of coincident points with equal values.
  std::vector<vtkIdType> byPosition(rep);
  std::sort(
    byPosition.begin(), byPosition.end(), [&](vtkIdType a, vtkIdType b) { return x[a] < x[b]; });
  std::vector<std::pair<vtkIdType, vtkIdType>> runs;
  for (vtkIdType begin = 0, end = 0; begin < np; begin = end)
  {
    bool same = true;
    for (end = begin + 1; end < np && x[byPosition[end]] == x[byPosition[begin]]; ++end)
    {
      same = same && SamePointData(grid->GetPointData(), byPosition[begin], byPosition[end]);
    }
    if (end - begin > 1 && same)
    {
      runs.emplace_back(begin, end);
    }
  }
  // Links between sets of different sources: the positions they share.
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> links;
  for (const auto& run : runs)
  {
    for (vtkIdType k = run.first; k < run.second; ++k)
    {
      for (vtkIdType l = run.first; l < run.second; ++l)
      {
        const vtkIdType p = byPosition[k], q = byPosition[l];
        if (source[p] != source[q])
        {
          ++links[{ set[p], set[q] }];
        }
      }
    }
  }
  // Each set's strongest link to each other source (the first set on a tie).
  std::map<std::pair<vtkIdType, vtkIdType>, std::pair<vtkIdType, vtkIdType>> best;
  for (const auto& link : links)
  {
    auto& b = best[{ link.first.first, source[link.first.second] }];
    if (link.second > b.first)
    {
      b = { link.second, link.first.second };
    }
  }
  for (const auto& run : runs)
  {
    for (vtkIdType k = run.first; k < run.second; ++k)
    {
      for (vtkIdType l = k + 1; l < run.second; ++l)
      {
        const vtkIdType p = byPosition[k], q = byPosition[l];
        const vtkIdType rp = Root(rep, p), rq = Root(rep, q);
        if (rp == rq || source[p] == source[q] ||
          (best[{ set[p], source[q] }].second != set[q] &&
            best[{ set[q], source[p] }].second != set[p]))
        {
          continue;
        }
        bool apart = false;
        for (vtkIdType i = run.first; i < run.second && !apart; ++i)
        {
          for (vtkIdType j = run.first; j < run.second && !apart; ++j)
          {
            apart = Root(rep, byPosition[i]) == rp && Root(rep, byPosition[j]) == rq &&
              source[byPosition[i]] == source[byPosition[j]];
          }
        }
        if (!apart)
        {
          const bool pFirst = gids->GetTuple1(rp) < gids->GetTuple1(rq);
          rep[pFirst ? rq : rp] = pFirst ? rp : rq;
        }
      }
    }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    rep[i] = Root(rep, i);
  }
  return rep;
}

// The grid with its points welded across source ranks (see WeldedSourceSeams) and in
// ascending global id order, or nullptr if there is nothing to weld and they are in
// that order already (or have no global ids). The mapper splits polygon faces from the
// smallest point id (the interpolation core's diagonal rule): in global id order, every
// rank splits a shared warped face the same way (as the serial mesh does where the ids
// are its point indices), whatever order redistribution appended the points in.
vtkSmartPointer<vtkUnstructuredGrid> InGlobalPointOrder(
  vtkUnstructuredGrid* grid, const std::vector<vtkIdType>& sourceOffsets)
{
  vtkDataArray* gids = grid ? grid->GetPointData()->GetGlobalIds() : nullptr;
  const vtkIdType np = grid ? grid->GetNumberOfPoints() : 0;
  if (!gids || gids->GetNumberOfTuples() != np || np == 0)
  {
    return nullptr;
  }
  const std::vector<vtkIdType> rep = WeldedSourceSeams(grid, gids, sourceOffsets);
  std::vector<vtkIdType> order;
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (rep[i] == i)
    {
      order.push_back(i);
    }
  }
  std::stable_sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return gids->GetTuple1(a) < gids->GetTuple1(b); });
  const auto kept = static_cast<vtkIdType>(order.size());
  bool unchanged = kept == np;
  for (vtkIdType i = 0; i < kept && unchanged; ++i)
  {
    unchanged = order[i] == i;
  }
  if (unchanged)
  {
    return nullptr;
  }
  std::vector<vtkIdType> newId(static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < kept; ++i)
  {
    newId[order[i]] = i;
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    newId[i] = newId[rep[i]];
  }
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(grid->GetPoints()->GetDataType());
  points->SetNumberOfPoints(kept);
  vtkPointData* inPD = grid->GetPointData();
  vtkPointData* outPD = out->GetPointData();
  outPD->CopyAllocate(inPD, kept);
  for (vtkIdType i = 0; i < kept; ++i)
  {
    points->SetPoint(i, grid->GetPoint(order[i]));
    outPD->CopyData(inPD, order[i], i);
  }
  out->SetPoints(points);
  // Cells in their order, their point ids (and polyhedron face streams) renumbered.
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(grid->GetCells());
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  for (vtkIdType k = 0; k < connectivity->GetNumberOfValues(); ++k)
  {
    connectivity->SetTuple1(k, static_cast<double>(newId[static_cast<vtkIdType>(connectivity->GetTuple1(k))]));
  }
  vtkIdTypeArray* faces = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  vtkNew<vtkIdTypeArray> newFaces;
  if (faces && locations)
  {
    newFaces->DeepCopy(faces);
    for (vtkIdType c = 0; c < locations->GetNumberOfValues(); ++c)
    {
      vtkIdType at = locations->GetValue(c);
      if (at < 0)
      {
        continue;
      }
      const vtkIdType nf = newFaces->GetValue(at++);
      for (vtkIdType f = 0; f < nf; ++f)
      {
        const vtkIdType n = newFaces->GetValue(at++);
        for (vtkIdType j = 0; j < n; ++j, ++at)
        {
          newFaces->SetValue(at, newId[newFaces->GetValue(at)]);
        }
      }
    }
    out->SetCells(grid->GetCellTypesArray(), cells, locations, newFaces);
  }
  else
  {
    out->SetCells(grid->GetCellTypesArray(), cells);
  }
  out->GetCellData()->ShallowCopy(grid->GetCellData());
  out->GetFieldData()->ShallowCopy(grid->GetFieldData());
  return out;
}

// The first of the boxes that holds x, -1 for none: each point of a mesh split over
// ranks is counted by one rank only (boxes that share faces share points).
int FirstBoxHolding(const std::vector<vtkBoundingBox>& boxes, const double x[3])
{
  for (std::size_t b = 0; b < boxes.size(); ++b)
  {
    if (boxes[b].ContainsPoint(x))
    {
      return static_cast<int>(b);
    }
  }
  return -1;
}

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
    if (this->DistributionMode == PRE_PARTITIONED)
    {
      vtkPVRenderView::SetOrderedCompositingConfiguration(
        inInfo, this, vtkPVRenderView::USE_BOUNDS_FOR_REDISTRIBUTION);
    }
    else
    {
      // The view cuts space into one box per rank over these points and moves whole
      // cells to every box they reach into; the mapper clips them (SetRegionBounds).
      vtkPVRenderView::SetOrderedCompositingConfiguration(inInfo, this,
        vtkPVRenderView::DATA_IS_REDISTRIBUTABLE | vtkPVRenderView::USE_DATA_FOR_LOAD_BALANCING);
      vtkPVRenderView::SetRedistributionModeToDuplicateBoundaryCells(inInfo, this);
    }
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
    vtkDataObject* piece = vtkPVView::GetDeliveredPiece(inInfo, this);
    if (piece != this->DeliveredPiece || (piece && piece->GetMTime() != this->DeliveredPieceTime))
    {
      this->DeliveredPiece = piece;
      this->DeliveredPieceTime = piece ? piece->GetMTime() : 0;
      this->OrderedPiece =
        InGlobalPointOrder(vtkUnstructuredGrid::SafeDownCast(piece), this->SourcePointOffsets);
    }
    this->Mapper->SetInputDataObject(
      this->OrderedPiece ? static_cast<vtkDataObject*>(this->OrderedPiece) : piece);
    this->UpdateMapperParameters(this->UpdateDistribution(inInfo));
    this->Actor->SetMapper(this->Mapper);
  }
  return 1;
}

void vtkHybridVolumeRepresentation::UpdateScalarComponent()
{
  // A vector array is rendered as the colour map's vector mode says: one component or
  // the magnitude, as ParaView colours it.
  vtkColorTransferFunction* ctf = this->Property->GetRGBTransferFunction(0);
  this->Mapper->SetScalarComponent(
    ctf && ctf->GetVectorMode() == vtkScalarsToColors::COMPONENT ? ctf->GetVectorComponent() : -1);
}

bool vtkHybridVolumeRepresentation::UpdateDistribution(vtkInformation* inInfo)
{
  this->UpdateScalarComponent();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  {
    // Each rank's share of the work (the benchmark of distributed rendering reads it).
    vtkDataSet* input = this->Mapper->GetDataSetInput();
    vtkHybridVolumeRenderStatistics* stats = this->Mapper->GetLastRenderStatistics();
    vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(),
      "HybridVolume rank %d: %lld cells, %d bricks, previous render %.4f s (prepare %.4f s, "
      "preset %d)",
      controller ? controller->GetLocalProcessId() : 0,
      static_cast<long long>(input ? input->GetNumberOfCells() : 0), stats->GetLastNumberOfBricks(),
      stats->GetLastRenderSeconds(), stats->GetLastPrepareSeconds(), stats->GetLastQualityPreset());
  }
  // Only in a render that ParaView composites across the ranks in visibility order:
  // every rank takes part in it (ParaView's redistribution before this request is
  // collective too). A render of one process alone (a client's, or the root's of data
  // gathered to it) must not wait on the others.
  auto* renderView = vtkPVRenderView::SafeDownCast(this->GetView());
  const bool lod = inInfo && inInfo->Has(vtkPVRenderView::USE_LOD()) &&
    inInfo->Get(vtkPVRenderView::USE_LOD()) != 0;
  const bool composited = ranks > 1 && renderView &&
    (lod ? renderView->GetUseDistributedRenderingForLODRender()
         : renderView->GetUseDistributedRenderingForRender()) &&
    renderView->GetUseOrderedCompositing();
  if (!composited)
  {
    this->Mapper->ClearRegionBounds();
    this->Mapper->SetGlobalMaxCellDiameter(0.0);
    this->Mapper->SetGlobalScalarRange(1.0, -1.0);
    return false;
  }
  const int rank = controller->GetLocalProcessId();
  // The rank's box: the view's cut that its redistributed piece was made for.
  auto* delivery =
    vtkPVRenderViewDataDeliveryManager::SafeDownCast(renderView->GetDeliveryManager());
  std::vector<vtkBoundingBox> cuts;
  if (delivery && static_cast<int>(delivery->GetCuts().size()) == ranks)
  {
    cuts = delivery->GetCuts();
  }
  double region[6];
  if (!cuts.empty() && cuts[rank].IsValid())
  {
    cuts[rank].GetBounds(region);
    this->Mapper->SetRegionBounds(region);
  }
  else
  {
    this->Mapper->ClearRegionBounds();
  }

  // Every rank reduces at every render (a few doubles), so no rank waits on another's
  // choice; the local terms are recomputed only when the piece or the array change.
  vtkDataSet* piece = this->Mapper->GetDataSetInput();
  bool onCells = false;
  vtkDataArray* scalars = piece ? this->Mapper->FindScalarArray(piece, &onCells) : nullptr;
  std::ostringstream key;
  key << piece << ':' << (piece ? piece->GetMTime() : 0) << ':' << scalars << ':'
      << (scalars ? scalars->GetMTime() : 0) << ':' << this->Mapper->GetScalarComponent() << ':'
      << (delivery ? delivery->GetCutsMTime().GetMTime() : 0);
  double* t = this->LocalTerms;
  if (key.str() != this->LocalTermsKey)
  {
    this->LocalTermsKey = key.str();
    this->LocalTermsSumKey.clear();
    // Maxima: cell diameter; -min, max of the values; -min, max of the bounds.
    std::fill(t, t + 9, -VTK_DOUBLE_MAX);
    t[0] = vtkHybridVolumeBrickPartition::ComputeMaxCellDiameter(
      vtkUnstructuredGrid::SafeDownCast(piece));
    if (scalars)
    {
      double range[2];
      scalars->GetFiniteRange(range, this->Mapper->GetScalarComponent());
      if (range[0] <= range[1])
      {
        t[1] = -range[0];
        t[2] = range[1];
      }
    }
    if (piece && piece->GetNumberOfPoints() > 0)
    {
      double b[6];
      piece->GetBounds(b);
      for (int k = 0; k < 6; ++k)
      {
        t[3 + k] = k % 2 ? b[k] : -b[k];
      }
    }
  }
  double global[9];
  controller->AllReduce(t, global, 9, vtkCommunicator::MAX_OP);
  this->Mapper->SetGlobalMaxCellDiameter(global[0]);
  this->Mapper->SetGlobalScalarRange(-global[1], global[2]);

  // The automatic unit distance of the whole mesh: the extinction summed over every
  // value once (each rank counts those in its box and no earlier one), over all points.
  double sums[2] = { 0.0, 0.0 };
  if (!(this->OpacityUnitDistance > 0.0))
  {
    std::ostringstream sumKey;
    sumKey << this->LocalTermsKey << ':' << global[1] << ':' << global[2] << ':'
           << (this->Mapper->GetDOIArrayName() ? this->Mapper->GetDOIArrayName() : "");
    if (sumKey.str() != this->LocalTermsSumKey)
    {
      this->LocalTermsSumKey = sumKey.str();
      std::vector<unsigned char> counted;
      if (scalars && !cuts.empty())
      {
        counted.resize(static_cast<std::size_t>(scalars->GetNumberOfTuples()), 0);
        vtkNew<vtkIdList> scratch;
        for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
        {
          double x[3] = { 0.0, 0.0, 0.0 };
          if (onCells)
          {
            // The cell's vertex centroid.
            vtkIdType n = 0;
            const vtkIdType* ids = nullptr;
            vtkUnstructuredGrid::SafeDownCast(piece)->GetCellPoints(i, n, ids, scratch);
            for (vtkIdType j = 0; j < n; ++j)
            {
              double p[3];
              piece->GetPoint(ids[j], p);
              x[0] += p[0] / n;
              x[1] += p[1] / n;
              x[2] += p[2] / n;
            }
          }
          else
          {
            piece->GetPoint(i, x);
          }
          counted[i] = FirstBoxHolding(cuts, x) == rank ? 1 : 0;
        }
      }
      vtkIdType count = 0;
      this->LocalTerms[9] = 0.0;
      this->Mapper->ComputeExtinctionSum(
        this->Property, counted.empty() ? nullptr : counted.data(), this->LocalTerms[9], count);
      this->LocalTerms[10] = static_cast<double>(count);
    }
    sums[0] = this->LocalTerms[9];
    sums[1] = this->LocalTerms[10];
  }
  double total[2];
  controller->AllReduce(sums, total, 2, vtkCommunicator::SUM_OP);
  const double bounds[6] = { -global[3], global[4], -global[5], global[6], -global[7], global[8] };
  this->DistributedUnitDistance = bounds[0] <= bounds[1]
    ? vtkHybridVolumeScene::DefaultUnitDistance(bounds, total[1] > 0 ? total[0] / total[1] : 0.0)
    : 1.0;
  return true;
}

void vtkHybridVolumeRepresentation::UpdateMapperParameters(bool distributed)
{
  double u = this->OpacityUnitDistance;
  if (!(u > 0.0) && distributed)
  {
    u = this->DistributedUnitDistance;
  }
  else if (!(u > 0.0))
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
  if (mib < 0.0)
  {
    this->Mapper->SetAutomaticTextureBudget(true); // from the GPU's memory (the mapper's rule)
    return;
  }
  this->Mapper->SetTextureBudget(static_cast<vtkIdType>(mib * 1024.0 * 1024.0));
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
