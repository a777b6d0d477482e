// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDepthCueEffect.h"

#include "vtkIllustrationView.h"

#include "vtkCamera.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkDepthCueEffect);

void vtkDepthCueEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  table.push_back(vtkIllustration::Parameter::Vector(
    "range", 2,
    [](vtkObject* o, const std::string&, double* v)
    {
      const double* r = static_cast<vtkDepthCueEffect*>(o)->GetRange();
      v[0] = r[0];
      v[1] = r[1];
    },
    [](vtkObject* o, const std::string&, const double* v)
    { static_cast<vtkDepthCueEffect*>(o)->SetRange(v[0], v[1]); })
                    .StoredWhen([](vtkObject* o, const std::string&)
                      { return static_cast<vtkDepthCueEffect*>(o)->GetUseManualRange(); }));
}

void vtkDepthCueEffect::SetRange(double nearDistance, double farDistance)
{
  if (this->Range[0] != nearDistance || this->Range[1] != farDistance || !this->UseManualRange)
  {
    this->Range[0] = nearDistance;
    this->Range[1] = farDistance;
    this->UseManualRange = true;
    this->Modified();
  }
}

int vtkDepthCueEffect::PrepareEffect(const PrepareContext& context)
{
  vtkCamera* camera = context.View ? context.View->GetCamera() : nullptr;
  const std::string why =
    context.View ? vtkIllustrationView::ValidateCamera(camera) : std::string("no view");
  if (!why.empty())
  {
    this->LastError = std::string(this->Name ? this->Name : "depth_cue") + ": view: " + why;
    return 0;
  }
  camera->GetPosition(this->Eye);
  camera->GetDirectionOfProjection(this->Direction);
  if (this->UseManualRange)
  {
    this->ActiveRange[0] = this->Range[0];
    this->ActiveRange[1] = this->Range[1];
  }
  else if (!this->ProjectedRange(
             context, this->Eye, this->Direction, this->ActiveRange[0], this->ActiveRange[1]))
  {
    this->ActiveRange[0] = 0;
    this->ActiveRange[1] = 1;
  }
  return 1;
}

double vtkDepthCueEffect::ComputeT(const double x[3], const double*) const
{
  const double d = (x[0] - this->Eye[0]) * this->Direction[0] +
    (x[1] - this->Eye[1]) * this->Direction[1] + (x[2] - this->Eye[2]) * this->Direction[2];
  const double len = this->ActiveRange[1] - this->ActiveRange[0];
  if (len == 0.0)
  {
    return d < this->ActiveRange[0] ? 0.0 : 1.0;
  }
  return std::min(1.0, std::max(0.0, (d - this->ActiveRange[0]) / len));
}

void vtkDepthCueEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseManualRange: " << this->UseManualRange << " Range: " << this->Range[0] << " "
     << this->Range[1] << "\n";
}
