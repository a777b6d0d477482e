// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrativeEffectFilter.h"

#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationObjects.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffect.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <vector>

vtkStandardNewMacro(vtkIllustrativeEffectFilter);
vtkCxxSetObjectMacro(vtkIllustrativeEffectFilter, Controller, vtkMultiProcessController);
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

namespace
{
// The influence of the hierarchy on each attribute at each point, in [0, 1] (0 where no
// effect drives it).
struct EvaluateInfluence
{
  vtkPoints* Points;
  vtkDataArray* Objects;
  vtkDataArray* Normals;
  vtkIllustrativeEffect* Effect;
  const std::vector<std::string>& Names;
  std::vector<double> Influence; // point-major: Names.size() values per point
  vtkIllustration::AbortCheck& Abort;

  void operator()(vtkIdType begin, vtkIdType end)
  {
    const size_t numAttributes = this->Names.size();
    for (vtkIdType i = begin; i < end; ++i)
    {
      if ((i - begin) % 16384 == 0 && this->Abort())
      {
        return;
      }
      double x[3], nrm[3] = { 0, 0, 0 };
      this->Points->GetPoint(i, x);
      if (this->Normals)
      {
        this->Normals->GetTuple(i, nrm);
      }
      const int object = this->Objects ? static_cast<int>(this->Objects->GetComponent(i, 0)) : 0;
      for (size_t a = 0; a < numAttributes; ++a)
      {
        double v = 0.0;
        if (this->Effect && this->Effect->Evaluate(this->Names[a], object, x, nrm, v))
        {
          this->Influence[i * numAttributes + a] =
            std::min(1.0, std::max(0.0, std::isfinite(v) ? v : 0.0));
        }
      }
    }
  }
};
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> vtkIllustrativeEffectFilter::MapInfluence(const std::string& name,
  const std::vector<double>& influence, size_t a, size_t numAttributes, vtkIdType n)
{
  // value = base + (maximum - base) * influence; Color through the transfer function.
  const double base = this->GetAttributeBase(name.c_str());
  const double maximum = this->GetAttributeMaximum(name.c_str());
  const bool isColor = name == vtkIllustration::ColorArray;
  auto values = vtkSmartPointer<vtkFloatArray>::New();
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
  return values;
}

//------------------------------------------------------------------------------
vtkIllustrativeEffectFilter::vtkIllustrativeEffectFilter()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkIllustrativeEffectFilter::~vtkIllustrativeEffectFilter()
{
  this->SetEffect(nullptr);
  this->SetColorTransferFunction(nullptr);
  this->SetObjectHierarchy(nullptr);
  this->SetView(nullptr);
  this->SetController(nullptr);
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
const char* vtkIllustrativeEffectFilter::GetAttributeRangeName(int i) const
{
  if (i < 0 || i >= static_cast<int>(this->Ranges.size()))
  {
    return nullptr;
  }
  auto it = this->Ranges.begin();
  std::advance(it, i);
  return it->first.c_str();
}

//------------------------------------------------------------------------------
std::string vtkIllustrativeEffectFilter::CheckAttributeRange(
  const char* name, double base, double maximum)
{
  for (double v : { base, maximum })
  {
    if (!std::isfinite(v) || v < 0)
    {
      return "the range must be finite and not negative";
    }
  }
  const std::string n = name ? name : "";
  if ((n == vtkIllustration::SaturationArray || n == vtkIllustration::OpacityArray) &&
    (base > 1 || maximum > 1))
  {
    return "Saturation and Opacity lie in [0, 1]";
  }
  return std::string();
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
  vtkDataObject* surfaces = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkDataObject::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller);
  const std::string bad = vtkIllustration::CheckArraySizes(input);
  if (!bad.empty())
  {
    vtkErrorMacro(<< "Cannot apply effects: " << bad << ".");
  }
  if (!vtkIllustration::AllSucceeded(distributed, bad.empty()))
  {
    if (bad.empty())
    {
      vtkErrorMacro(<< "Cannot apply effects: another process failed.");
    }
    return 0;
  }
  output->ShallowCopy(input);
  // A failed stage passes nothing on: a drawing without its effects is not written.
  auto fail = [output]()
  {
    output->Initialize();
    return 0;
  };

  std::set<std::string> attributes;
  if (this->Effect)
  {
    if (!this->Effect->Prepare(input, surfaces, this->ObjectHierarchy, this->View, distributed))
    {
      vtkErrorMacro(<< "Effect hierarchy: " << this->Effect->GetLastError() << ".");
      return fail();
    }
    this->Effect->GetDrivenAttributes(attributes);
  }
  for (const auto& kv : this->Ranges)
  {
    const std::string why =
      CheckAttributeRange(kv.first.c_str(), kv.second.first, kv.second.second);
    if (!why.empty())
    {
      vtkErrorMacro(<< "Attribute " << kv.first << ": " << why << ".");
      return fail();
    }
    attributes.insert(kv.first);
  }
  for (const std::string& a : attributes)
  {
    if (vtkIllustration::IsReservedArrayName(a.c_str()))
    {
      vtkErrorMacro(<< "Effect hierarchy: attribute '" << a.substr(0, 200)
                    << "' is the name of an array the pipeline itself writes; effects drive "
                       "other attributes (Width, Saturation, Opacity, Color, Randomness, "
                       "StyleMorph or a name of your own).");
      return fail();
    }
  }
  if (attributes.count(vtkIllustration::ColorArray) && !this->ColorTransferFunction)
  {
    vtkErrorMacro(<< "An effect drives Color, but no ColorTransferFunction is set.");
    return fail();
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

  // One pass over the points evaluates every attribute: position, normal and object
  // are read once per point.
  const std::vector<std::string> names(attributes.begin(), attributes.end());
  vtkIllustration::AbortCheck abort(this);
  EvaluateInfluence evaluate{ input->GetPoints(), objects, normals, this->Effect, names,
    std::vector<double>(static_cast<size_t>(n) * names.size(), 0.0), abort };
  if (!this->Effect || this->Effect->IsThreadSafe())
  {
    vtkSMPTools::For(0, n, evaluate);
  }
  else
  {
    evaluate(0, n);
  }
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  this->UpdateProgress(0.8);
  for (size_t a = 0; a < names.size(); ++a)
  {
    output->GetPointData()->AddArray(
      this->MapInfluence(names[a], evaluate.Influence, a, names.size(), n));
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
  if (vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller))
  {
    vtkIllustration::RequestLocalPiece(inputVector[1], distributed); // this piece's surfaces
  }
  else
  {
    vtkIllustration::RequestWholeInput(inputVector[1]); // the surfaces, for scope extents
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effect: " << this->Effect << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ColorTransferFunction: " << this->ColorTransferFunction << "\n";
  for (const auto& kv : this->Ranges)
  {
    os << indent << "Range " << kv.first << ": " << kv.second.first << " to " << kv.second.second
       << "\n";
  }
}
