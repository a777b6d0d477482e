// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrativeEffectGroup.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkIllustrativeEffectGroup);

//------------------------------------------------------------------------------
const char* vtkIllustrativeEffectGroup::GetBlendFunctionName(int blend)
{
  switch (blend)
  {
    case MAX:
      return "max";
    case MIN:
      return "min";
    case SUM:
      return "sum";
    case MULTIPLY:
      return "multiply";
    case AVERAGE:
      return "average";
    case WEIGHTED_AVERAGE:
      return "weighted_average";
    case REPLACE:
      return "replace";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectGroup::GetParameters(vtkIllustration::ParameterTable& table)
{
  this->Superclass::GetParameters(table);
  table.push_back(vtkIllustrationChoiceParameter(vtkIllustrativeEffectGroup, "blend", BlendFunction,
    "max", "min", "sum", "multiply", "average", "weighted_average", "replace"));
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffectGroup::AddEffect(vtkIllustrativeEffect* effect)
{
  if (!effect)
  {
    return 0;
  }
  auto* group = vtkIllustrativeEffectGroup::SafeDownCast(effect);
  if (effect == this || (group && group->Contains(this)))
  {
    vtkErrorMacro(<< "Adding " << (effect->GetName() ? effect->GetName() : effect->GetClassName())
                  << " to this group would make the effect hierarchy a cycle.");
    return 0;
  }
  this->Effects.emplace_back(effect);
  this->Modified();
  return 1;
}

//------------------------------------------------------------------------------
bool vtkIllustrativeEffectGroup::Contains(vtkIllustrativeEffect* effect) const
{
  // Depth-first over the groups below; a cycle cannot exist (AddEffect refuses one),
  // but the walk is bounded all the same.
  std::vector<const vtkIllustrativeEffectGroup*> stack{ this };
  size_t visited = 0;
  while (!stack.empty() && visited++ < 1000000)
  {
    const vtkIllustrativeEffectGroup* g = stack.back();
    stack.pop_back();
    if (g == effect)
    {
      return true;
    }
    for (const auto& child : g->Effects)
    {
      if (child == effect)
      {
        return true;
      }
      if (auto* sub = vtkIllustrativeEffectGroup::SafeDownCast(child))
      {
        stack.push_back(sub);
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectGroup::RemoveAllEffects()
{
  if (!this->Effects.empty())
  {
    this->Effects.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkIllustrativeEffect* vtkIllustrativeEffectGroup::GetEffect(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Effects.size()) ? this->Effects[i].Get() : nullptr;
}

//------------------------------------------------------------------------------
double vtkIllustrativeEffectGroup::ComputeT(const double*, const double*) const
{
  return 0.0;
}

//------------------------------------------------------------------------------
bool vtkIllustrativeEffectGroup::IsThreadSafe() const
{
  for (const auto& e : this->Effects)
  {
    if (!e->IsThreadSafe())
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkIllustrativeEffectGroup::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& e : this->Effects)
  {
    t = std::max(t, e->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkIllustrativeEffectGroup::PrepareEffect(const PrepareContext& parent)
{
  if (parent.Depth >= GetMaximumDepth())
  {
    this->LastError =
      "the effect hierarchy is nested deeper than " + std::to_string(GetMaximumDepth()) + " levels";
    return 0;
  }
  PrepareContext context = parent;
  ++context.Depth;
  for (const auto& e : this->Effects)
  {
    if (!e->PrepareInScope(context))
    {
      this->LastError = e->GetLastError();
      return 0;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectGroup::GetDrivenAttributes(std::set<std::string>& attributes) const
{
  for (const auto& e : this->Effects)
  {
    e->GetDrivenAttributes(attributes);
  }
}

//------------------------------------------------------------------------------
bool vtkIllustrativeEffectGroup::Evaluate(const std::string& attribute, int objectId,
  const double x[3], const double n[3], double& value) const
{
  if (!this->InScope(objectId))
  {
    return false;
  }
  int count = 0;
  double acc = 0.0, weights = 0.0;
  for (const auto& e : this->Effects)
  {
    double v;
    if (this->BlendFunction == WEIGHTED_AVERAGE)
    {
      // The child's weight weighs, it does not scale.
      const double w = e->GetWeight();
      if (!e->Evaluate(attribute, objectId, x, n, v))
      {
        continue;
      }
      const double unweighted = w > 0 ? v / w : 0.0;
      acc += w * unweighted;
      weights += w;
      ++count;
      continue;
    }
    if (!e->Evaluate(attribute, objectId, x, n, v))
    {
      continue;
    }
    if (count == 0)
    {
      acc = v;
    }
    else
    {
      switch (this->BlendFunction)
      {
        case MAX:
          acc = std::max(acc, v);
          break;
        case MIN:
          acc = std::min(acc, v);
          break;
        case SUM:
        case AVERAGE:
          acc += v;
          break;
        case MULTIPLY:
          acc *= v;
          break;
        case REPLACE:
          acc = v;
          break;
        default:
          break;
      }
    }
    ++count;
  }
  if (count == 0)
  {
    return false;
  }
  if (this->BlendFunction == SUM)
  {
    acc = std::min(1.0, std::max(0.0, acc));
  }
  else if (this->BlendFunction == AVERAGE)
  {
    acc /= count;
  }
  else if (this->BlendFunction == WEIGHTED_AVERAGE)
  {
    if (!(weights > 0))
    {
      return false;
    }
    acc /= weights;
  }
  value = this->Weight * this->MapT(acc);
  return true;
}

//------------------------------------------------------------------------------
void vtkIllustrativeEffectGroup::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlendFunction: " << GetBlendFunctionName(this->BlendFunction) << "\n";
  os << indent << "Effects: " << this->Effects.size() << "\n";
  for (const auto& e : this->Effects)
  {
    e->PrintSelf(os, indent.GetNextIndent());
  }
}
