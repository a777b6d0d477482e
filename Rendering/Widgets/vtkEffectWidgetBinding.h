// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEffectWidgetBinding
 * @brief   a VTK widget that places a spatial effect: drag it and the effect follows
 *
 * vtkEffectWidgetBinding ties one of VTK's 3D widgets to the effect whose volume it
 * shows, both ways: Bind() places the widget's representation where the effect is, and
 * every interaction (InteractionEvent, EndInteractionEvent) sets the effect from the
 * representation, so only what depends on the effect (the effect filter, the style stage,
 * a vtkLineDrawingMapper) executes again. The pairs:
 *
 * | widget                  | effect               | bound                              |
 * |-------------------------|----------------------|------------------------------------|
 * | vtkSphereWidget2        | vtkSphereEffect      | centre, radius                     |
 * | vtkBoxWidget2           | vtkBoxEffect         | bounds (rotation turned off: the   |
 * |                         |                      | effect's box is axis aligned)      |
 * | vtkImplicitPlaneWidget2 | vtkPlaneSweepEffect  | origin, direction (the normal)     |
 * | vtkLightWidget          | vtkLitVolumeEffect   | light position, focal point, cone  |
 * |                         |                      | angle, positional                  |
 *
 * Bind() returns false (with GetLastError()) for any other pair. UpdateEffect() sets the
 * effect from the widget at any time; GetNumberOfUpdates() counts the times the effect
 * changed.
 *
 * @sa vtkSphereEffect vtkBoxEffect vtkPlaneSweepEffect vtkLitVolumeEffect
 */
#ifndef vtkEffectWidgetBinding_h
#define vtkEffectWidgetBinding_h

#include "vtkIllustrationWidgetsModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class vtkAbstractWidget;
class vtkCallbackCommand;
class vtkIllustrativeEffect;

class VTKILLUSTRATIONWIDGETS_EXPORT vtkEffectWidgetBinding : public vtkObject
{
public:
  static vtkEffectWidgetBinding* New();
  vtkTypeMacro(vtkEffectWidgetBinding, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Tie `widget` (with its representation) to `effect`: the representation is placed
  /// from the effect, and each interaction sets the effect. Replaces an earlier binding.
  /// False, with GetLastError(), for a pair that is not one of the table's.
  bool Bind(vtkAbstractWidget* widget, vtkIllustrativeEffect* effect);

  /// Untie (the widget and the effect stay as they are).
  void Unbind();

  vtkGetObjectMacro(Widget, vtkAbstractWidget);
  vtkGetObjectMacro(Effect, vtkIllustrativeEffect);

  /// The effect set from the widget's representation now; true when it changed.
  bool UpdateEffect();

  /// Times an interaction (or UpdateEffect) changed the effect.
  vtkGetMacro(NumberOfUpdates, vtkIdType);

  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkEffectWidgetBinding();
  ~vtkEffectWidgetBinding() override;

  void PlaceWidget();
  static void OnInteraction(vtkObject*, unsigned long, void* self, void*);

  vtkAbstractWidget* Widget = nullptr;
  vtkIllustrativeEffect* Effect = nullptr;
  vtkCallbackCommand* Callback = nullptr;
  unsigned long Observers[2] = { 0, 0 };
  vtkIdType NumberOfUpdates = 0;
  std::string LastError;

private:
  vtkEffectWidgetBinding(const vtkEffectWidgetBinding&) = delete;
  void operator=(const vtkEffectWidgetBinding&) = delete;
};

#endif
