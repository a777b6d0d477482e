// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationSceneFormat.h"

#include "vtkIllustrationAnimation.h"
#include "vtkKeyframeTrack.h"

#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffect.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkImplicitFunctionEffect.h"
#include "vtkLineStyle.h"

#include "vtkBox.h"
#include "vtkCamera.h"
#include "vtkCylinder.h"
#include "vtkImplicitBoolean.h"
#include "vtkImplicitFunctionCollection.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkSphere.h"

#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace vtkIllustrationSceneFormat
{
namespace
{
std::string Index(const std::string& path, size_t i)
{
  return path + "[" + std::to_string(i) + "]";
}

double Number(const json& j, const std::string& path)
{
  if (!j.is_number())
  {
    throw Failure(path, "must be a number");
  }
  const double v = j.get<double>();
  if (!std::isfinite(v))
  {
    throw Failure(path, "must be finite");
  }
  return v;
}

void Vector(const json& j, const std::string& path, double* out, size_t n)
{
  if (!j.is_array() || j.size() != n)
  {
    throw Failure(path, "must be an array of " + std::to_string(n) + " numbers");
  }
  for (size_t i = 0; i < n; ++i)
  {
    out[i] = Number(j[i], Index(path, i));
  }
}

// The value of one parameter in JSON.
void ReadValue(
  const json& j, const std::string& path, const vtkIllustration::Parameter& p, double* v)
{
  using P = vtkIllustration::Parameter;
  switch (p.Kind)
  {
    case P::BOOLEAN:
      if (!j.is_boolean())
      {
        throw Failure(path, "must be true or false");
      }
      v[0] = j.get<bool>() ? 1.0 : 0.0;
      return;
    case P::CHOICE:
    {
      const std::string name = String(j, path);
      const int i = p.ChoiceIndex(name);
      if (i < 0)
      {
        throw Failure(path, "unknown value " + Quote(name) + " (use " + p.ChoiceList() + ")");
      }
      v[0] = i;
      return;
    }
    case P::VECTOR:
      Vector(j, path, v, static_cast<size_t>(p.Size));
      return;
    default:
      v[0] = Number(j, path);
  }
}

ordered_json WriteValue(const vtkIllustration::Parameter& p, const double* v)
{
  using P = vtkIllustration::Parameter;
  switch (p.Kind)
  {
    case P::BOOLEAN:
      return ordered_json(v[0] != 0.0);
    case P::CHOICE:
    {
      const size_t i = static_cast<size_t>(v[0]);
      return ordered_json(i < p.Choices.size() ? p.Choices[i] : std::string());
    }
    case P::VECTOR:
    {
      ordered_json a = ordered_json::array();
      for (int i = 0; i < p.Size; ++i)
      {
        a.push_back(p.Integral ? ordered_json(static_cast<long long>(v[i])) : ordered_json(v[i]));
      }
      return a;
    }
    default:
      return p.Integral ? ordered_json(static_cast<long long>(v[0])) : ordered_json(v[0]);
  }
}

std::vector<std::string> Segments(const std::string& key)
{
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.'))
  {
    parts.push_back(part);
  }
  return parts;
}

void CheckDepth(int depth, const std::string& path)
{
  if (depth > MaximumDepth)
  {
    throw Failure(path, "nested deeper than " + std::to_string(MaximumDepth) + " levels");
  }
}
}

//------------------------------------------------------------------------------
std::string Quote(const std::string& text)
{
  return "'" + (text.size() > 200 ? text.substr(0, 200) + "..." : text) + "'";
}

//------------------------------------------------------------------------------
json ReadFile(const std::string& path)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    throw Failure("", "cannot open the file");
  }
  if (!S_ISREG(st.st_mode))
  {
    throw Failure("", "not a regular file");
  }
  if (st.st_size > (256ll << 20))
  {
    throw Failure("", "the file is larger than 256 MB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Failure("", "cannot open the file");
  }
  std::stringstream text;
  text << in.rdbuf();
  try
  {
    return json::parse(text.str());
  }
  catch (const std::exception& e)
  {
    std::string what = e.what();
    throw Failure(
      "", "malformed JSON: " + (what.size() > 200 ? what.substr(0, 200) + "..." : what));
  }
}

//------------------------------------------------------------------------------
void Keys(const json& j, const std::string& path, const std::set<std::string>& allowed)
{
  if (!j.is_object())
  {
    throw Failure(path, "must be an object");
  }
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    if (!allowed.count(it.key()))
    {
      throw Failure(
        path + "." + (it.key().size() > 200 ? it.key().substr(0, 200) + "..." : it.key()),
        "unknown key");
    }
  }
}

//------------------------------------------------------------------------------
std::string String(const json& j, const std::string& path)
{
  if (!j.is_string())
  {
    throw Failure(path, "must be a string");
  }
  return j.get<std::string>();
}

//------------------------------------------------------------------------------
void ReadTable(const json& j, const std::string& path, const vtkIllustration::ParameterTable& table,
  vtkObject* target, const std::string& node, const std::set<std::string>& structural)
{
  // The keys known at each level: the first segments at the top, the next ones below.
  std::map<std::string, std::set<std::string>> nested;
  std::set<std::string> allowed = structural;
  for (const auto& p : table)
  {
    const std::vector<std::string> seg = Segments(p.Key);
    allowed.insert(seg[0]);
    for (size_t i = 1; i < seg.size(); ++i)
    {
      std::string prefix = seg[0];
      for (size_t k = 1; k < i; ++k)
      {
        prefix += "." + seg[k];
      }
      nested[prefix].insert(seg[i]);
    }
  }
  Keys(j, path, allowed);
  for (const auto& kv : nested)
  {
    const json* sub = &j;
    for (const std::string& s : Segments(kv.first))
    {
      sub = sub && sub->is_object() && sub->contains(s) ? &(*sub)[s] : nullptr;
    }
    if (sub)
    {
      Keys(*sub, path + "." + kv.first, kv.second);
    }
  }
  std::vector<double> v;
  for (const auto& p : table)
  {
    const json* value = &j;
    for (const std::string& s : Segments(p.Key))
    {
      value = value && value->is_object() && value->contains(s) ? &(*value)[s] : nullptr;
    }
    const std::string where = path + "." + p.Key;
    if (!value)
    {
      if (p.Required)
      {
        throw Failure(where, "missing");
      }
      continue;
    }
    v.assign(static_cast<size_t>(p.Size), 0.0);
    ReadValue(*value, where, p, v.data());
    const std::string why = p.Check(v.data());
    if (!why.empty())
    {
      throw Failure(where, why);
    }
    p.Set(target, node, v.data());
  }
}

//------------------------------------------------------------------------------
void WriteTable(ordered_json& j, const std::string& path,
  const vtkIllustration::ParameterTable& table, vtkObject* target, const std::string& node)
{
  std::vector<double> v;
  for (const auto& p : table)
  {
    if (p.IsSet && !p.IsSet(target, node))
    {
      continue;
    }
    v.assign(static_cast<size_t>(p.Size), 0.0);
    p.Get(target, node, v.data());
    for (double x : v)
    {
      if (!std::isfinite(x))
      {
        throw Failure(path + "." + p.Key, "cannot be stored: not a finite number");
      }
    }
    const std::string why = p.Check(v.data());
    if (!why.empty())
    {
      throw Failure(path + "." + p.Key, "cannot be stored: " + why);
    }
    ordered_json* level = &j;
    const std::vector<std::string> seg = Segments(p.Key);
    for (size_t i = 0; i + 1 < seg.size(); ++i)
    {
      level = &(*level)[seg[i]];
    }
    (*level)[seg.back()] = WriteValue(p, v.data());
  }
}

//------------------------------------------------------------------------------
void ReadCamera(const json& j, const std::string& path, vtkCamera* camera)
{
  vtkIllustration::ParameterTable table;
  vtkIllustrationView::GetCameraParameters(table);
  ReadTable(j, path, table, camera, "", {});
  const std::string why = vtkIllustrationView::ValidateCamera(camera);
  if (!why.empty())
  {
    throw Failure(path, "degenerate camera: " + why);
  }
}

//------------------------------------------------------------------------------
ordered_json WriteCamera(vtkCamera* camera, const std::string& path)
{
  const std::string why = vtkIllustrationView::ValidateCamera(camera);
  if (!why.empty())
  {
    throw Failure(path, "cannot be stored: " + why);
  }
  vtkIllustration::ParameterTable table;
  vtkIllustrationView::GetCameraParameters(table);
  ordered_json j = ordered_json::object();
  WriteTable(j, path, table, camera, "");
  return j;
}

//------------------------------------------------------------------------------
namespace
{
// f_P: nodes [t, value] (or [t, value, midpoint, sharpness], vtkPiecewiseFunction's
// shape of the segment after the node, both in [0, 1]), t in [0, 1] and increasing.
vtkSmartPointer<vtkPiecewiseFunction> ReadTransferFunction(const json& j, const std::string& path)
{
  if (!j.is_array() || j.empty())
  {
    throw Failure(path, "must be a non-empty array of [t, value] pairs");
  }
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AllowDuplicateScalarsOff();
  double last = -HUGE_VAL;
  for (size_t i = 0; i < j.size(); ++i)
  {
    const std::string at = Index(path, i);
    double node[4] = { 0, 0, 0.5, 0 };
    Vector(j[i], at, node, j[i].is_array() && j[i].size() == 4 ? 4 : 2);
    const std::string why = vtkIllustrativeEffect::CheckTransferNode(node[0], last);
    if (!why.empty())
    {
      throw Failure(at + "[0]", why);
    }
    for (int k = 2; k < 4; ++k)
    {
      if (!(node[k] >= 0 && node[k] <= 1))
      {
        throw Failure(at + "[" + std::to_string(k) + "]",
          std::string(k == 2 ? "midpoint" : "sharpness") + " must lie in [0, 1]");
      }
    }
    last = node[0];
    f->AddPoint(node[0], node[1], node[2], node[3]);
  }
  return f;
}

// A node of a transfer function: [t, value], with midpoint and sharpness when they are
// not the defaults (0.5, 0).
ordered_json TransferNode(double t, const ordered_json& value, double midpoint, double sharpness)
{
  ordered_json node = { t, value };
  if (midpoint != 0.5 || sharpness != 0.0)
  {
    node.push_back(midpoint);
    node.push_back(sharpness);
  }
  return node;
}

// The keys every effect has besides its parameters.
const std::set<std::string> EffectKeys = { "type", "name", "attribute", "fP", "scope" };
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkIllustrativeEffect> ReadEffect(const json& j, const std::string& path, int depth)
{
  CheckDepth(depth, path);
  if (!j.is_object())
  {
    throw Failure(path, "must be an object");
  }
  if (!j.contains("type"))
  {
    throw Failure(path + ".type", "missing");
  }
  const std::string type = String(j["type"], path + ".type");
  auto effect = vtk::TakeSmartPointer(vtkIllustrativeEffect::NewEffect(type.c_str()));
  if (!effect)
  {
    throw Failure(path + ".type",
      "unknown effect type " + Quote(type) + " (use " +
        vtkIllustrativeEffect::GetEffectTypeNames() + ")");
  }
  auto* group = vtkIllustrativeEffectGroup::SafeDownCast(effect);
  auto* implicit = vtkImplicitFunctionEffect::SafeDownCast(effect);
  std::set<std::string> structural = EffectKeys;
  if (group)
  {
    structural.insert("children");
  }
  if (implicit)
  {
    structural.insert("function");
  }
  vtkIllustration::ParameterTable table;
  effect->GetParameters(table);
  ReadTable(j, path, table, effect, "", structural);

  effect->SetName(j.contains("name") ? String(j["name"], path + ".name").c_str() : path.c_str());
  if (j.contains("attribute"))
  {
    // One attribute, or several driven by the same influence.
    const json& a = j["attribute"];
    std::vector<std::string> names;
    if (a.is_array())
    {
      for (size_t i = 0; i < a.size(); ++i)
      {
        names.push_back(String(a[i], Index(path + ".attribute", i)));
      }
    }
    else
    {
      names.push_back(String(a, path + ".attribute"));
    }
    if (names.empty())
    {
      throw Failure(path + ".attribute", "must name at least one attribute");
    }
    effect->SetAttribute(nullptr);
    for (const std::string& n : names)
    {
      if (n.empty())
      {
        throw Failure(path + ".attribute", "must not be empty");
      }
      effect->AddAttribute(n.c_str());
    }
  }
  if (j.contains("fP"))
  {
    effect->SetTransferFunction(ReadTransferFunction(j["fP"], path + ".fP"));
  }
  if (j.contains("scope"))
  {
    const json& s = j["scope"];
    if (!s.is_array())
    {
      throw Failure(path + ".scope", "must be an array of object names or ids");
    }
    for (size_t i = 0; i < s.size(); ++i)
    {
      if (s[i].is_string())
      {
        effect->AddScopeObject(s[i].get<std::string>().c_str());
      }
      else if (s[i].is_number_integer() && s[i].get<long long>() >= 0 &&
        s[i].get<long long>() <= INT32_MAX)
      {
        effect->AddScopeObjectId(static_cast<int>(s[i].get<long long>()));
      }
      else
      {
        throw Failure(Index(path + ".scope", i), "must be an object name or a non-negative id");
      }
    }
  }
  if (group)
  {
    if (!j.contains("children") || !j["children"].is_array())
    {
      throw Failure(path + ".children", "must be an array of effects");
    }
    for (size_t i = 0; i < j["children"].size(); ++i)
    {
      const std::string p = Index(path + ".children", i);
      group->AddEffect(ReadEffect(j["children"][i], p, depth + 1));
    }
  }
  if (implicit)
  {
    if (!j.contains("function"))
    {
      throw Failure(path + ".function", "missing");
    }
    implicit->SetFunction(ReadImplicit(j["function"], path + ".function", depth + 1));
  }
  return effect;
}

//------------------------------------------------------------------------------
ordered_json WriteEffect(vtkIllustrativeEffect* effect, const std::string& path, int depth)
{
  if (depth > MaximumDepth)
  {
    throw Failure(path, "nested deeper than " + std::to_string(MaximumDepth) + " levels");
  }
  auto* group = vtkIllustrativeEffectGroup::SafeDownCast(effect);
  if (!group && effect->GetNumberOfAttributes() == 0)
  {
    throw Failure(path + ".attribute", "cannot be stored: the effect drives no attribute");
  }
  ordered_json j = ordered_json::object();
  j["type"] = effect->GetEffectTypeName();
  if (effect->GetName())
  {
    j["name"] = effect->GetName();
  }
  if (effect->GetNumberOfAttributes() == 1)
  {
    j["attribute"] = effect->GetAttributeName(0);
  }
  else if (effect->GetNumberOfAttributes() > 1)
  {
    ordered_json a = ordered_json::array();
    for (int i = 0; i < effect->GetNumberOfAttributes(); ++i)
    {
      a.push_back(effect->GetAttributeName(i));
    }
    j["attribute"] = a;
  }
  vtkIllustration::ParameterTable table;
  effect->GetParameters(table);
  WriteTable(j, path, table, effect, "");
  if (vtkPiecewiseFunction* f = effect->GetTransferFunction())
  {
    ordered_json fp = ordered_json::array();
    double last = -HUGE_VAL;
    for (int i = 0; i < f->GetSize(); ++i)
    {
      double node[4];
      f->GetNodeValue(i, node);
      const std::string at = Index(path + ".fP", static_cast<size_t>(i));
      std::string why = vtkIllustrativeEffect::CheckTransferNode(node[0], last);
      if (why.empty() && !std::isfinite(node[1]))
      {
        why = "the value is not a finite number";
      }
      if (!why.empty())
      {
        throw Failure(at, "cannot be stored: " + why);
      }
      last = node[0];
      fp.push_back(TransferNode(node[0], node[1], node[2], node[3]));
    }
    if (!fp.empty())
    {
      j["fP"] = fp;
    }
  }
  if (effect->GetNumberOfScopeObjects() > 0)
  {
    ordered_json scope = ordered_json::array();
    for (int i = 0; i < effect->GetNumberOfScopeNames(); ++i)
    {
      scope.push_back(effect->GetScopeName(i));
    }
    for (int i = 0; i < effect->GetNumberOfScopeIds(); ++i)
    {
      scope.push_back(effect->GetScopeId(i));
    }
    j["scope"] = scope;
  }
  if (group)
  {
    ordered_json children = ordered_json::array();
    for (int i = 0; i < group->GetNumberOfEffects(); ++i)
    {
      children.push_back(WriteEffect(
        group->GetEffect(i), Index(path + ".children", static_cast<size_t>(i)), depth + 1));
    }
    j["children"] = children;
  }
  if (auto* implicit = vtkImplicitFunctionEffect::SafeDownCast(effect))
  {
    if (!implicit->GetFunction())
    {
      throw Failure(path + ".function", "cannot be stored: the effect has no function");
    }
    j["function"] = WriteImplicit(implicit->GetFunction(), path + ".function", depth + 1);
  }
  return j;
}

//------------------------------------------------------------------------------
namespace
{
// The parameters of VTK's implicit functions in scene documents (our rules for them).
vtkIllustration::ParameterTable ImplicitTable(vtkImplicitFunction* f)
{
  using vtkIllustration::Parameter;
  vtkIllustration::ParameterTable t;
  auto nonZero = [](const double* v) { return vtkIllustration::NonZeroVector(v, 3); };
  if (vtkPlane::SafeDownCast(f))
  {
    t.push_back(vtkIllustrationVectorParameter(vtkPlane, "origin", 3, Origin));
    Parameter normal = vtkIllustrationVectorParameter(vtkPlane, "normal", 3, Normal).Also(nonZero);
    normal.Set = [](vtkObject* o, const std::string&, const double* v)
    {
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      static_cast<vtkPlane*>(o)->SetNormal(v[0] / l, v[1] / l, v[2] / l);
    };
    t.push_back(normal);
  }
  else if (vtkSphere::SafeDownCast(f))
  {
    t.push_back(vtkIllustrationVectorParameter(vtkSphere, "center", 3, Center));
    t.push_back(vtkIllustrationNumberParameter(vtkSphere, "radius", Radius).Greater(0));
  }
  else if (vtkCylinder::SafeDownCast(f))
  {
    t.push_back(vtkIllustrationVectorParameter(vtkCylinder, "center", 3, Center));
    Parameter axis = vtkIllustrationVectorParameter(vtkCylinder, "center", 3, Center).Also(nonZero);
    axis.Key = "axis";
    axis.Get = [](vtkObject* o, const std::string&, double* v)
    { static_cast<vtkCylinder*>(o)->GetAxis(v); };
    axis.Set = [](vtkObject* o, const std::string&, const double* v)
    { static_cast<vtkCylinder*>(o)->SetAxis(v[0], v[1], v[2]); };
    t.push_back(axis);
    t.push_back(vtkIllustrationNumberParameter(vtkCylinder, "radius", Radius).Greater(0));
  }
  else if (vtkBox::SafeDownCast(f))
  {
    t.push_back(Parameter::Vector(
      "bounds", 6,
      [](vtkObject* o, const std::string&, double* v) { static_cast<vtkBox*>(o)->GetBounds(v); },
      [](vtkObject* o, const std::string&, const double* v) {
        static_cast<vtkBox*>(o)->SetBounds(v);
      }).MustGive());
  }
  return t;
}

const char* const BooleanTypes[] = { "union", "intersection", "difference" };
const int BooleanOperations[] = { vtkImplicitBoolean::VTK_UNION,
  vtkImplicitBoolean::VTK_INTERSECTION, vtkImplicitBoolean::VTK_DIFFERENCE };
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImplicitFunction> ReadImplicit(const json& j, const std::string& path, int depth)
{
  CheckDepth(depth, path);
  if (!j.is_object() || !j.contains("type"))
  {
    throw Failure(path, "must be an object with a \"type\"");
  }
  const std::string type = String(j["type"], path + ".type");
  vtkSmartPointer<vtkImplicitFunction> f;
  if (type == "plane")
  {
    auto p = vtkSmartPointer<vtkPlane>::New();
    p->SetNormal(0, 0, 1);
    f = p;
  }
  else if (type == "sphere")
  {
    f = vtkSmartPointer<vtkSphere>::New();
  }
  else if (type == "cylinder")
  {
    auto c = vtkSmartPointer<vtkCylinder>::New();
    c->SetAxis(0, 1, 0);
    f = c;
  }
  else if (type == "box")
  {
    f = vtkSmartPointer<vtkBox>::New();
  }
  for (int b = 0; b < 3; ++b)
  {
    if (type != BooleanTypes[b])
    {
      continue;
    }
    Keys(j, path, { "type", "functions" });
    if (!j.contains("functions") || !j["functions"].is_array() || j["functions"].empty())
    {
      throw Failure(path + ".functions", "must be a non-empty array of functions");
    }
    auto boolean = vtkSmartPointer<vtkImplicitBoolean>::New();
    boolean->SetOperationType(BooleanOperations[b]);
    for (size_t i = 0; i < j["functions"].size(); ++i)
    {
      boolean->AddFunction(
        ReadImplicit(j["functions"][i], Index(path + ".functions", i), depth + 1));
    }
    return boolean;
  }
  if (!f)
  {
    throw Failure(path + ".type",
      "unknown function type " + Quote(type) +
        " (use plane, sphere, cylinder, box, union, intersection, difference)");
  }
  ReadTable(j, path, ImplicitTable(f), f, "", { "type" });
  return f;
}

//------------------------------------------------------------------------------
ordered_json WriteImplicit(vtkImplicitFunction* f, const std::string& path, int depth)
{
  if (depth > MaximumDepth)
  {
    throw Failure(path, "nested deeper than " + std::to_string(MaximumDepth) + " levels");
  }
  ordered_json j = ordered_json::object();
  if (f->GetTransform())
  {
    throw Failure(path,
      "cannot be stored: the function has a transform (apply it to the "
      "function's own parameters instead)");
  }
  if (auto* boolean = vtkImplicitBoolean::SafeDownCast(f))
  {
    for (int b = 0; b < 3; ++b)
    {
      if (boolean->GetOperationType() == BooleanOperations[b])
      {
        j["type"] = BooleanTypes[b];
      }
    }
    if (!j.contains("type"))
    {
      throw Failure(path, "cannot store this boolean operation of implicit functions");
    }
    ordered_json functions = ordered_json::array();
    vtkImplicitFunctionCollection* c = boolean->GetFunction();
    c->InitTraversal();
    while (vtkImplicitFunction* child = c->GetNextItem())
    {
      functions.push_back(
        WriteImplicit(child, Index(path + ".functions", functions.size()), depth + 1));
    }
    if (functions.empty())
    {
      throw Failure(path + ".functions", "cannot be stored: the boolean has no functions");
    }
    j["functions"] = functions;
    return j;
  }
  j["type"] = vtkPlane::SafeDownCast(f) ? "plane"
    : vtkSphere::SafeDownCast(f)        ? "sphere"
    : vtkCylinder::SafeDownCast(f)      ? "cylinder"
    : vtkBox::SafeDownCast(f)           ? "box"
                                        : "";
  if (j["type"] == "")
  {
    throw Failure(
      path, std::string("cannot store an implicit function of class ") + f->GetClassName());
  }
  WriteTable(j, path, ImplicitTable(f), f, "");
  return j;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkLineStyle> ReadStyle(const json& j, const std::string& path, int depth)
{
  CheckDepth(depth, path);
  if (j.is_string())
  {
    auto s = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle(j.get<std::string>().c_str()));
    if (!s)
    {
      throw Failure(path,
        "unknown style " + Quote(j.get<std::string>()) + " (use " + vtkLineStyle::GetNamedStyles() +
          ")");
    }
    return s;
  }
  vtkIllustration::ParameterTable table;
  vtkLineStyle::GetParameters(table);
  // "version" is allowed, as in scene files, for style files of their own.
  if (!j.is_object())
  {
    throw Failure(path, "must be a style name or an object");
  }
  vtkSmartPointer<vtkLineStyle> s;
  if (j.is_object() && j.contains("version") && Number(j["version"], path + ".version") != Version)
  {
    throw Failure(path + ".version", "unsupported version (this program reads version 1)");
  }
  if (j.is_object() && j.contains("morph"))
  {
    // {"from": STYLE, "to": STYLE, "weight": w}: paper 001's style morphing.
    const json& m = j["morph"];
    const std::string mp = path + ".morph";
    Keys(m, mp, { "from", "to", "weight" });
    if (!m.contains("from") || !m.contains("to") || !m.contains("weight"))
    {
      throw Failure(mp, "needs \"from\", \"to\" and \"weight\"");
    }
    auto from = ReadStyle(m["from"], mp + ".from", depth + 1);
    auto to = ReadStyle(m["to"], mp + ".to", depth + 1);
    const double w = Number(m["weight"], mp + ".weight");
    if (w < 0 || w > 1)
    {
      throw Failure(mp + ".weight", "out of range (must be at least 0 and at most 1)");
    }
    s = vtk::TakeSmartPointer(vtkLineStyle::Morph(from, to, w));
    if (!s)
    {
      throw Failure(mp, vtkLineStyle::GetLastMorphError());
    }
    if (j.contains("base"))
    {
      throw Failure(path + ".base", "a style is either a morph or built on a base, not both");
    }
  }
  else if (j.is_object() && j.contains("base"))
  {
    s = ReadStyle(j["base"], path + ".base", depth + 1);
  }
  else
  {
    s = vtkSmartPointer<vtkLineStyle>::New();
  }
  ReadTable(j, path, table, s, "", { "base", "morph", "control_vertices", "version" });
  if (j.contains("control_vertices"))
  {
    const json& cv = j["control_vertices"];
    if (!cv.is_array())
    {
      throw Failure(path + ".control_vertices", "must be an array of [s, v] pairs");
    }
    s->RemoveAllControlVertices();
    for (size_t i = 0; i < cv.size(); ++i)
    {
      const std::string p = Index(path + ".control_vertices", i);
      double sv[2];
      Vector(cv[i], p, sv, 2);
      if (sv[0] < 0 || sv[0] > 1)
      {
        throw Failure(p + "[0]", "s must lie in [0, 1]");
      }
      s->AddControlVertex(sv[0], sv[1]);
    }
  }
  return s;
}

//------------------------------------------------------------------------------
ordered_json WriteStyle(vtkLineStyle* style, const std::string& path)
{
  ordered_json j = ordered_json::object();
  vtkIllustration::ParameterTable table;
  vtkLineStyle::GetParameters(table);
  WriteTable(j, path, table, style, "");
  ordered_json cv = ordered_json::array();
  for (int i = 0; i < style->GetNumberOfControlVertices(); ++i)
  {
    double v[2];
    style->GetControlVertex(i, v);
    if (!(v[0] >= 0 && v[0] <= 1) || !std::isfinite(v[1]))
    {
      throw Failure(Index(path + ".control_vertices", static_cast<size_t>(i)),
        "cannot be stored: s must lie in [0, 1] and the value be finite");
    }
    cv.push_back({ v[0], v[1] });
  }
  j["control_vertices"] = cv;
  return j;
}
//------------------------------------------------------------------------------
void ReadAnimation(const json& j, const std::string& path, vtkIllustrationAnimation* animation)
{
  Keys(j, path, { "fps", "start", "end", "tracks" });
  double fps = 24, start = 0, end = -1;
  if (j.contains("fps"))
  {
    fps = Number(j["fps"], path + ".fps");
    if (!(fps > 0 && fps <= 1000))
    {
      throw Failure(path + ".fps", "out of range (must be greater than 0 and at most 1000)");
    }
  }
  if (j.contains("start"))
  {
    start = Number(j["start"], path + ".start");
  }
  if (j.contains("end"))
  {
    end = Number(j["end"], path + ".end");
    if (end < start)
    {
      throw Failure(path + ".end", "must not be before the start");
    }
  }
  const json empty = json::array();
  const json& tracks = j.contains("tracks") ? j["tracks"] : empty;
  if (!tracks.is_array())
  {
    throw Failure(path + ".tracks", "must be an array of tracks");
  }
  std::vector<vtkSmartPointer<vtkKeyframeTrack>> read;
  for (size_t i = 0; i < tracks.size(); ++i)
  {
    const std::string tp = Index(path + ".tracks", i);
    const json& t = tracks[i];
    Keys(t, tp, { "target", "interpolation", "keys" });
    if (!t.contains("target"))
    {
      throw Failure(tp + ".target", "missing");
    }
    const std::string target = String(t["target"], tp + ".target");
    auto track = vtkSmartPointer<vtkKeyframeTrack>::New();
    track->SetTarget(target.c_str());
    const bool rotation =
      target.size() > 9 && target.compare(target.size() - 9, 9, ".rotation") == 0;
    track->SetRotation(rotation);
    int interpolation = vtkKeyframeTrack::TCB;
    if (t.contains("interpolation"))
    {
      interpolation = vtkKeyframeTrack::GetInterpolationFromName(
        String(t["interpolation"], tp + ".interpolation").c_str());
      if (interpolation < 0)
      {
        throw Failure(tp + ".interpolation", "must be step, linear, tcb or hermite");
      }
    }
    if (!t.contains("keys") || !t["keys"].is_array() || t["keys"].empty())
    {
      throw Failure(tp + ".keys", "must be a non-empty array of keys");
    }
    const json& keys = t["keys"];
    int components = -1;
    double last = -HUGE_VAL;
    for (size_t k = 0; k < keys.size(); ++k)
    {
      const std::string kp = Index(tp + ".keys", k);
      const json& key = keys[k];
      Keys(key, kp,
        { "time", "value", "interpolation", "tension", "continuity", "bias", "in", "out" });
      if (!key.contains("time") || !key.contains("value"))
      {
        throw Failure(kp, "a key needs \"time\" and \"value\"");
      }
      const double time = Number(key["time"], kp + ".time");
      if (!(time > last))
      {
        throw Failure(kp + ".time", "keys must be in increasing order of time");
      }
      last = time;
      const json& value = key["value"];
      const int n = value.is_array() ? static_cast<int>(value.size()) : 1;
      if (components < 0)
      {
        components = n;
        if (n < 1 || n > 16 || (rotation && n != 4))
        {
          throw Failure(kp + ".value",
            rotation ? "a rotation is a quaternion [x, y, z, w]"
                     : "must be a number or 1 to 16 numbers");
        }
        if (!rotation)
        {
          track->SetNumberOfComponents(n);
        }
      }
      if (n != components)
      {
        throw Failure(kp + ".value",
          "must have " + std::to_string(components) + " component(s), as the track's first key");
      }
      std::vector<double> v(static_cast<size_t>(n));
      if (value.is_array())
      {
        Vector(value, kp + ".value", v.data(), static_cast<size_t>(n));
      }
      else
      {
        v[0] = Number(value, kp + ".value");
      }
      int mode = interpolation;
      if (key.contains("interpolation"))
      {
        mode = vtkKeyframeTrack::GetInterpolationFromName(
          String(key["interpolation"], kp + ".interpolation").c_str());
        if (mode < 0)
        {
          throw Failure(kp + ".interpolation", "must be step, linear, tcb or hermite");
        }
      }
      const int index = track->AddKey(time, v.data(), mode);
      if (index < 0)
      {
        throw Failure(kp + ".value", rotation ? "a rotation must not be zero" : "must be finite");
      }
      double tcb[3] = { 0, 0, 0 };
      const char* names[3] = { "tension", "continuity", "bias" };
      for (int c = 0; c < 3; ++c)
      {
        if (key.contains(names[c]))
        {
          tcb[c] = Number(key[names[c]], kp + "." + names[c]);
          if (!(tcb[c] >= -1 && tcb[c] <= 1))
          {
            throw Failure(kp + "." + names[c], "out of range (must be at least -1 and at most 1)");
          }
        }
      }
      track->SetKeyTCB(index, tcb[0], tcb[1], tcb[2]);
      if (key.contains("in") || key.contains("out"))
      {
        std::vector<double> in(static_cast<size_t>(n), 0.0), out(static_cast<size_t>(n), 0.0);
        if (key.contains("in"))
        {
          Vector(key["in"], kp + ".in", in.data(), static_cast<size_t>(n));
        }
        if (key.contains("out"))
        {
          Vector(key["out"], kp + ".out", out.data(), static_cast<size_t>(n));
        }
        track->SetKeyTangents(index, in.data(), out.data());
      }
    }
    read.push_back(track);
  }
  animation->RemoveAllTracks();
  for (const auto& t : read)
  {
    animation->AddTrack(t);
  }
  animation->SetFrameRate(fps);
  animation->SetStartTime(start);
  animation->SetEndTime(end);
}

//------------------------------------------------------------------------------
ordered_json WriteAnimation(vtkIllustrationAnimation* animation, const std::string& path)
{
  ordered_json j = ordered_json::object();
  j["fps"] = animation->GetFrameRate();
  j["start"] = animation->GetStartTime();
  if (animation->GetEndTime() >= animation->GetStartTime())
  {
    j["end"] = animation->GetEndTime();
  }
  ordered_json tracks = ordered_json::array();
  for (int i = 0; i < animation->GetNumberOfTracks(); ++i)
  {
    vtkKeyframeTrack* track = animation->GetTrack(i);
    const std::string tp = Index(path + ".tracks", static_cast<size_t>(i));
    if (!track->GetTarget() || track->GetNumberOfKeys() == 0)
    {
      throw Failure(tp, "cannot be stored: a track needs a target and keys");
    }
    ordered_json t = ordered_json::object();
    t["target"] = track->GetTarget();
    ordered_json keys = ordered_json::array();
    const int n = track->GetNumberOfComponents();
    std::vector<double> v(static_cast<size_t>(n)), in(v), out(v);
    for (int k = 0; k < track->GetNumberOfKeys(); ++k)
    {
      ordered_json key = ordered_json::object();
      key["time"] = track->GetKeyTime(k);
      track->GetKeyValue(k, v.data());
      if (n == 1)
      {
        key["value"] = v[0];
      }
      else
      {
        key["value"] = v;
      }
      const int mode = track->GetKeyInterpolation(k);
      key["interpolation"] = vtkKeyframeTrack::GetInterpolationName(mode);
      double tcb[3];
      track->GetKeyTCB(k, tcb);
      const char* names[3] = { "tension", "continuity", "bias" };
      for (int c = 0; c < 3; ++c)
      {
        if (tcb[c] != 0.0)
        {
          key[names[c]] = tcb[c];
        }
      }
      if (mode == vtkKeyframeTrack::HERMITE)
      {
        track->GetKeyTangents(k, in.data(), out.data());
        key["in"] = in;
        key["out"] = out;
      }
      keys.push_back(key);
    }
    t["keys"] = keys;
    tracks.push_back(t);
  }
  j["tracks"] = tracks;
  return j;
}
}
