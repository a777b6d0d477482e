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
#include <string>
#include <vector>

namespace vtkIllustration
{
// What ear cutting may still spend on the polygons of one execution, in corners squared
// (its time grows with the square of a polygon's corners, about 10 ns each): the default
// is some seconds. Polygons past it are fanned, and counted.
struct EarCutBudget
{
  double Left = 5e8;
  vtkIdType Fanned = 0;
};

// What to say when `fanned` polygons went past the budget.
inline std::string FannedPolygons(vtkIdType fanned)
{
  return std::to_string(fanned) +
    " polygon(s) of many corners were fanned instead of ear-cut (ear cutting every one "
    "would take minutes); where such a polygon is not convex, its triangles overlap.";
}

// Triangles of one polygon (local indices into ids): a quad along its shorter diagonal,
// larger polygons by vtkPolygon's ear cutting, a fan where that fails or where `budget`
// (when given) has not the polygon's corners squared left. A fan of a polygon that is not
// convex overlaps itself.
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
    if (vtkMath::Distance2BetweenPoints(p[0], p[2]) <= vtkMath::Distance2BetweenPoints(p[1], p[3]))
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
  else if (budget && n <= 2048)
  {
    ++budget->Fanned;
  }
  poly->Initialize(
    static_cast<int>(std::min<vtkIdType>(n, 2048)), const_cast<vtkIdType*>(ids), pts);
  out->Reset();
  if (afford && poly->Triangulate(out) && out->GetNumberOfIds() >= 3)
  {
    for (vtkIdType i = 0; i + 2 < out->GetNumberOfIds(); i += 3)
    {
      tris.push_back({ ids[out->GetId(i)], ids[out->GetId(i + 1)], ids[out->GetId(i + 2)] });
    }
    return;
  }
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    tris.push_back({ ids[0], ids[i], ids[i + 1] });
  }
}

}

#endif
