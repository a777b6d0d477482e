// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSphereEffect.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkSphereEffect);

void vtkSphereEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  table.push_back(vtkIllustrationVectorParameter(vtkSphereEffect, "center", 3, Center));
  table.push_back(
    vtkIllustrationNumberParameter(vtkSphereEffect, "radius", Radius).Greater(0).MustGive());
}

double vtkSphereEffect::ComputeT(const double x[3], const double*) const
{
  const double d[3] = { x[0] - this->Center[0], x[1] - this->Center[1], x[2] - this->Center[2] };
  const double t = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / this->Radius;
  return t > 1 ? 1.0 : t;
}

void vtkSphereEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Center: " << this->Center[0] << " " << this->Center[1] << " " << this->Center[2]
     << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
}
