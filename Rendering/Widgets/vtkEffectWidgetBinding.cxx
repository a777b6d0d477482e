// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEffectWidgetBinding.h"

#include "vtkBoxEffect.h"
#include "vtkCameraEffect.h"
#include "vtkLitVolumeEffect.h"
#include "vtkPlaneSweepEffect.h"
#include "vtkSphereEffect.h"

#include "vtkActor.h"
#include "vtkBoxRepresentation.h"
#include "vtkBoxWidget2.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightRepresentation.h"
#include "vtkLightWidget.h"
#include "vtkLineRepresentation.h"
#include "vtkLineWidget2.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereRepresentation.h"
#include "vtkSphereWidget2.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkEffectWidgetBinding);

namespace
{
// Which pair, if any.
enum Pair
{
  NONE,
  SPHERE,
  BOX,
  PLANE,
  LIGHT,
  CAMERA
};

Pair PairOf(vtkAbstractWidget* w, vtkIllustrativeEffect* e)
{
  if (vtkSphereWidget2::SafeDownCast(w) && vtkSphereEffect::SafeDownCast(e))
  {
    return SPHERE;
  }
  if (vtkBoxWidget2::SafeDownCast(w) && vtkBoxEffect::SafeDownCast(e))
  {
    return BOX;
  }
  if (vtkImplicitPlaneWidget2::SafeDownCast(w) && vtkPlaneSweepEffect::SafeDownCast(e))
  {
    return PLANE;
  }
  if (vtkLightWidget::SafeDownCast(w) && vtkLitVolumeEffect::SafeDownCast(e))
  {
    return LIGHT;
  }
  if (vtkLineWidget2::SafeDownCast(w) && vtkCameraEffect::SafeDownCast(e))
  {
    return CAMERA;
  }
  return NONE;
}

bool Differ(const double* a, const double* b, int n)
{
  return !std::equal(a, a + n, b);
}

// The wireframe of a camera's view volume with `aspect` (width / height): the border of
// its view at each of `depths` (distances along its direction of projection), joined to
// one another and, for a perspective camera, to its position.
void FrustumLines(vtkCamera* camera, double aspect, const std::vector<double>& depths,
  vtkPoints* points, vtkCellArray* lines)
{
  // The corners of the camera's normalised view (as the effect projects: its window
  // centre, horizontal or vertical view angle and all) taken back to the world, each on
  // its line of sight, at each depth along the direction of projection.
  vtkNew<vtkMatrix4x4> back;
  back->DeepCopy(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  if (back->Determinant() == 0.0)
  {
    return;
  }
  back->Invert();
  auto world = [&](double u, double v, double z, double x[3])
  {
    const double in[4] = { u, v, z, 1.0 };
    double h[4];
    back->MultiplyPoint(in, h);
    for (int i = 0; i < 3; ++i)
    {
      x[i] = h[i] / h[3];
    }
  };
  double eye[3], d[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(d);
  // Each corner's line of sight: a point on it (on the near plane) and its direction.
  const double corner[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  double nearer[4][3], along[4][3];
  for (int k = 0; k < 4; ++k)
  {
    double further[3];
    world(corner[k][0], corner[k][1], -1.0, nearer[k]);
    world(corner[k][0], corner[k][1], 1.0, further);
    vtkMath::Subtract(further, nearer[k], along[k]);
    if (!(std::fabs(vtkMath::Dot(along[k], d)) > 0))
    {
      return;
    }
  }
  const vtkIdType apex = camera->GetParallelProjection() ? -1 : points->InsertNextPoint(eye);
  std::vector<std::array<vtkIdType, 4>> rings;
  for (double depth : depths)
  {
    std::array<vtkIdType, 4> ring;
    for (int k = 0; k < 4; ++k)
    {
      double from[3], x[3];
      vtkMath::Subtract(nearer[k], eye, from);
      const double t = (depth - vtkMath::Dot(from, d)) / vtkMath::Dot(along[k], d);
      for (int i = 0; i < 3; ++i)
      {
        x[i] = nearer[k][i] + t * along[k][i];
      }
      ring[k] = points->InsertNextPoint(x);
    }
    const vtkIdType loop[5] = { ring[0], ring[1], ring[2], ring[3], ring[0] };
    lines->InsertNextCell(5, loop);
    rings.push_back(ring);
  }
  for (int k = 0; k < 4 && !rings.empty(); ++k)
  {
    if (apex >= 0)
    {
      const vtkIdType edge[2] = { apex, rings.back()[k] };
      lines->InsertNextCell(2, edge);
    }
    else if (rings.size() > 1)
    {
      const vtkIdType edge[2] = { rings.front()[k], rings.back()[k] };
      lines->InsertNextCell(2, edge);
    }
  }
}

// The part of an effect that moves it without its own modification time changing: a
// camera effect's camera, a lit volume's light.
vtkObject* PartOf(vtkIllustrativeEffect* effect)
{
  if (auto* e = vtkCameraEffect::SafeDownCast(effect))
  {
    return e->GetEffectCamera();
  }
  if (auto* e = vtkLitVolumeEffect::SafeDownCast(effect))
  {
    return e->GetLight();
  }
  return nullptr;
}

// The wireframe of a camera effect's view volume, made again whenever the effect or its
// camera changed (a pipeline source: what a setter of vtkCamera changes after saying
// so is seen too).
class FrustumSource : public vtkPolyDataAlgorithm
{
public:
  static FrustumSource* New();
  vtkTypeMacro(FrustumSource, vtkPolyDataAlgorithm);
  void SetEffect(vtkCameraEffect* effect) // not held: the binding holds it while bound
  {
    if (effect != this->Effect)
    {
      this->Effect = effect;
      this->Modified();
    }
  }
  vtkMTimeType GetMTime() override
  {
    const vtkMTimeType t = this->Superclass::GetMTime();
    return this->Effect ? std::max(t, this->Effect->GetMTime()) : t; // its camera's included
  }

protected:
  FrustumSource() { this->SetNumberOfInputPorts(0); }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkPolyData* output = vtkPolyData::GetData(out);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble(); // world coordinates, as the camera has them
    vtkNew<vtkCellArray> lines;
    if (vtkCameraEffect* e = this->Effect)
    {
      vtkCamera* camera = e->GetEffectCamera();
      std::vector<double> depths;
      if (e->GetUseClippingRange())
      {
        const double* range = camera->GetClippingRange();
        depths = { range[0], range[1] };
      }
      else
      {
        depths = { camera->GetDistance() };
      }
      FrustumLines(camera, e->GetAspect(), depths, points, lines);
    }
    output->SetPoints(points);
    output->SetLines(lines);
    return 1;
  }

private:
  vtkCameraEffect* Effect = nullptr;
};
vtkStandardNewMacro(FrustumSource);
}

//------------------------------------------------------------------------------
vtkEffectWidgetBinding::vtkEffectWidgetBinding()
{
  this->Callback = vtkCallbackCommand::New();
  this->Callback->SetCallback(&vtkEffectWidgetBinding::OnInteraction);
  this->Callback->SetClientData(this);
  this->EffectCallback = vtkCallbackCommand::New();
  this->EffectCallback->SetCallback(&vtkEffectWidgetBinding::OnEffectChange);
  this->EffectCallback->SetClientData(this);
}

//------------------------------------------------------------------------------
vtkEffectWidgetBinding::~vtkEffectWidgetBinding()
{
  this->Unbind();
  this->Callback->Delete();
  this->EffectCallback->Delete();
  if (this->Frustum)
  {
    this->Frustum->Delete();
  }
}

//------------------------------------------------------------------------------
bool vtkEffectWidgetBinding::Bind(vtkAbstractWidget* widget, vtkIllustrativeEffect* effect)
{
  this->LastError.clear();
  this->Unbind();
  if (!widget || !effect)
  {
    this->LastError = "a widget and an effect are needed";
    return false;
  }
  if (PairOf(widget, effect) == NONE)
  {
    this->LastError = std::string("a ") + widget->GetClassName() + " cannot place a " +
      effect->GetClassName() +
      " (the pairs: vtkSphereWidget2 and vtkSphereEffect, vtkBoxWidget2 and vtkBoxEffect, "
      "vtkImplicitPlaneWidget2 and vtkPlaneSweepEffect, vtkLightWidget and vtkLitVolumeEffect, "
      "vtkLineWidget2 and vtkCameraEffect)";
    return false;
  }
  if (!widget->GetRepresentation())
  {
    widget->CreateDefaultRepresentation();
  }
  this->Widget = widget;
  this->Widget->Register(this);
  this->Effect = effect;
  this->Effect->Register(this);
  if (auto* box = vtkBoxWidget2::SafeDownCast(widget))
  {
    box->RotationEnabledOff(); // the effect's box is axis aligned
  }
  this->PlaceWidget();
  this->EffectObservers[0] = effect->AddObserver(vtkCommand::ModifiedEvent, this->EffectCallback);
  this->ObservePart();
  this->UpdateFrustum();
  this->Observers[0] = widget->AddObserver(vtkCommand::InteractionEvent, this->Callback);
  this->Observers[1] = widget->AddObserver(vtkCommand::EndInteractionEvent, this->Callback);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::Unbind()
{
  if (this->Widget)
  {
    this->Widget->RemoveObserver(this->Observers[0]);
    this->Widget->RemoveObserver(this->Observers[1]);
    this->Widget->UnRegister(this);
    this->Widget = nullptr;
    this->Modified();
  }
  if (this->Effect)
  {
    if (this->EffectObservers[0])
    {
      this->Effect->RemoveObserver(this->EffectObservers[0]);
      this->EffectObservers[0] = 0;
    }
    if (this->ObservedPart)
    {
      this->ObservedPart->RemoveObserver(this->EffectObservers[1]);
      this->ObservedPart->UnRegister(this);
      this->ObservedPart = nullptr;
      this->EffectObservers[1] = 0;
    }
    this->Effect->UnRegister(this);
    this->Effect = nullptr;
    this->UpdateFrustum();
  }
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::ObservePart()
{
  vtkObject* part = PartOf(this->Effect);
  if (part == this->ObservedPart)
  {
    return;
  }
  if (this->ObservedPart)
  {
    this->ObservedPart->RemoveObserver(this->EffectObservers[1]);
    this->ObservedPart->UnRegister(this);
    this->EffectObservers[1] = 0;
  }
  this->ObservedPart = part;
  if (part)
  {
    part->Register(this);
    this->EffectObservers[1] = part->AddObserver(vtkCommand::ModifiedEvent, this->EffectCallback);
  }
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::PlaceWidget()
{
  vtkWidgetRepresentation* rep = this->Widget->GetRepresentation();
  switch (PairOf(this->Widget, this->Effect))
  {
    case SPHERE:
    {
      auto* e = vtkSphereEffect::SafeDownCast(this->Effect);
      auto* r = vtkSphereRepresentation::SafeDownCast(rep);
      const double* c = e->GetCenter();
      const double radius = e->GetRadius();
      double bounds[6] = { c[0] - radius, c[0] + radius, c[1] - radius, c[1] + radius,
        c[2] - radius, c[2] + radius };
      r->PlaceWidget(bounds);
      r->SetCenter(const_cast<double*>(c));
      r->SetRadius(radius);
      break;
    }
    case BOX:
    {
      auto* e = vtkBoxEffect::SafeDownCast(this->Effect);
      double bounds[6];
      e->GetBounds(bounds);
      auto* r = vtkBoxRepresentation::SafeDownCast(rep);
      r->SetPlaceFactor(1.0);
      r->PlaceWidget(bounds);
      break;
    }
    case PLANE:
    {
      auto* e = vtkPlaneSweepEffect::SafeDownCast(this->Effect);
      auto* r = vtkImplicitPlaneRepresentation::SafeDownCast(rep);
      double o[3], n[3];
      e->GetOrigin(o);
      e->GetDirection(n);
      // A widget of a size to be seen: the plane's own extent is unbounded.
      const double s = std::max(1.0, vtkMath::Norm(o));
      double bounds[6] = { o[0] - s, o[0] + s, o[1] - s, o[1] + s, o[2] - s, o[2] + s };
      if (r->GetPlaceFactor() == 0.0)
      {
        r->SetPlaceFactor(1.0);
      }
      r->PlaceWidget(bounds);
      r->SetOrigin(o);
      r->SetNormal(n);
      break;
    }
    case LIGHT:
    {
      vtkLight* light = vtkLitVolumeEffect::SafeDownCast(this->Effect)->GetLight();
      auto* r = vtkLightRepresentation::SafeDownCast(rep);
      if (light)
      {
        r->SetLightPosition(light->GetPosition());
        r->SetFocalPoint(light->GetFocalPoint());
        r->SetConeAngle(light->GetConeAngle());
        r->SetPositional(light->GetPositional() != 0);
      }
      break;
    }
    case CAMERA:
    {
      vtkCamera* camera = vtkCameraEffect::SafeDownCast(this->Effect)->GetEffectCamera();
      auto* r = vtkLineRepresentation::SafeDownCast(rep);
      double p[3], f[3];
      camera->GetPosition(p);
      camera->GetFocalPoint(f);
      double bounds[6];
      for (int i = 0; i < 3; ++i)
      {
        bounds[2 * i] = std::min(p[i], f[i]);
        bounds[2 * i + 1] = std::max(p[i], f[i]);
      }
      r->SetPlaceFactor(1.0);
      r->PlaceWidget(bounds); // the handles' size follows the line's
      r->SetPoint1WorldPosition(p);
      r->SetPoint2WorldPosition(f);
      break;
    }
    case NONE:
      break;
  }
}

//------------------------------------------------------------------------------
vtkActor* vtkEffectWidgetBinding::GetFrustumActor()
{
  if (!this->Frustum)
  {
    this->Frustum = vtkActor::New();
    vtkNew<FrustumSource> source;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    this->Frustum->SetMapper(mapper);
    this->Frustum->GetProperty()->SetColor(1.0, 0.55, 0.1);
    this->Frustum->GetProperty()->SetLineWidth(2.0);
    this->Frustum->GetProperty()->LightingOff();
    this->Frustum->PickableOff();
    this->UpdateFrustum();
  }
  return this->Frustum;
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::UpdateFrustum()
{
  if (this->Frustum)
  {
    static_cast<FrustumSource*>(this->Frustum->GetMapper()->GetInputAlgorithm())
      ->SetEffect(vtkCameraEffect::SafeDownCast(this->Effect));
  }
}

//------------------------------------------------------------------------------
bool vtkEffectWidgetBinding::UpdateEffect()
{
  if (!this->Widget || !this->Effect)
  {
    return false;
  }
  // The effect's changes come from the widget: it is not placed again.
  this->Updating = true;
  const bool changed = this->UpdateFromWidget();
  this->Updating = false;
  if (changed)
  {
    ++this->NumberOfUpdates;
  }
  return changed;
}

//------------------------------------------------------------------------------
bool vtkEffectWidgetBinding::UpdateFromWidget()
{
  vtkWidgetRepresentation* rep = this->Widget->GetRepresentation();
  bool changed = false;
  switch (PairOf(this->Widget, this->Effect))
  {
    case SPHERE:
    {
      auto* e = vtkSphereEffect::SafeDownCast(this->Effect);
      auto* r = vtkSphereRepresentation::SafeDownCast(rep);
      double c[3];
      r->GetCenter(c);
      const double radius = r->GetRadius();
      changed = Differ(c, e->GetCenter(), 3) || radius != e->GetRadius();
      if (changed)
      {
        e->SetCenter(c);
        e->SetRadius(radius);
      }
      break;
    }
    case BOX:
    {
      auto* e = vtkBoxEffect::SafeDownCast(this->Effect);
      const double* b = vtkBoxRepresentation::SafeDownCast(rep)->GetBounds();
      changed = b && Differ(b, e->GetBounds(), 6) && b[0] < b[1] && b[2] < b[3] && b[4] < b[5];
      if (changed)
      {
        e->SetBounds(b[0], b[1], b[2], b[3], b[4], b[5]);
      }
      break;
    }
    case PLANE:
    {
      auto* e = vtkPlaneSweepEffect::SafeDownCast(this->Effect);
      auto* r = vtkImplicitPlaneRepresentation::SafeDownCast(rep);
      double o[3], n[3];
      r->GetOrigin(o);
      r->GetNormal(n);
      changed = Differ(o, e->GetOrigin(), 3) || Differ(n, e->GetDirection(), 3);
      if (changed)
      {
        e->SetOrigin(o);
        e->SetDirection(n);
      }
      break;
    }
    case LIGHT:
    {
      auto* e = vtkLitVolumeEffect::SafeDownCast(this->Effect);
      auto* r = vtkLightRepresentation::SafeDownCast(rep);
      vtkLight* light = e->GetLight();
      if (!light)
      {
        break;
      }
      const double* p = r->GetLightPosition();
      const double* f = r->GetFocalPoint();
      changed = Differ(p, light->GetPosition(), 3) || Differ(f, light->GetFocalPoint(), 3) ||
        r->GetConeAngle() != light->GetConeAngle() ||
        (r->GetPositional() != 0) != (light->GetPositional() != 0);
      if (changed)
      {
        light->SetPosition(p[0], p[1], p[2]);
        light->SetFocalPoint(f[0], f[1], f[2]);
        light->SetConeAngle(r->GetConeAngle());
        light->SetPositional(r->GetPositional());
        e->Modified(); // the effect's time covers its light
      }
      break;
    }
    case CAMERA:
    {
      vtkCamera* camera = vtkCameraEffect::SafeDownCast(this->Effect)->GetEffectCamera();
      auto* r = vtkLineRepresentation::SafeDownCast(rep);
      double p[3], f[3];
      r->GetPoint1WorldPosition(p);
      r->GetPoint2WorldPosition(f);
      changed = (Differ(p, camera->GetPosition(), 3) || Differ(f, camera->GetFocalPoint(), 3)) &&
        Differ(p, f, 3); // a camera looks somewhere
      if (changed)
      {
        // A line dragged along the view up would leave the camera no up: the old line of
        // sight becomes it (the camera pitches over), or any direction across the new one.
        double up[3], sight[3], old[3], side[3];
        camera->GetViewUp(up);
        camera->GetDirectionOfProjection(old);
        vtkMath::Subtract(f, p, sight);
        vtkMath::Normalize(sight);
        vtkMath::Cross(sight, up, side);
        if (!(vtkMath::Norm(side) > 1e-6 * vtkMath::Norm(up)))
        {
          vtkMath::Cross(sight, old, side);
          if (vtkMath::Norm(side) > 1e-6)
          {
            std::copy(old, old + 3, up);
          }
          else
          {
            double any[3];
            vtkMath::Perpendiculars(sight, any, side, 0.0);
            std::copy(any, any + 3, up);
          }
          camera->SetViewUp(up);
        }
        camera->SetPosition(p);
        camera->SetFocalPoint(f);
        camera->OrthogonalizeViewUp();
        this->Effect->Modified(); // the effect's time covers its camera
      }
      break;
    }
    case NONE:
      break;
  }
  return changed;
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::OnInteraction(vtkObject*, unsigned long, void* self, void*)
{
  static_cast<vtkEffectWidgetBinding*>(self)->UpdateEffect();
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::OnEffectChange(vtkObject*, unsigned long, void* self, void*)
{
  auto* binding = static_cast<vtkEffectWidgetBinding*>(self);
  if (binding->Updating || !binding->Effect)
  {
    return;
  }
  binding->ObservePart(); // SetEffectCamera may have given it another
  binding->PlaceWidget(); // moved by a script, an animation, a document: the widget follows
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Widget: " << this->Widget << "\n";
  os << indent << "Effect: " << this->Effect << "\n";
  os << indent << "NumberOfUpdates: " << this->NumberOfUpdates << "\n";
  os << indent << "FrustumActor: " << this->Frustum << "\n";
  os << indent << "ObservedPart: " << this->ObservedPart << "\n";
}
