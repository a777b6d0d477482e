// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineVisibilityFilter.h"

#include "vtkEmbreeOccluderLocator.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationProjection.h"
#include "vtkIllustrationRayRegion.h"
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
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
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
// lines have no smooth contours. Distributed runs: the faces are numbered over the whole
// scene, this process's from `faceOffset`; each process measures the faces it holds and
// the largest value over the processes is kept (every process then has them all).
std::vector<double> ClearanceOfSmoothContours(vtkPolyData* lines, vtkPolyData* occluders,
  double factor, vtkMultiProcessController* distributed, vtkIdType faceOffset)
{
  std::vector<double> clearance;
  vtkDataArray* type = lines->GetPointData()->GetArray(vtkIllustration::EdgeTypeArray);
  auto* faces = vtkIdTypeArray::SafeDownCast(
    lines->GetPointData()->GetArray(vtkIllustration::SegmentFaceIdsArray));
  const vtkIdType numPoints = lines->GetNumberOfPoints();
  const bool usable = factor > 0 && type && faces && faces->GetNumberOfComponents() == 2 &&
    type->GetNumberOfTuples() >= numPoints && faces->GetNumberOfTuples() >= numPoints;
  auto smooth = [&](vtkIdType i)
  { return static_cast<int>(type->GetComponent(i, 0)) == vtkFeatureLineExtractor::SMOOTH_CONTOUR; };
  vtkIdType first = 0;
  while (usable && first < numPoints && !smooth(first))
  {
    ++first;
  }
  int wanted = usable && first < numPoints ? 1 : 0; // decided by the lines alone
  if (distributed)
  {
    // Every process holds the same lines; should one decide otherwise, none gets any.
    const int mine[2] = { wanted, -wanted };
    int agreed[2] = { 0, 0 };
    distributed->AllReduce(mine, agreed, 2, vtkCommunicator::MIN_OP);
    wanted = agreed[0] == 1 && agreed[1] == -1 ? 1 : 0;
  }
  if (!wanted)
  {
    return clearance;
  }
  clearance.assign(static_cast<size_t>(numPoints), 0.0);
  vtkCellArray* polys = occluders ? occluders->GetPolys() : nullptr;
  if (polys && occluders->GetPoints() &&
    occluders->GetNumberOfVerts() + occluders->GetNumberOfLines() == 0)
  {
    const vtkIdType numFaces = polys->GetNumberOfCells();
    vtkPoints* pts = occluders->GetPoints();
    vtkNew<vtkIdList> corners;
    for (vtkIdType i = first; i < numPoints; ++i)
    {
      vtkIdType f[2];
      faces->GetTypedTuple(i, f);
      if (!smooth(i) || f[0] < faceOffset || f[0] - faceOffset >= numFaces)
      {
        continue;
      }
      polys->GetCellAtId(f[0] - faceOffset, corners);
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
  }
  if (distributed)
  {
    std::vector<double> mine(clearance);
    distributed->AllReduce(mine.data(), clearance.data(), numPoints, vtkCommunicator::MAX_OP);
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

// Occluders of fewer faces are not culled (CullOccluders).
constexpr vtkIdType CullFrom = 65536;

// A value not known yet: a distributed run asks every process for it first.
constexpr int Unknown = std::numeric_limits<int>::min();

// ---- Trace every line: sample each segment every Spacing pixels, bisect each change of
// visibility to Tolerance pixels, absorb slivers. TraceCell asks `value(i, u, p, ignore,
// numIgnore, clearance)` for the value at point p, on segment i at u (u = -1: vertex i);
// one process evaluates it there, a distributed run looks it up among the values already
// combined over the processes (TraceTogether).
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

  // The line's object: context objects hide only their own lines.
  int ObjectOf(vtkIdType c) const
  {
    return this->Objects ? static_cast<int>(this->Objects->GetComponent(c, 0)) : -1;
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    vtkIdType rays = 0;
    for (vtkIdType c = begin; c < end && !this->Abort(); ++c)
    {
      const int object = this->ObjectOf(c);
      this->TraceCell(c,
        [&](vtkIdType, double, const double* p, const vtkIdType* ignore, int numIgnore,
          double clearance)
        {
          ++rays;
          return this->Visible(p, ignore, numIgnore, clearance, object);
        });
    }
    this->Rays += rays;
  }

  // Results[c] from the values `value` gives; false, with Results[c] empty, when some
  // were Unknown (each asked for once: the vertices, the samples, and in each interval
  // whose ends differ the first bisection point not known yet).
  template <typename ValueFn>
  bool TraceCell(vtkIdType c, ValueFn&& value) const
  {
    const std::vector<vtkIdType>& ids = this->CellPoints[c];
    const size_t n = ids.size();
    std::vector<OutPoint>& out = this->Results[c];
    out.clear();
    if (n < 2)
    {
      return true;
    }
    vtkPoints* inPoints = this->Input->GetPoints();
    bool complete = true;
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
      vertexValue[i] = value(static_cast<vtkIdType>(i), -1.0, p, ignore, 4,
        std::max(clearance(i), i > 0 ? clearance(i - 1) : 0.0));
      complete &= vertexValue[i] != Unknown;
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
      auto at = [&](double u)
      {
        double p[3];
        for (int k = 0; k < 3; ++k)
        {
          p[k] = a[k] + u * (b[k] - a[k]);
        }
        return value(static_cast<vtkIdType>(i), u, p, ignore, 2, near);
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
        const int vNext = k == samples ? vertexValue[i + 1] : at(uNext);
        double lo = uPrev, hi = uNext;
        int vLo = vPrev;
        bool known = vLo != Unknown && vNext != Unknown;
        complete &= known;
        while (known && vLo != vNext)
        {
          // Bisect for the first change after lo.
          int vHi = vNext;
          double h = hi;
          while ((h - lo) * std::max(lengthPx, 1e-9) > this->Tolerance && (h - lo) > 1e-12)
          {
            const double mid = 0.5 * (lo + h);
            const int vm = at(mid);
            if (vm == Unknown)
            {
              known = complete = false;
              break;
            }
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
          if (!known)
          {
            break;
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
    if (!complete)
    {
      out.clear();
      return false;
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
    return true;
  }
};

// ---- Distributed runs: every process holds every line and runs the same trace, in
// step. In each round every line still waiting asks for the values it needs next (the
// same points, in the same order, on every process); each process evaluates them against
// its own piece of the occluders, and the values are summed over the processes, so that
// the trace sees what one process holding every occluder would see: behind the eye for
// all or none, the surfaces in front added up (binary: any hides), seen through context
// where nothing hides and any process saw context. The next round's points follow from
// those values; the trace ends when no line waits. Rounds are one per bisection step
// (about log2 of a segment's length over Tolerance, times the changes in one sample
// interval).

// A process's value, for summing over the processes, and the sum back as a value: the
// surfaces in front (at most 64 a process) in the low 32 bits, the processes that saw
// context above them (fewer than 2^31). Behind the eye depends on the view alone, the
// same on every process: it is not summed but read from the process's own value.
constexpr long long SeenContext = 1LL << 32;
long long EncodeValue(int v)
{
  return v == ThroughContext ? SeenContext : (v > 0 ? static_cast<long long>(v) : 0LL);
}
int DecodeValue(long long sum, int own, bool count)
{
  if (own == -1)
  {
    return -1;
  }
  const long long hits = sum % SeenContext;
  if (hits > 0)
  {
    return count ? static_cast<int>(std::min(hits, 64LL)) : 1;
  }
  return sum >= SeenContext ? ThroughContext : 0;
}

// Where a point's value is kept between rounds: its segment and u (-1 for a vertex).
struct TraceKey
{
  vtkIdType Segment;
  double U;
  bool operator==(const TraceKey& o) const { return this->Segment == o.Segment && this->U == o.U; }
};
struct TraceKeyHash
{
  size_t operator()(const TraceKey& k) const
  {
    uint64_t bits;
    std::memcpy(&bits, &k.U, sizeof bits);
    return std::hash<uint64_t>()(bits ^ (static_cast<uint64_t>(k.Segment) * 0x9E3779B97F4A7C15ull));
  }
};

// A point a line waits for: where it is kept, and what this process traces there.
struct TraceQuery
{
  TraceKey Key;
  double P[3];
  vtkIdType Ignore[4];
  int NumIgnore;
  double Clearance;
};

// The whole trace of a distributed run, on every process (results on all of them);
// false when this or another process was stopped, or the processes disagree.
bool TraceTogether(vtkMultiProcessController* controller, TraceLines& trace, vtkIdType numCells,
  bool count, int& rounds, std::string& error)
{
  rounds = 0;
  const size_t cells = static_cast<size_t>(numCells);
  std::vector<std::unordered_map<TraceKey, int, TraceKeyHash>> known(cells);
  std::vector<std::vector<TraceQuery>> waiting(cells);
  std::vector<vtkIdType> active(cells);
  for (size_t c = 0; c < cells; ++c)
  {
    active[c] = static_cast<vtkIdType>(c);
  }
  vtkIdType rays = 0;
  std::vector<long long> mine, all;
  std::vector<int> own;
  std::vector<size_t> offsets;
  const TraceKeyHash hash;
  while (!active.empty())
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(active.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType a = begin; a < end; ++a)
        {
          const size_t c = static_cast<size_t>(active[static_cast<size_t>(a)]);
          std::vector<TraceQuery>& asked = waiting[c];
          const auto& values = known[c];
          asked.clear();
          trace.TraceCell(static_cast<vtkIdType>(c),
            [&](vtkIdType i, double u, const double* p, const vtkIdType* ignore, int numIgnore,
              double clearance)
            {
              const auto it = values.find({ i, u });
              if (it != values.end())
              {
                return it->second;
              }
              TraceQuery q{ { i, u }, { p[0], p[1], p[2] }, { -1, -1, -1, -1 }, numIgnore,
                clearance };
              std::copy(ignore, ignore + numIgnore, q.Ignore);
              asked.push_back(q);
              return Unknown;
            });
        }
      });
    // Every process must ask for the same points (else the sums mix values): their number
    // and a checksum of where they are, the same on every process.
    offsets.assign(active.size() + 1, 0);
    uint64_t checksum = 0;
    for (size_t a = 0; a < active.size(); ++a)
    {
      const std::vector<TraceQuery>& asked = waiting[static_cast<size_t>(active[a])];
      offsets[a + 1] = offsets[a] + asked.size();
      for (const TraceQuery& q : asked)
      {
        checksum += hash(q.Key) + static_cast<uint64_t>(active[a]);
      }
    }
    const long long total = static_cast<long long>(offsets.back());
    const long long check = static_cast<long long>(checksum >> 2); // (so that -check fits)
    long long range[4] = { total, -total, check, -check }, agreed[4] = { 0, 0, 0, 0 };
    controller->AllReduce(range, agreed, 4, vtkCommunicator::MIN_OP);
    if (agreed[0] != total || -agreed[1] != total || agreed[2] != check || -agreed[3] != check)
    {
      error = "the processes' lines or settings differ (they asked for " +
        std::to_string(agreed[0]) + " to " + std::to_string(-agreed[1]) +
        " values, or other points, in one round)";
      return false;
    }
    if (!vtkIllustration::AllSucceeded(controller, !trace.Abort()))
    {
      return false;
    }
    if (total == 0)
    {
      break;
    }
    mine.assign(static_cast<size_t>(total), 0);
    all.assign(static_cast<size_t>(total), 0);
    own.assign(static_cast<size_t>(total), 0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(active.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType a = begin; a < end; ++a)
        {
          const vtkIdType c = active[static_cast<size_t>(a)];
          const int object = trace.ObjectOf(c);
          size_t k = offsets[static_cast<size_t>(a)];
          for (const TraceQuery& q : waiting[static_cast<size_t>(c)])
          {
            own[k] = trace.Visible(q.P, q.Ignore, q.NumIgnore, q.Clearance, object);
            mine[k] = EncodeValue(own[k]);
            ++k;
          }
        }
      });
    rays += total;
    ++rounds;
    controller->AllReduce(mine.data(), all.data(), total, vtkCommunicator::SUM_OP);
    std::vector<vtkIdType> still;
    for (size_t a = 0; a < active.size(); ++a)
    {
      const size_t c = static_cast<size_t>(active[a]);
      size_t k = offsets[a];
      for (const TraceQuery& q : waiting[c])
      {
        known[c][q.Key] = DecodeValue(all[k], own[k], count);
        ++k;
      }
      if (!waiting[c].empty())
      {
        still.push_back(active[a]);
      }
    }
    active.swap(still);
  }
  trace.Rays += rays;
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
  this->NumberOfRounds = 0;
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
      if (vtkDataArray* types = input->GetPointData()->GetArray(vtkIllustration::EdgeTypeArray))
      {
        shared->GetPointData()->AddArray(types); // for the smooth contours' clearance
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

  // ---- The occluders: the locator rebuilds only what changed (culled to these lines'
  // rays when asked).
  // (A smaller scene's whole BVHs take a few milliseconds, less than culling them.)
  this->Locator->SetDataSet(occluders);
  this->Locator->SetObjectHierarchy(this->ObjectHierarchy);
  std::shared_ptr<vtkIllustration::RayRegion> region;
  if (this->CullOccluders && occluders && occluders->GetNumberOfCells() >= CullFrom &&
    this->Locator->WouldUseRayRegion())
  {
    region = std::make_shared<vtkIllustration::RayRegion>();
    if (!region->Build(Projection(this->View), lines))
    {
      region = nullptr;
    }
  }
  this->Locator->SetRayRegion(region);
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
      const vtkIdType f = faceIds->GetValue(i);
      localFaceIds->SetValue(i, f >= faceOffset && f - faceOffset < numFaces ? f - faceOffset : -1);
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
  const std::vector<double> clearance = ClearanceOfSmoothContours(
    lines, occluders, this->SmoothContourClearance, distributed, faceOffset);
  const int* size = this->View->GetImageSize();
  vtkDataArray* objects = lines->GetCellData()->GetArray(vtkIllustration::ObjectIdArray);
  if (objects && (objects->GetNumberOfComponents() != 1 || objects->GetNumberOfTuples() < numCells))
  {
    objects = nullptr;
  }
  // Lines seen through a context object of another one get their own class.
  const Visibility visibility{ view, this->Locator, this->ComputeQuantitativeInvisibility, tnear,
    merge, context };
  TraceLines trace{ lines, cellPoints, view, visibility, faceIds, objects, clearance,
    this->SampleSpacing, this->Tolerance, this->MinimumPieceLength, 0.5 * (size[0] + size[1]),
    abort, results };
  std::string failed;
  bool traced = true;
  if (distributed)
  {
    traced = TraceTogether(distributed, trace, numCells, this->ComputeQuantitativeInvisibility,
      this->NumberOfRounds, failed);
  }
  else
  {
    vtkSMPTools::For(0, numCells, trace);
  }
  // Stopped (on any process) or failed: nothing half-made goes downstream.
  if (!traced || abort.Aborted())
  {
    output->Initialize();
    output->GetFieldData()->PassData(input->GetFieldData());
    if (!failed.empty())
    {
      vtkErrorMacro(<< "Cannot compute visibility: " << failed << ".");
      return 0;
    }
    return 1;
  }
  this->NumberOfRays = trace.Rays;
  this->UpdateProgress(0.8);
  if (distributed && distributed->GetLocalProcessId() != 0)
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
  os << indent << "CullOccluders: " << this->CullOccluders << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "NumberOfRounds: " << this->NumberOfRounds << "\n";
  os << indent << "BuildSeconds: " << this->BuildSeconds << "\n";
  os << indent << "TraceSeconds: " << this->TraceSeconds << "\n";
}
