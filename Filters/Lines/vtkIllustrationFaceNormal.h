// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationFaceNormal.h
 * @brief  Private to the Lines module: the unit normals of a scene surface's faces,
 *         computed by vtkSceneSurfaceFilter (its Normals cell array) and, when the
 *         surface is made without that array, by vtkFeatureLineExtractor, bit for bit
 *         the same (one definition, in vtkIllustrationFaceNormal.cxx, so that no compiler
 *         contracts the two callers' arithmetic differently). Not installed.
 */
#ifndef vtkIllustrationFaceNormal_h
#define vtkIllustrationFaceNormal_h

#include "vtkType.h"

namespace vtkIllustration
{
///@{
/// The unit normals of the `numTris` triangles `tris` (three point ids each) of the
/// points `xyz` (3 a point) into `out` (3 a triangle), in double precision, in parallel:
/// (b - a) x (c - a), divided by its length. The scene surface holds no face of zero
/// area.
void UnitFaceNormals(const float* xyz, const int* tris, vtkIdType numTris, double* out);
void UnitFaceNormals(const double* xyz, const int* tris, vtkIdType numTris, double* out);
///@}
}

#endif
