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
 * | vtkLineWidget2          | vtkCameraEffect      | effect camera position (point 1),  |
 * |                         |                      | focal point (point 2)              |
 *
 * A line widget shows where the effect camera stands and looks, not what it sees:
 * GetFrustumActor() is a wireframe of the effect camera's view volume (its apex at the
 * camera, the border of its view, where t = 1, at the focal point's distance or, with
 * UseClippingRange, the near and far clipping planes; a box for a parallel camera),
 * which follows every change of the effect and its camera (a drag, an animation, a
 * script). Add it to the widget's renderer. The effect camera keeps its view angle, aspect and
 * roll: a drag moves its position and focal point (its view up made orthogonal again).
 *
 * The effect moved otherwise (a script, an animation, a scene document: its own
 * parameters, a camera effect's camera, a lit volume's light) moves the widget with it.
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
class vtkActor;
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

  /// The view frustum of a bound camera effect (see above); an empty one otherwise.
  vtkActor* GetFrustumActor();

  /// Times an interaction (or UpdateEffect) changed the effect.
  vtkGetMacro(NumberOfUpdates, vtkIdType);

  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkEffectWidgetBinding();
  ~vtkEffectWidgetBinding() override;

  void PlaceWidget();
  void UpdateFrustum();
  static void OnInteraction(vtkObject*, unsigned long, void* self, void*);
  static void OnEffectChange(vtkObject*, unsigned long, void* self, void*);
  void ObservePart();      // the bound effect's camera or light, whichever it is now
  bool UpdateFromWidget(); // UpdateEffect's work

  vtkAbstractWidget* Widget = nullptr;
  vtkIllustrativeEffect* Effect = nullptr;
  vtkCallbackCommand* Callback = nullptr;
  vtkActor* Frustum = nullptr;
  vtkCallbackCommand* EffectCallback = nullptr;
  vtkObject* ObservedPart = nullptr;
  unsigned long EffectObservers[2] = { 0, 0 }; // on the effect, on its camera or light
  bool Updating = false;                       // in UpdateEffect
  unsigned long Observers[2] = { 0, 0 };
  vtkIdType NumberOfUpdates = 0;
  std::string LastError;

private:
  vtkEffectWidgetBinding(const vtkEffectWidgetBinding&) = delete;
  void operator=(const vtkEffectWidgetBinding&) = delete;
};

#endif
