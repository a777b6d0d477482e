// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrativeEffectGroup
 * @brief   a node of the effect hierarchy: blends the influence of its children
 *
 * A group holds effects and other groups (paper 000, section 4.5). For each attribute,
 * the children that drive it at a point (right attribute, point in scope) are blended
 * with BlendFunction:
 *
 * - MAX (default, the paper's recommendation), MIN;
 * - SUM, clamped to [0, 1]; MULTIPLY;
 * - AVERAGE; WEIGHTED_AVERAGE (children's Weights are the weights, their influence
 *   unweighted: sum w_i f_i / sum w_i);
 * - REPLACE: the last child that drives the attribute there wins.
 *
 * The blend then passes through the group's own transfer function and Weight, and a
 * group's scope restricts all its children. A group whose children do not drive an
 * attribute at a point does not drive it either.
 *
 * The hierarchy is a tree: AddEffect() refuses a child that is the group itself or that
 * contains it, directly or through other groups, and Prepare() refuses hierarchies
 * deeper than GetMaximumDepth() levels.
 */
#ifndef vtkIllustrativeEffectGroup_h
#define vtkIllustrativeEffectGroup_h

#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkIllustrativeEffect.h"

#include "vtkSmartPointer.h" // for vtkSmartPointer

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkIllustrativeEffectGroup : public vtkIllustrativeEffect
{
public:
  static vtkIllustrativeEffectGroup* New();
  vtkTypeMacro(vtkIllustrativeEffectGroup, vtkIllustrativeEffect);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BlendFunctions
  {
    MAX = 0,
    MIN,
    SUM,
    MULTIPLY,
    AVERAGE,
    WEIGHTED_AVERAGE,
    REPLACE
  };

  /// Name of a blend function ("max", "min", "sum", "multiply", "average",
  /// "weighted_average", "replace"); nullptr for an unknown value.
  static const char* GetBlendFunctionName(int blend);

  ///@{
  /// How children are combined. Default: MAX.
  vtkSetClampMacro(BlendFunction, int, MAX, REPLACE);
  vtkGetMacro(BlendFunction, int);
  ///@}

  ///@{
  /// Children, evaluated in order. AddEffect() returns 0, adding nothing, for a null
  /// effect or one that would make a cycle.
  int AddEffect(vtkIllustrativeEffect* effect);
  void RemoveAllEffects();
  int GetNumberOfEffects() const { return static_cast<int>(this->Effects.size()); }
  vtkIllustrativeEffect* GetEffect(int i) const;
  ///@}

  /// Whether `effect` is this group or lies anywhere below it.
  bool Contains(vtkIllustrativeEffect* effect) const;

  /// The deepest hierarchy Prepare() accepts: 256 levels.
  static int GetMaximumDepth() { return 256; }

  const char* GetEffectTypeName() const override { return "group"; }
  /// Adds blend.
  VTK_WRAPEXCLUDE void GetParameters(vtkIllustration::ParameterTable& table) override;

  /// Groups compute no t of their own: 0.
  double ComputeT(const double x[3], const double n[3]) const override;

  VTK_WRAPEXCLUDE void GetDrivenAttributes(std::set<std::string>& attributes) const override;
  VTK_WRAPEXCLUDE bool Evaluate(const std::string& attribute, int objectId, const double x[3],
    const double n[3], double& value) const override;

  /// True when every child is.
  bool IsThreadSafe() const override;

  /// Includes the children's modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkIllustrativeEffectGroup() = default;
  ~vtkIllustrativeEffectGroup() override = default;
  int PrepareEffect(const PrepareContext& context) override;

  int BlendFunction = MAX;
  std::vector<vtkSmartPointer<vtkIllustrativeEffect>> Effects;

private:
  vtkIllustrativeEffectGroup(const vtkIllustrativeEffectGroup&) = delete;
  void operator=(const vtkIllustrativeEffectGroup&) = delete;
};

#endif
