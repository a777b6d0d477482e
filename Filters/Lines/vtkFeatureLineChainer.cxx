// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLineChainer.h"

#include "vtkFeatureLineExtractor.h"

#include "vtkIllustrationAbort.h"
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
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFeatureLineChainer);
vtkCxxSetObjectMacro(vtkFeatureLineChainer, Controller, vtkMultiProcessController);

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

namespace
{
// Whether a segment's type is anchored on the model rather than on the view.
bool Anchored(unsigned char type)
{
  return type != vtkFeatureLineExtractor::CONTOUR &&
    type != vtkFeatureLineExtractor::SMOOTH_CONTOUR &&
    type != vtkFeatureLineExtractor::SUGGESTIVE_CONTOUR;
}

// ---- Stage 1: weld points by exact position, split every line cell into segments.
struct Segments
{
  std::vector<std::array<double, 3>> Points;
  std::vector<Segment> Segs;
  std::string Error;

  bool Read(vtkPolyData* input)
  {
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
    vtkPoints* inPoints = input->GetPoints();
    const vtkIdType numInPoints = input->GetNumberOfPoints();
    std::vector<vtkIdType> weldId(static_cast<size_t>(numInPoints));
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
        auto ins = weld.emplace(x, static_cast<vtkIdType>(this->Points.size()));
        if (ins.second)
        {
          this->Points.push_back(x);
        }
        weldId[i] = ins.first->second;
      }
    }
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
          this->Error =
            "Line cell " + std::to_string(cell) + " refers to a point that does not exist.";
          return false;
        }
        s.A = weldId[ids[j]];
        s.B = weldId[ids[j + 1]];
        if (s.A != s.B)
        {
          this->Segs.push_back(s);
        }
      }
    }
    return true;
  }
};

// ---- Stage 2: point-to-segment incidence, and where a path continues.
struct Incidence
{
  const std::vector<Segment>& Segs;
  bool Merge;
  std::vector<vtkIdType> Start, Incident;

  Incidence(const Segments& s, bool merge)
    : Segs(s.Segs)
    , Merge(merge)
  {
    const vtkIdType numPoints = static_cast<vtkIdType>(s.Points.size());
    const vtkIdType numSegs = static_cast<vtkIdType>(s.Segs.size());
    this->Start.assign(static_cast<size_t>(numPoints) + 1, 0);
    for (const Segment& g : s.Segs)
    {
      ++this->Start[g.A + 1];
      ++this->Start[g.B + 1];
    }
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      this->Start[i + 1] += this->Start[i];
    }
    this->Incident.resize(static_cast<size_t>(this->Start[numPoints]));
    std::vector<vtkIdType> fill(this->Start.begin(), this->Start.end() - 1);
    for (vtkIdType g = 0; g < numSegs; ++g)
    {
      this->Incident[fill[s.Segs[g].A]++] = g;
      this->Incident[fill[s.Segs[g].B]++] = g;
    }
  }

  bool SameClass(vtkIdType s, vtkIdType t) const
  {
    return this->Segs[s].Object == this->Segs[t].Object &&
      (this->Merge || this->Segs[s].Type == this->Segs[t].Type);
  }
  vtkIdType Other(vtkIdType s, vtkIdType p) const
  {
    return this->Segs[s].A == p ? this->Segs[s].B : this->Segs[s].A;
  }
  // The segment that continues s through point p, or -1 where the path ends.
  vtkIdType Next(vtkIdType s, vtkIdType p) const
  {
    vtkIdType found = -1, count = 0;
    for (vtkIdType j = this->Start[p]; j < this->Start[p + 1]; ++j)
    {
      const vtkIdType t = this->Incident[j];
      if (this->SameClass(s, t))
      {
        if (++count > 2)
        {
          return -1; // a junction: no need to count the rest (a hub of thousands)
        }
        if (t != s)
        {
          found = t;
        }
      }
    }
    return count == 2 ? found : -1;
  }
};

// ---- Stage 3: the output polylines and their arrays.
// ---- Contours that follow the previous frame's (FollowPreviousContours).
// The last frame's contour points: where they were and the PathParameter they had.
struct ContourHistory
{
  vtkNew<vtkPoints> Points;
  std::vector<double> Parameter, Length;
  std::vector<int> Object;
  vtkNew<vtkStaticPointLocator> Locator;
  vtkNew<vtkPolyData> Data;
  bool Built = false;

  void Clear()
  {
    this->Points->Initialize();
    this->Points->SetDataTypeToDouble();
    this->Parameter.clear();
    this->Length.clear();
    this->Object.clear();
    this->Built = false;
  }
  void Add(const double x[3], double t, double length, int object)
  {
    this->Points->InsertNextPoint(x);
    this->Parameter.push_back(t);
    this->Length.push_back(length);
    this->Object.push_back(object);
  }
  void Build()
  {
    this->Data->SetPoints(this->Points);
    this->Locator->SetDataSet(this->Data);
    this->Built = this->Points->GetNumberOfPoints() > 0;
    if (this->Built)
    {
      this->Locator->BuildLocator();
    }
  }
};

// The arc length at every point of a path.
std::vector<double> ArcLengths(const std::vector<vtkIdType>& pts, const Segments& in)
{
  std::vector<double> s(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i)
  {
    const auto& x = in.Points[pts[i]];
    const auto& y = in.Points[pts[i - 1]];
    s[i] = s[i - 1] +
      std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
        (x[2] - y[2]) * (x[2] - y[2]));
  }
  return s;
}

// Turn a contour path so that its PathParameter follows the previous frame's at the same
// places (the nearest previous contour point of its object within `radius`): a closed
// loop starts where the previous parameter was 0 and runs the same way; an open path runs
// from the end whose parameters agree best. Unmatched paths stay as they are.
void FollowPrevious(const ContourHistory& h, double radius, int object, bool closed,
  std::vector<vtkIdType>& pts, std::vector<vtkIdType>& segs, const Segments& in)
{
  const std::vector<double> s = ArcLengths(pts, in);
  const double L = s.back();
  if (!h.Built || !(L > 0))
  {
    return;
  }
  // Matches: (arc length here, parameter there, that path's length).
  struct Match
  {
    double S, T, Length;
  };
  std::vector<Match> matches;
  const size_t n = closed ? pts.size() - 1 : pts.size();
  for (size_t i = 0; i < n; ++i)
  {
    double d2;
    const vtkIdType id =
      h.Locator->FindClosestPointWithinRadius(radius, in.Points[pts[i]].data(), d2);
    if (id >= 0 && h.Object[static_cast<size_t>(id)] == object)
    {
      matches.push_back(
        { s[i], h.Parameter[static_cast<size_t>(id)], h.Length[static_cast<size_t>(id)] });
    }
  }
  if (matches.size() < 2)
  {
    return;
  }
  if (closed)
  {
    // The start's arc length, on the circle of circumference L, for either direction:
    // the circular mean of s - t (same way) or s + t (the other way).
    double sum[2][2] = { { 0, 0 }, { 0, 0 } };
    for (const Match& m : matches)
    {
      for (int d = 0; d < 2; ++d)
      {
        const double a = 2 * vtkMath::Pi() * (d == 0 ? m.S - m.T : m.S + m.T) / L;
        sum[d][0] += std::cos(a);
        sum[d][1] += std::sin(a);
      }
    }
    const int d = std::hypot(sum[1][0], sum[1][1]) > std::hypot(sum[0][0], sum[0][1]) ? 1 : 0;
    double start = std::atan2(sum[d][1], sum[d][0]) * L / (2 * vtkMath::Pi());
    start = start < 0 ? start + L : start;
    // The vertex nearest that arc length (on the circle).
    size_t j = 0;
    double best = HUGE_VAL;
    for (size_t i = 0; i < n; ++i)
    {
      const double gap = std::fabs(s[i] - start);
      const double around = std::min(gap, L - gap);
      if (around < best)
      {
        best = around;
        j = i;
      }
    }
    std::vector<vtkIdType> p2, s2;
    for (size_t k = 0; k < n; ++k)
    {
      p2.push_back(pts[(j + k) % n]);
      s2.push_back(segs[(j + k) % n]);
    }
    p2.push_back(pts[j]);
    if (d == 1)
    {
      std::reverse(p2.begin(), p2.end());
      std::reverse(s2.begin(), s2.end());
    }
    pts.swap(p2);
    segs.swap(s2);
    return;
  }
  // Open: the direction whose parameters differ least (median) from the previous ones.
  std::vector<double> forward, backward;
  for (const Match& m : matches)
  {
    forward.push_back(std::fabs(m.S - m.T));
    backward.push_back(std::fabs(L - m.S - m.T));
  }
  auto median = [](std::vector<double>& v)
  {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  if (median(backward) < median(forward))
  {
    std::reverse(pts.begin(), pts.end());
    std::reverse(segs.begin(), segs.end());
  }
}

struct PathOutput
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Lines;
  vtkNew<vtkIntArray> PathIdP, ObjectP, PathIdC, ObjectC;
  vtkNew<vtkDoubleArray> ParamP, LengthC;
  vtkNew<vtkUnsignedCharArray> TypeP, TypeC, ClosedC;
  vtkNew<vtkFloatArray> NormalP;
  vtkNew<vtkIdTypeArray> FacesP;

  PathOutput()
  {
    this->Points->SetDataTypeToDouble();
    this->PathIdP->SetName(vtkIllustration::PathIdArray);
    this->ParamP->SetName(vtkIllustration::PathParameterArray);
    this->TypeP->SetName(vtkIllustration::EdgeTypeArray);
    this->ObjectP->SetName(vtkIllustration::ObjectIdArray);
    this->NormalP->SetName(vtkIllustration::NormalsArray);
    this->NormalP->SetNumberOfComponents(3);
    this->FacesP->SetName(vtkIllustration::SegmentFaceIdsArray);
    this->FacesP->SetNumberOfComponents(2);
    this->PathIdC->SetName(vtkIllustration::PathIdArray);
    this->TypeC->SetName(vtkIllustration::EdgeTypeArray);
    this->ObjectC->SetName(vtkIllustration::ObjectIdArray);
    this->LengthC->SetName(vtkIllustration::PathLengthArray);
    this->ClosedC->SetName(vtkIllustration::ClosedArray);
  }

  // One path: its points, PathParameter by arc length, the normal of each point (mean of
  // the segments on either side) and the faces of the segment starting there.
  void Add(int pathId, const std::vector<vtkIdType>& pathPts,
    const std::vector<vtkIdType>& pathSegs, bool closed, const Segments& in)
  {
    const std::vector<Segment>& segs = in.Segs;
    const size_t n = pathPts.size();
    std::vector<vtkIdType> ids(n);
    double length = 0.0;
    for (size_t i = 0; i < n; ++i)
    {
      const auto& x = in.Points[pathPts[i]];
      if (i > 0)
      {
        const auto& y = in.Points[pathPts[i - 1]];
        length += std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
          (x[2] - y[2]) * (x[2] - y[2]));
      }
      ids[i] = this->Points->InsertNextPoint(x.data());
      this->PathIdP->InsertNextValue(pathId);
      this->ParamP->InsertNextValue(length);
      const Segment& own = segs[pathSegs[i < n - 1 ? i : n - 2]];
      this->TypeP->InsertNextValue(own.Type);
      this->ObjectP->InsertNextValue(own.Object);
      const Segment* before =
        i > 0 ? &segs[pathSegs[i - 1]] : (closed ? &segs[pathSegs.back()] : nullptr);
      const Segment* after =
        i < n - 1 ? &segs[pathSegs[i]] : (closed ? &segs[pathSegs.front()] : nullptr);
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
      this->NormalP->InsertNextTuple3(nrm[0], nrm[1], nrm[2]);
      vtkIdType faces[2] = { -1, -1 };
      if (i < n - 1)
      {
        faces[0] = segs[pathSegs[i]].Faces[0];
        faces[1] = segs[pathSegs[i]].Faces[1];
      }
      this->FacesP->InsertNextTypedTuple(faces);
    }
    this->Lines->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
    const Segment& first = segs[pathSegs.front()];
    this->PathIdC->InsertNextValue(pathId);
    this->TypeC->InsertNextValue(first.Type);
    this->ObjectC->InsertNextValue(first.Object);
    this->LengthC->InsertNextValue(length);
    this->ClosedC->InsertNextValue(closed ? 1 : 0);
  }

  void Fill(vtkPolyData* output)
  {
    output->SetPoints(this->Points);
    output->SetLines(this->Lines);
    vtkPointData* pd = output->GetPointData();
    pd->AddArray(this->PathIdP);
    pd->AddArray(this->ParamP);
    pd->AddArray(this->TypeP);
    pd->AddArray(this->ObjectP);
    pd->SetNormals(this->NormalP);
    pd->AddArray(this->FacesP);
    vtkCellData* ocd = output->GetCellData();
    ocd->AddArray(this->PathIdC);
    ocd->AddArray(this->TypeC);
    ocd->AddArray(this->ObjectC);
    ocd->AddArray(this->LengthC);
    ocd->AddArray(this->ClosedC);
  }
};
}

struct vtkFeatureLineChainer::HistoryData : ContourHistory
{
};

//------------------------------------------------------------------------------
vtkFeatureLineChainer::vtkFeatureLineChainer()
  : History(new HistoryData)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->History->Clear();
}

//------------------------------------------------------------------------------
vtkFeatureLineChainer::~vtkFeatureLineChainer()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkFeatureLineChainer::ResetContourHistory()
{
  this->History->Clear();
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkFeatureLineChainer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const std::string bad = vtkIllustration::CheckArraySizes(input);
  if (!bad.empty())
  {
    vtkErrorMacro(<< "Cannot chain the lines: " << bad << ".");
  }
  const bool any = input->GetLines() && input->GetNumberOfLines() > 0 && input->GetPoints();
  Segments in;
  bool read = true;
  if (bad.empty() && any && !(read = in.Read(input)))
  {
    vtkErrorMacro(<< in.Error);
  }
  // In a distributed run process 0 alone has lines: every process fails with it, so that
  // none waits for it downstream.
  if (!vtkIllustration::AllSucceeded(
        vtkIllustration::Distributed(this->Controller), bad.empty() && read))
  {
    return 0;
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  if (!any)
  {
    return 1;
  }
  const Incidence graph(in, this->MergeEdgeTypes);
  const vtkIdType numSegs = static_cast<vtkIdType>(in.Segs.size());

  // ---- Walk the paths, in the order of their first segment.
  vtkIllustration::AbortCheck abort(this);
  int piece = 0, pieces = 1;
  if (vtkIllustration::Distributed(this->Controller))
  {
    // Process 0 holds every line (the others none): all its paths are its piece.
  }
  else if (!vtkIllustration::RequestedPiece(outputVector->GetInformationObject(0), piece, pieces))
  {
    vtkErrorMacro(<< "Piece "
                  << outputVector->GetInformationObject(0)->Get(
                       vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
                  << " of "
                  << outputVector->GetInformationObject(0)->Get(
                       vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
                  << " does not exist.");
    return 0;
  }
  PathOutput out;
  // Contours that follow the previous frame's: matched within 2 % of the lines' extent.
  const bool follow = this->FollowPreviousContours;
  if (!follow)
  {
    this->History->Clear();
  }
  ContourHistory next;
  next.Clear();
  double radius = 0;
  {
    double b[6];
    input->GetBounds(b);
    radius = 0.02 *
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4]));
  }
  std::vector<char> visited(static_cast<size_t>(numSegs), 0);
  std::vector<vtkIdType> pathPts, pathSegs;
  int pathId = 0;
  // Paths anchored on the model (boundaries, borders, creases: their segments are the
  // same in every view) first, then the view's contours: the anchored paths keep their
  // PathId, start and PathParameter from frame to frame.
  std::vector<vtkIdType> order;
  order.reserve(static_cast<size_t>(numSegs));
  for (int pass = 0; pass < 2; ++pass)
  {
    for (vtkIdType s = 0; s < numSegs; ++s)
    {
      if (Anchored(in.Segs[s].Type) == (pass == 0))
      {
        order.push_back(s);
      }
    }
  }
  for (vtkIdType k = 0; k < numSegs; ++k)
  {
    const vtkIdType s0 = order[static_cast<size_t>(k)];
    if (visited[s0])
    {
      continue;
    }
    if (k % 4096 == 0)
    {
      this->UpdateProgress(static_cast<double>(k) / numSegs);
      if (abort())
      {
        break;
      }
    }
    // Walk backwards to the start of the path (or once around a loop).
    vtkIdType cur = s0, p = in.Segs[s0].A;
    bool closed = false;
    for (;;)
    {
      const vtkIdType t = graph.Next(cur, p);
      if (t < 0)
      {
        break;
      }
      if (t == s0)
      {
        closed = true;
        break;
      }
      p = graph.Other(t, p);
      cur = t;
    }
    if (closed)
    {
      cur = s0;
      p = in.Segs[s0].A;
    }
    // Walk forwards, collecting points and segments.
    pathPts.assign(1, p);
    pathSegs.clear();
    for (;;)
    {
      visited[cur] = 1;
      pathSegs.push_back(cur);
      p = graph.Other(cur, p);
      pathPts.push_back(p);
      const vtkIdType t = graph.Next(cur, p);
      if (t < 0 || visited[t])
      {
        break;
      }
      cur = t;
    }
    closed = pathPts.size() > 2 && pathPts.front() == pathPts.back();
    const Segment& first = in.Segs[pathSegs.front()];
    if (follow &&
      std::none_of(
        pathSegs.begin(), pathSegs.end(), [&in](vtkIdType g) { return Anchored(in.Segs[g].Type); }))
    {
      FollowPrevious(*this->History, radius, first.Object, closed, pathPts, pathSegs, in);
      const std::vector<double> s = ArcLengths(pathPts, in);
      for (size_t i = 0; i < pathPts.size(); ++i)
      {
        next.Add(in.Points[pathPts[i]].data(), s[i], s.back(), first.Object);
      }
    }
    if (pathId % pieces == piece) // another piece's path keeps its PathId all the same
    {
      out.Add(pathId, pathPts, pathSegs, closed, in);
    }
    ++pathId;
  }
  if (abort.Aborted())
  {
    output->Initialize(); // nothing half-made goes downstream (the object names do)
    output->GetFieldData()->PassData(input->GetFieldData());
    return 1;
  }
  if (follow)
  {
    this->History->Clear();
    this->History->Points->ShallowCopy(next.Points); // next is dropped: share its array
    this->History->Parameter.swap(next.Parameter);
    this->History->Length.swap(next.Length);
    this->History->Object.swap(next.Object);
    this->History->Build();
  }
  out.Fill(output);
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
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "MergeEdgeTypes: " << this->MergeEdgeTypes << "\n";
  os << indent << "FollowPreviousContours: " << this->FollowPreviousContours << "\n";
}
