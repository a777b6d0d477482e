// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationObjectHierarchy.h"

#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"

#include <cmath>
#include <iterator>
#include <set>

vtkStandardNewMacro(vtkIllustrationObjectHierarchy);

int vtkIllustrationObjectHierarchy::SetParent(const char* child, const char* parent)
{
  if (!child || !*child)
  {
    return 0;
  }
  const std::string c = child, p = parent ? parent : "";
  if (p.empty())
  {
    if (this->Parents.erase(c))
    {
      this->Modified();
    }
    return 1;
  }
  // Refuse a cycle: the new parent must not lie within the child.
  if (this->IsWithin(p.c_str(), c.c_str()))
  {
    vtkErrorMacro(<< "Making '" << p << "' the parent of '" << c << "' would make a cycle.");
    return 0;
  }
  auto it = this->Parents.find(c);
  if (it == this->Parents.end() || it->second != p)
  {
    this->Parents[c] = p;
    this->Modified();
  }
  return 1;
}

const char* vtkIllustrationObjectHierarchy::GetParent(const char* node) const
{
  auto it = this->Parents.find(node ? node : "");
  return it == this->Parents.end() ? nullptr : it->second.c_str();
}

template <typename Fn>
bool vtkIllustrationObjectHierarchy::WalkUp(const char* node, Fn&& fn) const
{
  if (!node)
  {
    return false;
  }
  std::string n = node;
  // Bounded by the number of links: SetParent refuses cycles, but a walk never hangs.
  for (size_t steps = 0; steps <= this->Parents.size(); ++steps)
  {
    if (fn(n))
    {
      return true;
    }
    auto it = this->Parents.find(n);
    if (it == this->Parents.end())
    {
      return false;
    }
    n = it->second;
  }
  return false;
}

bool vtkIllustrationObjectHierarchy::IsWithin(const char* node, const char* ancestor) const
{
  return ancestor && this->WalkUp(node, [&](const std::string& n) { return n == ancestor; });
}

bool vtkIllustrationObjectHierarchy::HasNode(const char* name) const
{
  if (!name)
  {
    return false;
  }
  if (this->Parents.count(name) || this->Transforms.count(name))
  {
    return true;
  }
  for (const auto& kv : this->Parents)
  {
    if (kv.second == name)
    {
      return true;
    }
  }
  return false;
}

void vtkIllustrationObjectHierarchy::RemoveAllNodes()
{
  if (!this->Parents.empty() || !this->Transforms.empty() || !this->OccludeSettings.empty() ||
    !this->VisibilitySettings.empty())
  {
    this->Parents.clear();
    this->Transforms.clear();
    this->OccludeSettings.clear();
    this->VisibilitySettings.clear();
    this->Modified();
  }
}

void vtkIllustrationObjectHierarchy::SetFlag(
  std::map<std::string, bool>& flags, const char* node, bool value)
{
  if (!node || !*node)
  {
    return;
  }
  auto it = flags.find(node);
  if (it == flags.end() || it->second != value)
  {
    flags[node] = value;
    this->Modified();
  }
}

void vtkIllustrationObjectHierarchy::RemoveFlag(
  std::map<std::string, bool>& flags, const char* node)
{
  if (node && flags.erase(node))
  {
    this->Modified();
  }
}

int vtkIllustrationObjectHierarchy::OwnFlag(
  const std::map<std::string, bool>& flags, const char* node)
{
  auto it = node ? flags.find(node) : flags.end();
  return it == flags.end() ? -1 : (it->second ? 1 : 0);
}

bool vtkIllustrationObjectHierarchy::InheritedFlag(
  const std::map<std::string, bool>& flags, const char* node) const
{
  bool value = true; // without a setting on the way up
  if (!flags.empty())
  {
    this->WalkUp(node,
      [&](const std::string& n)
      {
        auto o = flags.find(n);
        if (o != flags.end())
        {
          value = o->second;
        }
        return o != flags.end();
      });
  }
  return value;
}

namespace
{
const double Identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

bool IsIdentity(const double m[16])
{
  for (int i = 0; i < 16; ++i)
  {
    if (m[i] != Identity[i])
    {
      return false;
    }
  }
  return true;
}

// Whether the linear part is zero: the node is scaled to nothing (glTF's way of hiding it).
bool IsCollapse(const double m[16])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (m[4 * r + c] != 0.0)
      {
        return false;
      }
    }
  }
  return true;
}

// c = a * b (row-major 4x4).
void Multiply(const double a[16], const double b[16], double c[16])
{
  double r[16];
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      r[4 * i + j] = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j] +
        a[4 * i + 3] * b[12 + j];
    }
  }
  std::copy(r, r + 16, c);
}
}

std::string vtkIllustrationObjectHierarchy::CheckTransform(const double m[16])
{
  for (int i = 0; i < 16; ++i)
  {
    if (!std::isfinite(m[i]))
    {
      return "must have finite elements";
    }
  }
  if (m[12] == 0.0 && m[13] == 0.0 && m[14] == 0.0 && m[15] == 1.0 && IsCollapse(m))
  {
    return std::string(); // scales the node to nothing: hides it
  }
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  // Invertible relative to its own scale: |det| against the product of the column
  // lengths (1 for a rotation; near 0 when the axes are nearly dependent or one is
  // crushed), so that a scene in millimetres and one in metres are judged alike.
  double scale = 1.0;
  for (int c = 0; c < 3; ++c)
  {
    scale *= std::sqrt(m[c] * m[c] + m[4 + c] * m[4 + c] + m[8 + c] * m[8 + c]);
  }
  if (!(std::fabs(det) > 1e-12 * scale) || !(scale > 0.0) || m[12] != 0.0 || m[13] != 0.0 ||
    m[14] != 0.0 || m[15] != 1.0)
  {
    return "must be affine (last row 0 0 0 1) and invertible, or scale to nothing in every "
           "direction (which hides the node)";
  }
  return std::string();
}

int vtkIllustrationObjectHierarchy::SetTransform(const char* node, const double m[16])
{
  if (!node || !*node || !m)
  {
    return 0;
  }
  const std::string why = CheckTransform(m);
  if (!why.empty())
  {
    vtkErrorMacro(<< "The transform of '" << node << "' " << why << ".");
    return 0;
  }
  auto it = this->Transforms.find(node);
  if (IsIdentity(m))
  {
    if (it != this->Transforms.end())
    {
      this->Transforms.erase(it);
      this->Modified();
    }
    return 1;
  }
  std::array<double, 16> value;
  std::copy(m, m + 16, value.begin());
  if (it == this->Transforms.end() || it->second != value)
  {
    this->Transforms[node] = value;
    this->Modified();
  }
  return 1;
}

int vtkIllustrationObjectHierarchy::SetTransform(const char* node, vtkMatrix4x4* matrix)
{
  return matrix ? this->SetTransform(node, matrix->GetData()) : this->SetTransform(node, Identity);
}

bool vtkIllustrationObjectHierarchy::GetTransform(const char* node, double m[16]) const
{
  auto it = this->Transforms.find(node ? node : "");
  if (it == this->Transforms.end())
  {
    std::copy(Identity, Identity + 16, m);
    return false;
  }
  std::copy(it->second.begin(), it->second.end(), m);
  return true;
}

const std::vector<std::string>& vtkIllustrationObjectHierarchy::Nodes() const
{
  // Built once per modification: writers walk every node by index.
  if (this->NodesTime < this->MTime.GetMTime() || this->NodesTime == 0)
  {
    std::set<std::string> nodes;
    for (const auto& kv : this->Parents)
    {
      nodes.insert(kv.first);
      nodes.insert(kv.second);
    }
    for (const auto& kv : this->Transforms)
    {
      nodes.insert(kv.first);
    }
    for (const auto* flags : { &this->OccludeSettings, &this->VisibilitySettings })
    {
      for (const auto& kv : *flags)
      {
        nodes.insert(kv.first);
      }
    }
    this->NodeList.assign(nodes.begin(), nodes.end());
    this->NodesTime = this->MTime.GetMTime();
  }
  return this->NodeList;
}

int vtkIllustrationObjectHierarchy::GetNumberOfNodes() const
{
  return static_cast<int>(this->Nodes().size());
}

const char* vtkIllustrationObjectHierarchy::GetNodeName(int i) const
{
  const std::vector<std::string>& nodes = this->Nodes();
  return i >= 0 && i < static_cast<int>(nodes.size()) ? nodes[i].c_str() : nullptr;
}

void vtkIllustrationObjectHierarchy::DeepCopy(vtkIllustrationObjectHierarchy* other)
{
  if (!other || other == this)
  {
    return;
  }
  if (this->Parents != other->Parents || this->Transforms != other->Transforms ||
    this->OccludeSettings != other->OccludeSettings ||
    this->VisibilitySettings != other->VisibilitySettings)
  {
    this->Parents = other->Parents;
    this->Transforms = other->Transforms;
    this->OccludeSettings = other->OccludeSettings;
    this->VisibilitySettings = other->VisibilitySettings;
    this->Modified();
  }
}

void vtkIllustrationObjectHierarchy::GetParameters(vtkIllustration::ParameterTable& table)
{
  auto self = [](vtkObject* o) { return static_cast<vtkIllustrationObjectHierarchy*>(o); };
  table.push_back(vtkIllustration::Parameter::Vector(
    "transform", 16,
    [self](vtkObject* o, const std::string& node, double* v)
    { self(o)->GetTransform(node.c_str(), v); },
    [self](vtkObject* o, const std::string& node, const double* v)
    { self(o)->SetTransform(node.c_str(), v); })
                    .Also([](const double* v) { return CheckTransform(v); })
                    .StoredWhen(
                      [self](vtkObject* o, const std::string& node)
                      {
                        double m[16];
                        return self(o)->GetTransform(node.c_str(), m);
                      }));
  // The inherited flags, stored where a node has its own setting.
  using H = vtkIllustrationObjectHierarchy;
  auto flag = [self](const char* key, std::map<std::string, bool> H::*flags)
  {
    return vtkIllustration::Parameter::Boolean(
      key,
      [self, flags](vtkObject* o, const std::string& node, double* v)
      { *v = self(o)->InheritedFlag(self(o)->*flags, node.c_str()) ? 1.0 : 0.0; },
      [self, flags](vtkObject* o, const std::string& node, const double* v)
      { self(o)->SetFlag(self(o)->*flags, node.c_str(), *v != 0.0); })
      .StoredWhen([self, flags](vtkObject* o, const std::string& node)
        { return OwnFlag(self(o)->*flags, node.c_str()) >= 0; });
  };
  table.push_back(flag("occludes", &H::OccludeSettings));
  table.push_back(flag("visible", &H::VisibilitySettings));
}

void vtkIllustrationObjectHierarchy::RemoveAllTransforms()
{
  if (!this->Transforms.empty())
  {
    this->Transforms.clear();
    this->Modified();
  }
}

bool vtkIllustrationObjectHierarchy::IsHidden(const char* node) const
{
  if (!node)
  {
    return false;
  }
  if (!this->GetVisibility(node))
  {
    return true;
  }
  return !this->Transforms.empty() &&
    this->WalkUp(node,
      [&](const std::string& n)
      {
        auto t = this->Transforms.find(n);
        return t != this->Transforms.end() && IsCollapse(t->second.data());
      });
}

bool vtkIllustrationObjectHierarchy::GetWorldTransform(const char* node, double m[16]) const
{
  std::copy(Identity, Identity + 16, m);
  if (!node || this->Transforms.empty())
  {
    return false;
  }
  bool any = false;
  // From the node up to its root: world = T_root * ... * T_parent * T_node.
  this->WalkUp(node,
    [&](const std::string& n)
    {
      auto t = this->Transforms.find(n);
      if (t != this->Transforms.end())
      {
        Multiply(t->second.data(), m, m);
        any = true;
      }
      return false; // every node on the way
    });
  return any;
}

void vtkIllustrationObjectHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const auto& kv : this->Parents)
  {
    os << indent << kv.first << " -> " << kv.second << "\n";
  }
  for (const auto& kv : this->Transforms)
  {
    os << indent << kv.first << " transform:";
    for (double v : kv.second)
    {
      os << " " << v;
    }
    os << "\n";
  }
  for (const auto& kv : this->OccludeSettings)
  {
    os << indent << kv.first << " occludes: " << (kv.second ? "yes" : "no") << "\n";
  }
  for (const auto& kv : this->VisibilitySettings)
  {
    os << indent << kv.first << " visible: " << (kv.second ? "yes" : "no") << "\n";
  }
}
