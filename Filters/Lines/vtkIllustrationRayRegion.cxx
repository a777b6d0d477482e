// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationRayRegion.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkIllustration
{
namespace
{
// Cells of at least MinCell pixels, at most MaxCellsAcross a side (plus the margins);
// segments of at most MaxCellsMarked cells in all.
constexpr double MinCell = 1.0;
constexpr double MaxCellsAcross = 1024.0;
constexpr double MaxCellsMarked = 16.0 * 1024 * 1024;
// A segment marks the cells it passes within this many cells of (and more where its
// points' coordinates are coarse for the pixels: a model far from the origin).
constexpr double Reach = 0.01;
}

//------------------------------------------------------------------------------
bool RayRegion::Build(const Projection& view, vtkPolyData* lines)
{
  this->View = view;
  this->NX = this->NY = 0;
  this->Sum.clear();
  this->Blocks.clear();
  vtkPoints* points = lines ? lines->GetPoints() : nullptr;
  if (!points || lines->GetNumberOfLines() == 0 || points->GetNumberOfPoints() == 0)
  {
    return false;
  }
  // The rays must keep the image of their start (a camera whose projection meets at its
  // position, or runs along its direction).
  if (!this->View.RaysKeepTheirImage())
  {
    return false;
  }
  // Projected about the eye (perspective: the rows of x, y and w vanish there, exactly
  // so here) or about the lines' centre (parallel).
  const bool parallel = this->View.IsParallel();
  if (parallel)
  {
    double b[6];
    points->GetBounds(b);
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
    }
  }
  else
  {
    std::copy(this->View.GetEye(), this->View.GetEye() + 3, this->Origin);
  }
  const double* dir = this->View.GetDirection();
  const double unit = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
  for (int i = 0; i < 3; ++i)
  {
    const double* r = this->View.GetRow(i < 2 ? i : 3);
    std::copy(r, r + 3, this->Rows[i]);
    this->Offset[i] = parallel
      ? r[0] * this->Origin[0] + r[1] * this->Origin[1] + r[2] * this->Origin[2] + r[3]
      : 0.0;
    if (parallel && unit > 0)
    {
      // Rays are endless in a parallel view: what is left of the rows along the view
      // direction (at most 1e-12 of them) is taken out, so that none drifts off its image.
      const double along = (r[0] * dir[0] + r[1] * dir[1] + r[2] * dir[2]) / unit;
      for (int k = 0; k < 3; ++k)
      {
        this->Rows[i][k] -= along * dir[k];
      }
    }
  }
  // A ray starts where the trace puts it, up to the rounding of its coordinates: at most
  // a few units in their last place off its segment. In pixels, at the point nearest the
  // eye (the largest pixels per unit), that widens what a segment marks.
  double largest = std::max(
    { std::fabs(this->Origin[0]), std::fabs(this->Origin[1]), std::fabs(this->Origin[2]) });
  double perUnit = 0.0; // pixels per world unit, at most, at the lines' points
  const double w = this->View.GetWidth(), h = this->View.GetHeight();
  auto rowSize = [this](int i) {
    return std::fabs(this->Rows[i][0]) + std::fabs(this->Rows[i][1]) + std::fabs(this->Rows[i][2]);
  };
  // The image position of every point a segment uses.
  const vtkIdType numPoints = points->GetNumberOfPoints();
  std::vector<double> xy(2 * static_cast<size_t>(numPoints));
  std::vector<char> projected(static_cast<size_t>(numPoints), 0);
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  double length = 0.0; // of the projected segments, in pixels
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
        double depth;
        if (!this->ToImage(p, q[0], q[1], depth) || !std::isfinite(q[0]) || !std::isfinite(q[1]))
        {
          return false; // at or behind the eye: its segments' rays project anywhere
        }
        projected[static_cast<size_t>(id)] = 1;
        const double nx = std::fabs(2.0 * q[0] / w - 1.0), ny = std::fabs(1.0 - 2.0 * q[1] / h);
        perUnit = std::max(perUnit,
          0.5 * std::max(w * (rowSize(0) + nx * rowSize(2)), h * (rowSize(1) + ny * rowSize(2))) /
            depth);
        largest = std::max({ largest, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2]) });
        x0 = std::min(x0, q[0]);
        x1 = std::max(x1, q[0]);
        y0 = std::min(y0, q[1]);
        y1 = std::max(y1, q[1]);
      }
      if (k > 0)
      {
        const double* r = xy.data() + 2 * ids[k - 1];
        length += std::hypot(q[0] - r[0], q[1] - r[1]);
      }
    }
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  if (!(x1 >= x0) || !(extent < 1e7)) // (no segment, or spanning too much)
  {
    return false;
  }

  // The grid: two cells of margin on every side.
  this->Cell = std::max(MinCell, extent / MaxCellsAcross);
  const double rounding = 16.0 * std::numeric_limits<double>::epsilon() * largest * perUnit;
  const double reach = Reach + rounding / this->Cell;
  if (!(length / this->Cell < MaxCellsMarked) || !(reach <= 1.0))
  {
    return false; // too long to mark, or too coarse a precision to tell the cells
  }
  this->X0 = x0 - 2.0 * this->Cell;
  this->Y0 = y0 - 2.0 * this->Cell;
  this->NX = static_cast<int>(std::floor((x1 - this->X0) / this->Cell)) + 3;
  this->NY = static_cast<int>(std::floor((y1 - this->Y0) / this->Cell)) + 3;
  const size_t nx = static_cast<size_t>(this->NX);
  const size_t ny = static_cast<size_t>(this->NY);
  std::vector<unsigned char> mark(nx * ny, 0);
  // Every cell that a segment (in grid units) meets, or passes within `reach` of: those
  // of its box whose corners do not all lie on one side of it. A long segment goes in
  // pieces of at most 8 cells, so that the boxes stay small.
  auto markSegment = [&](double ax, double ay, double bx, double by)
  {
    const double dx = bx - ax, dy = by - ay;
    const int i0 = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - reach)));
    const int i1 = std::min(this->NX - 1, static_cast<int>(std::floor(std::max(ax, bx) + reach)));
    const int j0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - reach)));
    const int j1 = std::min(this->NY - 1, static_cast<int>(std::floor(std::max(ay, by) + reach)));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        int below = 0, above = 0;
        for (int c = 0; c < 4; ++c)
        {
          const double cx = i + (c & 1 ? 1.0 + reach : -reach) - ax;
          const double cy = j + (c & 2 ? 1.0 + reach : -reach) - ay;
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
  }
  return true;
}

//------------------------------------------------------------------------------
bool RayRegion::CanStop(const double a[3], const double b[3], const double c[3]) const
{
  float gx[3], gy[3], gw[3];
  if (!this->ToGrid(a, gx[0], gy[0], gw[0]) || !this->ToGrid(b, gx[1], gy[1], gw[1]) ||
    !this->ToGrid(c, gx[2], gy[2], gw[2]))
  {
    return true; // a corner at or behind the eye: kept
  }
  return this->CanStopGrid(gx, gy, gw);
}

//------------------------------------------------------------------------------
bool RayRegion::SameAs(const RayRegion& other) const
{
  if (this == &other)
  {
    return true;
  }
  return this->View.SameAs(other.View) &&
    std::equal(this->Origin, this->Origin + 3, other.Origin) && this->X0 == other.X0 &&
    this->Y0 == other.Y0 && this->Cell == other.Cell && this->NX == other.NX &&
    this->NY == other.NY && this->Sum == other.Sum;
}
}
