// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBoxEffect.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBoxEffect);

void vtkBoxEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  table.push_back(vtkIllustrationVectorParameter(vtkBoxEffect, "bounds", 6, Bounds)
                    .MustGive()
                    .Also(
                      [](const double* b)
                      {
                        for (int k = 0; k < 3; ++k)
                        {
                          if (!(b[2 * k + 1] > b[2 * k]))
                          {
                            return std::string(
                              "must be [xmin, xmax, ymin, ymax, zmin, zmax] with min < max");
                          }
                        }
                        return std::string();
                      }));
  table.push_back(
    vtkIllustrationChoiceParameter(vtkBoxEffect, "mode", Mode, "ray", "surface_distance"));
  table.push_back(
    vtkIllustrationNumberParameter(vtkBoxEffect, "distance_scale", DistanceScale).Greater(0));
}

double vtkBoxEffect::ComputeT(const double x[3], const double*) const
{
  if (this->Mode == SURFACE_DISTANCE)
  {
    double d2 = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double d =
        std::max({ this->Bounds[2 * k] - x[k], 0.0, x[k] - this->Bounds[2 * k + 1] });
      d2 += d * d;
    }
    return std::min(1.0, std::sqrt(d2) / this->DistanceScale);
  }
  // The ray from the centre through x leaves the box where the largest of
  // |x_k - c_k| / h_k reaches 1, so t is that largest ratio.
  double t = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double c = 0.5 * (this->Bounds[2 * k] + this->Bounds[2 * k + 1]);
    const double h = 0.5 * (this->Bounds[2 * k + 1] - this->Bounds[2 * k]);
    t = std::max(t, std::fabs(x[k] - c) / h);
  }
  return std::min(1.0, t);
}

void vtkBoxEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bounds:";
  for (double b : this->Bounds)
  {
    os << " " << b;
  }
  os << "\n" << indent << "Mode: " << (this->Mode == RAY ? "ray" : "surface_distance") << "\n";
  os << indent << "DistanceScale: " << this->DistanceScale << "\n";
}
