// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLineChainer.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationPieces.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFeatureLineChainer);

namespace
{
struct Segment
{
  vtkIdType A, B; // welded point ids
  unsigned char Type;
  int Object;
  vtkIdType Faces[2];
  float Normal[3];
};

struct KeyHash
{
  size_t operator()(const std::array<double, 3>& k) const
  {
    uint64_t h = 1469598103934665603ull;
    for (double v : k)
    {
      uint64_t b;
      std::memcpy(&b, &v, sizeof(b));
      h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return static_cast<size_t>(h);
  }
};
}

//------------------------------------------------------------------------------
int vtkFeatureLineChainer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->GetFieldData()->PassData(input->GetFieldData());
  if (!input->GetLines() || input->GetNumberOfLines() == 0 || !input->GetPoints())
  {
    return 1;
  }

  vtkCellData* cd = input->GetCellData();
  vtkDataArray* typeIn = cd->GetArray(vtkIllustration::EdgeTypeArray);
  vtkDataArray* objectIn = cd->GetArray(vtkIllustration::ObjectIdArray);
  vtkDataArray* facesIn = cd->GetArray(vtkIllustration::FaceIdsArray);
  if (facesIn && facesIn->GetNumberOfComponents() != 2)
  {
    facesIn = nullptr;
  }
  vtkDataArray* normalsIn = cd->GetArray(vtkIllustration::NormalsArray);
  if (normalsIn && normalsIn->GetNumberOfComponents() != 3)
  {
    normalsIn = nullptr;
  }
  const vtkIdType cellOffset = input->GetNumberOfVerts();

  // ---- Weld points by exact position, then split every line cell into segments.
  vtkPoints* inPoints = input->GetPoints();
  const vtkIdType numInPoints = input->GetNumberOfPoints();
  std::vector<vtkIdType> weldId(static_cast<size_t>(numInPoints));
  std::vector<std::array<double, 3>> points;
  {
    std::unordered_map<std::array<double, 3>, vtkIdType, KeyHash> weld;
    weld.reserve(static_cast<size_t>(numInPoints));
    for (vtkIdType i = 0; i < numInPoints; ++i)
    {
      std::array<double, 3> x;
      inPoints->GetPoint(i, x.data());
      for (double& v : x)
      {
        v = v == 0.0 ? 0.0 : v;
      }
      auto ins = weld.emplace(x, static_cast<vtkIdType>(points.size()));
      if (ins.second)
      {
        points.push_back(x);
      }
      weldId[i] = ins.first->second;
    }
  }

  std::vector<Segment> segs;
  {
    auto iter = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
    vtkIdType cell = 0;
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cell)
    {
      vtkIdType n;
      const vtkIdType* ids;
      iter->GetCurrentCell(n, ids);
      const vtkIdType cellId = cellOffset + cell;
      Segment s{};
      s.Type = typeIn ? static_cast<unsigned char>(typeIn->GetComponent(cellId, 0)) : 0;
      s.Object = objectIn ? static_cast<int>(objectIn->GetComponent(cellId, 0)) : 0;
      s.Faces[0] = facesIn ? static_cast<vtkIdType>(facesIn->GetComponent(cellId, 0)) : -1;
      s.Faces[1] = facesIn ? static_cast<vtkIdType>(facesIn->GetComponent(cellId, 1)) : -1;
      for (int k = 0; k < 3; ++k)
      {
        s.Normal[k] = normalsIn ? static_cast<float>(normalsIn->GetComponent(cellId, k)) : 0.f;
      }
      for (vtkIdType j = 0; j + 1 < n; ++j)
      {
        if (ids[j] < 0 || ids[j] >= numInPoints || ids[j + 1] < 0 || ids[j + 1] >= numInPoints)
        {
          vtkErrorMacro(<< "Line cell " << cell << " refers to a point that does not exist.");
          return 0;
        }
        s.A = weldId[ids[j]];
        s.B = weldId[ids[j + 1]];
        if (s.A != s.B)
        {
          segs.push_back(s);
        }
      }
    }
  }
  const vtkIdType numSegs = static_cast<vtkIdType>(segs.size());
  const vtkIdType numPoints = static_cast<vtkIdType>(points.size());

  // ---- Point-to-segment incidence.
  std::vector<vtkIdType> start(static_cast<size_t>(numPoints) + 1, 0);
  for (const Segment& s : segs)
  {
    ++start[s.A + 1];
    ++start[s.B + 1];
  }
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<vtkIdType> incident(static_cast<size_t>(start[numPoints]));
  {
    std::vector<vtkIdType> fill(start.begin(), start.end() - 1);
    for (vtkIdType s = 0; s < numSegs; ++s)
    {
      incident[fill[segs[s].A]++] = s;
      incident[fill[segs[s].B]++] = s;
    }
  }
  const bool merge = this->MergeEdgeTypes;
  auto sameClass = [&](vtkIdType s, vtkIdType t) {
    return segs[s].Object == segs[t].Object && (merge || segs[s].Type == segs[t].Type);
  };
  auto other = [&](vtkIdType s, vtkIdType p) { return segs[s].A == p ? segs[s].B : segs[s].A; };
  // The segment that continues s through point p, or -1 where the path ends.
  auto next = [&](vtkIdType s, vtkIdType p) -> vtkIdType {
    vtkIdType found = -1, count = 0;
    for (vtkIdType j = start[p]; j < start[p + 1]; ++j)
    {
      const vtkIdType t = incident[j];
      if (sameClass(s, t))
      {
        ++count;
        if (t != s)
        {
          found = t;
        }
      }
    }
    return count == 2 ? found : -1;
  };

  // ---- Walk the paths.
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> outLines;
  vtkNew<vtkIntArray> pathIdP;
  pathIdP->SetName(vtkIllustration::PathIdArray);
  vtkNew<vtkDoubleArray> paramP;
  paramP->SetName(vtkIllustration::PathParameterArray);
  vtkNew<vtkUnsignedCharArray> typeP;
  typeP->SetName(vtkIllustration::EdgeTypeArray);
  vtkNew<vtkIntArray> objectP;
  objectP->SetName(vtkIllustration::ObjectIdArray);
  vtkNew<vtkFloatArray> normalP;
  normalP->SetName(vtkIllustration::NormalsArray);
  normalP->SetNumberOfComponents(3);
  vtkNew<vtkIdTypeArray> facesP;
  facesP->SetName(vtkIllustration::SegmentFaceIdsArray);
  facesP->SetNumberOfComponents(2);

  vtkNew<vtkIntArray> pathIdC;
  pathIdC->SetName(vtkIllustration::PathIdArray);
  vtkNew<vtkUnsignedCharArray> typeC;
  typeC->SetName(vtkIllustration::EdgeTypeArray);
  vtkNew<vtkIntArray> objectC;
  objectC->SetName(vtkIllustration::ObjectIdArray);
  vtkNew<vtkDoubleArray> lengthC;
  lengthC->SetName(vtkIllustration::PathLengthArray);
  vtkNew<vtkUnsignedCharArray> closedC;
  closedC->SetName(vtkIllustration::ClosedArray);

  int piece = 0, pieces = 1;
  vtkIllustration::RequestedPiece(outputVector->GetInformationObject(0), piece, pieces);
  std::vector<char> visited(static_cast<size_t>(numSegs), 0);
  std::vector<vtkIdType> pathPts, pathSegs;
  int pathId = 0;
  for (vtkIdType s0 = 0; s0 < numSegs; ++s0)
  {
    if (visited[s0])
    {
      continue;
    }
    if (s0 % 4096 == 0)
    {
      this->UpdateProgress(static_cast<double>(s0) / numSegs);
      if (this->GetAbortExecute())
      {
        break;
      }
    }
    // Walk backwards to the start of the path (or once around a loop).
    vtkIdType cur = s0, p = segs[s0].A;
    bool closed = false;
    for (;;)
    {
      const vtkIdType t = next(cur, p);
      if (t < 0)
      {
        break;
      }
      if (t == s0)
      {
        closed = true;
        break;
      }
      p = other(t, p);
      cur = t;
    }
    if (closed)
    {
      cur = s0;
      p = segs[s0].A;
    }
    // Walk forwards, collecting points and segments.
    pathPts.assign(1, p);
    pathSegs.clear();
    for (;;)
    {
      visited[cur] = 1;
      pathSegs.push_back(cur);
      p = other(cur, p);
      pathPts.push_back(p);
      const vtkIdType t = next(cur, p);
      if (t < 0 || visited[t])
      {
        break;
      }
      cur = t;
    }
    closed = pathPts.size() > 2 && pathPts.front() == pathPts.back();
    if (pathId % pieces != piece)
    {
      ++pathId; // another piece's path: PathId stays that of the whole drawing
      continue;
    }

    // Emit the polyline.
    const size_t n = pathPts.size();
    std::vector<vtkIdType> ids(n);
    double length = 0.0;
    for (size_t i = 0; i < n; ++i)
    {
      const auto& x = points[pathPts[i]];
      if (i > 0)
      {
        const auto& y = points[pathPts[i - 1]];
        length += std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
          (x[2] - y[2]) * (x[2] - y[2]));
      }
      ids[i] = outPoints->InsertNextPoint(x.data());
      pathIdP->InsertNextValue(pathId);
      paramP->InsertNextValue(length);
      const Segment& own = segs[pathSegs[i < n - 1 ? i : n - 2]];
      typeP->InsertNextValue(own.Type);
      objectP->InsertNextValue(own.Object);
      // Normal: mean of the segments on either side of the point.
      const Segment* before = i > 0 ? &segs[pathSegs[i - 1]] : (closed ? &segs[pathSegs.back()] : nullptr);
      const Segment* after = i < n - 1 ? &segs[pathSegs[i]] : (closed ? &segs[pathSegs.front()] : nullptr);
      float nrm[3] = { 0, 0, 0 };
      for (const Segment* s : { before, after })
      {
        if (s)
        {
          for (int k = 0; k < 3; ++k)
          {
            nrm[k] += s->Normal[k];
          }
        }
      }
      const float l = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      if (l > 0)
      {
        for (float& v : nrm)
        {
          v /= l;
        }
      }
      normalP->InsertNextTuple3(nrm[0], nrm[1], nrm[2]);
      vtkIdType faces[2] = { -1, -1 };
      if (i < n - 1)
      {
        faces[0] = segs[pathSegs[i]].Faces[0];
        faces[1] = segs[pathSegs[i]].Faces[1];
      }
      facesP->InsertNextTypedTuple(faces);
    }
    outLines->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
    const Segment& first = segs[pathSegs.front()];
    pathIdC->InsertNextValue(pathId);
    typeC->InsertNextValue(first.Type);
    objectC->InsertNextValue(first.Object);
    lengthC->InsertNextValue(length);
    closedC->InsertNextValue(closed ? 1 : 0);
    ++pathId;
  }

  output->SetPoints(outPoints);
  output->SetLines(outLines);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(pathIdP);
  pd->AddArray(paramP);
  pd->AddArray(typeP);
  pd->AddArray(objectP);
  pd->SetNormals(normalP);
  pd->AddArray(facesP);
  vtkCellData* ocd = output->GetCellData();
  ocd->AddArray(pathIdC);
  ocd->AddArray(typeC);
  ocd->AddArray(objectC);
  ocd->AddArray(lengthC);
  ocd->AddArray(closedC);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureLineChainer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkIllustration::CanHandlePieces(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureLineChainer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkIllustration::RequestWholeInput(inputVector[0]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkFeatureLineChainer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeEdgeTypes: " << this->MergeEdgeTypes << "\n";
}
