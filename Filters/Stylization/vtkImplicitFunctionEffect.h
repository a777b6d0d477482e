// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImplicitFunctionEffect
 * @brief   volume of interest given by any vtkImplicitFunction
 *
 * t = clamp((F(x) - Offset) / DistanceScale, 0, 1), where F is the implicit function
 * (negative inside for VTK's planes, spheres, cylinders, boxes and booleans). With
 * vtkPlane (a signed distance) t is the distance in front of the plane over
 * DistanceScale. VTK's implicit functions are evaluated on one thread.
 */
#ifndef vtkImplicitFunctionEffect_h
#define vtkImplicitFunctionEffect_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class vtkImplicitFunction;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkImplicitFunctionEffect : public vtkIllustrativeEffect
{
public:
  static vtkImplicitFunctionEffect* New();
  vtkTypeMacro(vtkImplicitFunctionEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectTypeName() const override { return "implicit"; }
  /// Adds offset, distance_scale (non-zero).
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  ///@{
  /// The implicit function (required).
  virtual void SetFunction(vtkImplicitFunction* f);
  vtkGetObjectMacro(Function, vtkImplicitFunction);
  ///@}

  ///@{
  /// Value of F where t = 0. Default: 0.
  vtkSetMacro(Offset, double);
  vtkGetMacro(Offset, double);
  ///@}

  ///@{
  /// Change of F over which t goes from 0 to 1. Default: 1. Range: != 0 (a negative
  /// scale makes t grow towards the inside).
  vtkSetMacro(DistanceScale, double);
  vtkGetMacro(DistanceScale, double);
  ///@}

  double ComputeT(const double x[3], const double n[3]) const override;
  bool IsThreadSafe() const override { return false; }
  vtkMTimeType GetMTime() override;

protected:
  vtkImplicitFunctionEffect() = default;
  ~vtkImplicitFunctionEffect() override;
  int PrepareEffect(const PrepareContext& context) override;

  vtkImplicitFunction* Function = nullptr;
  double Offset = 0.0;
  double DistanceScale = 1.0;

private:
  vtkImplicitFunctionEffect(const vtkImplicitFunctionEffect&) = delete;
  void operator=(const vtkImplicitFunctionEffect&) = delete;
};

#endif
