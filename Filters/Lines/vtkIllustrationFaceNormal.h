// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationFaceNormal.h
 * @brief  Private to the Lines module: the one unit normal of a scene surface's face,
 *         computed by vtkSceneSurfaceFilter (its Normals cell array) and, when the
 *         surface is made without that array, by vtkFeatureLineExtractor, bit for bit
 *         the same. Not installed.
 */
#ifndef vtkIllustrationFaceNormal_h
#define vtkIllustrationFaceNormal_h

#include <cmath>
#include <cstddef>

namespace vtkIllustration
{
// The unit normal of the triangle `tri` (three point ids) of the points `xyz` (3 floats or
// doubles a point), in double precision: (b - a) x (c - a), divided by its length. The
// scene surface holds no face of zero area.
template <typename T>
inline void UnitFaceNormal(const T* xyz, const int* tri, double out[3])
{
  const T* pa = xyz + 3 * static_cast<size_t>(tri[0]);
  const T* pb = xyz + 3 * static_cast<size_t>(tri[1]);
  const T* pc = xyz + 3 * static_cast<size_t>(tri[2]);
  const double a[3] = { static_cast<double>(pa[0]), static_cast<double>(pa[1]),
    static_cast<double>(pa[2]) };
  const double u[3] = { pb[0] - a[0], pb[1] - a[1], pb[2] - a[2] };
  const double v[3] = { pc[0] - a[0], pc[1] - a[1], pc[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  out[0] = n[0] / l;
  out[1] = n[1] / l;
  out[2] = n[2] / l;
}
}

#endif
