// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSphereEffect
 * @brief   spherical volume of interest: t = distance from the centre / radius
 *
 * t is 0 at Center, grows linearly to 1 on the sphere of Radius and stays 1 outside
 * (paper 000, section 4.2). Use a falling f_P (e.g. (0,1),(1,0)) to emphasise the
 * inside.
 */
#ifndef vtkSphereEffect_h
#define vtkSphereEffect_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkSphereEffect : public vtkIllustrativeEffect
{
public:
  static vtkSphereEffect* New();
  vtkTypeMacro(vtkSphereEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Centre. Default: (0,0,0).
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  const char* GetEffectTypeName() const override { return "sphere"; }
  /// Adds center, radius.
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  ///@{
  /// Radius. Default: 1. Range: > 0 (checked at Prepare()).
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

  double ComputeT(const double x[3], const double n[3]) const override;

protected:
  vtkSphereEffect() = default;
  ~vtkSphereEffect() override = default;

  double Center[3] = { 0, 0, 0 };
  double Radius = 1.0;

private:
  vtkSphereEffect(const vtkSphereEffect&) = delete;
  void operator=(const vtkSphereEffect&) = delete;
};

#endif
