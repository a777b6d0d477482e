// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationRayRegion.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

namespace vtkIllustration
{
namespace
{
// Cells of at least MinCell pixels, at most MaxCellsAcross a side (plus the margins);
// segments of at most MaxCellsMarked cells in all.
constexpr double MinCell = 1.0;
constexpr double MaxCellsAcross = 1024.0;
constexpr double MaxCellsMarked = 16.0 * 1024 * 1024;
// A segment marks the cells it passes within this many cells of (rounding).
constexpr double Reach = 0.01;
}

//------------------------------------------------------------------------------
bool RayRegion::Build(const Projection& view, vtkPolyData* lines)
{
  this->View = view;
  this->NX = this->NY = 0;
  this->Marked = 0;
  this->Sum.clear();
  this->Blocks.clear();
  vtkPoints* points = lines ? lines->GetPoints() : nullptr;
  if (!points || lines->GetNumberOfLines() == 0)
  {
    return false;
  }
  // The image position of every point a segment uses.
  const vtkIdType numPoints = points->GetNumberOfPoints();
  std::vector<double> xy(2 * static_cast<size_t>(numPoints));
  std::vector<char> projected(static_cast<size_t>(numPoints), 0);
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  double length = 0.0; // of the projected segments, in pixels
  vtkIdType first = -1;
  auto iter = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; n > 1 && k < n; ++k)
    {
      const vtkIdType id = ids[k];
      if (id < 0 || id >= numPoints)
      {
        return false;
      }
      double* q = xy.data() + 2 * id;
      if (!projected[static_cast<size_t>(id)])
      {
        double p[3];
        points->GetPoint(id, p);
        if (!this->View.ToImage(p, q[0], q[1]) || !std::isfinite(q[0]) || !std::isfinite(q[1]))
        {
          return false; // at or behind the eye: its segments' rays project anywhere
        }
        projected[static_cast<size_t>(id)] = 1;
        x0 = std::min(x0, q[0]);
        x1 = std::max(x1, q[0]);
        y0 = std::min(y0, q[1]);
        y1 = std::max(y1, q[1]);
        first = first < 0 ? id : first;
      }
      if (k > 0)
      {
        const double* r = xy.data() + 2 * ids[k - 1];
        length += std::hypot(q[0] - r[0], q[1] - r[1]);
      }
    }
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  if (first < 0 || !(extent < 1e7))
  {
    return false;
  }

  // The rays must project to their start: a point half-way to the eye (or further
  // along a parallel view) lands where the point does.
  {
    double p[3], dir[3], dist, a[2], b[2];
    points->GetPoint(first, p);
    this->View.TowardsViewer(p, dir, dist);
    for (double t : { 0.5, 0.999 })
    {
      const double along = std::isfinite(dist)
        ? t * dist
        : 4.0 * t * (1.0 + std::fabs(p[0]) + std::fabs(p[1]) + std::fabs(p[2]));
      const double q[3] = { p[0] + along * dir[0], p[1] + along * dir[1], p[2] + along * dir[2] };
      a[0] = xy[2 * first];
      a[1] = xy[2 * first + 1];
      if (!this->View.ToImage(q, b[0], b[1]) ||
        !(std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) <= 1e-3))
      {
        return false;
      }
    }
  }

  // The grid: two cells of margin on every side.
  this->Cell = std::max(MinCell, extent / MaxCellsAcross);
  if (!(length / this->Cell < MaxCellsMarked))
  {
    return false;
  }
  this->X0 = x0 - 2.0 * this->Cell;
  this->Y0 = y0 - 2.0 * this->Cell;
  this->NX = static_cast<int>(std::floor((x1 - this->X0) / this->Cell)) + 3;
  this->NY = static_cast<int>(std::floor((y1 - this->Y0) / this->Cell)) + 3;
  const size_t nx = static_cast<size_t>(this->NX);
  const size_t ny = static_cast<size_t>(this->NY);
  std::vector<unsigned char> mark(nx * ny, 0);
  // Every cell that a segment (in grid units) meets, or passes within Reach of: those
  // of its box whose corners do not all lie on one side of it. A long segment goes in
  // pieces of at most 8 cells, so that the boxes stay small.
  auto markSegment = [&](double ax, double ay, double bx, double by)
  {
    const double dx = bx - ax, dy = by - ay;
    const int i0 = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - Reach)));
    const int i1 = std::min(this->NX - 1, static_cast<int>(std::floor(std::max(ax, bx) + Reach)));
    const int j0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - Reach)));
    const int j1 = std::min(this->NY - 1, static_cast<int>(std::floor(std::max(ay, by) + Reach)));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        int below = 0, above = 0;
        for (int c = 0; c < 4; ++c)
        {
          const double cx = i + (c & 1 ? 1.0 + Reach : -Reach) - ax;
          const double cy = j + (c & 2 ? 1.0 + Reach : -Reach) - ay;
          const double side = dx * cy - dy * cx;
          below += side < 0 ? 1 : 0;
          above += side > 0 ? 1 : 0;
        }
        if (below < 4 && above < 4)
        {
          mark[static_cast<size_t>(j) * nx + static_cast<size_t>(i)] = 1;
        }
      }
    }
  };
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      const double* a = xy.data() + 2 * ids[k];
      const double* b = xy.data() + 2 * ids[k + 1];
      const double ax = (a[0] - this->X0) / this->Cell, ay = (a[1] - this->Y0) / this->Cell;
      const double bx = (b[0] - this->X0) / this->Cell, by = (b[1] - this->Y0) / this->Cell;
      const int pieces = std::max(
        1, static_cast<int>(std::ceil(std::max(std::fabs(bx - ax), std::fabs(by - ay)) / 8)));
      for (int s = 0; s < pieces; ++s)
      {
        const double t0 = static_cast<double>(s) / pieces;
        const double t1 = static_cast<double>(s + 1) / pieces;
        markSegment(
          ax + t0 * (bx - ax), ay + t0 * (by - ay), ax + t1 * (bx - ax), ay + t1 * (by - ay));
      }
    }
  }
  // Blocks of cells with a marked one, and the cells summed: a box of cells is asked in
  // four reads.
  this->BX = (this->NX >> BlockShift) + 1;
  this->BY = (this->NY >> BlockShift) + 1;
  this->Blocks.assign(static_cast<size_t>(this->BX) * static_cast<size_t>(this->BY), 0);
  for (size_t j = 0; j < ny; ++j)
  {
    for (size_t i = 0; i < nx; ++i)
    {
      this->Blocks[(j >> BlockShift) * static_cast<size_t>(this->BX) + (i >> BlockShift)] |=
        mark[j * nx + i];
    }
  }
  this->Sum.assign((nx + 1) * (ny + 1), 0);
  for (size_t j = 0; j < ny; ++j)
  {
    std::uint32_t row = 0;
    for (size_t i = 0; i < nx; ++i)
    {
      row += mark[j * nx + i];
      this->Sum[(j + 1) * (nx + 1) + i + 1] = this->Sum[j * (nx + 1) + i + 1] + row;
    }
    this->Marked += row;
  }
  return true;
}

//------------------------------------------------------------------------------
bool RayRegion::ToGrid(const double p[3], float& gx, float& gy) const
{
  double x, y;
  if (!this->View.ToImage(p, x, y))
  {
    return false;
  }
  gx = static_cast<float>((x - this->X0) / this->Cell);
  gy = static_cast<float>((y - this->Y0) / this->Cell);
  return true;
}

//------------------------------------------------------------------------------
bool RayRegion::CanStopGrid(const float gx[3], const float gy[3]) const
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
  // Most triangles are far from every line: their blocks have no marked cell.
  bool near = false;
  for (int bj = j0 >> BlockShift; bj <= j1 >> BlockShift && !near; ++bj)
  {
    for (int bi = i0 >> BlockShift; bi <= i1 >> BlockShift && !near; ++bi)
    {
      near = this->Blocks[static_cast<size_t>(bj) * static_cast<size_t>(this->BX) + bi] != 0;
    }
  }
  if (!near)
  {
    return false;
  }
  const size_t w = static_cast<size_t>(this->NX) + 1;
  const std::uint32_t* s = this->Sum.data();
  const size_t a = static_cast<size_t>(j0) * w, b = static_cast<size_t>(j1 + 1) * w;
  return s[b + i1 + 1] + s[a + i0] != s[a + i1 + 1] + s[b + i0];
}

//------------------------------------------------------------------------------
bool RayRegion::CanStop(const double a[3], const double b[3], const double c[3]) const
{
  float gx[3], gy[3];
  if (!this->ToGrid(a, gx[0], gy[0]) || !this->ToGrid(b, gx[1], gy[1]) ||
    !this->ToGrid(c, gx[2], gy[2]))
  {
    return true; // a corner at or behind the eye: kept
  }
  return this->CanStopGrid(gx, gy);
}

//------------------------------------------------------------------------------
bool RayRegion::SameAs(const RayRegion& other) const
{
  return this->View.SameAs(other.View) && this->X0 == other.X0 && this->Y0 == other.Y0 &&
    this->Cell == other.Cell && this->NX == other.NX && this->NY == other.NY &&
    this->Sum == other.Sum;
}
}
