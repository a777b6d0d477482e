// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLitVolumeEffect.h"

#include "vtkIllustrationOwned.h"

#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkLitVolumeEffect);

vtkLitVolumeEffect::vtkLitVolumeEffect()
{
  this->Light = vtkLight::New();
}

vtkLitVolumeEffect::~vtkLitVolumeEffect()
{
  this->Light->Delete();
}

//------------------------------------------------------------------------------
void vtkLitVolumeEffect::SetLight(vtkLight* value)
{
  vtkIllustration::SetOwnedOrDefault(this, this->Light, value);
}

void vtkLitVolumeEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  auto light = [](vtkObject* o) { return static_cast<vtkLitVolumeEffect*>(o)->GetLight(); };
  auto vec = [light](
               const char* key, double* (vtkLight::*get)(), void (vtkLight::*set)(const double*))
  {
    return vtkIllustration::Parameter::Vector(
      key, 3,
      [light, get](vtkObject* o, const std::string&, double* v)
      {
        const double* x = (light(o)->*get)();
        std::copy(x, x + 3, v);
      },
      [light, set](vtkObject* o, const std::string&, const double* v) { (light(o)->*set)(v); });
  };
  table.push_back(vec("light.position", &vtkLight::GetPosition, &vtkLight::SetPosition).MustGive());
  table.push_back(vec("light.focal_point", &vtkLight::GetFocalPoint, &vtkLight::SetFocalPoint));
  table.push_back(vtkIllustration::Parameter::Boolean(
    "light.positional",
    [light](vtkObject* o, const std::string&, double* v) { *v = light(o)->GetPositional(); },
    [light](vtkObject* o, const std::string&, const double* v)
    { light(o)->SetPositional(*v != 0); }));
  table.push_back(vtkIllustration::Parameter::Number(
    "light.cone_angle",
    [light](vtkObject* o, const std::string&, double* v) { *v = light(o)->GetConeAngle(); },
    [light](vtkObject* o, const std::string&, const double* v) { light(o)->SetConeAngle(*v); })
                    .Greater(0)
                    .AtMost(180));
  table.push_back(
    vtkIllustrationChoiceParameter(vtkLitVolumeEffect, "mode", Mode, "lambert", "angle"));
}

vtkMTimeType vtkLitVolumeEffect::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Light)
  {
    t = std::max(t, this->Light->GetMTime());
  }
  return t;
}

int vtkLitVolumeEffect::PrepareEffect(const PrepareContext&)
{
  const std::string who = this->Name ? this->Name : "lit_volume";
  if (!this->Light)
  {
    this->LastError = who + ": no light";
    return 0;
  }
  double p[3], f[3];
  this->Light->GetPosition(p);
  this->Light->GetFocalPoint(f);
  for (int k = 0; k < 3; ++k)
  {
    this->Position[k] = p[k];
    this->Axis[k] = f[k] - p[k];
  }
  const double l = vtkMath::Norm(this->Axis);
  this->Positional = this->Light->GetPositional() != 0;
  if (!(l > 0))
  {
    if (!this->Positional)
    {
      this->LastError =
        who + ": a directional light needs a position different from its focal point";
      return 0;
    }
    this->Axis[0] = this->Axis[1] = 0;
    this->Axis[2] = -1;
  }
  else
  {
    for (double& v : this->Axis)
    {
      v /= l;
    }
  }
  const double cone = this->Light->GetConeAngle();
  this->CosCone =
    this->Positional && cone < 90.0 ? std::cos(vtkMath::RadiansFromDegrees(cone)) : -1.0;
  return 1;
}

double vtkLitVolumeEffect::ComputeT(const double x[3], const double n[3]) const
{
  double l[3];
  if (this->Positional)
  {
    for (int k = 0; k < 3; ++k)
    {
      l[k] = this->Position[k] - x[k];
    }
    const double d = vtkMath::Norm(l);
    if (!(d > 0))
    {
      return 1.0;
    }
    for (double& v : l)
    {
      v /= d;
    }
    // Spot cone: the angle between the axis and the direction to the point.
    if (this->CosCone > -1.0 && -vtkMath::Dot(l, this->Axis) < this->CosCone)
    {
      return 0.0;
    }
  }
  else
  {
    for (int k = 0; k < 3; ++k)
    {
      l[k] = -this->Axis[k];
    }
  }
  const double nl = vtkMath::Norm(n);
  if (!(nl > 0))
  {
    return 0.0;
  }
  const double c = std::max(-1.0, std::min(1.0, vtkMath::Dot(n, l) / nl));
  if (this->Mode == ANGLE)
  {
    return 1.0 - std::acos(c) / vtkMath::Pi();
  }
  return std::max(0.0, c);
}

void vtkLitVolumeEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Light: " << this->Light << "\n";
  os << indent << "Mode: " << (this->Mode == LAMBERT ? "lambert" : "angle") << "\n";
}
