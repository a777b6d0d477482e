// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrativeEffectFilter.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjects.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrativeEffect.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationView.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkIllustrativeEffectFilter);
vtkCxxSetObjectMacro(vtkIllustrativeEffectFilter, Effect, vtkIllustrativeEffect);
vtkCxxSetObjectMacro(vtkIllustrativeEffectFilter, ColorTransferFunction, vtkColorTransferFunction);
vtkCxxSetObjectMacro(vtkIllustrativeEffectFilter, ObjectHierarchy, vtkIllustrationObjectHierarchy);
vtkCxxSetObjectMacro(vtkIllustrativeEffectFilter, View, vtkIllustrationView);

namespace
{
std::pair<double, double> DefaultRange(const std::string& name)
{
  if (name == vtkIllustration::WidthArray)
  {
    return { 0.3, 3.0 };
  }
  if (name == vtkIllustration::SaturationArray || name == vtkIllustration::OpacityArray)
  {
    return { 0.15, 1.0 };
  }
  return { 0.0, 1.0 };
}
}

//------------------------------------------------------------------------------
vtkIllustrativeEffectFilter::vtkIllustrativeEffectFilter()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkIllustrativeEffectFilter::~vtkIllustrativeEffectFilter()
{
  this->SetEffect(nullptr);
  this->SetColorTransferFunction(nullptr);
  this->SetObjectHierarchy(nullptr);
  this->SetView(nullptr);
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectFilter::SetAttributeRange(const char* name, double base, double maximum)
{
  if (!name || !*name)
  {
    return;
  }
  auto it = this->Ranges.find(name);
  if (it == this->Ranges.end() || it->second.first != base || it->second.second != maximum)
  {
    this->Ranges[name] = { base, maximum };
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkIllustrativeEffectFilter::GetAttributeBase(const char* name) const
{
  auto it = this->Ranges.find(name ? name : "");
  return it != this->Ranges.end() ? it->second.first : DefaultRange(name ? name : "").first;
}

//------------------------------------------------------------------------------
double vtkIllustrativeEffectFilter::GetAttributeMaximum(const char* name) const
{
  auto it = this->Ranges.find(name ? name : "");
  return it != this->Ranges.end() ? it->second.second : DefaultRange(name ? name : "").second;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectFilter::RemoveAllAttributeRanges()
{
  if (!this->Ranges.empty())
  {
    this->Ranges.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkIllustrativeEffectFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Effect)
  {
    t = std::max(t, this->Effect->GetMTime());
  }
  if (this->ColorTransferFunction)
  {
    t = std::max(t, this->ColorTransferFunction->GetMTime());
  }
  if (this->ObjectHierarchy)
  {
    t = std::max(t, this->ObjectHierarchy->GetMTime());
  }
  if (this->View)
  {
    t = std::max(t, this->View->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffectFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  vtkIllustration::AcceptScene(info);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffectFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataObject* surfaces =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);

  std::set<std::string> attributes;
  if (this->Effect)
  {
    if (!this->Effect->Prepare(input, surfaces, this->ObjectHierarchy, this->View))
    {
      vtkErrorMacro(<< "Effect hierarchy: " << this->Effect->GetLastError() << ".");
      return 0;
    }
    this->Effect->GetDrivenAttributes(attributes);
  }
  for (const auto& kv : this->Ranges)
  {
    attributes.insert(kv.first);
  }
  if (attributes.count(vtkIllustration::ColorArray) && !this->ColorTransferFunction)
  {
    vtkErrorMacro(<< "An effect drives Color, but no ColorTransferFunction is set.");
    return 0;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0 || attributes.empty())
  {
    return 1;
  }
  vtkDataArray* objects = input->GetPointData()->GetArray(vtkIllustration::ObjectIdArray);
  vtkDataArray* normals = input->GetPointData()->GetArray(vtkIllustration::NormalsArray);
  if (normals && normals->GetNumberOfComponents() != 3)
  {
    normals = nullptr;
  }
  vtkPoints* points = input->GetPoints();
  const bool parallel = !this->Effect || this->Effect->IsThreadSafe();

  // One pass over the points evaluates every attribute: position, normal and object
  // are read once per point.
  const std::vector<std::string> names(attributes.begin(), attributes.end());
  const size_t numAttributes = names.size();
  std::vector<double> influence(static_cast<size_t>(n) * numAttributes, 0.0);
  auto evaluate = [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3], nrm[3] = { 0, 0, 0 };
      points->GetPoint(i, x);
      if (normals)
      {
        normals->GetTuple(i, nrm);
      }
      const int object = objects ? static_cast<int>(objects->GetComponent(i, 0)) : 0;
      for (size_t a = 0; a < numAttributes; ++a)
      {
        double v = 0.0;
        if (this->Effect && this->Effect->Evaluate(names[a], object, x, nrm, v))
        {
          influence[i * numAttributes + a] = std::min(1.0, std::max(0.0, std::isfinite(v) ? v : 0.0));
        }
      }
    }
  };
  if (parallel)
  {
    vtkSMPTools::For(0, n, evaluate);
  }
  else
  {
    evaluate(0, n);
  }
  this->UpdateProgress(0.8);
  for (size_t a = 0; a < numAttributes; ++a)
  {
    const std::string& name = names[a];
    const double base = this->GetAttributeBase(name.c_str());
    const double maximum = this->GetAttributeMaximum(name.c_str());
    const bool isColor = name == vtkIllustration::ColorArray;
    vtkNew<vtkFloatArray> values;
    values->SetName(name.c_str());
    values->SetNumberOfComponents(isColor ? 3 : 1);
    values->SetNumberOfTuples(n);
    float* out = values->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double f = influence[i * numAttributes + a];
      if (isColor)
      {
        double rgb[3];
        this->ColorTransferFunction->GetColor(f, rgb);
        for (int k = 0; k < 3; ++k)
        {
          out[3 * i + k] = static_cast<float>(rgb[k]);
        }
      }
      else
      {
        out[i] = static_cast<float>(base + (maximum - base) * f);
      }
    }
    output->GetPointData()->AddArray(values);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffectFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkIllustration::CanHandlePieces(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffectFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkIllustration::RequestSamePiece(inputVector[0], outputVector->GetInformationObject(0));
  vtkIllustration::RequestWholeInput(inputVector[1]); // the surfaces, for scope extents
  return 1;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effect: " << this->Effect << "\n";
  os << indent << "ColorTransferFunction: " << this->ColorTransferFunction << "\n";
  for (const auto& kv : this->Ranges)
  {
    os << indent << "Range " << kv.first << ": " << kv.second.first << " to " << kv.second.second << "\n";
  }
}
