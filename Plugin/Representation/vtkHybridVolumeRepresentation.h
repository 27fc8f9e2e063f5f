// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeRepresentation
 * @brief ParaView representation "Hybrid Volume": unstructured grids through vtkHybridVolumeMapper.
 *
 * Delivers the input (an unstructured grid, or the blocks of a multi-block or
 * partitioned collection merged into one grid) to the render view without
 * tetrahedralizing it, and renders it with vtkHybridVolumeMapper in a
 * vtkPVLODVolume. Colours come from ParaView's colour map (the LUT is the
 * vtkVolumeProperty's colour transfer function, its range the scalar window); the
 * DOI, opacities, boundary, optical model, interpolation scheme and quality are
 * the mapper's properties, forwarded. ParaView's interactive renders use the
 * mapper's interactive preset and still renders the chosen quality (the mapper
 * follows the render window's desired update rate).
 *
 * Written as a vtkVolumeRepresentation rather than a
 * vtkUnstructuredGridVolumeRepresentation because the latter's preprocessor
 * tetrahedralizes and merges its input its own way.
 */
#ifndef vtkHybridVolumeRepresentation_h
#define vtkHybridVolumeRepresentation_h

#include "HybridVolumeRepresentationModule.h" // for export macro
#include "vtkSmartPointer.h"                  // for ivars
#include "vtkVolumeRepresentation.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkHybridVolumeMapper;
class vtkUnstructuredGrid;

class HYBRIDVOLUMEREPRESENTATION_EXPORT vtkHybridVolumeRepresentation
  : public vtkVolumeRepresentation
{
public:
  static vtkHybridVolumeRepresentation* New();
  vtkTypeMacro(vtkHybridVolumeRepresentation, vtkVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /** Selects the coloured array (the representation's ColorArrayName). */
  void SetInputArrayToProcess(
    int idx, int port, int connection, int fieldAssociation, const char* name) override;

  /** The DOI array list's entry for no array (HybridVolume.xml's none_string). */
  static constexpr const char* NoDOIArray = "None (opacity editor)";

  ///@{
  /** Forwarded to vtkHybridVolumeMapper (NoDOIArray or empty: none). */
  void SetDOIArrayName(const char* name);
  void SetFocusOpacity(double value);
  void SetContextOpacity(double value);
  void SetContextLuminance(double value);
  void SetBoundaryMode(int mode);
  void SetBoundaryColor(double r, double g, double b);
  void SetOpticalModel(int model);
  void SetInterpolationScheme(int scheme);
  void SetQualityPreset(int preset);
  void SetInteractiveSinglePeel(int single);
  void SetInteractiveSubsampling(int subsampling);
  void SetInteractiveUnstructuredShare(double share);
  void SetLinearCellTolerance(double tolerance);
  void SetMaxCellsPerBrick(int cells);
  /** Texture memory budget in MiB (the mapper takes bytes); negative: automatic. */
  void SetTextureBudgetMiB(double mib);
  void SetStructuredErrorTolerance(double tolerance);
  ///@}

  ///@{
  /**
   * Opacity unit distance; 0 (default): the one that gives a typical ray an optical
   * depth of 1 (vtkHybridVolumeMapper::ComputeUnitDistance), computed when the data,
   * the coloured array or its component change (not when the opacity function does,
   * so that its edits act on the image as d = PWF(s) says).
   */
  void SetOpacityUnitDistance(double u);
  double GetOpacityUnitDistance() const { return this->OpacityUnitDistance; }
  /** The unit distance of the last render (the automatic one when 0 is set). */
  double GetEffectiveUnitDistance() const { return this->EffectiveUnitDistance; }
  ///@}

  ///@{
  /**
   * Parallel rendering (pvbatch under MPI, pvserver). REDISTRIBUTE (default): ParaView
   * cuts the mesh into one box per rank (kD cuts over the points) and moves the cells,
   * each rank holding every cell that reaches into its box whole; the mapper clips its
   * rays to the box, every rank samples and classifies with the whole mesh's cell
   * diameter, scalar range and unit distance, and IceT composites the ranks' images in
   * visibility order: the image is the serial one. PRE_PARTITIONED moves nothing and
   * orders the ranks by their pieces' bounds: right only for pieces whose bounding
   * boxes do not overlap.
   */
  enum
  {
    REDISTRIBUTE = 0,
    PRE_PARTITIONED = 1
  };
  vtkSetClampMacro(DistributionMode, int, REDISTRIBUTE, PRE_PARTITIONED);
  vtkGetMacro(DistributionMode, int);
  ///@}

  vtkHybridVolumeMapper* GetMapper() { return this->Mapper; }

protected:
  vtkHybridVolumeRepresentation();
  ~vtkHybridVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;
  /** What the mapper reads from the colour map at each render (the vector component). */
  void UpdateScalarComponent();
  /** The unit distance at each render (distributed: UpdateDistribution's automatic one). */
  void UpdateMapperParameters(bool distributed);
  /** Drops the input cells that upstream ghost marks give to another rank. */
  void DropGhostCells();
  /** Global point ids where no rank's points have them (collective; see there). */
  void AddGlobalPointIds();

  vtkHybridVolumeMapper* Mapper;
  vtkSmartPointer<vtkUnstructuredGrid> Cache;
  double DataBounds[6];
  double OpacityUnitDistance = 0.0;
  double EffectiveUnitDistance = 1.0;
  double AutoUnitDistance = 1.0;   // the automatic one, kept while AutoUnitDistanceKey holds
  std::string AutoUnitDistanceKey; // what it was computed for

  // Whether to ask the view for distributed rendering (not in one process that
  // renders through the EGL window: see the definition).
  bool NeedsDistributedRendering();

  // Across ranks, at every render that ParaView composites in visibility order
  // (collective): the rank's cut box and the whole mesh's values to the mapper
  // (vtkHybridVolumeMapper::SetRegionBounds ...), and the automatic unit distance from
  // all ranks' terms. False otherwise (one process, or a render of one process alone).
  bool UpdateDistribution(vtkInformation* inInfo);

  int DistributionMode = REDISTRIBUTE;
  // This rank's terms of the whole mesh's values, kept while the key holds.
  std::string LocalTermsKey;
  double LocalTerms[11] = {}; // see UpdateDistribution
  std::string LocalTermsSumKey;
  // The delivered piece, and the same with its points in global id order (or null).
  vtkDataObject* DeliveredPiece = nullptr;
  vtkMTimeType DeliveredPieceTime = 0;
  vtkSmartPointer<vtkUnstructuredGrid> OrderedPiece;
  // The first global id of each rank's points (and the total) where AddGlobalPointIds
  // numbered the points of several ranks; empty otherwise.
  std::vector<vtkIdType> SourcePointOffsets;
  double DistributedUnitDistance = 1.0;

private:
  vtkHybridVolumeRepresentation(const vtkHybridVolumeRepresentation&) = delete;
  void operator=(const vtkHybridVolumeRepresentation&) = delete;
};

#endif
