// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCameraEffect.h"

#include "vtkIllustrationOwned.h"

#include "vtkIllustrationView.h"

#include "vtkCamera.h"
#include "vtkIllustrationView.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCameraEffect);

vtkCameraEffect::vtkCameraEffect()
{
  this->EffectCamera = vtkCamera::New();
}

vtkCameraEffect::~vtkCameraEffect()
{
  this->EffectCamera->Delete();
}

//------------------------------------------------------------------------------
void vtkCameraEffect::SetEffectCamera(vtkCamera* value)
{
  vtkIllustration::SetOwnedOrDefault(this, this->EffectCamera, value);
}

void vtkCameraEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  vtkIllustration::ParameterTable camera;
  vtkIllustrationView::GetCameraParameters(camera);
  for (vtkIllustration::Parameter p : camera)
  {
    // The same parameters, on this effect's camera.
    auto get = p.Get;
    auto set = p.Set;
    p.Get = [get](vtkObject* o, const std::string& node, double* v)
    { get(static_cast<vtkCameraEffect*>(o)->GetEffectCamera(), node, v); };
    p.Set = [set](vtkObject* o, const std::string& node, const double* v)
    { set(static_cast<vtkCameraEffect*>(o)->GetEffectCamera(), node, v); };
    table.push_back(p);
  }
  table.push_back(
    vtkIllustrationNumberParameter(vtkCameraEffect, "aspect", Aspect).AtLeast(1e-6).AtMost(1e6));
  table.push_back(
    vtkIllustrationNumberParameter(vtkCameraEffect, "outside", OutsideValue).AtLeast(0).AtMost(1));
  table.push_back(
    vtkIllustrationBooleanParameter(vtkCameraEffect, "use_clipping_range", UseClippingRange));
}

vtkMTimeType vtkCameraEffect::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->EffectCamera)
  {
    t = std::max(t, this->EffectCamera->GetMTime());
  }
  return t;
}

int vtkCameraEffect::PrepareEffect(const PrepareContext&)
{
  const std::string why = vtkIllustrationView::ValidateCamera(this->EffectCamera);
  if (!why.empty())
  {
    this->LastError = std::string(this->Name ? this->Name : "camera") + ": effect camera: " + why;
    return 0;
  }
  this->Projection.Set(this->EffectCamera, this->Aspect);
  return 1;
}

double vtkCameraEffect::ComputeT(const double x[3], const double*) const
{
  double u, v, z;
  if (!this->Projection.ToNormalized(x, u, v, z))
  {
    return this->OutsideValue; // behind the effect camera
  }
  if (this->UseClippingRange && (z < -1.0 || z > 1.0))
  {
    return this->OutsideValue;
  }
  const double t = std::max(std::fabs(u), std::fabs(v));
  return t > 1.0 ? this->OutsideValue : t;
}

void vtkCameraEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EffectCamera: " << this->EffectCamera << "\n";
  os << indent << "Aspect: " << this->Aspect << "\n";
  os << indent << "OutsideValue: " << this->OutsideValue << "\n";
  os << indent << "UseClippingRange: " << this->UseClippingRange << "\n";
}
