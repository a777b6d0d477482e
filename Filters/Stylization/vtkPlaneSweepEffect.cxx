// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPlaneSweepEffect.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkPlaneSweepEffect);

void vtkPlaneSweepEffect::SetSegment(double start, double end)
{
  if (this->Segment[0] != start || this->Segment[1] != end || !this->UseManualSegment)
  {
    this->Segment[0] = start;
    this->Segment[1] = end;
    this->UseManualSegment = true;
    this->Modified();
  }
}

void vtkPlaneSweepEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  table.push_back(vtkIllustrationVectorParameter(vtkPlaneSweepEffect, "origin", 3, Origin));
  table.push_back(vtkIllustrationVectorParameter(vtkPlaneSweepEffect, "direction", 3, Direction)
                    .Also([](const double* v) { return vtkIllustration::NonZeroVector(v, 3); }));
  table.push_back(vtkIllustration::Parameter::Vector(
    "segment", 2,
    [](vtkObject* o, const std::string&, double* v)
    {
      const double* s = static_cast<vtkPlaneSweepEffect*>(o)->GetSegment();
      v[0] = s[0];
      v[1] = s[1];
    },
    [](vtkObject* o, const std::string&, const double* v)
    { static_cast<vtkPlaneSweepEffect*>(o)->SetSegment(v[0], v[1]); })
                    .StoredWhen([](vtkObject* o, const std::string&)
                      { return static_cast<vtkPlaneSweepEffect*>(o)->GetUseManualSegment(); }));
}

int vtkPlaneSweepEffect::PrepareEffect(const PrepareContext& context)
{
  const double* d = this->Direction;
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int k = 0; k < 3; ++k)
  {
    this->Unit[k] = d[k] / l;
  }
  if (this->UseManualSegment)
  {
    this->ActiveSegment[0] = this->Segment[0];
    this->ActiveSegment[1] = this->Segment[1];
  }
  else if (!this->ProjectedRange(
             context, this->Origin, this->Unit, this->ActiveSegment[0], this->ActiveSegment[1]))
  {
    this->ActiveSegment[0] = 0;
    this->ActiveSegment[1] = 1;
  }
  return 1;
}

double vtkPlaneSweepEffect::ComputeT(const double x[3], const double*) const
{
  const double s = (x[0] - this->Origin[0]) * this->Unit[0] +
    (x[1] - this->Origin[1]) * this->Unit[1] + (x[2] - this->Origin[2]) * this->Unit[2];
  const double len = this->ActiveSegment[1] - this->ActiveSegment[0];
  if (len == 0.0)
  {
    return s < this->ActiveSegment[0] ? 0.0 : 1.0;
  }
  const double t = (s - this->ActiveSegment[0]) / len;
  return t < 0 ? 0.0 : (t > 1 ? 1.0 : t);
}

void vtkPlaneSweepEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2]
     << "\n";
  os << indent << "Direction: " << this->Direction[0] << " " << this->Direction[1] << " "
     << this->Direction[2] << "\n";
  os << indent << "UseManualSegment: " << this->UseManualSegment << " Segment: " << this->Segment[0]
     << " " << this->Segment[1] << "\n";
  os << indent << "ActiveSegment: " << this->ActiveSegment[0] << " " << this->ActiveSegment[1]
     << "\n";
}
