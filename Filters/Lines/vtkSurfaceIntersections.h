// SPDX-License-Identifier: BSD-3-Clause
// Where the triangles of a scene pass through each other: the intersection curves of
// vtkFeatureLineExtractor's INTERSECTION lines, as segments between canonical points.
//
// Candidate pairs come from a uniform grid over the regions where objects' bounding
// boxes overlap (or over each object, for intersections within one object), each pair
// tested once (in the first grid cell both boxes share); triangles far larger than the
// grid's cells meet the others in coarser grids, and a cell crowded with triangles far
// smaller than itself is refined by a grid of its own; every candidate is tested
// exactly (signs of the corners against the other triangle's plane, then the overlap of
// the two crossings along the planes' common line). An end point of a segment is where
// an edge of one triangle crosses the other triangle, computed from that edge and that
// triangle alone and named by them (IntersectionPoint): the neighbouring segment of the
// curve ends at the same point with the same name, so segments join exactly into curves.
// Corners lying exactly on the other plane count as above it (symbolic perturbation),
// so coplanar contact gives no segment and every crossing has two end points. Where the
// crossings of the two triangles end at the same place (an edge of each meets the other
// there, as in mirror-symmetric scenes; decided from the two edges alone), the end is named
// by the two edges; a corner lying exactly on the other plane is an end of its own, at
// its exact position; segments
// shorter than 1e-9 of the triangles' size are left out.
#ifndef vtkSurfaceIntersections_h
#define vtkSurfaceIntersections_h

#include "vtkType.h"

#include <array>
#include <functional>
#include <vector>

namespace vtkIllustration
{
/// A named end point: where the edge U-V (U < V, vertex ids) crosses the plane of
/// triangle W (X = -1), or, where an edge crosses another edge exactly (the curve passes
/// over a corner of both triangles' boundaries), the crossing of the edges U-V and W-X
/// (U-V the lower pair).
struct IntersectionPoint
{
  int U, V, W, X;
  bool operator==(const IntersectionPoint& o) const
  {
    return this->U == o.U && this->V == o.V && this->W == o.W && this->X == o.X;
  }
  bool operator<(const IntersectionPoint& o) const
  {
    return this->U != o.U ? this->U < o.U
      : this->V != o.V    ? this->V < o.V
      : this->W != o.W    ? this->W < o.W
                          : this->X < o.X;
  }
};

struct IntersectionSegment
{
  int FaceA, FaceB; // the two triangles, FaceA < FaceB
  IntersectionPoint Ends[2];
  std::array<double, 3> Points[2];
};

/// The intersection segments of the triangles `tris` (3 vertex ids each) with corners
/// `points` (3 doubles each). Triangles of different objects (`objects`, one id per
/// triangle) are tested; with `withinObjects`, also triangles of one object that share
/// no corner. `skip(face)` leaves a triangle out (hidden objects). `abort()` is polled;
/// when it returns true the result is incomplete. Segments are sorted by their faces,
/// so the result does not depend on the number of threads. `pairsConsidered`, when
/// given, is set to the number of candidate pairs looked at (the work of the search:
/// near linear in the triangles, however unevenly sized and crowded they are).
std::vector<IntersectionSegment> IntersectSurfaces(const double* points, const int* tris,
  vtkIdType numTris, const int* objects, bool withinObjects,
  const std::function<bool(vtkIdType)>& skip, const std::function<bool()>& abort,
  long long* pairsConsidered = nullptr);
}

#endif
