// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPlaneSweepEffect
 * @brief   plane-sweep effect: relative position along an effect ray (paper 000, 4.1)
 *
 * A plane perpendicular to the effect ray (Origin, Direction) sweeps through space. The
 * positions where it first and last touches the objects in scope bound the *active
 * segment*; t is the relative position of a point's perpendicular projection onto the
 * ray within that segment (0 at its start, 1 at its end, clamped). The segment comes
 * from the scope's surfaces (or lines) unless set by hand with SetSegment().
 */
#ifndef vtkPlaneSweepEffect_h
#define vtkPlaneSweepEffect_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkPlaneSweepEffect : public vtkIllustrativeEffect
{
public:
  static vtkPlaneSweepEffect* New();
  vtkTypeMacro(vtkPlaneSweepEffect, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetEffectTypeName() const override { return "plane_sweep"; }
  /// Adds origin, direction (non-zero), segment (stored when set by hand).
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  ///@{
  /// The effect ray. Default: origin (0,0,0), direction (0,0,1). The direction must
  /// not be zero; it is normalised.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  ///@}

  ///@{
  /// A hand-set active segment, as signed distances along the ray from Origin; used
  /// when UseManualSegment is on. Default: off, [0, 1].
  void SetSegment(double start, double end);
  vtkGetVector2Macro(Segment, double);
  vtkSetMacro(UseManualSegment, bool);
  vtkGetMacro(UseManualSegment, bool);
  vtkBooleanMacro(UseManualSegment, bool);
  ///@}

  /// The active segment used by the last Prepare().
  vtkGetVector2Macro(ActiveSegment, double);

  double ComputeT(const double x[3], const double n[3]) const override;

protected:
  vtkPlaneSweepEffect() = default;
  ~vtkPlaneSweepEffect() override = default;
  int PrepareEffect(const PrepareContext& context) override;

  double Origin[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, 1 };
  double Segment[2] = { 0, 1 };
  bool UseManualSegment = false;
  double ActiveSegment[2] = { 0, 1 };
  double Unit[3] = { 0, 0, 1 };

private:
  vtkPlaneSweepEffect(const vtkPlaneSweepEffect&) = delete;
  void operator=(const vtkPlaneSweepEffect&) = delete;
};

#endif
