// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCameraEffect.h"

#include "vtkIllustrationView.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCameraEffect);
vtkCxxSetObjectMacro(vtkCameraEffect, EffectCamera, vtkCamera);

vtkCameraEffect::~vtkCameraEffect()
{
  this->SetEffectCamera(nullptr);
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
