// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrativeEffect.h"

#include "vtkBoxEffect.h"
#include "vtkCameraEffect.h"
#include "vtkDepthCueEffect.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkImplicitFunctionEffect.h"
#include "vtkLitVolumeEffect.h"
#include "vtkPlaneSweepEffect.h"
#include "vtkSphereEffect.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMultiProcessController.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

vtkCxxSetObjectMacro(vtkIllustrativeEffect, TransferFunction, vtkPiecewiseFunction);

//------------------------------------------------------------------------------
vtkIllustrativeEffect::vtkIllustrativeEffect()
{
  this->SetAttribute("Width");
}

//------------------------------------------------------------------------------
vtkIllustrativeEffect::~vtkIllustrativeEffect()
{
  this->SetName(nullptr);
  this->SetTransferFunction(nullptr);
}

//------------------------------------------------------------------------------
vtkIllustrativeEffect* vtkIllustrativeEffect::NewEffect(const char* typeName)
{
  const std::string t = typeName ? typeName : "";
  if (t == "group")
  {
    return vtkIllustrativeEffectGroup::New();
  }
  if (t == "plane_sweep")
  {
    return vtkPlaneSweepEffect::New();
  }
  if (t == "sphere")
  {
    return vtkSphereEffect::New();
  }
  if (t == "box")
  {
    return vtkBoxEffect::New();
  }
  if (t == "implicit")
  {
    return vtkImplicitFunctionEffect::New();
  }
  if (t == "camera")
  {
    return vtkCameraEffect::New();
  }
  if (t == "lit_volume")
  {
    return vtkLitVolumeEffect::New();
  }
  if (t == "depth_cue")
  {
    return vtkDepthCueEffect::New();
  }
  return nullptr;
}

//------------------------------------------------------------------------------
const char* vtkIllustrativeEffect::GetEffectTypeNames()
{
  return "group, plane_sweep, sphere, box, implicit, camera, lit_volume, depth_cue";
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::GetParameters(vtkIllustration::ParameterTable& table)
{
  table.push_back(
    vtkIllustrationNumberParameter(vtkIllustrativeEffect, "weight", Weight).AtLeast(0));
}

//------------------------------------------------------------------------------
std::string vtkIllustrativeEffect::CheckTransferNode(double t, double previous)
{
  if (!std::isfinite(t) || t < 0 || t > 1)
  {
    return "t must lie in [0, 1]";
  }
  if (!(t > previous))
  {
    return "t must increase from pair to pair";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkIllustrativeEffect::CheckParameters()
{
  vtkIllustration::ParameterTable table;
  this->GetParameters(table);
  return vtkIllustration::CheckParameters(table, this);
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::SetAttribute(const char* name)
{
  std::vector<std::string> next;
  if (name && *name)
  {
    next.emplace_back(name);
  }
  if (next != this->Attributes)
  {
    this->Attributes.swap(next);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::AddAttribute(const char* name)
{
  if (name && *name &&
    std::find(this->Attributes.begin(), this->Attributes.end(), name) == this->Attributes.end())
  {
    this->Attributes.emplace_back(name);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkIllustrativeEffect::GetAttribute() const
{
  return this->Attributes.empty() ? nullptr : this->Attributes[0].c_str();
}

//------------------------------------------------------------------------------
const char* vtkIllustrativeEffect::GetAttributeName(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Attributes.size()) ? this->Attributes[i].c_str()
                                                                 : nullptr;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::AddScopeObject(const char* name)
{
  if (name)
  {
    this->ScopeNames.emplace_back(name);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::AddScopeObjectId(int objectId)
{
  this->ScopeIds.push_back(objectId);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::RemoveAllScopeObjects()
{
  if (!this->ScopeNames.empty() || !this->ScopeIds.empty())
  {
    this->ScopeNames.clear();
    this->ScopeIds.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkIllustrativeEffect::GetScopeName(int i) const
{
  return i >= 0 && i < static_cast<int>(this->ScopeNames.size()) ? this->ScopeNames[i].c_str()
                                                                 : nullptr;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffect::GetScopeId(int i) const
{
  return i >= 0 && i < static_cast<int>(this->ScopeIds.size()) ? this->ScopeIds[i] : -1;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffect::GetNumberOfScopeObjects() const
{
  return static_cast<int>(this->ScopeNames.size() + this->ScopeIds.size());
}

//------------------------------------------------------------------------------
vtkMTimeType vtkIllustrativeEffect::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->TransferFunction)
  {
    t = std::max(t, this->TransferFunction->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
double vtkIllustrativeEffect::MapT(double t) const
{
  t = std::min(1.0, std::max(0.0, std::isfinite(t) ? t : 0.0));
  if (!this->Nodes.empty())
  {
    // Piecewise linear, clamped to the end values outside the nodes.
    const size_t n = this->Nodes.size() / 2;
    if (t <= this->Nodes[0])
    {
      return this->Nodes[1];
    }
    if (t >= this->Nodes[2 * (n - 1)])
    {
      return this->Nodes[2 * (n - 1) + 1];
    }
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1)
    {
      const size_t mid = (lo + hi) / 2;
      (this->Nodes[2 * mid] <= t ? lo : hi) = mid;
    }
    const double x0 = this->Nodes[2 * lo], y0 = this->Nodes[2 * lo + 1];
    const double x1 = this->Nodes[2 * hi], y1 = this->Nodes[2 * hi + 1];
    return x1 > x0 ? y0 + (t - x0) / (x1 - x0) * (y1 - y0) : y1;
  }
  if (!this->Table.empty())
  {
    const double s = t * (this->Table.size() - 1);
    const size_t i = std::min(this->Table.size() - 2, static_cast<size_t>(s));
    const double f = s - i;
    return this->Table[i] * (1 - f) + this->Table[i + 1] * f;
  }
  return t;
}

//------------------------------------------------------------------------------
bool vtkIllustrativeEffect::InScope(int objectId) const
{
  return !this->HasScope || this->ResolvedScope.count(objectId) > 0;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffect::Prepare(vtkPolyData* lines, vtkDataObject* surfaces,
  vtkIllustrationObjectHierarchy* hierarchy, vtkIllustrationView* view,
  vtkMultiProcessController* controller)
{
  std::set<const vtkIllustrativeEffect*> prepared;
  PrepareContext context{ lines, surfaces, nullptr, hierarchy, view, 0, &prepared,
    vtkIllustration::Distributed(controller) };
  return this->PrepareInScope(context);
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffect::PrepareInScope(const PrepareContext& parent)
{
  this->LastError.clear();
  // (ParaView sets an unnamed effect's name to "": the class names it then.)
  const std::string who =
    this->Name && *this->Name ? std::string(this->Name) : std::string(this->GetClassName());
  // An effect keeps what Prepare resolves (its scope, its ranges): it can have one
  // place in a hierarchy only.
  if (parent.Prepared && !parent.Prepared->insert(this).second)
  {
    this->LastError = who +
      ": the effect appears twice in the effect hierarchy (use a second effect with the "
      "same settings in the second place)";
    return 0;
  }
  const std::string invalid = this->CheckParameters();
  if (!invalid.empty())
  {
    this->LastError = who + ": " + invalid;
    return 0;
  }

  // f_P: keep the nodes of a piecewise-linear function exactly, sample anything else.
  this->Nodes.clear();
  this->Table.clear();
  if (vtkPiecewiseFunction* f = this->TransferFunction)
  {
    const int n = f->GetSize();
    bool linear = n > 0;
    std::vector<double> nodes;
    for (int i = 0; i < n; ++i)
    {
      double v[4];
      f->GetNodeValue(i, v);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      {
        this->LastError = who + ": transfer function has a non-finite node";
        return 0;
      }
      linear &= std::fabs(v[2] - 0.5) < 1e-12 && std::fabs(v[3]) < 1e-12;
      nodes.push_back(v[0]);
      nodes.push_back(v[1]);
    }
    if (linear)
    {
      this->Nodes = nodes;
    }
    else if (n > 0)
    {
      this->Table.resize(4097);
      f->GetTable(0.0, 1.0, static_cast<int>(this->Table.size()), this->Table.data());
    }
  }

  // Scope: own names and ids, intersected with the parent's.
  this->ResolvedScope.clear();
  this->HasScope = !this->ScopeNames.empty() || !this->ScopeIds.empty();
  if (this->HasScope)
  {
    vtkStringArray* names = nullptr;
    if (parent.Lines)
    {
      names = vtkStringArray::SafeDownCast(
        parent.Lines->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray));
    }
    for (const std::string& name : this->ScopeNames)
    {
      bool found = false;
      for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
      {
        const std::string object = names->GetValue(i);
        if (object == name ||
          (parent.Hierarchy && parent.Hierarchy->IsWithin(object.c_str(), name.c_str())))
        {
          this->ResolvedScope.insert(static_cast<int>(i));
          found = true;
        }
      }
      // A group of the hierarchy with no object below it is an empty scope, not an error.
      found |= parent.Hierarchy && parent.Hierarchy->HasNode(name.c_str());
      if (!found)
      {
        this->LastError =
          who + ": scope names object '" + name + "', which the scene does not have";
        return 0;
      }
    }
    this->ResolvedScope.insert(this->ScopeIds.begin(), this->ScopeIds.end());
  }
  if (parent.Scope)
  {
    if (this->HasScope)
    {
      std::set<int> both;
      for (int id : this->ResolvedScope)
      {
        if (parent.Scope->count(id))
        {
          both.insert(id);
        }
      }
      this->ResolvedScope.swap(both);
    }
    else
    {
      this->ResolvedScope = *parent.Scope;
    }
    this->HasScope = true;
  }
  PrepareContext context{ parent.Lines, parent.Surfaces,
    this->HasScope ? &this->ResolvedScope : nullptr, parent.Hierarchy, parent.View, parent.Depth,
    parent.Prepared, parent.Controller };
  if (!this->PrepareEffect(context))
  {
    if (this->LastError.empty())
    {
      this->LastError = who + ": cannot be evaluated";
    }
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffect::PrepareEffect(const PrepareContext&)
{
  return 1;
}

//------------------------------------------------------------------------------
bool vtkIllustrativeEffect::ProjectedRange(const PrepareContext& context, const double origin[3],
  const double dir[3], double& lo, double& hi) const
{
  lo = HUGE_VAL;
  hi = -HUGE_VAL;
  auto project = [&](const double x[3])
  {
    const double d =
      (x[0] - origin[0]) * dir[0] + (x[1] - origin[1]) * dir[1] + (x[2] - origin[2]) * dir[2];
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  };
  // Surface points are in their object's own coordinates: the hierarchy places them.
  vtkStringArray* objectNames = nullptr;
  std::map<int, std::array<double, 16>> transforms;
  auto transformed = [&](int object, double x[3])
  {
    if (!context.Hierarchy || !context.Hierarchy->HasTransforms() || !objectNames)
    {
      return;
    }
    auto it = transforms.find(object);
    if (it == transforms.end())
    {
      std::array<double, 16> m;
      const bool moves = object >= 0 && object < objectNames->GetNumberOfValues() &&
        context.Hierarchy->GetWorldTransform(objectNames->GetValue(object).c_str(), m.data());
      if (!moves)
      {
        m[0] = HUGE_VAL; // marks "not moved"
      }
      it = transforms.emplace(object, m).first;
    }
    const double* m = it->second.data();
    if (m[0] == HUGE_VAL)
    {
      return;
    }
    const double p[3] = { x[0], x[1], x[2] };
    for (int r = 0; r < 3; ++r)
    {
      x[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
    }
  };
  auto scan = [&](vtkPolyData* pd, bool cellObjects)
  {
    if (!pd || !pd->GetPoints())
    {
      return;
    }
    objectNames = cellObjects ? vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(
                                  vtkIllustration::ObjectNamesArray))
                              : nullptr;
    vtkDataArray* objects = cellObjects
      ? pd->GetCellData()->GetArray(vtkIllustration::ObjectIdArray)
      : pd->GetPointData()->GetArray(vtkIllustration::ObjectIdArray);
    if ((!context.Scope || !objects) &&
      (!cellObjects || !objects || !context.Hierarchy || !context.Hierarchy->HasTransforms()))
    {
      for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
      {
        double x[3];
        pd->GetPoint(i, x);
        project(x);
      }
      return;
    }
    if (!cellObjects)
    {
      for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
      {
        if (context.Scope->count(static_cast<int>(objects->GetComponent(i, 0))))
        {
          double x[3];
          pd->GetPoint(i, x);
          project(x);
        }
      }
      return;
    }
    vtkIdType cellId = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
    auto iter = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellId)
    {
      const int object = static_cast<int>(objects->GetComponent(cellId, 0));
      if (context.Scope && !context.Scope->count(object))
      {
        continue;
      }
      vtkIdType n;
      const vtkIdType* ids;
      iter->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        double x[3];
        pd->GetPoint(ids[k], x);
        transformed(object, x);
        project(x);
      }
    }
  };
  if (auto* pd = vtkPolyData::SafeDownCast(context.Surfaces))
  {
    scan(pd, true);
  }
  else if (auto* cds = vtkCompositeDataSet::SafeDownCast(context.Surfaces))
  {
    auto it = vtk::TakeSmartPointer(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      scan(vtkPolyData::SafeDownCast(it->GetCurrentDataObject()), true);
    }
  }
  // A distributed run: the range over every process's piece.
  auto reduce = [&]()
  {
    if (context.Controller)
    {
      const double mine[2] = { lo, -hi };
      double all[2];
      context.Controller->AllReduce(mine, all, 2, vtkCommunicator::MIN_OP);
      lo = all[0];
      hi = -all[1];
    }
  };
  reduce();
  if (!(hi >= lo))
  {
    scan(context.Lines, false);
    reduce();
  }
  return hi >= lo;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::GetDrivenAttributes(std::set<std::string>& attributes) const
{
  attributes.insert(this->Attributes.begin(), this->Attributes.end());
}

//------------------------------------------------------------------------------
bool vtkIllustrativeEffect::Evaluate(const std::string& attribute, int objectId, const double x[3],
  const double n[3], double& value) const
{
  if (!this->InScope(objectId) ||
    std::find(this->Attributes.begin(), this->Attributes.end(), attribute) ==
      this->Attributes.end())
  {
    return false;
  }
  value = this->Weight * this->MapT(this->ComputeT(x, n));
  return true;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Name: " << (this->Name ? this->Name : "(none)") << "\n";
  os << indent << "Attributes:";
  for (const auto& a : this->Attributes)
  {
    os << " " << a;
  }
  os << "\n";
  os << indent << "Weight: " << this->Weight << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction << "\n";
  os << indent << "Scope:";
  for (const auto& n : this->ScopeNames)
  {
    os << " '" << n << "'";
  }
  for (int id : this->ScopeIds)
  {
    os << " " << id;
  }
  os << (this->GetNumberOfScopeObjects() ? "" : " (every object)") << "\n";
}
