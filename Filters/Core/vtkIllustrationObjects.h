// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationObjects.h
 * @brief  The objects of a scene: the vtkPolyData leaves of a data object, named.
 *
 * A vtkPolyData is one object. In a composite data set every non-empty vtkPolyData
 * leaf is one object, named after its own block name or, when it has none, after its
 * nearest named ancestor block (vtkGLTFReader names nodes and meshes, not the leaves);
 * repeated names get "#2", "#3", ... Objects keep the order of a depth-first walk, which
 * is the order of ObjectId. Not wrapped: an internal helper of the module.
 */
#ifndef vtkIllustrationObjects_h
#define vtkIllustrationObjects_h

#include "vtkAlgorithm.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiPieceDataSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <set>
#include <string>
#include <vector>

namespace vtkIllustration
{
struct SceneObject
{
  vtkPolyData* Data;
  std::string Name;
};

namespace detail
{
inline std::string BlockName(vtkCompositeDataSet* parent, unsigned int i)
{
  vtkInformation* md = nullptr;
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(parent))
  {
    md = mb->HasMetaData(i) ? mb->GetMetaData(i) : nullptr;
  }
  else if (auto* mp = vtkMultiPieceDataSet::SafeDownCast(parent))
  {
    md = mp->HasMetaData(i) ? mp->GetMetaData(i) : nullptr;
  }
  if (md && md->Has(vtkCompositeDataSet::NAME()))
  {
    return md->Get(vtkCompositeDataSet::NAME());
  }
  return std::string();
}

inline void Walk(vtkDataObject* obj, const std::string& name, std::vector<SceneObject>& out)
{
  if (!obj)
  {
    return;
  }
  if (auto* pd = vtkPolyData::SafeDownCast(obj))
  {
    if (pd->GetNumberOfPoints() > 0 || pd->GetNumberOfCells() > 0)
    {
      out.push_back({ pd, name });
    }
    return;
  }
  if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(obj))
  {
    for (unsigned int i = 0; i < mb->GetNumberOfBlocks(); ++i)
    {
      const std::string own = BlockName(mb, i);
      Walk(mb->GetBlock(i), own.empty() ? name : own, out);
    }
    return;
  }
  if (auto* mp = vtkMultiPieceDataSet::SafeDownCast(obj))
  {
    for (unsigned int i = 0; i < mp->GetNumberOfPieces(); ++i)
    {
      const std::string own = BlockName(mp, i);
      Walk(mp->GetPieceAsDataObject(i), own.empty() ? name : own, out);
    }
    return;
  }
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(obj))
  {
    auto it = vtk::TakeSmartPointer(cds->NewIterator());
    it->SkipEmptyNodesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      std::string own;
      if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
      {
        own = it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME());
      }
      Walk(it->GetCurrentDataObject(), own.empty() ? name : own, out);
    }
  }
}
}

/// Input port information for a scene: a vtkPolyData or a composite data set of them.
inline void AcceptScene(vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
}

/// Append the objects of `obj` to `out`; unnamed ones get `fallback` (or "object N").
/// Every name in `out` is unique: a name already taken (by an object before it, in this
/// call or an earlier one) gets the first free "#2", "#3", ...; generated and renamed
/// names never take a name that an object has of its own.
inline void CollectObjects(
  vtkDataObject* obj, std::vector<SceneObject>& out, const std::string& fallback = std::string())
{
  const size_t first = out.size();
  detail::Walk(obj, fallback, out);
  std::set<std::string> own; // names the objects have of their own
  for (size_t i = first; i < out.size(); ++i)
  {
    if (!out[i].Name.empty())
    {
      own.insert(out[i].Name);
    }
  }
  std::set<std::string> taken;
  for (size_t i = 0; i < first; ++i)
  {
    taken.insert(out[i].Name);
  }
  for (size_t i = first; i < out.size(); ++i)
  {
    const bool generated = out[i].Name.empty();
    const std::string base = generated ? "object " + std::to_string(i) : out[i].Name;
    std::string name = base;
    for (int k = 2; taken.count(name) || ((generated || name != base) && own.count(name)); ++k)
    {
      name = base + "#" + std::to_string(k);
    }
    taken.insert(name);
    out[i].Name = name;
  }
}
}

#endif
