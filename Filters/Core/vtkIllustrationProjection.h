// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationProjection.h
 * @brief  The one world-to-image projection of the illustration modules.
 *
 * Built from a vtkIllustrationView (or a camera and an image size): the visibility
 * filter measures lengths in pixels with it, the style filter places strokes, the
 * extractor and the depth cue take the direction towards the viewer from it, and the
 * camera effect its normalised view coordinates. Image coordinates have their origin
 * at the top-left corner, x to the right and y down, in pixels of an image of
 * Width x Height. Not wrapped: an internal helper of the modules.
 */
#ifndef vtkIllustrationProjection_h
#define vtkIllustrationProjection_h

#include "vtkCamera.h"
#include "vtkIllustrationView.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <cmath>
#include <string>

namespace vtkIllustration
{
class Projection
{
public:
  Projection() = default;
  explicit Projection(vtkIllustrationView* view) { this->Set(view); }
  Projection(vtkCamera* camera, int width, int height) { this->Set(camera, width, height); }

  void Set(vtkIllustrationView* view)
  {
    this->Set(view->GetCamera(), view->GetImageSize()[0], view->GetImageSize()[1]);
  }

  void Set(vtkCamera* camera, int width, int height)
  {
    this->Set(camera, height > 0 ? static_cast<double>(width) / height : 1.0);
    this->Width = width;
    this->Height = height;
  }

  /// For normalised view coordinates only: a view of the given aspect (width / height).
  void Set(vtkCamera* camera, double aspect)
  {
    this->Width = this->Height = 1;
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
    // In front of the eye: relative to the camera's distance, so that a model of 1e-14
    // units seen from 4e-14 units is not taken for one behind the eye.
    this->MinDepth = 1e-12 * camera->GetDistance();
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
    if (!this->Parallel && !(h[3] > this->MinDepth))
    {
      return false;
    }
    double nx = h[0] / h[3], ny = h[1] / h[3];
    x = (nx + 1.0) * 0.5 * this->Width;
    y = (1.0 - ny) * 0.5 * this->Height;
    return true;
  }

  /// Normalised view coordinates of a world point: u, v in [-1, 1] across the view,
  /// z in [-1, 1] between the clipping planes. Returns false at or behind the eye
  /// (perspective only).
  bool ToNormalized(const double p[3], double& u, double& v, double& z) const
  {
    double h[4];
    for (int i = 0; i < 4; ++i)
    {
      h[i] = M[i][0] * p[0] + M[i][1] * p[1] + M[i][2] * p[2] + M[i][3];
    }
    if (!(h[3] > 0.0) && !this->Parallel)
    {
      return false;
    }
    u = h[0] / h[3];
    v = h[1] / h[3];
    z = h[2] / h[3];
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

  /// Whether every ray towards the viewer (TowardsViewer) stays on the image of its start:
  /// the projection meets at the eye (perspective: the rows of x, y and w vanish there) or
  /// runs along the view direction (parallel: they do not change along it), within
  /// 1e-12 of their size, with a constant, positive w in a parallel view. True for
  /// vtkCamera's own projections, window centre included; false for a shear of a parallel
  /// view, an off-axis eye away from the camera's position, or an explicit projection
  /// matrix whose centre is elsewhere.
  bool RaysKeepTheirImage() const
  {
    const double* e = this->Eye;
    const double* d = this->Direction;
    const double eye = std::fabs(e[0]) + std::fabs(e[1]) + std::fabs(e[2]);
    for (int i : { 0, 1, 3 })
    {
      const double* r = this->M[i];
      const double size = std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]);
      const double off = this->Parallel ? r[0] * d[0] + r[1] * d[1] + r[2] * d[2]
                                        : r[0] * e[0] + r[1] * e[1] + r[2] * e[2] + r[3];
      const double scale = this->Parallel ? size : size * eye + std::fabs(r[3]);
      if (!(std::fabs(off) <= 1e-12 * scale))
      {
        return false;
      }
    }
    // Parallel: a w that does not change across the view either (and is positive), so
    // that no point is seen mirrored.
    const double* r = this->M[3];
    return !this->Parallel ||
      (r[3] > 0 && std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]) <= 1e-12 * r[3]);
  }

  /// Whether `other` projects every point as this one does (the same matrix, eye,
  /// direction and image).
  bool SameAs(const Projection& other) const
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        if (this->M[i][j] != other.M[i][j])
        {
          return false;
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (this->Eye[k] != other.Eye[k] || this->Direction[k] != other.Direction[k])
      {
        return false;
      }
    }
    return this->Parallel == other.Parallel && this->MinDepth == other.MinDepth &&
      this->Width == other.Width && this->Height == other.Height;
  }

  bool IsParallel() const { return this->Parallel; }
  /// Row i of the world-to-clip matrix (4 numbers), the least depth in front of the eye,
  /// and the image size.
  const double* GetRow(int i) const { return this->M[i]; }
  double GetMinDepth() const { return this->MinDepth; }
  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  const double* GetEye() const { return this->Eye; }
  const double* GetDirection() const { return this->Direction; }

private:
  double M[4][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 0, 0, 0, 1 } };
  double Eye[3] = { 0, 0, 0 };
  double Direction[3] = { 0, 0, -1 };
  bool Parallel = false;
  double MinDepth = 1e-12; // the least depth in front of the eye
  int Width = 1;
  int Height = 1;
};
}

#endif
