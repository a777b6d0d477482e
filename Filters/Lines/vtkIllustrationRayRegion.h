// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationRayRegion.h
 * @brief  Private to the Lines module: where in the image the visibility rays of one
 *         trace can go, so that the occluder locator builds its BVHs from only the
 *         triangles that can stop one of them. Not installed.
 *
 * vtkLineVisibilityFilter traces a ray from points of the lines' segments towards the
 * viewer. Every point of such a ray projects to the image point of its start: the rays of
 * a trace all project onto the lines' own projected segments. A triangle whose projection
 * misses those segments cannot stop any of them.
 *
 * The region is a grid over the lines' projected box, of cells of at least one pixel
 * (at most 1024 a side, plus two cells of margin), where the cells that a segment passes
 * through (or within 0.01 of a cell of) are marked. A triangle can stop a ray when its
 * projected box, widened by a thousandth of its size and of a cell, meets a marked cell
 * (a block mask, then a summed-area table, answer that in a few reads), or when a
 * corner lies at or behind the eye, or when its corners' depths differ more than
 * 1e5 times (hits are confirmed within 1e-9 of a triangle's edges, which grows in the
 * image with that ratio). Build() refuses (no culling) when there are no line segments
 * or a line refers to a point that does not exist, when a line point lies at or behind
 * the eye, when the rays do not keep their start's image (a camera whose projection does
 * not meet at its position: Projection::RaysKeepTheirImage), when the lines span 1e7
 * pixels or more or are too long to mark cheaply, or when the coordinates' rounding is
 * more than a cell in the image (a small model far from the origin).
 */
#ifndef vtkIllustrationRayRegion_h
#define vtkIllustrationRayRegion_h

#include "vtkIllustrationProjection.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

class vtkPolyData;

namespace vtkIllustration
{
class RayRegion
{
public:
  /// The region of the rays from the segments of the line cells of `lines` (world
  /// coordinates) seen in `view`. False: none can be told (every triangle is kept).
  bool Build(const Projection& view, vtkPolyData* lines);

  /// Whether a ray of the region can meet the triangle of world corners a, b, c.
  bool CanStop(const double a[3], const double b[3], const double c[3]) const;

  /// The same in two steps: the grid coordinates and depth of a world point (false: at
  /// or behind the eye, or beyond any grid, where a triangle is kept), and whether a ray
  /// can meet the triangle whose corners have grid coordinates gx, gy and depths gw.
  bool ToGrid(const double p[3], float& gx, float& gy, float& gw) const;
  bool CanStopGrid(const float gx[3], const float gy[3], const float gw[3]) const;

  /// Whether the two regions are the same (the same view, grid and marked cells).
  bool SameAs(const RayRegion& other) const;

private:
  /// The image position of a world point, projected about Origin, and its depth (1 in a
  /// parallel view); false: at or behind the eye.
  bool ToImage(const double p[3], double& x, double& y, double& w) const;

  Projection View;
  // The projection about a point of the scene, Origin (the eye, in perspective): the rows
  // of x, y and w applied to p - Origin, plus Offset. World coordinates far from 0 (a
  // model at 1e9) then keep the precision of their differences, and in perspective every
  // ray towards the eye keeps its start's image exactly (Offset is 0 there).
  double Origin[3] = { 0, 0, 0 };
  double Rows[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 0 } };
  double Offset[3] = { 0, 0, 1 };
  double X0 = 0, Y0 = 0, Cell = 1; // the grid's corner and cell size, in pixels
  int NX = 0, NY = 0;
  std::vector<std::uint32_t> Sum;      // (NX + 1) x (NY + 1): marked cells below and left
  static constexpr int BlockShift = 4; // blocks of 16 x 16 cells
  int BX = 0, BY = 0;
  std::vector<unsigned char> Blocks; // BX x BY: 1 where a cell is marked
};

inline bool RayRegion::ToImage(const double p[3], double& x, double& y, double& w) const
{
  const double d[3] = { p[0] - this->Origin[0], p[1] - this->Origin[1], p[2] - this->Origin[2] };
  double h[3];
  for (int i = 0; i < 3; ++i)
  {
    h[i] =
      this->Rows[i][0] * d[0] + this->Rows[i][1] * d[1] + this->Rows[i][2] * d[2] + this->Offset[i];
  }
  if (!(h[2] > (this->View.IsParallel() ? 0.0 : this->View.GetMinDepth())))
  {
    return false;
  }
  x = (h[0] / h[2] + 1.0) * 0.5 * this->View.GetWidth();
  y = (1.0 - h[1] / h[2]) * 0.5 * this->View.GetHeight();
  w = h[2];
  return true;
}

inline bool RayRegion::ToGrid(const double p[3], float& gx, float& gy, float& gw) const
{
  double x, y, w;
  if (!this->ToImage(p, x, y, w))
  {
    return false;
  }
  x = (x - this->X0) / this->Cell;
  y = (y - this->Y0) / this->Cell;
  if (!(std::fabs(x) <= 1e30 && std::fabs(y) <= 1e30 && w <= 1e30))
  {
    return false; // (beyond what a float holds)
  }
  gx = static_cast<float>(x);
  gy = static_cast<float>(y);
  gw = static_cast<float>(w);
  return true;
}

inline bool RayRegion::CanStopGrid(const float gx[3], const float gy[3], const float gw[3]) const
{
  if (this->Sum.empty())
  {
    return true;
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!(std::fabs(gx[k]) <= 1e30f && std::fabs(gy[k]) <= 1e30f))
    {
      return true; // not a number (a corner at or behind the eye), or beyond any grid: kept
    }
  }
  // A hit is confirmed within 1e-9 of the triangle's edges: in the image that grows
  // with the ratio of its corners' depths. Beyond 1e5 (a corner almost at the eye), kept.
  if (std::max({ gw[0], gw[1], gw[2] }) > 1e5f * std::min({ gw[0], gw[1], gw[2] }))
  {
    return true;
  }
  const float xmin = std::min({ gx[0], gx[1], gx[2] }), xmax = std::max({ gx[0], gx[1], gx[2] });
  const float ymin = std::min({ gy[0], gy[1], gy[2] }), ymax = std::max({ gy[0], gy[1], gy[2] });
  // A little wider than the triangle: single-precision grid positions (about 1e-4 of a
  // cell), and hits confirmed within 1e-9 of its edges.
  const float pad = 1e-3f * (xmax - xmin + ymax - ymin + 1.0f);
  // The cell of v, for v clamped to [-1, n] (-1 and n: beside the grid).
  auto cell = [](float v, int n)
  { return static_cast<int>(std::min(std::max(v, -1.0f), static_cast<float>(n)) + 1.0f) - 1; };
  int i0 = cell(xmin - pad, this->NX), i1 = cell(xmax + pad, this->NX);
  int j0 = cell(ymin - pad, this->NY), j1 = cell(ymax + pad, this->NY);
  if (i1 < 0 || j1 < 0 || i0 >= this->NX || j0 >= this->NY)
  {
    return false; // beside the grid, which holds every marked cell
  }
  i0 = std::max(i0, 0);
  j0 = std::max(j0, 0);
  i1 = std::min(i1, this->NX - 1);
  j1 = std::min(j1, this->NY - 1);
  // Most triangles are small and far from every line: the blocks they lie in (at most
  // 2 x 2 of them) have no marked cell. Larger ones go to the sums straight away.
  const int bi0 = i0 >> BlockShift, bi1 = i1 >> BlockShift;
  const int bj0 = j0 >> BlockShift, bj1 = j1 >> BlockShift;
  if (bi1 - bi0 <= 1 && bj1 - bj0 <= 1)
  {
    const unsigned char* b = this->Blocks.data();
    const size_t bx = static_cast<size_t>(this->BX);
    if (!(b[bj0 * bx + bi0] | b[bj0 * bx + bi1] | b[bj1 * bx + bi0] | b[bj1 * bx + bi1]))
    {
      return false;
    }
  }
  const size_t w = static_cast<size_t>(this->NX) + 1;
  const std::uint32_t* s = this->Sum.data();
  const size_t a = static_cast<size_t>(j0) * w, b = static_cast<size_t>(j1 + 1) * w;
  return s[b + i1 + 1] + s[a + i0] != s[a + i1 + 1] + s[b + i0];
}
}

#endif
