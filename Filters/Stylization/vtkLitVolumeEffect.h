// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLitVolumeEffect
 * @brief   lit-volume effect: how much a light illuminates a line (paper 000, 4.4)
 *
 * With l the unit vector from the point to a vtkLight (its position for a positional
 * light, position - focal point for a directional one) and n the line's surface normal
 * (the Normals point array written by the extraction):
 * - LAMBERT (default): t = max(0, n . l), the diffuse term normalised to [0, 1];
 * - ANGLE: t = 1 - angle(n, l) / 180 degrees (1 facing the light, 0 facing away).
 * A positional light with a cone angle below 90 degrees is a spot light: points
 * outside its cone get t = 0. Points without a normal get t = 0.
 */
#ifndef vtkLitVolumeEffect_h
#define vtkLitVolumeEffect_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class vtkLight;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkLitVolumeEffect : public vtkIllustrativeEffect
{
public:
  static vtkLitVolumeEffect* New();
  vtkTypeMacro(vtkLitVolumeEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectTypeName() const override { return "lit_volume"; }
  /// Adds light.position, light.focal_point, light.positional, light.cone_angle (the
  /// light's) and mode.
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  enum Modes
  {
    LAMBERT = 0,
    ANGLE = 1
  };

  ///@{
  /// The light. Default: a light of its own (VTK's default light), never null
  /// (SetLight(nullptr) gives the effect a new default light).
  virtual void SetLight(vtkLight* light);
  vtkGetObjectMacro(Light, vtkLight);
  ///@}

  ///@{
  /// LAMBERT or ANGLE. Default: LAMBERT.
  vtkSetClampMacro(Mode, int, LAMBERT, ANGLE);
  vtkGetMacro(Mode, int);
  ///@}

  double ComputeT(const double x[3], const double n[3]) const override;
  vtkMTimeType GetMTime() override;

protected:
  vtkLitVolumeEffect();
  ~vtkLitVolumeEffect() override;
  int PrepareEffect(const PrepareContext& context) override;

  vtkLight* Light = nullptr;
  int Mode = LAMBERT;
  bool Positional = false;
  double Position[3] = { 0, 0, 1 };
  double Axis[3] = { 0, 0, -1 }; // direction the light shines (spot axis)
  double CosCone = -1.0;         // spot cone (cos of the half angle), -1: none

private:
  vtkLitVolumeEffect(const vtkLitVolumeEffect&) = delete;
  void operator=(const vtkLitVolumeEffect&) = delete;
};

#endif
