// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceIntersections.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

namespace vtkIllustration
{
namespace
{
using Box = std::array<double, 6>; // xmin, xmax, ymin, ymax, zmin, zmax

bool Overlap(const Box& a, const Box& b)
{
  return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] &&
    b[4] <= a[5];
}

// Signed distance (times the normal's length) of point x from the plane of triangle t,
// from t's corners in their stored order: the same number whichever pair asks.
double Side(const double* P, const int* t, const double* x)
{
  const double* p0 = P + 3 * t[0];
  const double* p1 = P + 3 * t[1];
  const double* p2 = P + 3 * t[2];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
  return n[0] * (x[0] - p0[0]) + n[1] * (x[1] - p0[1]) + n[2] * (x[2] - p0[2]);
}

std::array<double, 3> Normal(const double* P, const int* t)
{
  const double* p0 = P + 3 * t[0];
  const double* p1 = P + 3 * t[1];
  const double* p2 = P + 3 * t[2];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  return { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
}

// The two points where the edges of triangle `t` cross the plane of triangle `other`
// (corners on the plane count as above it); false when it does not cross it.
bool Crossing(const double* P, const int* tris, int t, int other, IntersectionPoint ends[2],
  std::array<double, 3> points[2])
{
  const int* c = tris + 3 * t;
  const int* o = tris + 3 * other;
  bool above[3];
  for (int k = 0; k < 3; ++k)
  {
    above[k] = Side(P, o, P + 3 * c[k]) >= 0.0;
  }
  if (above[0] == above[1] && above[1] == above[2])
  {
    return false;
  }
  int found = 0;
  for (int k = 0; k < 3 && found < 2; ++k)
  {
    if (above[k] == above[(k + 1) % 3])
    {
      continue;
    }
    const int u = std::min(c[k], c[(k + 1) % 3]), v = std::max(c[k], c[(k + 1) % 3]);
    const double du = Side(P, o, P + 3 * u), dv = Side(P, o, P + 3 * v);
    const double* pu = P + 3 * u;
    const double* pv = P + 3 * v;
    if (du == 0.0 || dv == 0.0)
    {
      // A corner exactly on the plane: the end is the corner itself, named by it (every
      // edge of the fan around it crosses there), at its exact position.
      const int c0 = du == 0.0 ? u : v;
      const double* pc = P + 3 * c0;
      ends[found] = { c0, c0, other, -1 };
      points[found] = { pc[0], pc[1], pc[2] };
      ++found;
      continue;
    }
    const double s = du / (du - dv); // du and dv lie on different sides
    ends[found] = { u, v, other, -1 };
    points[found] = { pu[0] + s * (pv[0] - pu[0]), pu[1] + s * (pv[1] - pu[1]),
      pu[2] + s * (pv[2] - pu[2]) };
    ++found;
  }
  return found == 2;
}

// The longest edge of a triangle.
double Size(const double* P, const int* t)
{
  double longest = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double* p = P + 3 * t[k];
    const double* q = P + 3 * t[(k + 1) % 3];
    longest = std::max(longest,
      std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2])));
  }
  return longest;
}

// Where the edges of two edge-plane end points cross: named by the two edges, placed
// by them alone (the midpoint of their closest points), the same for every pair of
// triangles that meets there.
double EdgeCrossing(const double* P, const IntersectionPoint& e1, const IntersectionPoint& e2,
  IntersectionPoint& key, std::array<double, 3>& x)
{
  int a = e1.U, b = e1.V, c = e2.U, d = e2.V;
  if (c < a || (c == a && d < b))
  {
    std::swap(a, c);
    std::swap(b, d);
  }
  key = { a, b, c, d };
  const double* p = P + 3 * a;
  const double* q = P + 3 * c;
  const double u[3] = { P[3 * b] - p[0], P[3 * b + 1] - p[1], P[3 * b + 2] - p[2] };
  const double v[3] = { P[3 * d] - q[0], P[3 * d + 1] - q[1], P[3 * d + 2] - q[2] };
  const double w[3] = { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const double vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const double vw = v[0] * w[0] + v[1] * w[1] + v[2] * w[2];
  const double den = uu * vv - uv * uv;
  double s = den > 0 ? (uv * vw - vv * uw) / den : 0.0;
  double t = den > 0 ? (uu * vw - uv * uw) / den : (vv > 0 ? vw / vv : 0.0);
  s = std::min(1.0, std::max(0.0, s));
  t = std::min(1.0, std::max(0.0, t));
  double gap = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    x[k] = 0.5 * ((p[k] + s * u[k]) + (q[k] + t * v[k]));
    gap += ((p[k] + s * u[k]) - (q[k] + t * v[k])) * ((p[k] + s * u[k]) - (q[k] + t * v[k]));
  }
  // How far apart the edges pass, against their lengths: 0 where they meet.
  return std::sqrt(gap) / std::max(std::sqrt(uu) + std::sqrt(vv), 1e-300);
}

// Whether two edge ends are one point: the edges meet (within 1e-9 of their lengths). It
// depends on the two edges alone, so every pair of triangles around the meeting point
// decides alike.
bool EdgesMeet(const double* P, const IntersectionPoint& e1, const IntersectionPoint& e2,
  IntersectionPoint& key, std::array<double, 3>& x)
{
  if (e1.U == e1.V || e2.U == e2.V)
  {
    return false; // a corner on the plane is its own end
  }
  return EdgeCrossing(P, e1, e2, key, x) <= 1e-9;
}

// The segment where triangles a < b pass through each other, if they do.
bool Intersect(const double* P, const int* tris, int a, int b, IntersectionSegment& out)
{
  IntersectionPoint ea[2], eb[2];
  std::array<double, 3> pa[2], pb[2];
  if (!Crossing(P, tris, a, b, ea, pa) || !Crossing(P, tris, b, a, eb, pb))
  {
    return false;
  }
  const auto na = Normal(P, tris + 3 * a), nb = Normal(P, tris + 3 * b);
  const double d[3] = { na[1] * nb[2] - na[2] * nb[1], na[2] * nb[0] - na[0] * nb[2],
    na[0] * nb[1] - na[1] * nb[0] };
  if (!(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 0.0))
  {
    return false; // parallel planes
  }
  auto along = [&](const std::array<double, 3>& x)
  { return d[0] * x[0] + d[1] * x[1] + d[2] * x[2]; };
  double sa[2] = { along(pa[0]), along(pa[1]) }, sb[2] = { along(pb[0]), along(pb[1]) };
  if (sa[0] > sa[1])
  {
    std::swap(sa[0], sa[1]);
    std::swap(ea[0], ea[1]);
    std::swap(pa[0], pa[1]);
  }
  if (sb[0] > sb[1])
  {
    std::swap(sb[0], sb[1]);
    std::swap(eb[0], eb[1]);
    std::swap(pb[0], pb[1]);
  }
  // Lengths along the common line, in world units; what is shorter than `tol` is a
  // point: the crossings end together, or the triangles only touch.
  const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double* v : { sa, sa + 1, sb, sb + 1 })
  {
    *v /= dl;
  }
  const double tol = 1e-9 * (Size(P, tris + 3 * a) + Size(P, tris + 3 * b));
  const double lo = std::max(sa[0], sb[0]), hi = std::min(sa[1], sb[1]);
  if (!(hi - lo > tol))
  {
    return false;
  }
  out.FaceA = a;
  out.FaceB = b;
  // Each end: the later start (the earlier finish) of the two crossings, or both edges'
  // crossing when they end together.
  auto end = [&](int k, bool fromA, IntersectionPoint& key, std::array<double, 3>& x)
  {
    // A corner on the other plane that the other crossing also ends at (an edge of the
    // other triangle runs through it): the corner, at its exact position.
    const bool cornerA = ea[k].U == ea[k].V, cornerB = eb[k].U == eb[k].V;
    if ((cornerA || cornerB) && std::fabs(sa[k] - sb[k]) <= tol)
    {
      key = cornerA ? ea[k] : eb[k];
      x = cornerA ? pa[k] : pb[k];
      return;
    }
    if (EdgesMeet(P, ea[k], eb[k], key, x))
    {
      return;
    }
    key = fromA ? ea[k] : eb[k];
    x = fromA ? pa[k] : pb[k];
  };
  end(0, sa[0] >= sb[0], out.Ends[0], out.Points[0]);
  end(1, sa[1] <= sb[1], out.Ends[1], out.Points[1]);
  return !(out.Ends[0] == out.Ends[1]);
}
}

//------------------------------------------------------------------------------
std::vector<IntersectionSegment> IntersectSurfaces(const double* points, const int* tris,
  vtkIdType numTris, const int* objects, bool withinObjects,
  const std::function<bool(vtkIdType)>& skip, const std::function<bool()>& abort,
  long long* pairsConsidered)
{
  std::vector<IntersectionSegment> result;
  if (pairsConsidered)
  {
    *pairsConsidered = 0;
  }
  if (numTris < 2)
  {
    return result;
  }
  // ---- Boxes of triangles and objects.
  std::vector<Box> boxes(static_cast<size_t>(numTris));
  vtkSMPTools::For(0, numTris,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        Box& b = boxes[f];
        b = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
        for (int k = 0; k < 3; ++k)
        {
          const double* p = points + 3 * tris[3 * f + k];
          for (int c = 0; c < 3; ++c)
          {
            b[2 * c] = std::min(b[2 * c], p[c]);
            b[2 * c + 1] = std::max(b[2 * c + 1], p[c]);
          }
        }
      }
    });
  int numObjects = 0;
  for (vtkIdType f = 0; f < numTris; ++f)
  {
    numObjects = std::max(numObjects, objects[f] + 1);
  }
  std::vector<Box> objectBox(static_cast<size_t>(numObjects),
    Box{ HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL });
  std::vector<char> skipped(static_cast<size_t>(numTris), 0);
  for (vtkIdType f = 0; f < numTris; ++f)
  {
    const Box& b = boxes[f];
    const bool finite = std::isfinite(b[0]) && std::isfinite(b[1]) && std::isfinite(b[2]) &&
      std::isfinite(b[3]) && std::isfinite(b[4]) && std::isfinite(b[5]);
    skipped[f] = !finite || objects[f] < 0 || (skip && skip(f)) ? 1 : 0;
    if (skipped[f])
    {
      continue;
    }
    Box& o = objectBox[objects[f]];
    for (int c = 0; c < 6; c += 2)
    {
      o[c] = std::min(o[c], boxes[f][c]);
      o[c + 1] = std::max(o[c + 1], boxes[f][c + 1]);
    }
  }
  // Which objects' boxes overlap which: a triangle is a candidate when its box overlaps
  // another object's (or, within objects, always).
  // Swept along x: only objects whose x ranges overlap are compared (thousands of parts
  // of a scan, one beside the other, are not compared all with all).
  std::vector<std::vector<int>> overlapping(static_cast<size_t>(numObjects));
  std::vector<int> byX;
  for (int i = 0; i < numObjects; ++i)
  {
    if (objectBox[i][0] <= objectBox[i][1])
    {
      byX.push_back(i);
    }
  }
  std::sort(byX.begin(), byX.end(),
    [&](int a, int b)
    { return objectBox[a][0] < objectBox[b][0] || (objectBox[a][0] == objectBox[b][0] && a < b); });
  for (size_t i = 0; i < byX.size(); ++i)
  {
    const Box& a = objectBox[byX[i]];
    for (size_t j = i + 1; j < byX.size() && objectBox[byX[j]][0] <= a[1]; ++j)
    {
      if (Overlap(a, objectBox[byX[j]]))
      {
        overlapping[byX[i]].push_back(byX[j]);
        overlapping[byX[j]].push_back(byX[i]);
      }
    }
  }
  std::vector<int> candidates;
  for (vtkIdType f = 0; f < numTris; ++f)
  {
    if (skipped[f])
    {
      continue;
    }
    bool candidate = withinObjects;
    for (int j : overlapping[objects[f]])
    {
      candidate = candidate || Overlap(boxes[f], objectBox[j]);
    }
    if (candidate)
    {
      candidates.push_back(static_cast<int>(f));
    }
  }
  if (candidates.size() < 2 || abort())
  {
    return result;
  }

  // ---- Pair tests, each pair once.
  auto shareCorner = [&](int a, int b)
  {
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        if (tris[3 * a + i] == tris[3 * b + j])
        {
          return true;
        }
      }
    }
    return false;
  };
  auto testable = [&](int a, int b)
  {
    if (objects[a] == objects[b] && (!withinObjects || shareCorner(a, b)))
    {
      return false;
    }
    return Overlap(boxes[a], boxes[b]);
  };
  vtkSMPThreadLocal<std::vector<IntersectionSegment>> found;
  auto test = [&](int a, int b, std::vector<IntersectionSegment>& out)
  {
    IntersectionSegment s;
    if (Intersect(points, tris, std::min(a, b), std::max(a, b), s))
    {
      out.push_back(s);
    }
  };
  Box all{ HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (int f : candidates)
  {
    for (int c = 0; c < 6; c += 2)
    {
      all[c] = std::min(all[c], boxes[f][c]);
      all[c + 1] = std::max(all[c + 1], boxes[f][c + 1]);
    }
  }
  const double span = std::max({ all[1] - all[0], all[3] - all[2], all[5] - all[4] });
  if (!std::isfinite(span) || !(span > 0))
  {
    return result;
  }
  // Cells twice the median size of `members` (triangles of zero size left out), at most
  // 2^20 per axis.
  auto cellFor = [&](const std::vector<int>& members)
  {
    std::vector<double> sizes;
    for (int f : members)
    {
      const Box& b = boxes[f];
      const double size = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
      if (size > 0)
      {
        sizes.push_back(size);
      }
    }
    double cell = span;
    if (!sizes.empty())
    {
      std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
      cell = 2.0 * sizes[sizes.size() / 2];
    }
    return std::max({ cell, span / double(1 << 20), 1e-300 });
  };
  // The cell of size `cell` (from the corner of `all`) that holds the lower corner of the
  // common part of two boxes: where a pair sharing cells is tested.
  using CellKey = std::array<int64_t, 3>;
  auto cellOf = [&](double x, int axis, double cell)
  {
    return static_cast<int64_t>(
      std::min(double((1 << 21) - 1), std::max(0.0, std::floor((x - all[2 * axis]) / cell))));
  };
  auto commonCell = [&](int a, int b, double cell)
  {
    const Box& p = boxes[a];
    const Box& q = boxes[b];
    return CellKey{ cellOf(std::max(p[0], q[0]), 0, cell), cellOf(std::max(p[2], q[2]), 1, cell),
      cellOf(std::max(p[4], q[4]), 2, cell) };
  };
  std::atomic<long long> considered(0); // pairs of cell members looked at
  using Wanted = std::function<bool(int, int)>;
  // One uniform grid: `members` in the cells their boxes cover (those that would cover
  // more than 64 are returned instead), and every pair that shares a cell, `wanted` and
  // testable, tested in the first cell of the two boxes' common part only. A crowded cell
  // (many triangles far smaller than the cell, a finely meshed part among coarse ones)
  // gets a finer grid of its own, for the pairs whose first common cell it is, and so on
  // down: no cell compares all its members with all unless they are of its size.
  // With `anchors`, only pairs with at least one anchor are wanted, and a cell compares
  // its anchors with its members (the large triangles of a coarse level with the fine
  // ones around them), unrefined.
  std::function<std::vector<int>(
    const std::vector<int>&, double, const Wanted&, int, const std::vector<char>*)>
    gridPass = [&](const std::vector<int>& members, double cell, const Wanted& wanted, int depth,
                 const std::vector<char>* anchors)
  {
    std::vector<std::pair<uint64_t, int>> entries;
    std::vector<int> overflow;
    for (int f : members)
    {
      const Box& b = boxes[f];
      int64_t lo[3], hi[3], count = 1;
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = cellOf(b[2 * k], k, cell);
        hi[k] = cellOf(b[2 * k + 1], k, cell);
        count *= hi[k] - lo[k] + 1;
      }
      if (count > 64)
      {
        overflow.push_back(f);
        continue;
      }
      for (int64_t x = lo[0]; x <= hi[0]; ++x)
      {
        for (int64_t y = lo[1]; y <= hi[1]; ++y)
        {
          for (int64_t z = lo[2]; z <= hi[2]; ++z)
          {
            entries.emplace_back((static_cast<uint64_t>(x) << 42) |
                (static_cast<uint64_t>(y) << 21) | static_cast<uint64_t>(z),
              f);
          }
        }
      }
    }
    vtkSMPTools::Sort(entries.begin(), entries.end());
    std::vector<size_t> starts;
    for (size_t i = 0; i < entries.size(); ++i)
    {
      if (i == 0 || entries[i].first != entries[i - 1].first)
      {
        starts.push_back(i);
      }
    }
    starts.push_back(entries.size());
    auto keyOf = [&](size_t c)
    {
      const uint64_t key = entries[starts[c]].first;
      return CellKey{ static_cast<int64_t>(key >> 42),
        static_cast<int64_t>((key >> 21) & ((1u << 21) - 1)),
        static_cast<int64_t>(key & ((1u << 21) - 1)) };
    };
    // Cells of more than this many members, whose members are mostly far smaller than
    // the cell, are refined.
    const size_t crowded = 96;
    vtkSMPThreadLocal<std::vector<size_t>> refine;
    vtkSMPTools::For(0, static_cast<vtkIdType>(starts.size() - 1),
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<IntersectionSegment>& out = found.Local();
        long long looked = 0;
        for (vtkIdType c = begin; c < end && !abort(); ++c)
        {
          const size_t first = starts[c], last = starts[c + 1];
          const CellKey here = keyOf(static_cast<size_t>(c));
          if (anchors)
          {
            for (size_t i = first; i < last; ++i)
            {
              const int a = entries[i].second;
              if (!(*anchors)[a])
              {
                continue;
              }
              looked += static_cast<long long>(last - first);
              for (size_t j = first; j < last; ++j)
              {
                const int b = entries[j].second;
                if (j != i && (!(*anchors)[b] || i < j) && wanted(a, b) && testable(a, b) &&
                  commonCell(a, b, cell) == here)
                {
                  test(a, b, out);
                }
              }
            }
            continue;
          }
          if (last - first > crowded && depth < 16)
          {
            refine.Local().push_back(static_cast<size_t>(c));
            continue;
          }
          looked += static_cast<long long>((last - first) * (last - first - 1) / 2);
          for (size_t i = first; i < last; ++i)
          {
            for (size_t j = i + 1; j < last; ++j)
            {
              const int a = entries[i].second, b = entries[j].second;
              if (wanted(a, b) && testable(a, b) && commonCell(a, b, cell) == here)
              {
                test(a, b, out);
              }
            }
          }
        }
        considered += looked;
      });
    std::vector<size_t> crowdedCells;
    for (auto& local : refine)
    {
      crowdedCells.insert(crowdedCells.end(), local.begin(), local.end());
    }
    std::sort(crowdedCells.begin(), crowdedCells.end());
    for (size_t c : crowdedCells)
    {
      if (abort())
      {
        break;
      }
      std::vector<int> inside;
      for (size_t i = starts[c]; i < starts[c + 1]; ++i)
      {
        inside.push_back(entries[i].second);
      }
      const CellKey here = keyOf(c);
      // The pairs this cell owns, and no other.
      const Wanted owned = [&, here, cell](int a, int b)
      { return wanted(a, b) && commonCell(a, b, cell) == here; };
      const double finer = cellFor(inside);
      std::vector<int> big;
      if (finer <= 0.5 * cell)
      {
        big = gridPass(inside, finer, owned, depth + 1, nullptr);
      }
      else
      {
        big = inside; // members of the cell's own size: all with all
      }
      // What the finer grid could not hold (or every member, unrefined) meets every
      // member of the cell, each pair once.
      std::vector<char> isBig(inside.size(), 0);
      std::sort(big.begin(), big.end());
      for (size_t i = 0; i < inside.size(); ++i)
      {
        isBig[i] = std::binary_search(big.begin(), big.end(), inside[i]) ? 1 : 0;
      }
      considered += static_cast<long long>(big.size() * inside.size());
      vtkSMPTools::For(0, static_cast<vtkIdType>(big.size()),
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<IntersectionSegment>& out = found.Local();
          for (vtkIdType k = begin; k < end && !abort(); ++k)
          {
            const int a = big[static_cast<size_t>(k)];
            for (size_t i = 0; i < inside.size(); ++i)
            {
              const int b = inside[i];
              if (b != a && (!isBig[i] || a < b) && owned(a, b) && testable(a, b))
              {
                test(a, b, out);
              }
            }
          }
        });
    }
    return overflow;
  };
  // ---- Three levels. The fine grid pairs the triangles of about the usual size. Those
  // far larger than its cells (a coarse implant beside a fine scan, a floor under small
  // parts) meet every triangle in a coarse grid of their own size, and the few larger
  // still every candidate whose box they overlap; no level repeats a pair.
  std::vector<char> level(static_cast<size_t>(numTris), 0); // 1 large, 2 huge
  const std::vector<int> large = gridPass(
    candidates, cellFor(candidates), [](int, int) { return true; }, 0, nullptr);
  std::vector<int> huge;
  if (!large.empty())
  {
    for (int f : large)
    {
      level[f] = 1;
    }
    huge = gridPass(
      candidates, cellFor(large), [](int, int) { return true; }, 0, &level);
    for (int f : huge)
    {
      level[f] = 2;
    }
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(huge.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<IntersectionSegment>& out = found.Local();
      considered += static_cast<long long>((end - begin) * candidates.size());
      for (vtkIdType i = begin; i < end && !abort(); ++i)
      {
        const int a = huge[i];
        for (int b : candidates)
        {
          if (b != a && (level[b] != 2 || b > a) && testable(a, b))
          {
            test(a, b, out);
          }
        }
      }
    });
  if (pairsConsidered)
  {
    *pairsConsidered = considered.load();
  }
  for (auto& local : found)
  {
    result.insert(result.end(), local.begin(), local.end());
  }
  std::sort(result.begin(), result.end(),
    [](const IntersectionSegment& x, const IntersectionSegment& y)
    { return x.FaceA < y.FaceA || (x.FaceA == y.FaceA && x.FaceB < y.FaceB); });
  return result;
}
}
