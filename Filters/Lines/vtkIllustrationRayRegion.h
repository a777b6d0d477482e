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
 * misses those segments (by more than a cell of the grid below) cannot stop any of them.
 *
 * The region is a grid over the lines' projected box, of cells of at least one pixel
 * (at most 1024 a side, plus margins), where the cells the segments pass through and
 * their neighbours are marked; a triangle can stop a ray when its projected box meets a
 * marked cell (a summed-area table answers that in four reads), or when a corner lies at
 * or behind the eye. Build() refuses (no culling) when a line point lies at or behind the
 * eye, when the rays would not project to one point (a camera whose projection does not
 * meet at its position), or when the lines are too long to mark cheaply.
 */
#ifndef vtkIllustrationRayRegion_h
#define vtkIllustrationRayRegion_h

#include "vtkIllustrationProjection.h"
#include "vtkType.h"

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

  /// The same in two steps: the grid coordinates of a world point (false: at or behind
  /// the eye, where a triangle is kept), and whether a ray can meet the triangle whose
  /// corners have grid coordinates gx, gy.
  bool ToGrid(const double p[3], float& gx, float& gy) const;
  bool CanStopGrid(const float gx[3], const float gy[3]) const;

  /// Whether the two regions are the same (the same view, grid and marked cells).
  bool SameAs(const RayRegion& other) const;

  /// Marked cells, and cells of the grid.
  vtkIdType GetNumberOfMarkedCells() const { return this->Marked; }
  vtkIdType GetNumberOfCells() const { return static_cast<vtkIdType>(this->NX) * this->NY; }

private:
  Projection View;
  double X0 = 0, Y0 = 0, Cell = 1; // the grid's corner and cell size, in pixels
  int NX = 0, NY = 0;
  vtkIdType Marked = 0;
  std::vector<std::uint32_t> Sum;      // (NX + 1) x (NY + 1): marked cells below and left
  static constexpr int BlockShift = 4; // blocks of 16 x 16 cells
  int BX = 0, BY = 0;
  std::vector<unsigned char> Blocks; // BX x BY: 1 where a cell is marked
};
}

#endif
