// SPDX-License-Identifier: BSD-3-Clause
#include "vtkConnectedPartsFilter.h"

#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjects.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cstdint>
#include <cstring>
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
// A point position as a key: the bits of its coordinates (-0 folded onto +0), so that
// every value, NaN included, has one place in the map.
using PositionKey = std::array<uint64_t, 3>;
PositionKey KeyOf(const double x[3])
{
  PositionKey key;
  for (int k = 0; k < 3; ++k)
  {
    const double v = x[k] == 0.0 ? 0.0 : x[k];
    std::memcpy(&key[k], &v, sizeof(v));
  }
  return key;
}

// The connected parts of one object (faces sharing a point or a point position), in the
// order of their first face (polygons, then strips); an object of one part is returned
// whole. Vertices and lines go with the part of their first point. Point and cell data
// are copied to the parts. `error` is set, and nothing returned, when a cell refers to
// a point that does not exist.
std::vector<vtkSmartPointer<vtkPolyData>> Parts(
  vtkPolyData* pd, std::string& error, size_t maxParts)
{
  if (!pd || pd->GetNumberOfPolys() + pd->GetNumberOfStrips() == 0)
  {
    return { pd };
  }
  const vtkIdType np = pd->GetNumberOfPoints();
  const vtkIdType numCells = pd->GetNumberOfCells();
  // Every cell's points, checked once.
  std::vector<vtkIdType> offsets{ 0 }, conn;
  std::vector<char> surface; // 1 for polygons and strips
  offsets.reserve(static_cast<size_t>(numCells) + 1);
  vtkCellArray* arrays[4] = { pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips() };
  for (int a = 0; a < 4; ++a)
  {
    vtkCellArray* cells = arrays[a];
    if (!cells)
    {
      continue;
    }
    vtkIdType n;
    const vtkIdType* ids;
    for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
    {
      for (vtkIdType j = 0; j < n; ++j)
      {
        if (ids[j] < 0 || ids[j] >= np)
        {
          error =
            "cell " + std::to_string(offsets.size() - 1) + " refers to a point that does not exist";
          return {};
        }
        conn.push_back(ids[j]);
      }
      offsets.push_back(static_cast<vtkIdType>(conn.size()));
      surface.push_back(a >= 2 ? 1 : 0);
    }
  }
  // Union-find over point positions (bit-identical positions are one point).
  std::vector<vtkIdType> parent(static_cast<size_t>(np));
  std::map<PositionKey, vtkIdType> firstAt;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    parent[i] = firstAt.emplace(KeyOf(x), i).first->second;
  }
  auto find = [&](vtkIdType i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  const size_t numAll = surface.size();
  for (size_t c = 0; c < numAll; ++c)
  {
    for (vtkIdType k = offsets[c] + 1; surface[c] && k < offsets[c + 1]; ++k)
    {
      const vtkIdType a = find(conn[offsets[c]]), b = find(conn[k]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::map<vtkIdType, int> partOf; // root -> part number, in order of first face
  for (size_t c = 0; c < numAll; ++c)
  {
    if (surface[c] && offsets[c + 1] > offsets[c])
    {
      partOf.emplace(find(conn[offsets[c]]), static_cast<int>(partOf.size()));
    }
  }
  if (partOf.size() < 2)
  {
    return { pd };
  }
  std::vector<int> cellPart(numAll, 0);
  for (size_t c = 0; c < numAll; ++c)
  {
    if (offsets[c + 1] > offsets[c])
    {
      auto it = partOf.find(find(conn[offsets[c]]));
      cellPart[c] = it != partOf.end() ? it->second : 0;
    }
  }
  // Build the parts: points (with their data) in order of first use, cells in order.
  const size_t numParts = partOf.size();
  if (numParts > maxParts)
  {
    error = "it has " + std::to_string(numParts) + " connected parts, more than the " +
      std::to_string(maxParts) + " left of MaximumNumberOfParts (each part is an object)";
    return {};
  }
  std::vector<vtkSmartPointer<vtkPolyData>> parts(numParts);
  std::vector<vtkSmartPointer<vtkCellArray>> partCells[4];
  std::vector<std::map<vtkIdType, vtkIdType>> remap(numParts);
  for (size_t k = 0; k < numParts; ++k)
  {
    auto& part = parts[k];
    part = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetDataType(pd->GetPoints()->GetDataType());
    part->SetPoints(pts);
    part->GetPointData()->CopyAllocate(pd->GetPointData());
    part->GetCellData()->CopyAllocate(pd->GetCellData());
    part->GetFieldData()->ShallowCopy(pd->GetFieldData());
    for (auto& cells : partCells)
    {
      cells.push_back(vtkSmartPointer<vtkCellArray>::New());
    }
  }
  std::vector<std::vector<vtkIdType>> cellIds(numParts); // input cell of each output cell
  std::vector<vtkIdType> local;
  size_t c = 0;
  for (int a = 0; a < 4; ++a)
  {
    const vtkIdType count = arrays[a] ? arrays[a]->GetNumberOfCells() : 0;
    for (vtkIdType i = 0; i < count; ++i, ++c)
    {
      const int k = cellPart[c];
      local.clear();
      for (vtkIdType j = offsets[c]; j < offsets[c + 1]; ++j)
      {
        auto ins = remap[k].emplace(conn[j], parts[k]->GetNumberOfPoints());
        if (ins.second)
        {
          const vtkIdType added = parts[k]->GetPoints()->InsertNextPoint(pd->GetPoint(conn[j]));
          parts[k]->GetPointData()->CopyData(pd->GetPointData(), conn[j], added);
        }
        local.push_back(ins.first->second);
      }
      partCells[a][k]->InsertNextCell(static_cast<vtkIdType>(local.size()), local.data());
    }
  }
  // Cell data in the output's cell order (vertices, lines, polygons, strips).
  for (size_t k = 0; k < numParts; ++k)
  {
    vtkPolyData* part = parts[k];
    part->SetVerts(partCells[0][k]);
    part->SetLines(partCells[1][k]);
    part->SetPolys(partCells[2][k]);
    part->SetStrips(partCells[3][k]);
  }
  std::vector<vtkIdType> nextCell(numParts, 0);
  c = 0;
  for (int a = 0; a < 4; ++a)
  {
    const vtkIdType count = arrays[a] ? arrays[a]->GetNumberOfCells() : 0;
    for (vtkIdType i = 0; i < count; ++i, ++c)
    {
      const int k = cellPart[c];
      parts[k]->GetCellData()->CopyData(
        pd->GetCellData(), static_cast<vtkIdType>(c), nextCell[k]++);
    }
  }
  for (auto& part : parts)
  {
    part->Squeeze();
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
  vtkIllustration::AbortCheck abort(this);
  this->NumberOfDroppedParts = 0;
  for (size_t i = 0; i < objects.size() && !abort(); ++i)
  {
    std::string error = vtkIllustration::CheckArraySizes(objects[i].Data);
    const std::vector<vtkSmartPointer<vtkPolyData>> parts = error.empty()
      ? Parts(objects[i].Data, error,
          static_cast<size_t>(this->MaximumNumberOfParts) - result->GetNumberOfBlocks())
      : std::vector<vtkSmartPointer<vtkPolyData>>();
    if (!error.empty())
    {
      vtkErrorMacro(<< "Object " << i << " (" << objects[i].Name << "): " << error << ".");
      result->Initialize();
      return 0;
    }
    for (size_t k = 0; k < parts.size(); ++k)
    {
      if (this->MinimumPartTriangles > 0)
      {
        vtkIdType triangles = 0;
        for (vtkCellArray* cells : { parts[k]->GetPolys(), parts[k]->GetStrips() })
        {
          triangles +=
            cells ? cells->GetNumberOfConnectivityIds() - 2 * cells->GetNumberOfCells() : 0;
        }
        if (triangles < this->MinimumPartTriangles)
        {
          ++this->NumberOfDroppedParts;
          continue;
        }
      }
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
  os << indent << "MaximumNumberOfParts: " << this->MaximumNumberOfParts << "\n";
  os << indent << "MinimumPartTriangles: " << this->MinimumPartTriangles << "\n";
}
