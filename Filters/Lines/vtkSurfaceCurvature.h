// SPDX-License-Identifier: BSD-3-Clause
// Per-vertex curvature of a triangle surface, for vtkFeatureLineExtractor's suggestive
// contours: the second fundamental form as a symmetric 3x3 tensor S (in world axes), so
// that the normal curvature in a tangent direction t is t'St / t't.
//
// Each face's form comes from the change of the vertex normals along its three edges
// (a least-squares fit in the face's plane, after Rusinkiewicz 2004); a vertex takes the
// area-weighted mean of its faces' tensors. On a sphere of radius r with outward normals
// every normal curvature is 1/r (positive where the surface bends away from its normal).
#ifndef vtkSurfaceCurvature_h
#define vtkSurfaceCurvature_h

#include "vtkType.h"

#include <array>
#include <vector>

namespace vtkIllustration
{
/// S per point (xx, xy, xz, yy, yz, zz), zero for points on no face. `smoothing` passes
/// then average each point's tensor with those of its faces' corners (area-weighted),
/// which removes the noise of scanned surfaces (each pass reaches one ring further).
std::vector<std::array<double, 6>> CurvatureTensors(const double* points, vtkIdType numPoints,
  const int* tris, vtkIdType numTris, const double* vertexNormals, int smoothing = 0);

/// t'St / t't for a tangent direction t; 0 for t = 0.
inline double NormalCurvature(const std::array<double, 6>& s, const double t[3])
{
  const double tt = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
  if (!(tt > 0))
  {
    return 0.0;
  }
  const double q = s[0] * t[0] * t[0] + s[3] * t[1] * t[1] + s[5] * t[2] * t[2] +
    2 * (s[1] * t[0] * t[1] + s[2] * t[0] * t[2] + s[4] * t[1] * t[2]);
  return q / tt;
}
}

#endif
