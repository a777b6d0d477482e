// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineVisibilityFilter.h"

#include "vtkEmbreeOccluderLocator.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationProjection.h"
#include "vtkIllustrationView.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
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
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkLineVisibilityFilter);
vtkCxxSetObjectMacro(vtkLineVisibilityFilter, Controller, vtkMultiProcessController);
vtkCxxSetObjectMacro(vtkLineVisibilityFilter, View, vtkIllustrationView);
vtkCxxSetObjectMacro(vtkLineVisibilityFilter, Locator, vtkEmbreeOccluderLocator);
vtkCxxSetObjectMacro(vtkLineVisibilityFilter, ObjectHierarchy, vtkIllustrationObjectHierarchy);

namespace
{
using vtkIllustration::Projection;

struct OutPoint
{
  vtkIdType Segment; // input segment start (point index within the cell)
  double U;          // parameter along that segment
  int Value;         // surfaces in front (-1 behind the eye, ThroughContext)
  bool StartsRun;    // first point of a new piece
};

// Pieces shorter than minLength pixels take the value of a neighbouring piece (the one
// on the far side of a path end, the one both neighbours share, or the longer one),
// and neighbours of equal value are joined. This removes the slivers left where a line
// ends exactly on an occluding contour.
template <typename ScreenFn>
void AbsorbShortPieces(std::vector<OutPoint>& out, double minLength, ScreenFn&& screen)
{
  std::vector<std::vector<OutPoint>> runs;
  for (const OutPoint& op : out)
  {
    if (op.StartsRun || runs.empty())
    {
      runs.emplace_back();
    }
    runs.back().push_back(op);
  }
  if (runs.size() < 2)
  {
    return;
  }
  auto length = [&](const std::vector<OutPoint>& run)
  {
    double total = 0.0, px = 0, py = 0;
    bool have = false;
    for (const OutPoint& op : run)
    {
      double x, y;
      if (!screen(op, x, y))
      {
        return HUGE_VAL; // behind the eye: never absorbed
      }
      if (have)
      {
        total += std::hypot(x - px, y - py);
      }
      px = x;
      py = y;
      have = true;
    }
    return total;
  };
  std::vector<double> lengths;
  for (const auto& run : runs)
  {
    lengths.push_back(length(run));
  }
  while (runs.size() > 1)
  {
    size_t shortest = 0;
    for (size_t r = 1; r < runs.size(); ++r)
    {
      if (lengths[r] < lengths[shortest])
      {
        shortest = r;
      }
    }
    if (!(lengths[shortest] < minLength))
    {
      break;
    }
    size_t nb;
    if (shortest == 0)
    {
      nb = 1;
    }
    else if (shortest + 1 == runs.size())
    {
      nb = shortest - 1;
    }
    else if (runs[shortest - 1][0].Value == runs[shortest + 1][0].Value)
    {
      nb = shortest - 1;
    }
    else
    {
      nb = lengths[shortest - 1] >= lengths[shortest + 1] ? shortest - 1 : shortest + 1;
    }
    const int value = runs[nb][0].Value;
    for (OutPoint& op : runs[shortest])
    {
      op.Value = value;
    }
    // Join every pair of neighbours that now share a value.
    for (size_t r = 0; r + 1 < runs.size();)
    {
      if (runs[r][0].Value == runs[r + 1][0].Value)
      {
        runs[r].insert(runs[r].end(), runs[r + 1].begin() + 1, runs[r + 1].end());
        lengths[r] += lengths[r + 1];
        runs.erase(runs.begin() + r + 1);
        lengths.erase(lengths.begin() + r + 1);
      }
      else
      {
        ++r;
      }
    }
  }
  out.clear();
  for (auto& run : runs)
  {
    for (size_t k = 0; k < run.size(); ++k)
    {
      run[k].StartsRun = k == 0;
      out.push_back(run[k]);
    }
  }
}

// Per input point, the distance within which a smooth-contour point ignores hits: `factor`
// times the longest edge of the face it lies on (its SegmentFaceIds). Empty when the
// lines have no smooth contours.
std::vector<double> ClearanceOfSmoothContours(
  vtkPolyData* lines, vtkPolyData* occluders, double factor)
{
  std::vector<double> clearance;
  vtkDataArray* type = lines->GetPointData()->GetArray(vtkIllustration::EdgeTypeArray);
  auto* faces = vtkIdTypeArray::SafeDownCast(
    lines->GetPointData()->GetArray(vtkIllustration::SegmentFaceIdsArray));
  vtkCellArray* polys = occluders ? occluders->GetPolys() : nullptr;
  if (!(factor > 0) || !type || !faces || faces->GetNumberOfComponents() != 2 || !polys ||
    !occluders->GetPoints() || occluders->GetNumberOfVerts() + occluders->GetNumberOfLines() > 0)
  {
    return clearance;
  }
  const vtkIdType numPoints = lines->GetNumberOfPoints();
  const vtkIdType numFaces = polys->GetNumberOfCells();
  vtkPoints* pts = occluders->GetPoints();
  vtkNew<vtkIdList> corners;
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (static_cast<int>(type->GetComponent(i, 0)) != vtkFeatureLineExtractor::SMOOTH_CONTOUR)
    {
      continue;
    }
    vtkIdType f[2];
    faces->GetTypedTuple(i, f);
    if (f[0] < 0 || f[0] >= numFaces)
    {
      continue;
    }
    clearance.resize(static_cast<size_t>(numPoints), 0.0);
    polys->GetCellAtId(f[0], corners);
    double longest = 0.0;
    for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
    {
      double a[3], b[3];
      pts->GetPoint(corners->GetId(k), a);
      pts->GetPoint(corners->GetId((k + 1) % corners->GetNumberOfIds()), b);
      longest = std::max(longest, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
    }
    clearance[static_cast<size_t>(i)] = factor * longest;
  }
  return clearance;
}

// A point that nothing hides, seen through a context surface of another object: its own
// value, so that pieces are split where a line passes behind a context object.
constexpr int ThroughContext = -2;

// Number of surfaces in front of a point (binary mode: 0 or 1); -1 behind the eye;
// ThroughContext when only context surfaces are (and Context asks for them).
struct Visibility
{
  const Projection& View;
  const vtkEmbreeOccluderLocator* Locator;
  bool Count;
  double TNear, Merge;
  bool Context;

  int operator()(
    const double p[3], const vtkIdType* ignore, int numIgnore, double clearance, int object) const
  {
    double dir[3], dist;
    this->View.TowardsViewer(p, dir, dist);
    if (!this->View.IsParallel())
    {
      // Behind the eye, or at it: not drawable.
      const double* d = this->View.GetDirection();
      const double* e = this->View.GetEye();
      if ((p[0] - e[0]) * d[0] + (p[1] - e[1]) * d[1] + (p[2] - e[2]) * d[2] <= 0.0)
      {
        return -1;
      }
    }
    bool through = false;
    const int hits = this->Locator->Occluders(p, dir, std::max(this->TNear, clearance), dist,
      ignore, numIgnore, this->Count, this->Merge, object, this->Context ? &through : nullptr);
    return through ? ThroughContext : hits;
  }
};

// ---- Trace every line: sample each segment every Spacing pixels, bisect each change of
// visibility to Tolerance pixels, absorb slivers.
struct TraceLines
{
  vtkPolyData* Input;
  const std::vector<std::vector<vtkIdType>>& CellPoints;
  const Projection& View;
  const Visibility& Visible;
  vtkIdTypeArray* FaceIds;
  vtkDataArray* Objects;                // ObjectId per cell, or null
  const std::vector<double>& Clearance; // per input point; empty: none
  double Spacing, Tolerance, MinimumPiece, OffScreenLength;
  vtkIllustration::AbortCheck& Abort;
  std::vector<std::vector<OutPoint>>& Results;
  std::atomic<vtkIdType> Rays{ 0 };

  void operator()(vtkIdType begin, vtkIdType end)
  {
    vtkIdType rays = 0;
    for (vtkIdType c = begin; c < end && !this->Abort(); ++c)
    {
      rays += this->TraceCell(c);
    }
    this->Rays += rays;
  }

  vtkIdType TraceCell(vtkIdType c)
  {
    const std::vector<vtkIdType>& ids = this->CellPoints[c];
    const size_t n = ids.size();
    if (n < 2)
    {
      return 0;
    }
    vtkPoints* inPoints = this->Input->GetPoints();
    vtkIdType rays = 0;
    // The line's object: context objects hide only their own lines.
    const int object = this->Objects ? static_cast<int>(this->Objects->GetComponent(c, 0)) : -1;
    std::vector<OutPoint>& out = this->Results[c];
    std::vector<double> px(n), py(n);
    std::vector<char> onScreen(n);
    std::vector<int> vertexValue(n);
    // Smooth contours lie on the smooth surface, inside the faceted one around them: hits
    // within their clearance (a few faces' size) are that same surface, not occluders.
    auto clearance = [&](size_t i)
    { return this->Clearance.empty() ? 0.0 : this->Clearance[static_cast<size_t>(ids[i])]; };
    auto faces = [&](size_t i, vtkIdType* f)
    {
      if (this->FaceIds && i < n - 1)
      {
        this->FaceIds->GetTypedTuple(ids[i], f);
      }
      else
      {
        f[0] = f[1] = -1;
      }
    };
    for (size_t i = 0; i < n; ++i)
    {
      double p[3];
      inPoints->GetPoint(ids[i], p);
      onScreen[i] = this->View.ToImage(p, px[i], py[i]) ? 1 : 0;
      vtkIdType ignore[4];
      faces(i, ignore);
      if (i > 0)
      {
        faces(i - 1, ignore + 2);
      }
      else
      {
        ignore[2] = ignore[3] = -1;
      }
      vertexValue[i] =
        this->Visible(p, ignore, 4, std::max(clearance(i), i > 0 ? clearance(i - 1) : 0.0), object);
      ++rays;
    }
    out.push_back({ 0, 0.0, vertexValue[0], true });
    for (size_t i = 0; i + 1 < n; ++i)
    {
      double a[3], b[3];
      inPoints->GetPoint(ids[i], a);
      inPoints->GetPoint(ids[i + 1], b);
      vtkIdType ignore[2];
      faces(i, ignore);
      const double near = std::max(clearance(i), clearance(i + 1));
      auto value = [&](double u)
      {
        double p[3];
        for (int k = 0; k < 3; ++k)
        {
          p[k] = a[k] + u * (b[k] - a[k]);
        }
        ++rays;
        return this->Visible(p, ignore, 2, near, object);
      };
      const double lengthPx = onScreen[i] && onScreen[i + 1]
        ? std::hypot(px[i + 1] - px[i], py[i + 1] - py[i])
        : this->OffScreenLength;
      const int samples =
        static_cast<int>(std::min(4096.0, std::max(1.0, std::ceil(lengthPx / this->Spacing))));
      double uPrev = 0.0;
      int vPrev = vertexValue[i];
      for (int k = 1; k <= samples; ++k)
      {
        const double uNext = static_cast<double>(k) / samples;
        const int vNext = k == samples ? vertexValue[i + 1] : value(uNext);
        double lo = uPrev, hi = uNext;
        int vLo = vPrev;
        while (vLo != vNext)
        {
          // Bisect for the first change after lo.
          int vHi = vNext;
          double h = hi;
          while ((h - lo) * std::max(lengthPx, 1e-9) > this->Tolerance && (h - lo) > 1e-12)
          {
            const double mid = 0.5 * (lo + h);
            const int vm = value(mid);
            if (vm == vLo)
            {
              lo = mid;
            }
            else
            {
              h = mid;
              vHi = vm;
            }
          }
          const double u = 0.5 * (lo + h);
          out.push_back({ static_cast<vtkIdType>(i), u, vLo, false });
          out.push_back({ static_cast<vtkIdType>(i), u, vHi, true });
          lo = h;
          vLo = vHi;
        }
        uPrev = uNext;
        vPrev = vNext;
      }
      out.push_back({ static_cast<vtkIdType>(i + 1), 0.0, vertexValue[i + 1], false });
    }
    if (this->MinimumPiece > 0.0)
    {
      auto screen = [&](const OutPoint& op, double& x, double& y)
      {
        double a[3], b[3], p[3];
        inPoints->GetPoint(ids[op.Segment], a);
        if (op.U == 0.0)
        {
          return this->View.ToImage(a, x, y);
        }
        inPoints->GetPoint(ids[op.Segment + 1], b);
        for (int k = 0; k < 3; ++k)
        {
          p[k] = a[k] + op.U * (b[k] - a[k]);
        }
        return this->View.ToImage(p, x, y);
      };
      AbsorbShortPieces(out, this->MinimumPiece, screen);
    }
    return rays;
  }
};

// ---- Distributed runs: every process traces every line against its own piece of the
// occluders, and process 0 combines, point by point, what lies in front.

// The whole scene's value at a point from the processes' values there: behind the eye
// for all or none; the surfaces in front add up (binary: any hides); a point that
// nothing hides is seen through context when any process saw context in front of it.
int CombineValues(const std::vector<int>& values, bool count)
{
  int hits = 0;
  bool through = false;
  for (int v : values)
  {
    if (v == -1)
    {
      return -1;
    }
    if (v == ThroughContext)
    {
      through = true;
    }
    else if (v > 0)
    {
      hits = count ? std::min(hits + v, 64) : 1;
    }
  }
  return hits > 0 ? hits : (through ? ThroughContext : 0);
}

// One process's trace of one line as a step function: the value at each vertex and the
// changes (u, value after) along each segment, in order.
struct Steps
{
  std::vector<int> Vertex;
  std::vector<std::vector<std::pair<double, int>>> Changes;
};

// Read a trace written by TraceLines::TraceCell (without absorbing short pieces): the
// vertex points (U = 0) and, between them, pairs of points at one U (the value before,
// then the value after a change).
void ReadSteps(const double* data, vtkIdType count, size_t numPoints, Steps& steps)
{
  steps.Vertex.assign(numPoints, 0);
  steps.Changes.assign(numPoints > 0 ? numPoints - 1 : 0, {});
  for (vtkIdType k = 0; k < count; ++k)
  {
    const double* op = data + 4 * k;
    const size_t segment = static_cast<size_t>(op[0]);
    const int value = static_cast<int>(op[2]);
    if (op[1] == 0.0)
    {
      if (segment < numPoints)
      {
        steps.Vertex[segment] = value;
      }
    }
    else if (op[3] != 0.0 && segment < steps.Changes.size())
    {
      steps.Changes[segment].emplace_back(op[1], value);
    }
  }
}

// The trace of one line for the whole scene, in TraceCell's form, from every process's.
std::vector<OutPoint> MergeSteps(const std::vector<Steps>& all, size_t numPoints, bool count)
{
  std::vector<OutPoint> out;
  if (numPoints < 2 || all.empty())
  {
    return out;
  }
  std::vector<int> current(all.size());
  auto vertexValue = [&](size_t i)
  {
    for (size_t r = 0; r < all.size(); ++r)
    {
      current[r] = all[r].Vertex[i];
    }
    return CombineValues(current, count);
  };
  out.push_back({ 0, 0.0, vertexValue(0), true });
  struct Change
  {
    double U;
    size_t Process;
    int Value;
  };
  std::vector<Change> changes;
  for (size_t i = 0; i + 1 < numPoints; ++i)
  {
    int value = vertexValue(i); // sets `current` to every process's value at vertex i
    changes.clear();
    for (size_t r = 0; r < all.size(); ++r)
    {
      for (const auto& c : all[r].Changes[i])
      {
        changes.push_back({ c.first, r, c.second });
      }
    }
    std::sort(changes.begin(), changes.end(),
      [](const Change& a, const Change& b)
      { return a.U < b.U || (a.U == b.U && a.Process < b.Process); });
    for (size_t k = 0; k < changes.size();)
    {
      const double u = changes[k].U;
      for (; k < changes.size() && changes[k].U == u; ++k)
      {
        current[changes[k].Process] = changes[k].Value;
      }
      const int next = CombineValues(current, count);
      if (next != value)
      {
        out.push_back({ static_cast<vtkIdType>(i), u, value, false });
        out.push_back({ static_cast<vtkIdType>(i), u, next, true });
        value = next;
      }
    }
    out.push_back({ static_cast<vtkIdType>(i + 1), 0.0, vertexValue(i + 1), false });
  }
  return out;
}

// Gather every process's traces on process 0 and combine them there, short pieces then
// absorbed; false on the other processes.
bool CombineTraces(vtkMultiProcessController* controller, vtkPolyData* lines,
  const std::vector<std::vector<vtkIdType>>& cellPoints, const Projection& view,
  std::vector<std::vector<OutPoint>>& results, bool count, double minimumPiece)
{
  // Each process's traces, flat: per line its number of points, then 4 numbers each.
  std::vector<double> mine;
  for (const auto& cell : results)
  {
    mine.push_back(static_cast<double>(cell.size()));
    for (const OutPoint& op : cell)
    {
      mine.insert(mine.end(),
        { static_cast<double>(op.Segment), op.U, static_cast<double>(op.Value),
          op.StartsRun ? 1.0 : 0.0 });
    }
  }
  const int numProcs = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  const vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(static_cast<size_t>(numProcs), 0), offsets(lengths.size(), 0);
  controller->Gather(&length, lengths.data(), 1, 0);
  std::vector<double> all;
  if (rank == 0)
  {
    vtkIdType total = 0;
    for (int r = 0; r < numProcs; ++r)
    {
      offsets[static_cast<size_t>(r)] = total;
      total += lengths[static_cast<size_t>(r)];
    }
    all.resize(static_cast<size_t>(total));
  }
  controller->GatherV(mine.data(), all.data(), length, lengths.data(), offsets.data(), 0);
  if (rank != 0)
  {
    return false;
  }
  std::vector<size_t> at(static_cast<size_t>(numProcs));
  for (int r = 0; r < numProcs; ++r)
  {
    at[static_cast<size_t>(r)] = static_cast<size_t>(offsets[static_cast<size_t>(r)]);
  }
  std::vector<Steps> steps(static_cast<size_t>(numProcs));
  vtkPoints* points = lines->GetPoints();
  for (size_t c = 0; c < results.size(); ++c)
  {
    const std::vector<vtkIdType>& ids = cellPoints[c];
    for (size_t r = 0; r < steps.size(); ++r)
    {
      const vtkIdType n = static_cast<vtkIdType>(all[at[r]]);
      ReadSteps(all.data() + at[r] + 1, n, ids.size(), steps[r]);
      at[r] += 1 + 4 * static_cast<size_t>(n);
    }
    results[c] = MergeSteps(steps, ids.size(), count);
    if (minimumPiece > 0.0 && !results[c].empty())
    {
      auto screen = [&](const OutPoint& op, double& x, double& y)
      {
        double a[3], b[3], p[3];
        points->GetPoint(ids[op.Segment], a);
        if (op.U == 0.0)
        {
          return view.ToImage(a, x, y);
        }
        points->GetPoint(ids[op.Segment + 1], b);
        for (int k = 0; k < 3; ++k)
        {
          p[k] = a[k] + op.U * (b[k] - a[k]);
        }
        return view.ToImage(p, x, y);
      };
      AbsorbShortPieces(results[c], minimumPiece, screen);
    }
  }
  return true;
}

// ---- The pieces as polylines: point data interpolated, cell data copied, Visible
// (and QuantitativeInvisibility) on both.
void AssemblePieces(vtkPolyData* input, const std::vector<std::vector<vtkIdType>>& cellPoints,
  const std::vector<std::vector<OutPoint>>& results, bool countQI, vtkPolyData* output)
{
  vtkPoints* inPoints = input->GetPoints();
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  vtkPointData* outPD = output->GetPointData();
  vtkCellData* outCD = output->GetCellData();
  vtkIdType total = 0;
  for (const auto& r : results)
  {
    total += static_cast<vtkIdType>(r.size());
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(inPoints->GetDataType());
  outPoints->Allocate(total);
  outPD->InterpolateAllocate(inPD, total);
  outCD->CopyAllocate(inCD);
  vtkNew<vtkUnsignedCharArray> visibleP;
  visibleP->SetName(vtkIllustration::VisibleArray);
  visibleP->Allocate(total);
  vtkNew<vtkUnsignedCharArray> visibleC;
  visibleC->SetName(vtkIllustration::VisibleArray);
  vtkNew<vtkIntArray> qiP;
  qiP->SetName(vtkIllustration::QuantitativeInvisibilityArray);
  vtkNew<vtkIntArray> qiC;
  qiC->SetName(vtkIllustration::QuantitativeInvisibilityArray);
  vtkNew<vtkCellArray> outLines;
  std::vector<vtkIdType> piece;
  for (size_t c = 0; c < results.size(); ++c)
  {
    const std::vector<OutPoint>& r = results[c];
    const std::vector<vtkIdType>& ids = cellPoints[c];
    piece.clear();
    int pieceValue = 0;
    // The Visible class and the surfaces in front (QuantitativeInvisibility) of a value.
    auto visibleClass = [](int value) -> unsigned char
    {
      return value == 0           ? vtkIllustration::VISIBLE
        : value == ThroughContext ? vtkIllustration::VISIBLE_THROUGH_CONTEXT
                                  : vtkIllustration::HIDDEN;
    };
    auto inFront = [](int value) { return value == ThroughContext ? 0 : value; };
    auto flush = [&]()
    {
      if (piece.size() >= 2)
      {
        const vtkIdType cellId =
          outLines->InsertNextCell(static_cast<vtkIdType>(piece.size()), piece.data());
        outCD->CopyData(inCD, static_cast<vtkIdType>(c), cellId);
        visibleC->InsertNextValue(visibleClass(pieceValue));
        qiC->InsertNextValue(inFront(pieceValue));
      }
      piece.clear();
    };
    for (const OutPoint& op : r)
    {
      if (op.StartsRun)
      {
        flush();
        pieceValue = op.Value;
      }
      double x[3];
      vtkIdType id;
      if (op.U == 0.0)
      {
        inPoints->GetPoint(ids[op.Segment], x);
        id = outPoints->InsertNextPoint(x);
        outPD->CopyData(inPD, ids[op.Segment], id);
      }
      else
      {
        double a[3], b[3];
        inPoints->GetPoint(ids[op.Segment], a);
        inPoints->GetPoint(ids[op.Segment + 1], b);
        for (int j = 0; j < 3; ++j)
        {
          x[j] = a[j] + op.U * (b[j] - a[j]);
        }
        id = outPoints->InsertNextPoint(x);
        outPD->InterpolateEdge(inPD, id, ids[op.Segment], ids[op.Segment + 1], op.U);
      }
      visibleP->InsertNextValue(visibleClass(pieceValue));
      qiP->InsertNextValue(inFront(pieceValue));
      piece.push_back(id);
    }
    flush();
  }
  output->SetPoints(outPoints);
  output->SetLines(outLines);
  outPD->AddArray(visibleP);
  outCD->AddArray(visibleC);
  if (countQI)
  {
    outPD->AddArray(qiP);
    outCD->AddArray(qiC);
  }
}
}

//------------------------------------------------------------------------------
vtkLineVisibilityFilter::vtkLineVisibilityFilter()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(2);
  this->Locator = vtkEmbreeOccluderLocator::New();
}

//------------------------------------------------------------------------------
vtkLineVisibilityFilter::~vtkLineVisibilityFilter()
{
  this->SetController(nullptr);
  this->SetView(nullptr);
  this->SetLocator(nullptr);
  this->SetObjectHierarchy(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineVisibilityFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkObject* o : { static_cast<vtkObject*>(this->View), static_cast<vtkObject*>(this->Locator),
         static_cast<vtkObject*>(this->ObjectHierarchy) })
  {
    if (o)
    {
      t = std::max(t, o->GetMTime());
    }
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* occluders = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfRays = 0;
  this->BuildSeconds = 0.0;
  this->TraceSeconds = 0.0;
  vtkIllustration::AbortCheck abort(this);
  vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller);
  const std::string why = this->View ? this->View->Validate() : std::string("no view (SetView)");
  const std::string bad = why.empty() ? vtkIllustration::CheckArraySizes(input) : why;
  if (!bad.empty())
  {
    vtkErrorMacro(<< "Cannot compute visibility: " << bad << ".");
  }
  if (!vtkIllustration::AllSucceeded(distributed, bad.empty()))
  {
    if (bad.empty())
    {
      vtkErrorMacro(<< "Cannot compute visibility: another process failed.");
    }
    return 0;
  }
  if (!this->Locator)
  {
    this->Locator = vtkEmbreeOccluderLocator::New();
  }
  output->GetFieldData()->PassData(input->GetFieldData());

  // In a distributed run process 0 holds every line: every process traces them all.
  vtkPolyData* lines = input;
  vtkNew<vtkPolyData> shared;
  if (distributed)
  {
    if (distributed->GetLocalProcessId() == 0)
    {
      // What the trace reads: the points, the cells, the faces beside each segment and
      // each line's object.
      shared->SetPoints(input->GetPoints());
      shared->SetVerts(input->GetVerts());
      shared->SetLines(input->GetLines());
      if (vtkDataArray* faces =
            input->GetPointData()->GetArray(vtkIllustration::SegmentFaceIdsArray))
      {
        shared->GetPointData()->AddArray(faces);
      }
      if (vtkDataArray* objects = input->GetCellData()->GetArray(vtkIllustration::ObjectIdArray))
      {
        shared->GetCellData()->AddArray(objects);
      }
    }
    distributed->Broadcast(shared, 0);
    lines = shared;
  }
  if (!lines->GetPoints() || lines->GetNumberOfLines() == 0)
  {
    return 1;
  }

  // ---- The occluders: the locator rebuilds only what changed.
  this->Locator->SetDataSet(occluders);
  this->Locator->SetObjectHierarchy(this->ObjectHierarchy);
  this->Locator->Update();
  const bool built = !*this->Locator->GetLastError();
  if (!built)
  {
    vtkErrorMacro(<< "Cannot compute visibility: " << this->Locator->GetLastError() << ".");
  }
  if (!vtkIllustration::AllSucceeded(distributed, built))
  {
    if (built)
    {
      vtkErrorMacro(<< "Cannot compute visibility: another process failed.");
    }
    return 0;
  }
  this->BuildSeconds = this->Locator->GetLastBuildSeconds();
  this->UpdateProgress(0.2);

  // ---- Trace.
  vtkNew<vtkTimerLog> traceTimer;
  traceTimer->StartTimer();
  const Projection view(this->View);
  double diagonal = this->Locator->GetDiagonal();
  bool context = this->Locator->HasContextObjects();
  vtkIdType faceOffset = 0; // this process's first face in the whole scene
  if (distributed)
  {
    // The whole scene's extent and context objects; the pieces' faces are numbered one
    // after the other (as vtkFeatureLineExtractor numbers them).
    double b[7];
    this->Locator->GetWorldBounds(b);
    const double mine[7] = { b[0], -b[1], b[2], -b[3], b[4], -b[5], context ? -1.0 : 0.0 };
    distributed->AllReduce(mine, b, 7, vtkCommunicator::MIN_OP);
    diagonal = b[0] <= -b[1] ? std::sqrt((b[1] + b[0]) * (b[1] + b[0]) +
                                 (b[3] + b[2]) * (b[3] + b[2]) + (b[5] + b[4]) * (b[5] + b[4]))
                             : 1.0;
    context = b[6] < 0.0;
    const long long numFaces = occluders ? occluders->GetNumberOfPolys() : 0;
    std::vector<long long> counts(static_cast<size_t>(distributed->GetNumberOfProcesses()), 0);
    distributed->AllGather(&numFaces, counts.data(), 1);
    for (int r = 0; r < distributed->GetLocalProcessId(); ++r)
    {
      faceOffset += static_cast<vtkIdType>(counts[static_cast<size_t>(r)]);
    }
  }
  // The hit offset and merge distance are single precision, as Embree's rays are.
  const double tnear = static_cast<float>(std::max(this->RelativeOffset * diagonal, 0.0));
  const double merge = static_cast<float>(std::max(1e-7 * diagonal, 0.0));
  vtkIdTypeArray* faceIds = this->UseFaceIds
    ? vtkIdTypeArray::SafeDownCast(
        lines->GetPointData()->GetArray(vtkIllustration::SegmentFaceIdsArray))
    : nullptr;
  if (faceIds && faceIds->GetNumberOfComponents() != 2)
  {
    faceIds = nullptr;
  }
  vtkNew<vtkIdTypeArray> localFaceIds;
  if (distributed && faceIds)
  {
    // Faces of the whole scene as this piece's (-1: another process's face).
    const vtkIdType numFaces = occluders ? occluders->GetNumberOfPolys() : 0;
    localFaceIds->SetNumberOfComponents(2);
    localFaceIds->SetNumberOfTuples(faceIds->GetNumberOfTuples());
    for (vtkIdType i = 0; i < faceIds->GetNumberOfValues(); ++i)
    {
      const vtkIdType f = faceIds->GetValue(i) - faceOffset;
      localFaceIds->SetValue(i, f >= 0 && f < numFaces ? f : -1);
    }
    faceIds = localFaceIds;
  }
  const vtkIdType numCells = lines->GetNumberOfCells();
  std::vector<std::vector<OutPoint>> results(static_cast<size_t>(numCells));
  std::vector<std::vector<vtkIdType>> cellPoints(static_cast<size_t>(numCells));
  {
    auto iter = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
    vtkIdType c = lines->GetNumberOfVerts();
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      iter->GetCurrentCell(n, ids);
      cellPoints[c].assign(ids, ids + n);
    }
  }
  const std::vector<double> clearance = distributed
    ? std::vector<double>() // (the faces of another piece are not known here)
    : ClearanceOfSmoothContours(lines, occluders, this->SmoothContourClearance);
  const int* size = this->View->GetImageSize();
  vtkDataArray* objects = lines->GetCellData()->GetArray(vtkIllustration::ObjectIdArray);
  if (objects && (objects->GetNumberOfComponents() != 1 || objects->GetNumberOfTuples() < numCells))
  {
    objects = nullptr;
  }
  // Lines seen through a context object of another one get their own class.
  const Visibility visibility{ view, this->Locator, this->ComputeQuantitativeInvisibility, tnear,
    merge, context };
  // Distributed: short pieces are absorbed once the processes' traces are combined.
  TraceLines trace{ lines, cellPoints, view, visibility, faceIds, objects, clearance,
    this->SampleSpacing, this->Tolerance, distributed ? 0.0 : this->MinimumPieceLength,
    0.5 * (size[0] + size[1]), abort, results };
  vtkSMPTools::For(0, numCells, trace);
  // Stopped (on any process, in a distributed run): nothing half-made goes downstream.
  if (!vtkIllustration::AllSucceeded(distributed, !abort.Aborted()))
  {
    output->Initialize();
    output->GetFieldData()->PassData(input->GetFieldData());
    return 1;
  }
  this->NumberOfRays = trace.Rays;
  this->UpdateProgress(0.8);

  if (distributed &&
    !CombineTraces(distributed, lines, cellPoints, view, results,
      this->ComputeQuantitativeInvisibility, this->MinimumPieceLength))
  {
    return 1; // the other processes' output is empty: process 0 holds the lines
  }
  AssemblePieces(input, cellPoints, results, this->ComputeQuantitativeInvisibility, output);
  traceTimer->StopTimer();
  this->TraceSeconds = traceTimer->GetElapsedTime();
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkIllustration::CanHandlePieces(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkIllustration::RequestSamePiece(inputVector[0], outputVector->GetInformationObject(0));
  if (vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller))
  {
    vtkIllustration::RequestLocalPiece(inputVector[1], distributed); // this piece's occluders
  }
  else
  {
    vtkIllustration::RequestWholeInput(inputVector[1]); // every occluder
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkLineVisibilityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "Locator: " << this->Locator << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MinimumPieceLength: " << this->MinimumPieceLength << "\n";
  os << indent << "RelativeOffset: " << this->RelativeOffset << "\n";
  os << indent << "SmoothContourClearance: " << this->SmoothContourClearance << "\n";
  os << indent << "ComputeQuantitativeInvisibility: " << this->ComputeQuantitativeInvisibility
     << "\n";
  os << indent << "UseFaceIds: " << this->UseFaceIds << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "BuildSeconds: " << this->BuildSeconds << "\n";
  os << indent << "TraceSeconds: " << this->TraceSeconds << "\n";
}
