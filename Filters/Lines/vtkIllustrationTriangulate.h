// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationTriangulate.h
 * @brief  Private to the Lines module: the one triangulation of a polygon, shared by
 *         vtkSceneSurfaceFilter and vtkEmbreeOccluderLocator. Not installed.
 */
#ifndef vtkIllustrationTriangulate_h
#define vtkIllustrationTriangulate_h

#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkPolygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace vtkIllustration
{
// What ear cutting may still spend on the polygons of one execution, in corners squared
// (its time grows with the square of a polygon's corners, about 10 ns each): the default
// is some seconds. Polygons past it are fanned; Fanned counts the fans that overlap.
struct EarCutBudget
{
  double Left = 5e8;
  vtkIdType Fanned = 0; // polygons fanned whose fan does not cover them once
};

// What to say when `fanned` polygons were fanned whose fans overlap.
inline std::string FannedPolygons(vtkIdType fanned)
{
  return std::to_string(fanned) +
    " polygon(s) were fanned instead of ear-cut (of more than 2,048 corners, past the "
    "ear-cutting budget, or crossing themselves) and their fans overlap: the drawing may "
    "show wrong lines there. Triangulate them before.";
}

// The Newell normal of the polygon of corners ids (n of them): its length is twice the
// polygon's area.
inline void NewellNormal(vtkIdType n, const vtkIdType* ids, vtkPoints* pts, double normal[3])
{
  normal[0] = normal[1] = normal[2] = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    pts->GetPoint(ids[i], a);
    pts->GetPoint(ids[(i + 1) % n], b);
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
}

// Twice the area of triangle a, b, c along `normal` (times its length; negative: the
// triangle faces away).
inline double FacingArea(const double* a, const double* b, const double* c, const double normal[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double w[3];
  vtkMath::Cross(u, v, w);
  return vtkMath::Dot(w, normal);
}

// Whether triangles `tris` of the polygon of corners ids (n of them) cover it once: each
// faces the polygon's way (its Newell normal) and their areas add up to the polygon's, as
// they do for a fan of a convex polygon or for ear clipping of a simple one, and not for
// a polygon that crosses itself or a fan of one that is not convex.
inline bool CoverOnce(vtkIdType n, const vtkIdType* ids, vtkPoints* pts,
  const std::array<vtkIdType, 3>* tris, size_t numTris)
{
  double normal[3];
  NewellNormal(n, ids, pts, normal);
  const double area = vtkMath::Norm(normal); // twice the polygon's
  if (!(area > 0))
  {
    return false;
  }
  const double unit[3] = { normal[0] / area, normal[1] / area, normal[2] / area };
  double sum = 0;
  for (size_t t = 0; t < numTris; ++t)
  {
    double a[3], b[3], c[3];
    pts->GetPoint(tris[t][0], a);
    pts->GetPoint(tris[t][1], b);
    pts->GetPoint(tris[t][2], c);
    const double facing = FacingArea(a, b, c, unit);
    if (facing < -1e-9 * area)
    {
      return false;
    }
    sum += std::fabs(facing);
  }
  return sum <= area * (1 + 1e-6);
}

// Ear clipping in the polygon's plane (the Newell normal's largest axis dropped), for
// the polygons vtkPolygon's ear cutting gives up on: an ear is a corner that turns the
// polygon's way and whose triangle holds no other corner. Appends the triangles and
// returns true, or false (nothing appended) when no ear is left before the end (a
// polygon that crosses itself).
inline bool ClipEars(
  vtkIdType n, const vtkIdType* ids, vtkPoints* pts, std::vector<std::array<vtkIdType, 3>>& tris)
{
  std::vector<std::array<double, 3>> p(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    pts->GetPoint(ids[i], p[static_cast<size_t>(i)].data());
  }
  double normal[3];
  NewellNormal(n, ids, pts, normal);
  int drop = 0;
  for (int k = 1; k < 3; ++k)
  {
    drop = std::fabs(normal[k]) > std::fabs(normal[drop]) ? k : drop;
  }
  if (!(std::fabs(normal[drop]) > 0))
  {
    return false;
  }
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const double sense = normal[drop] > 0 ? 1.0 : -1.0; // the polygon turns this way in (u, v)
  auto turn = [&](size_t a, size_t b, size_t c)
  {
    return sense *
      ((p[b][u] - p[a][u]) * (p[c][v] - p[a][v]) - (p[b][v] - p[a][v]) * (p[c][u] - p[a][u]));
  };
  std::vector<size_t> left(static_cast<size_t>(n));
  for (size_t i = 0; i < left.size(); ++i)
  {
    left[i] = i;
  }
  std::vector<std::array<vtkIdType, 3>> made;
  while (left.size() > 3)
  {
    bool clipped = false;
    for (size_t i = 0; i < left.size() && !clipped; ++i)
    {
      const size_t a = left[(i + left.size() - 1) % left.size()], b = left[i],
                   c = left[(i + 1) % left.size()];
      if (!(turn(a, b, c) > 0))
      {
        continue; // reflex or straight
      }
      bool empty = true;
      for (size_t q : left)
      {
        if (q != a && q != b && q != c && turn(a, b, q) >= 0 && turn(b, c, q) >= 0 &&
          turn(c, a, q) >= 0)
        {
          empty = false;
          break;
        }
      }
      if (empty)
      {
        made.push_back({ ids[a], ids[b], ids[c] });
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
        clipped = true;
      }
    }
    if (!clipped)
    {
      return false;
    }
  }
  made.push_back({ ids[left[0]], ids[left[1]], ids[left[2]] });
  if (!CoverOnce(n, ids, pts, made.data(), made.size()))
  {
    return false; // (a polygon that crosses itself: its last triangle is reversed)
  }
  tris.insert(tris.end(), made.begin(), made.end());
  return true;
}

// Triangles of one polygon (local indices into ids): a quad along its shorter diagonal
// unless only the other keeps both halves facing the quad's way (a concave quad: the
// diagonal from its reflex corner), larger polygons by vtkPolygon's ear cutting (ClipEars
// where that gives up), a fan where both fail or where `budget` (when given) has not the
// polygon's corners squared left. A fan that does not cover its polygon once (CoverOnce:
// the polygon is not convex, or crosses itself) is counted in `budget`.
inline void TriangulatePolygon(vtkIdType n, const vtkIdType* ids, vtkPoints* pts, vtkPolygon* poly,
  vtkIdList* out, std::vector<std::array<vtkIdType, 3>>& tris, EarCutBudget* budget = nullptr)
{
  tris.clear();
  if (n < 3)
  {
    return;
  }
  if (n == 3)
  {
    tris.push_back({ ids[0], ids[1], ids[2] });
    return;
  }
  if (n == 4)
  {
    double p[4][3];
    for (int i = 0; i < 4; ++i)
    {
      pts->GetPoint(ids[i], p[i]);
    }
    // Whether the halves of each diagonal face the quad's way (its Newell normal).
    double normal[3];
    NewellNormal(4, ids, pts, normal);
    auto faces = [&](int a, int b, int c) { return FacingArea(p[a], p[b], p[c], normal) > 0; };
    const bool along02 = faces(0, 1, 2) && faces(0, 2, 3);
    const bool along13 = faces(0, 1, 3) && faces(1, 2, 3);
    const bool shorter02 =
      vtkMath::Distance2BetweenPoints(p[0], p[2]) <= vtkMath::Distance2BetweenPoints(p[1], p[3]);
    if (along02 == along13 ? shorter02 : along02)
    {
      tris.push_back({ ids[0], ids[1], ids[2] });
      tris.push_back({ ids[0], ids[2], ids[3] });
    }
    else
    {
      tris.push_back({ ids[0], ids[1], ids[3] });
      tris.push_back({ ids[1], ids[2], ids[3] });
    }
    return;
  }
  // Ear cutting takes time quadratic in the corners: a polygon of thousands (a malformed
  // or exotic file) is fanned instead, in a moment, and so is every polygon once the
  // budget is spent (tens of thousands of polygons of hundreds of corners).
  const double work = static_cast<double>(n) * static_cast<double>(n);
  const bool afford = n <= 2048 && (!budget || budget->Left >= work);
  if (budget && afford)
  {
    budget->Left -= work;
  }
  if (afford)
  {
    poly->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), pts);
    out->Reset();
    if (poly->Triangulate(out) && out->GetNumberOfIds() >= 3)
    {
      for (vtkIdType i = 0; i + 2 < out->GetNumberOfIds(); i += 3)
      {
        tris.push_back({ ids[out->GetId(i)], ids[out->GetId(i + 1)], ids[out->GetId(i + 2)] });
      }
      return;
    }
  }
  // Clipping ears takes up to corners cubed (each ear found among the corners left, each
  // tested against them), about 1 ns each: charged to the budget as an eighth of that.
  const double clip = work * static_cast<double>(n) / 8.0;
  if (afford && (budget ? budget->Left >= clip : n <= 256))
  {
    if (budget)
    {
      budget->Left -= clip;
    }
    if (ClipEars(n, ids, pts, tris))
    {
      return;
    }
  }
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    tris.push_back({ ids[0], ids[i], ids[i + 1] });
  }
  if (budget && !CoverOnce(n, ids, pts, tris.data(), tris.size()))
  {
    ++budget->Fanned;
  }
}

}

#endif
