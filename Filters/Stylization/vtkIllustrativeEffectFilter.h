// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrativeEffectFilter
 * @brief   apply an effect hierarchy to lines: per-point Width, Saturation, Opacity, ...
 *
 * Input port 0: lines with points in world coordinates (any output of the line
 * filters; ObjectId and Normals point arrays are used when present). Optional input
 * port 1: the scene surfaces (output 1 of vtkFeatureLineExtractor), from which plane
 * sweeps and depth cues take the extent of the objects in their scope.
 *
 * For every attribute an effect drives, and every point, the root effect (a single
 * effect or a vtkIllustrativeEffectGroup) gives an influence i in [0, 1] (none where no
 * effect drives it there: i = 0), and the attribute is mapped onto its range:
 * value = base + (maximum - base) * i. Defaults: Width 0.3 to 3.0 (pixels of the
 * output at its DPI, in every format), Saturation 0.15 to 1.0 and Opacity 0.15 to 1.0 (the
 * paper warns that background lines with width or saturation 0 vanish), any other
 * named scalar 0 to 1. "Color" maps i through the ColorTransferFunction into an RGB
 * array. Attributes given a range with SetAttributeRange are written even when no
 * effect drives them (at their base).
 *
 * Output: the input (shallow copy) plus the attribute arrays as float point data. The
 * filter is cheap and reuses its input: changing an effect parameter re-executes only
 * this filter (its modification time includes the whole hierarchy), never extraction
 * or visibility. Points are evaluated in parallel with vtkSMPTools.
 */
#ifndef vtkIllustrativeEffectFilter_h
#define vtkIllustrativeEffectFilter_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <map>     // for std::map
#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkColorTransferFunction;
class vtkFloatArray;
class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkIllustrativeEffect;
class vtkMultiProcessController;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkIllustrativeEffectFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkIllustrativeEffectFilter* New();
  vtkTypeMacro(vtkIllustrativeEffectFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The root of the effect hierarchy. Default: none (no attribute is driven).
  virtual void SetEffect(vtkIllustrativeEffect* effect);
  vtkGetObjectMacro(Effect, vtkIllustrativeEffect);
  ///@}

  ///@{
  /// The scene surfaces (input port 1, optional).
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /// Range of an attribute: its value without influence (base) and at full influence.
  void SetAttributeRange(const char* name, double base, double maximum);
  double GetAttributeBase(const char* name) const;
  double GetAttributeMaximum(const char* name) const;
  void RemoveAllAttributeRanges();
  /// The attributes given a range, in name order.
  int GetNumberOfAttributeRanges() const { return static_cast<int>(this->Ranges.size()); }
  const char* GetAttributeRangeName(int i) const;
  ///@}

  /// An empty string when `base` and `maximum` can be the range of attribute `name`:
  /// finite and not negative; at most 1 for Saturation and Opacity.
  static std::string CheckAttributeRange(const char* name, double base, double maximum);

  ///@{
  /// Colours for the "Color" attribute: influence in [0, 1] to RGB. Default: none.
  virtual void SetColorTransferFunction(vtkColorTransferFunction* f);
  vtkGetObjectMacro(ColorTransferFunction, vtkColorTransferFunction);
  ///@}

  ///@{
  /// The object hierarchy: a scope naming a node covers its sub-tree, and its world
  /// transforms place the surfaces of port 1. Default: none.
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* h);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  ///@}

  ///@{
  /// The view, for effects that depend on it (vtkDepthCueEffect). Default: none.
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// The controller of a distributed run (vtkIllustrationPieces.h): with more than one
  /// process, each reads its own piece of the surfaces (port 1) and what the effects take
  /// from the scene (a plane sweep's segment, a depth cue's range) is computed over every
  /// piece. Default: the global controller (vtkMultiProcessController::GetGlobalController()).
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Includes the effect hierarchy, the object hierarchy, the view and the colour
  /// transfer function.
  vtkMTimeType GetMTime() override;

protected:
  vtkIllustrativeEffectFilter();
  ~vtkIllustrativeEffectFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIllustrativeEffect* Effect = nullptr;
  vtkColorTransferFunction* ColorTransferFunction = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  vtkIllustrationView* View = nullptr;
  vtkMultiProcessController* Controller = nullptr;
  std::map<std::string, std::pair<double, double>> Ranges;

private:
  // One output array from the influences on attribute `a` of `numAttributes`.
  vtkSmartPointer<vtkFloatArray> MapInfluence(const std::string& name,
    const std::vector<double>& influence, size_t a, size_t numAttributes, vtkIdType n);

  vtkIllustrativeEffectFilter(const vtkIllustrativeEffectFilter&) = delete;
  void operator=(const vtkIllustrativeEffectFilter&) = delete;
};

#endif
