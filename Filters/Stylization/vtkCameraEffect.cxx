// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCameraEffect.h"

#include "vtkIllustrationProjection.h"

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
  const std::string why = vtkIllustration::Projection::Validate(this->EffectCamera);
  if (!why.empty())
  {
    this->LastError = std::string(this->Name ? this->Name : "camera") + ": effect camera: " + why;
    return 0;
  }
  vtkMatrix4x4* m = this->EffectCamera->GetCompositeProjectionTransformMatrix(this->Aspect, -1, 1);
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      this->M[i][j] = m->GetElement(i, j);
    }
  }
  this->Parallel = this->EffectCamera->GetParallelProjection() != 0;
  return 1;
}

double vtkCameraEffect::ComputeT(const double x[3], const double*) const
{
  double h[4];
  for (int i = 0; i < 4; ++i)
  {
    h[i] = this->M[i][0] * x[0] + this->M[i][1] * x[1] + this->M[i][2] * x[2] + this->M[i][3];
  }
  if (!(h[3] > 0.0) && !this->Parallel)
  {
    return this->OutsideValue; // behind the effect camera
  }
  const double u = h[0] / h[3], v = h[1] / h[3], z = h[2] / h[3];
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
