// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEffectWidgetBinding.h"

#include "vtkBoxEffect.h"
#include "vtkLitVolumeEffect.h"
#include "vtkPlaneSweepEffect.h"
#include "vtkSphereEffect.h"

#include "vtkBoxRepresentation.h"
#include "vtkBoxWidget2.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkLight.h"
#include "vtkLightRepresentation.h"
#include "vtkLightWidget.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkSphereRepresentation.h"
#include "vtkSphereWidget2.h"

#include <algorithm>
#include <cmath>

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
  LIGHT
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
  return NONE;
}

bool Differ(const double* a, const double* b, int n)
{
  return !std::equal(a, a + n, b);
}
}

//------------------------------------------------------------------------------
vtkEffectWidgetBinding::vtkEffectWidgetBinding()
{
  this->Callback = vtkCallbackCommand::New();
  this->Callback->SetCallback(&vtkEffectWidgetBinding::OnInteraction);
  this->Callback->SetClientData(this);
}

//------------------------------------------------------------------------------
vtkEffectWidgetBinding::~vtkEffectWidgetBinding()
{
  this->Unbind();
  this->Callback->Delete();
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
      "vtkImplicitPlaneWidget2 and vtkPlaneSweepEffect, vtkLightWidget and vtkLitVolumeEffect)";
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
    this->Effect->UnRegister(this);
    this->Effect = nullptr;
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
    case NONE:
      break;
  }
}

//------------------------------------------------------------------------------
bool vtkEffectWidgetBinding::UpdateEffect()
{
  if (!this->Widget || !this->Effect)
  {
    return false;
  }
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
    case NONE:
      break;
  }
  if (changed)
  {
    ++this->NumberOfUpdates;
  }
  return changed;
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::OnInteraction(vtkObject*, unsigned long, void* self, void*)
{
  static_cast<vtkEffectWidgetBinding*>(self)->UpdateEffect();
}

//------------------------------------------------------------------------------
void vtkEffectWidgetBinding::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Widget: " << this->Widget << "\n";
  os << indent << "Effect: " << this->Effect << "\n";
  os << indent << "NumberOfUpdates: " << this->NumberOfUpdates << "\n";
}
