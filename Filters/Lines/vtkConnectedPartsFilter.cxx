// SPDX-License-Identifier: BSD-3-Clause
#include "vtkConnectedPartsFilter.h"

#include "vtkIllustrationObjects.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkConnectedPartsFilter);

//------------------------------------------------------------------------------
int vtkConnectedPartsFilter::FillInputPortInformation(int, vtkInformation* info)
{
  vtkIllustration::AcceptScene(info);
  return 1;
}

namespace
{
// The connected parts of one object (faces sharing a point or a point position), in the
// order of their first polygon; an object of one part is returned whole.
std::vector<vtkSmartPointer<vtkPolyData>> Parts(vtkPolyData* pd)
{
  if (!pd || pd->GetNumberOfPolys() == 0)
  {
    return { pd };
  }
  // Union-find over point positions (bit-identical positions are one point).
  const vtkIdType np = pd->GetNumberOfPoints();
  std::vector<vtkIdType> parent(static_cast<size_t>(np));
  std::map<std::array<double, 3>, vtkIdType> firstAt;
  for (vtkIdType i = 0; i < np; ++i)
  {
    std::array<double, 3> x;
    pd->GetPoint(i, x.data());
    parent[i] = firstAt.emplace(x, i).first->second;
  }
  std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  vtkCellArray* polys = pd->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 1; k < n; ++k)
    {
      const vtkIdType a = find(ids[0]), c = find(ids[k]);
      if (a != c)
      {
        parent[std::max(a, c)] = std::min(a, c);
      }
    }
  }
  std::map<vtkIdType, int> partOf; // root -> part number, in order of first polygon
  std::vector<int> cellPart;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    const vtkIdType root = find(ids[0]);
    auto it = partOf.emplace(root, static_cast<int>(partOf.size())).first;
    cellPart.push_back(it->second);
  }
  if (partOf.size() < 2)
  {
    return { pd };
  }
  std::vector<vtkSmartPointer<vtkPolyData>> parts(partOf.size());
  std::vector<std::map<vtkIdType, vtkIdType>> remap(partOf.size());
  for (auto& part : parts)
  {
    part = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataType(pd->GetPoints()->GetDataType());
    part->SetPoints(pts);
    vtkNew<vtkCellArray> cells;
    part->SetPolys(cells);
  }
  size_t c = 0;
  std::vector<vtkIdType> local;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++c)
  {
    const int k = cellPart[c];
    local.clear();
    for (vtkIdType j = 0; j < n; ++j)
    {
      auto ins = remap[k].emplace(ids[j], parts[k]->GetNumberOfPoints());
      if (ins.second)
      {
        double x[3];
        pd->GetPoint(ids[j], x);
        parts[k]->GetPoints()->InsertNextPoint(x);
      }
      local.push_back(ins.first->second);
    }
    parts[k]->GetPolys()->InsertNextCell(n, local.data());
  }
  return parts;
}
}

//------------------------------------------------------------------------------
int vtkConnectedPartsFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* result = vtkMultiBlockDataSet::GetData(outputVector, 0);
  std::vector<vtkIllustration::SceneObject> objects;
  vtkIllustration::CollectObjects(input, objects);
  for (size_t i = 0; i < objects.size(); ++i)
  {
    const std::vector<vtkSmartPointer<vtkPolyData>> parts = Parts(objects[i].Data);
    for (size_t k = 0; k < parts.size(); ++k)
    {
      const unsigned int b = result->GetNumberOfBlocks();
      result->SetBlock(b, parts[k]);
      const std::string name =
        parts.size() == 1 ? objects[i].Name : objects[i].Name + "/part " + std::to_string(k + 1);
      result->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name.c_str());
    }
    this->UpdateProgress(static_cast<double>(i + 1) / objects.size());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkConnectedPartsFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
