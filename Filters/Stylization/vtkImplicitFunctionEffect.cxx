// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImplicitFunctionEffect.h"

#include "vtkImplicitFunction.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkImplicitFunctionEffect);
vtkCxxSetObjectMacro(vtkImplicitFunctionEffect, Function, vtkImplicitFunction);

vtkImplicitFunctionEffect::~vtkImplicitFunctionEffect()
{
  this->SetFunction(nullptr);
}

vtkMTimeType vtkImplicitFunctionEffect::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Function)
  {
    t = std::max(t, this->Function->GetMTime());
  }
  return t;
}

void vtkImplicitFunctionEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  table.push_back(vtkIllustrationNumberParameter(vtkImplicitFunctionEffect, "offset", Offset));
  table.push_back(
    vtkIllustrationNumberParameter(vtkImplicitFunctionEffect, "distance_scale", DistanceScale)
      .Also([](const double* v) { return vtkIllustration::NonZeroVector(v, 1); }));
}

int vtkImplicitFunctionEffect::PrepareEffect(const PrepareContext&)
{
  if (!this->Function)
  {
    this->LastError = std::string(this->Name ? this->Name : "implicit") + ": no implicit function";
    return 0;
  }
  return 1;
}

double vtkImplicitFunctionEffect::ComputeT(const double x[3], const double*) const
{
  double p[3] = { x[0], x[1], x[2] };
  const double f = this->Function->FunctionValue(p);
  const double t = (f - this->Offset) / this->DistanceScale;
  return std::isfinite(t) ? std::min(1.0, std::max(0.0, t)) : 1.0;
}

void vtkImplicitFunctionEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Function: " << this->Function << "\n";
  os << indent << "Offset: " << this->Offset << "\n";
  os << indent << "DistanceScale: " << this->DistanceScale << "\n";
}
