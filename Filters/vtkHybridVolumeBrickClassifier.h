// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeBrickClassifier
 * @brief Classifies the bricks of vtkHybridVolumeBrickPartition as empty,
 * unstructured (focus) or structured (context) by their importance under a byte
 * budget (Muigg et al. 2007, sections 3.3-3.4). The work is hv::ClassifyBrickSet
 * (Filters/Core/hvBrickSet.h) on the typed brick set of its input; this class is its
 * VTK adaptor (it reads each brick's own arrays; the OpenGL mapper calls the core
 * directly, on the input's fields).
 *
 * Per brick: importance = (mean DOI + normalized entropy of the DOI histogram +
 * normalized entropy of the scalar histogram) / 3, each term in [0,1] (histograms
 * of NumberOfBins bins, default 64; the scalar histogram spans the scalar's range
 * over all bricks). A brick whose maximum DOI is 0 is empty. The others, by
 * decreasing importance, are unstructured while the sum of their texture-set bytes
 * (cell, face and vertex sets sized as in hvBrickClassify.h, from the topology
 * counts the partition stored) fits ByteBudget; the rest are structured.
 *
 * Output: the input bricks (shallow) with field data `hvBrickClass` (int: 0 empty,
 * 1 unstructured, 2 structured), `hvBrickImportance`, `hvBrickMeanDOI`,
 * `hvBrickDOIEntropy`, `hvBrickScalarEntropy` (double), `hvBrickBytes` (vtkIdType,
 * unstructured texture bytes) and `hvBrickBytesPerCell` (double).
 *
 * Statistics are cached per brick and recomputed only for the arrays that changed
 * (DOI or scalar array object or MTime, bin count, scalar range); a budget change
 * only re-runs the selection. The pipeline runs the filter only when its input or
 * parameters change, never per frame. Mean DOI is over the brick's points (points of
 * straddling cells count in each brick they are in). NaN values are skipped.
 */
#ifndef vtkHybridVolumeBrickClassifier_h
#define vtkHybridVolumeBrickClassifier_h

#include "HybridVolumeFiltersModule.h" // for export macro
#include "vtkPartitionedDataSetAlgorithm.h"

#include <memory> // for std::unique_ptr

class HYBRIDVOLUMEFILTERS_EXPORT vtkHybridVolumeBrickClassifier : public vtkPartitionedDataSetAlgorithm
{
public:
  static vtkHybridVolumeBrickClassifier* New();
  vtkTypeMacro(vtkHybridVolumeBrickClassifier, vtkPartitionedDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BrickClasses
  {
    EMPTY = 0,
    UNSTRUCTURED = 1,
    STRUCTURED = 2
  };

  /** Sets the input bricks (as SetInputDataObject(0, bricks)). */
  void SetInputData(vtkDataObject* bricks) { this->SetInputDataObject(0, bricks); }

  ///@{
  /** Point array of the scalar channel (default: the bricks' active scalars). */
  vtkSetStringMacro(ScalarArrayName);
  vtkGetStringMacro(ScalarArrayName);
  ///@}

  ///@{
  /** Point array of the degree of interest (default "DOI"). */
  vtkSetStringMacro(DOIArrayName);
  vtkGetStringMacro(DOIArrayName);
  ///@}

  ///@{
  /** Bytes of texture memory for unstructured bricks (default 256 MiB). */
  vtkSetClampMacro(ByteBudget, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(ByteBudget, vtkIdType);
  ///@}

  ///@{
  /** Histogram bins (default 64). */
  vtkSetClampMacro(NumberOfBins, int, 2, 65536);
  vtkGetMacro(NumberOfBins, int);
  ///@}

  ///@{
  /** Results of the last execution (brick index = partition index). */
  int GetNumberOfBricks() const;
  int GetBrickClass(int brick) const;
  double GetBrickImportance(int brick) const;
  vtkIdType GetBrickBytes(int brick) const;
  /** Bytes of all unstructured bricks. */
  vtkGetMacro(UnstructuredBytes, vtkIdType);
  /** Texture bytes per cell if every brick were unstructured. */
  vtkGetMacro(BytesPerCell, double);
  /** Brick histograms (DOI or scalar) recomputed by the last execution. */
  vtkGetMacro(NumberOfStatisticsUpdates, int);
  ///@}

protected:
  vtkHybridVolumeBrickClassifier();
  ~vtkHybridVolumeBrickClassifier() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* ScalarArrayName = nullptr;
  char* DOIArrayName = nullptr;
  vtkIdType ByteBudget = vtkIdType(256) << 20;
  int NumberOfBins = 64;
  vtkIdType UnstructuredBytes = 0;
  double BytesPerCell = 0;
  int NumberOfStatisticsUpdates = 0;

private:
  vtkHybridVolumeBrickClassifier(const vtkHybridVolumeBrickClassifier&) = delete;
  void operator=(const vtkHybridVolumeBrickClassifier&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
