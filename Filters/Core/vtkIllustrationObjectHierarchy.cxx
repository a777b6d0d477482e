// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationObjectHierarchy.h"

#include "vtkObjectFactory.h"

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

bool vtkIllustrationObjectHierarchy::IsWithin(const char* node, const char* ancestor) const
{
  if (!node || !ancestor)
  {
    return false;
  }
  std::string n = node;
  for (size_t steps = 0; steps <= this->Parents.size(); ++steps)
  {
    if (n == ancestor)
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

bool vtkIllustrationObjectHierarchy::HasNode(const char* name) const
{
  if (!name)
  {
    return false;
  }
  if (this->Parents.count(name))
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
  if (!this->Parents.empty())
  {
    this->Parents.clear();
    this->Modified();
  }
}

void vtkIllustrationObjectHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const auto& kv : this->Parents)
  {
    os << indent << kv.first << " -> " << kv.second << "\n";
  }
}
