// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationFaceNormal.h"

#include "vtkSMPTools.h"

#include <cmath>
#include <cstddef>

namespace
{
template <typename T>
void UnitNormal(const T* xyz, const int* tri, double out[3])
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

template <typename T>
void UnitNormals(const T* xyz, const int* tris, vtkIdType numTris, double* out)
{
  vtkSMPTools::For(0, numTris,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        UnitNormal(xyz, tris + 3 * f, out + 3 * f);
      }
    });
}
}

namespace vtkIllustration
{
void UnitFaceNormals(const float* xyz, const int* tris, vtkIdType numTris, double* out)
{
  UnitNormals(xyz, tris, numTris, out);
}

void UnitFaceNormals(const double* xyz, const int* tris, vtkIdType numTris, double* out)
{
  UnitNormals(xyz, tris, numTris, out);
}
}
