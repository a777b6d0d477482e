// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCameraEffect
 * @brief   camera effect: relative 2D position inside an effect camera's frustum
 *
 * The effect camera (not the view camera) projects each point (paper 000, section 4.3);
 * with normalised device coordinates (u, v) in [-1, 1] inside its view, t is
 * max(|u|, |v|): 0 on the effect camera's line of sight, 1 on the border of its view.
 * Points outside the frustum (beside it, behind the camera, or beyond its clipping
 * range when UseClippingRange is on) get OutsideValue. A 2D influence: t does not
 * change along a line of sight.
 */
#ifndef vtkCameraEffect_h
#define vtkCameraEffect_h

#include "vtkIllustrationProjection.h"        // for vtkIllustration::Projection
#include "vtkIllustrationSetters.h"           // for SetClamped, SetFinite
#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class vtkCamera;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkCameraEffect : public vtkIllustrativeEffect
{
public:
  static vtkCameraEffect* New();
  vtkTypeMacro(vtkCameraEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectTypeName() const override { return "camera"; }
  /// Adds the effect camera's position, focal_point, view_up, view_angle, parallel,
  /// parallel_scale (vtkIllustrationView::GetCameraParameters) and aspect, outside,
  /// use_clipping_range.
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  ///@{
  /// The effect camera. Default: a camera of its own, never null (SetEffectCamera(nullptr)
  /// gives the effect a new default camera).
  virtual void SetEffectCamera(vtkCamera* camera);
  vtkGetObjectMacro(EffectCamera, vtkCamera);
  ///@}

  ///@{
  /// Width / height of the effect camera's view. Default: 1. Range: > 0.
  virtual void SetAspect(double value)
  {
    vtkIllustration::SetClamped(this, "Aspect", this->Aspect, value, 1e-6, 1e6);
  }
  vtkGetMacro(Aspect, double);
  ///@}

  ///@{
  /// t for points outside the frustum. Default: 1. Range: [0, 1].
  virtual void SetOutsideValue(double value)
  {
    vtkIllustration::SetClamped(this, "OutsideValue", this->OutsideValue, value, 0.0, 1.0);
  }
  vtkGetMacro(OutsideValue, double);
  ///@}

  ///@{
  /// Treat points nearer or farther than the camera's clipping range as outside.
  /// Default: off.
  vtkSetMacro(UseClippingRange, bool);
  vtkGetMacro(UseClippingRange, bool);
  vtkBooleanMacro(UseClippingRange, bool);
  ///@}

  double ComputeT(const double x[3], const double n[3]) const override;
  vtkMTimeType GetMTime() override;

protected:
  vtkCameraEffect();
  ~vtkCameraEffect() override;
  int PrepareEffect(const PrepareContext& context) override;

  vtkCamera* EffectCamera = nullptr;
  double Aspect = 1.0;
  double OutsideValue = 1.0;
  bool UseClippingRange = false;
  vtkIllustration::Projection Projection; // of the effect camera, set by Prepare()

private:
  vtkCameraEffect(const vtkCameraEffect&) = delete;
  void operator=(const vtkCameraEffect&) = delete;
};

#endif
