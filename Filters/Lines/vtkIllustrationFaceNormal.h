// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationFaceNormal.h
 * @brief  Private to the Lines module: the one unit normal of a scene surface's face,
 *         computed by vtkSceneSurfaceFilter (its Normals cell array) and, when the
 *         surface is made without that array, by vtkFeatureLineExtractor, bit for bit
 *         the same (one definition, in vtkIllustrationFaceNormal.cxx, so that no compiler
 *         contracts the two callers' arithmetic differently). Not installed.
 */
#ifndef vtkIllustrationFaceNormal_h
#define vtkIllustrationFaceNormal_h

namespace vtkIllustration
{
///@{
/// The unit normal of the triangle `tri` (three point ids) of the points `xyz` (3 a
/// point), in double precision: (b - a) x (c - a), divided by its length. The scene
/// surface holds no face of zero area.
void UnitFaceNormal(const float* xyz, const int* tri, double out[3]);
void UnitFaceNormal(const double* xyz, const int* tri, double out[3]);
///@}
}

#endif
