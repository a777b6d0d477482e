// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDepthCueEffect
 * @brief   depth cue: distance from the view camera between near and far
 *
 * The classic case, for comparison: t = (d - Near) / (Far - Near), clamped, where d is
 * the distance of the point from the view's camera along its direction of projection.
 * The view is the one given to Prepare() (vtkIllustrativeEffectFilter passes its own).
 * Unless UseManualRange is on, Near and Far are the smallest and largest d over the
 * objects in scope.
 */
#ifndef vtkDepthCueEffect_h
#define vtkDepthCueEffect_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkDepthCueEffect : public vtkIllustrativeEffect
{
public:
  static vtkDepthCueEffect* New();
  vtkTypeMacro(vtkDepthCueEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectTypeName() const override { return "depth_cue"; }
  /// Adds range (stored when set by hand).
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  ///@{
  /// Hand-set depth range (distances along the view direction), used when
  /// UseManualRange is on. Default: off, [0, 1].
  void SetRange(double nearDistance, double farDistance);
  vtkGetVector2Macro(Range, double);
  vtkSetMacro(UseManualRange, bool);
  vtkGetMacro(UseManualRange, bool);
  vtkBooleanMacro(UseManualRange, bool);
  ///@}

  /// The range used by the last Prepare().
  vtkGetVector2Macro(ActiveRange, double);

  double ComputeT(const double x[3], const double n[3]) const override;

protected:
  vtkDepthCueEffect() = default;
  ~vtkDepthCueEffect() override = default;
  int PrepareEffect(const PrepareContext& context) override;

  double Range[2] = { 0, 1 };
  bool UseManualRange = false;
  double ActiveRange[2] = { 0, 1 };
  double Eye[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, -1 };

private:
  vtkDepthCueEffect(const vtkDepthCueEffect&) = delete;
  void operator=(const vtkDepthCueEffect&) = delete;
};

#endif
