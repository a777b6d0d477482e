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
#include "vtkCommunicator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiPieceDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <functional>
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

inline void Walk(vtkDataObject* obj, const std::string& name, std::vector<SceneObject>& out,
  bool keepEmpty = false)
{
  if (!obj)
  {
    if (keepEmpty)
    {
      out.push_back({ nullptr, name }); // a leaf that another process may hold
    }
    return;
  }
  if (auto* pd = vtkPolyData::SafeDownCast(obj))
  {
    if (keepEmpty || pd->GetNumberOfPoints() > 0 || pd->GetNumberOfCells() > 0)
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
      Walk(mb->GetBlock(i), own.empty() ? name : own, out, keepEmpty);
    }
    return;
  }
  if (auto* mp = vtkMultiPieceDataSet::SafeDownCast(obj))
  {
    for (unsigned int i = 0; i < mp->GetNumberOfPieces(); ++i)
    {
      const std::string own = BlockName(mp, i);
      Walk(mp->GetPieceAsDataObject(i), own.empty() ? name : own, out, keepEmpty);
    }
    return;
  }
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(obj))
  {
    auto it = vtk::TakeSmartPointer(cds->NewIterator());
    it->SetSkipEmptyNodes(!keepEmpty);
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      std::string own;
      if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
      {
        own = it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME());
      }
      Walk(it->GetCurrentDataObject(), own.empty() ? name : own, out, keepEmpty);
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

inline void NameObjects(std::vector<SceneObject>& out, size_t first);

/// Append the objects of `obj` to `out`; unnamed ones get `fallback` (or "object N").
/// Every name in `out` is unique: a name already taken (by an object before it, in this
/// call or an earlier one) gets the first free "#2", "#3", ...; generated and renamed
/// names never take a name that an object has of its own.
inline void CollectObjects(
  vtkDataObject* obj, std::vector<SceneObject>& out, const std::string& fallback = std::string())
{
  const size_t first = out.size();
  detail::Walk(obj, fallback, out);
  NameObjects(out, first);
}

/// The objects of one process's piece of a distributed scene (vtkIllustrationPieces.h):
/// each process walks its piece of every input, empty and missing (null) leaves
/// included, so that the i-th leaf is the same object on every process; a leaf that is
/// empty on every process is dropped, as CollectObjects drops it; the others are named
/// input by input as CollectObjects names them. A leaf missing here but held elsewhere
/// is an empty vtkPolyData of `placeholders` here. A collective call; on every process
/// an empty string, or the reason when the pieces' block structures or names differ.
inline std::string CollectObjectsOfPieces(const std::vector<vtkDataObject*>& inputs,
  vtkMultiProcessController* controller, std::vector<SceneObject>& out,
  std::vector<vtkSmartPointer<vtkPolyData>>& placeholders)
{
  std::vector<SceneObject> leaves;
  std::vector<size_t> inputOf; // per leaf, its input
  for (size_t i = 0; i < inputs.size(); ++i)
  {
    detail::Walk(inputs[i], std::string(), leaves, true);
    inputOf.resize(leaves.size(), i);
  }
  const int mine[2] = { static_cast<int>(leaves.size()), -static_cast<int>(leaves.size()) };
  int most[2] = { 0, 0 };
  controller->AllReduce(mine, most, 2, vtkCommunicator::MAX_OP);
  if (most[0] != -most[1])
  {
    return "the pieces of the scene differ in their blocks (" + std::to_string(-most[1]) + " to " +
      std::to_string(most[0]) + " polygonal leaves on different processes)";
  }
  std::vector<int> here(leaves.size()), anywhere(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i)
  {
    vtkPolyData* pd = leaves[i].Data;
    here[i] = pd && (pd->GetNumberOfPoints() > 0 || pd->GetNumberOfCells() > 0) ? 1 : 0;
  }
  if (!leaves.empty())
  {
    controller->AllReduce(
      here.data(), anywhere.data(), static_cast<vtkIdType>(here.size()), vtkCommunicator::MAX_OP);
  }
  for (size_t input = 0; input < inputs.size(); ++input)
  {
    const size_t first = out.size();
    for (size_t i = 0; i < leaves.size(); ++i)
    {
      if (inputOf[i] != input || !anywhere[i])
      {
        continue;
      }
      if (!leaves[i].Data)
      {
        placeholders.push_back(vtkSmartPointer<vtkPolyData>::New());
        leaves[i].Data = placeholders.back();
      }
      out.push_back(leaves[i]);
    }
    NameObjects(out, first);
  }
  // The names must agree too (a block named differently on two processes is two objects).
  std::string all;
  for (const SceneObject& o : out)
  {
    all += o.Name;
    all += '\n';
  }
  const long long hash = static_cast<long long>(std::hash<std::string>()(all) >> 1);
  const long long bounds[2] = { hash, -hash };
  long long agreed[2] = { 0, 0 };
  controller->AllReduce(bounds, agreed, 2, vtkCommunicator::MAX_OP);
  if (agreed[0] != -agreed[1])
  {
    return "the pieces of the scene name their blocks differently on different processes";
  }
  return std::string();
}

/// Give the objects from `first` on unique names (see CollectObjects).
inline void NameObjects(std::vector<SceneObject>& out, size_t first)
{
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
