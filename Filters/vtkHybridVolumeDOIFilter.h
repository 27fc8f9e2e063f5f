// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHybridVolumeDOIFilter
 * @brief Computes the degree of interest (DOI) point array from smooth brushes.
 *
 * The DOI in [0,1] drives both the optical model (focus+context) and the brick
 * classification of the hybrid renderer. It is either an existing point or cell
 * array passed through (clamped to [0,1]) or the fuzzy combination (OR = max,
 * AND = min) of smooth brushes on any point or cell arrays, exactly as
 * Documentation/scene-files.md defines them.
 *
 * Caveats: brushes on multi-component arrays use the magnitude (as ParaView's
 * colouring does). Values given per cell (cell arrays) are turned into point
 * values by averaging the cells around each point, as vtkCellDataToPointData
 * does. NaN values get DOI 0 and are counted in a warning.
 */
#ifndef vtkHybridVolumeDOIFilter_h
#define vtkHybridVolumeDOIFilter_h

#include "HybridVolumeFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

namespace hv
{
struct Brush;
}

class HYBRIDVOLUMEFILTERS_EXPORT vtkHybridVolumeDOIFilter : public vtkDataSetAlgorithm
{
public:
  static vtkHybridVolumeDOIFilter* New();
  vtkTypeMacro(vtkHybridVolumeDOIFilter, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CombineModes
  {
    COMBINE_OR = 0,
    COMBINE_AND = 1
  };

  ///@{
  /**
   * Name of an existing point or cell array to pass through as the DOI. When set
   * (non-empty), brushes are ignored.
   */
  vtkSetStringMacro(InputDOIArrayName);
  vtkGetStringMacro(InputDOIArrayName);
  ///@}

  ///@{
  /** How brushes combine: COMBINE_OR (max, default) or COMBINE_AND (min). */
  vtkSetClampMacro(CombineMode, int, COMBINE_OR, COMBINE_AND);
  vtkGetMacro(CombineMode, int);
  ///@}

  ///@{
  /** Name of the output point array. Default "DOI". */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  ///@}

  /**
   * Adds a brush: 1 inside [low, high], falling smoothly to 0 over `smooth`
   * outside it; `negate` gives 1 - d.
   */
  void AddBrush(const char* arrayName, double low, double high, double smooth, bool negate = false);
  void RemoveAllBrushes();
  int GetNumberOfBrushes() const;

  /**
   * Sets the DOI from the "doi" value of a scene file: either a JSON string (an
   * array name, passed through) or an object {"combine": "or"|"and", "brushes":
   * [{"array": ..., "range": [lo, hi], "smooth": s, "not": false}]}. An empty text
   * clears both (DOI = 1 everywhere). Unknown keys and malformed values are errors:
   * returns false and leaves the filter unchanged.
   */
  bool SetDOIFromJSON(const char* json);

  ///@{
  /**
   * For comparisons with VTK's mappers, where the DOI must be a function of the
   * rendered scalar: true when every brush is on `arrayName` (and no pass-through
   * array is set); then EvaluateBrushes gives the combined DOI at a value.
   */
  bool IsFunctionOfArray(const char* arrayName) const;
  double EvaluateBrushes(double value) const;
  ///@}

#ifndef __VTK_WRAP__
  /** The brushes (for the renderers, which evaluate them at every sample; hvBrush.h). */
  void GetBrushList(std::vector<hv::Brush>& brushes) const;
#endif

  /** Number of NaN input values met in the last execution. */
  vtkGetMacro(NumberOfNaNValues, vtkIdType);

protected:
  vtkHybridVolumeDOIFilter();
  ~vtkHybridVolumeDOIFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* InputDOIArrayName = nullptr;
  char* OutputArrayName = nullptr;
  int CombineMode = COMBINE_OR;
  vtkIdType NumberOfNaNValues = 0;

private:
  vtkHybridVolumeDOIFilter(const vtkHybridVolumeDOIFilter&) = delete;
  void operator=(const vtkHybridVolumeDOIFilter&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
