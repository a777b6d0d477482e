// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationProjection.h
 * @brief  World-to-image projection of a vtkCamera for a given output size.
 *
 * Used by the visibility filter (to measure lengths in pixels) and by the exporters
 * (to place strokes). Image coordinates have their origin at the top-left corner,
 * x to the right and y down, in pixels of an image of Width x Height.
 * Not wrapped: an internal helper of the module.
 */
#ifndef vtkIllustrationProjection_h
#define vtkIllustrationProjection_h

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <cmath>
#include <string>

namespace vtkIllustration
{
class Projection
{
public:
  /// Check that a camera can be used: finite, distinct position and focal point,
  /// view-up not parallel to the view direction, sensible angle/scale. Returns an
  /// empty string when valid, otherwise a one-line reason.
  static std::string Validate(vtkCamera* camera)
  {
    if (!camera)
    {
      return "no camera";
    }
    double p[3], f[3], up[3];
    camera->GetPosition(p);
    camera->GetFocalPoint(f);
    camera->GetViewUp(up);
    for (int i = 0; i < 3; ++i)
    {
      if (!std::isfinite(p[i]) || !std::isfinite(f[i]) || !std::isfinite(up[i]))
      {
        return "camera has non-finite position, focal point or view-up";
      }
    }
    double d[3] = { f[0] - p[0], f[1] - p[1], f[2] - p[2] };
    double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(dl > 0.0))
    {
      return "camera position equals its focal point";
    }
    double c[3] = { d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2],
      d[0] * up[1] - d[1] * up[0] };
    double ul = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    double cl = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (!(ul > 0.0) || cl < 1e-9 * dl * ul)
    {
      return "camera view-up is zero or parallel to the view direction";
    }
    if (camera->GetParallelProjection())
    {
      if (!(camera->GetParallelScale() > 0.0) || !std::isfinite(camera->GetParallelScale()))
      {
        return "camera parallel scale must be positive";
      }
    }
    else if (!(camera->GetViewAngle() > 0.0 && camera->GetViewAngle() < 180.0))
    {
      return "camera view angle must lie in (0, 180) degrees";
    }
    return std::string();
  }

  Projection() = default;
  Projection(vtkCamera* camera, int width, int height) { this->Set(camera, width, height); }

  void Set(vtkCamera* camera, int width, int height)
  {
    this->Width = width;
    this->Height = height;
    double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        this->M[i][j] = m->GetElement(i, j);
      }
    }
    this->Parallel = camera->GetParallelProjection() != 0;
    camera->GetPosition(this->Eye);
    camera->GetDirectionOfProjection(this->Direction);
  }

  /// Project a world point. Returns false when the point lies at or behind the eye
  /// (perspective only); x, y are then left unchanged.
  bool ToImage(const double p[3], double& x, double& y) const
  {
    double h[4];
    for (int i = 0; i < 4; ++i)
    {
      h[i] = M[i][0] * p[0] + M[i][1] * p[1] + M[i][2] * p[2] + M[i][3];
    }
    if (!this->Parallel && !(h[3] > 1e-12))
    {
      return false;
    }
    double nx = h[0] / h[3], ny = h[1] / h[3];
    x = (nx + 1.0) * 0.5 * this->Width;
    y = (1.0 - ny) * 0.5 * this->Height;
    return true;
  }

  /// Unit vector from p towards the viewer, and the distance to the eye
  /// (infinite for a parallel projection).
  void TowardsViewer(const double p[3], double dir[3], double& distance) const
  {
    if (this->Parallel)
    {
      dir[0] = -this->Direction[0];
      dir[1] = -this->Direction[1];
      dir[2] = -this->Direction[2];
      distance = HUGE_VAL;
      return;
    }
    double d[3] = { this->Eye[0] - p[0], this->Eye[1] - p[1], this->Eye[2] - p[2] };
    distance = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double s = distance > 0 ? 1.0 / distance : 0.0;
    dir[0] = d[0] * s;
    dir[1] = d[1] * s;
    dir[2] = d[2] * s;
  }

  bool IsParallel() const { return this->Parallel; }
  const double* GetEye() const { return this->Eye; }
  const double* GetDirection() const { return this->Direction; }

private:
  double M[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
  double Eye[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, -1 };
  bool Parallel = false;
  int Width = 1;
  int Height = 1;
};
}

#endif
