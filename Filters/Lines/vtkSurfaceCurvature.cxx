// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceCurvature.h"

#include "vtkSMPTools.h"

#include <cmath>

namespace vtkIllustration
{
std::vector<std::array<double, 6>> CurvatureTensors(const double* P, vtkIdType numPoints,
  const int* tris, vtkIdType numTris, const double* N, int smoothing)
{
  // ---- Per face: the form in the face's frame (t1, t2), as a 3D tensor, and its area.
  std::vector<std::array<double, 6>> face(static_cast<size_t>(numTris));
  std::vector<double> area(static_cast<size_t>(numTris), 0.0);
  vtkSMPTools::For(0, numTris,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        face[f].fill(0.0);
        const int* t = tris + 3 * f;
        double e[3][3], dn[3][3];
        for (int k = 0; k < 3; ++k)
        {
          // Edge k runs from corner k+1 to corner k+2 (opposite corner k).
          const int a = t[(k + 1) % 3], b = t[(k + 2) % 3];
          for (int c = 0; c < 3; ++c)
          {
            e[k][c] = P[3 * b + c] - P[3 * a + c];
            dn[k][c] = N[3 * b + c] - N[3 * a + c];
          }
        }
        double n[3] = { e[2][1] * e[0][2] - e[2][2] * e[0][1],
          e[2][2] * e[0][0] - e[2][0] * e[0][2], e[2][0] * e[0][1] - e[2][1] * e[0][0] };
        const double twice = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const double len0 = std::sqrt(e[0][0] * e[0][0] + e[0][1] * e[0][1] + e[0][2] * e[0][2]);
        if (!(twice > 0) || !(len0 > 0))
        {
          continue;
        }
        for (double& c : n)
        {
          c /= twice;
        }
        const double t1[3] = { e[0][0] / len0, e[0][1] / len0, e[0][2] / len0 };
        const double t2[3] = { n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2],
          n[0] * t1[1] - n[1] * t1[0] };
        // Least squares for II = [a b; b c]: II (x, y) = (dn.t1, dn.t2) for each edge.
        double m[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }, r[3] = { 0, 0, 0 };
        for (int k = 0; k < 3; ++k)
        {
          const double x = e[k][0] * t1[0] + e[k][1] * t1[1] + e[k][2] * t1[2];
          const double y = e[k][0] * t2[0] + e[k][1] * t2[1] + e[k][2] * t2[2];
          const double u = dn[k][0] * t1[0] + dn[k][1] * t1[1] + dn[k][2] * t1[2];
          const double v = dn[k][0] * t2[0] + dn[k][1] * t2[1] + dn[k][2] * t2[2];
          // Rows (x, y, 0) -> u and (0, x, y) -> v.
          m[0][0] += x * x;
          m[0][1] += x * y;
          m[1][1] += x * x + y * y;
          m[1][2] += x * y;
          m[2][2] += y * y;
          r[0] += x * u;
          r[1] += y * u + x * v;
          r[2] += y * v;
        }
        m[1][0] = m[0][1];
        m[2][1] = m[1][2];
        // Solve by Cramer's rule.
        auto det3 = [](const double a[3][3])
        {
          return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
            a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
            a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        };
        const double d = det3(m);
        if (!(std::fabs(d) > 0))
        {
          continue;
        }
        double sol[3];
        for (int c = 0; c < 3; ++c)
        {
          double mc[3][3];
          for (int i = 0; i < 3; ++i)
          {
            for (int j = 0; j < 3; ++j)
            {
              mc[i][j] = j == c ? r[i] : m[i][j];
            }
          }
          sol[c] = det3(mc) / d;
        }
        const double A = sol[0], B = sol[1], C = sol[2];
        auto entry = [&](int i, int j)
        { return A * t1[i] * t1[j] + B * (t1[i] * t2[j] + t2[i] * t1[j]) + C * t2[i] * t2[j]; };
        face[f] = { entry(0, 0), entry(0, 1), entry(0, 2), entry(1, 1), entry(1, 2), entry(2, 2) };
        area[f] = 0.5 * twice;
      }
    });
  // ---- Per vertex: the area-weighted mean of its faces'.
  std::vector<std::array<double, 6>> vertex(static_cast<size_t>(numPoints));
  std::vector<double> weight(static_cast<size_t>(numPoints), 0.0);
  for (auto& s : vertex)
  {
    s.fill(0.0);
  }
  for (vtkIdType f = 0; f < numTris; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = tris[3 * f + k];
      for (int c = 0; c < 6; ++c)
      {
        vertex[v][c] += area[f] * face[f][c];
      }
      weight[v] += area[f];
    }
  }
  for (vtkIdType v = 0; v < numPoints; ++v)
  {
    if (weight[v] > 0)
    {
      for (double& c : vertex[v])
      {
        c /= weight[v];
      }
    }
  }
  // ---- Smoothing: each face takes the mean of its corners', each point the area-weighted
  // mean of its faces'.
  for (int pass = 0; pass < smoothing; ++pass)
  {
    vtkSMPTools::For(0, numTris,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType f = begin; f < end; ++f)
        {
          for (int c = 0; c < 6; ++c)
          {
            face[f][c] =
              (vertex[tris[3 * f]][c] + vertex[tris[3 * f + 1]][c] + vertex[tris[3 * f + 2]][c]) /
              3.0;
          }
        }
      });
    for (auto& s : vertex)
    {
      s.fill(0.0);
    }
    for (vtkIdType f = 0; f < numTris; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        auto& s = vertex[tris[3 * f + k]];
        for (int c = 0; c < 6; ++c)
        {
          s[c] += area[f] * face[f][c];
        }
      }
    }
    for (vtkIdType v = 0; v < numPoints; ++v)
    {
      if (weight[v] > 0)
      {
        for (double& c : vertex[v])
        {
          c /= weight[v];
        }
      }
    }
  }
  return vertex;
}
}
