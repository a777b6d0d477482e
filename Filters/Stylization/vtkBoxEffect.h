// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBoxEffect
 * @brief   box volume of interest (paper 000, section 4.2)
 *
 * Two measures, as the paper suggests:
 * - RAY (default): the ray from the box centre through the point leaves the box at q;
 *   t = |x - c| / |q - c|: 0 at the centre, 1 on the box surface and outside.
 * - SURFACE_DISTANCE: t = distance from x to the box / DistanceScale: 0 inside, growing
 *   outside, 1 at DistanceScale away.
 */
#ifndef vtkBoxEffect_h
#define vtkBoxEffect_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkBoxEffect : public vtkIllustrativeEffect
{
public:
  static vtkBoxEffect* New();
  vtkTypeMacro(vtkBoxEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectTypeName() const override { return "box"; }
  /// Adds bounds (min < max on every axis), mode, distance_scale (> 0).
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  enum Modes
  {
    RAY = 0,
    SURFACE_DISTANCE = 1
  };

  ///@{
  /// The box (xmin, xmax, ymin, ymax, zmin, zmax), axis aligned. Default: unit cube
  /// centred at the origin.
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /// RAY or SURFACE_DISTANCE. Default: RAY.
  vtkSetClampMacro(Mode, int, RAY, SURFACE_DISTANCE);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// Distance at which t reaches 1 in SURFACE_DISTANCE mode. Default: 1. Range: > 0.
  vtkSetMacro(DistanceScale, double);
  vtkGetMacro(DistanceScale, double);
  ///@}

  double ComputeT(const double x[3], const double n[3]) const override;

protected:
  vtkBoxEffect() = default;
  ~vtkBoxEffect() override = default;

  double Bounds[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  int Mode = RAY;
  double DistanceScale = 1.0;

private:
  vtkBoxEffect(const vtkBoxEffect&) = delete;
  void operator=(const vtkBoxEffect&) = delete;
};

#endif
