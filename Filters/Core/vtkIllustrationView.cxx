// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationView.h"

#include "vtkIllustrationSetters.h"

#include "vtkIllustrationOwned.h"
#include "vtkIllustrationParallel.h"

#include "vtkCamera.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkIllustrationView);

namespace
{
struct NamedView
{
  const char* Name;
  double Direction[3]; // from the focal point towards the eye
  double Up[3];
};
const NamedView NamedViews[] = {
  { "front", { 0, 0, 1 }, { 0, 1, 0 } }, { "back", { 0, 0, -1 }, { 0, 1, 0 } },
  { "left", { -1, 0, 0 }, { 0, 1, 0 } }, { "right", { 1, 0, 0 }, { 0, 1, 0 } },
  { "top", { 0, 1, 0 }, { 0, 0, -1 } }, { "bottom", { 0, -1, 0 }, { 0, 0, 1 } },
  { "iso", { 1, 1, 1 }, { 0, 1, 0 } }, // normalised below
};

// Folds every point of a data set or of the leaves of a composite into `acc`, with
// fn(acc, point). A large data set of float or double points goes in parallel: runs of
// consecutive points are each folded into a copy of `acc`, and the copies are merged
// into it in point order with merge(acc, run). That is one serial pass's result when
// fn and merge take minima and maxima that keep the first value met on ties.
template <typename Acc, typename Fn, typename Merge>
void FoldPoints(vtkDataObject* data, Acc& acc, const Fn& fn, const Merge& merge)
{
  auto visit = [&](vtkDataSet* ds)
  {
    if (!ds)
    {
      return;
    }
    // Float and double points are read in place (no virtual call a point).
    auto* ps = vtkPointSet::SafeDownCast(ds);
    vtkDataArray* xyz = ps && ps->GetPoints() ? ps->GetPoints()->GetData() : nullptr;
    const vtkIdType n = ds->GetNumberOfPoints();
    const bool shaped = xyz && xyz->GetNumberOfComponents() == 3 && xyz->GetNumberOfTuples() == n;
    const float* floats = shaped && vtkFloatArray::FastDownCast(xyz)
      ? vtkFloatArray::FastDownCast(xyz)->GetPointer(0)
      : nullptr;
    const double* doubles = shaped && vtkDoubleArray::FastDownCast(xyz)
      ? vtkDoubleArray::FastDownCast(xyz)->GetPointer(0)
      : nullptr;
    if (!floats && !doubles)
    {
      double p[3];
      for (vtkIdType i = 0; i < n; ++i)
      {
        ds->GetPoint(i, p);
        fn(acc, p);
      }
      return;
    }
    auto fold = [&](vtkIdType begin, vtkIdType end, Acc& into)
    {
      if (floats)
      {
        double p[3];
        for (vtkIdType i = begin; i < end; ++i)
        {
          p[0] = floats[3 * i];
          p[1] = floats[3 * i + 1];
          p[2] = floats[3 * i + 2];
          fn(into, p);
        }
      }
      else
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          fn(into, doubles + 3 * i);
        }
      }
    };
    const vtkIdType runs = std::min<vtkIdType>(8, n / vtkIllustration::ThreadedFrom);
    if (runs < 2)
    {
      fold(0, n, acc);
      return;
    }
    std::vector<Acc> folded(static_cast<size_t>(runs), acc);
    vtkSMPTools::For(0, runs, 1,
      [&](vtkIdType r0, vtkIdType r1)
      {
        for (vtkIdType r = r0; r < r1; ++r)
        {
          fold(n * r / runs, n * (r + 1) / runs, folded[static_cast<size_t>(r)]);
        }
      });
    for (const Acc& run : folded)
    {
      merge(acc, run);
    }
  };
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
  {
    auto it = vtk::TakeSmartPointer(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      visit(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
    return;
  }
  visit(vtkDataSet::SafeDownCast(data));
}
}

//------------------------------------------------------------------------------
vtkIllustrationView::vtkIllustrationView()
{
  this->Camera = vtkCamera::New();
  this->CameraTime.Modified();
}

//------------------------------------------------------------------------------
vtkIllustrationView::~vtkIllustrationView()
{
  this->Camera->Delete();
}

//------------------------------------------------------------------------------
void vtkIllustrationView::SetCamera(vtkCamera* value)
{
  if (vtkIllustration::SetOwnedOrDefault(this, this->Camera, value))
  {
    this->CameraTime.Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkIllustrationView::GetCameraMTime()
{
  return std::max(this->CameraTime.GetMTime(), this->Camera->GetMTime());
}

//------------------------------------------------------------------------------
vtkMTimeType vtkIllustrationView::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Camera->GetMTime());
}

//------------------------------------------------------------------------------
double vtkIllustrationView::GetAspect() const
{
  return this->ImageSize[1] > 0 ? static_cast<double>(this->ImageSize[0]) / this->ImageSize[1]
                                : 1.0;
}

//------------------------------------------------------------------------------
double vtkIllustrationView::GetPixelsPerWorldUnit() const
{
  vtkCamera* camera = this->Camera;
  const int height = this->ImageSize[1];
  if (!camera || height < 1)
  {
    return 1.0;
  }
  if (camera->GetParallelProjection())
  {
    return height / (2.0 * std::max(1e-300, camera->GetParallelScale()));
  }
  const double d = std::max(1e-300, camera->GetDistance());
  return height / (2.0 * d * std::tan(0.5 * camera->GetViewAngle() * vtkMath::Pi() / 180.0));
}

//------------------------------------------------------------------------------
std::string vtkIllustrationView::ValidateCamera(vtkCamera* camera)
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
  const double d[3] = { f[0] - p[0], f[1] - p[1], f[2] - p[2] };
  const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(dl > 0.0))
  {
    return "camera position equals its focal point";
  }
  const double c[3] = { d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2],
    d[0] * up[1] - d[1] * up[0] };
  const double ul = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
  const double cl = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  if (!(ul > 0.0) || cl < 1e-9 * dl * ul)
  {
    return "camera view-up is zero or parallel to the view direction";
  }
  if (camera->GetParallelProjection())
  {
    const double scale = camera->GetParallelScale();
    if (!(scale > 0.0) || !std::isfinite(scale))
    {
      return "camera parallel scale must be positive";
    }
    // The view's height against the distance to the focal point: beyond these the
    // drawing is a dot or a zoom without bound.
    if (scale < 1e-9 * dl || scale > 1e9 * dl)
    {
      return "camera parallel scale must lie within 1e-9 to 1e9 times the distance to the "
             "focal point";
    }
  }
  else if (!(camera->GetViewAngle() > 0.0 && camera->GetViewAngle() < 180.0))
  {
    return "camera view angle must lie in (0, 180) degrees";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkIllustrationView::Validate() const
{
  const std::string camera = ValidateCamera(this->Camera);
  if (!camera.empty())
  {
    return camera;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1 || this->ImageSize[0] > 32768 ||
    this->ImageSize[1] > 32768)
  {
    return "image size must be between 1 and 32768 pixels";
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkIllustrationView::GetCameraParameters(vtkIllustration::ParameterTable& table)
{
  using vtkIllustration::Parameter;
  table.push_back(vtkIllustrationVectorParameter(vtkCamera, "position", 3, Position).MustGive());
  table.push_back(
    vtkIllustrationVectorParameter(vtkCamera, "focal_point", 3, FocalPoint).MustGive());
  table.push_back(vtkIllustrationVectorParameter(vtkCamera, "view_up", 3, ViewUp)
                    .Also([](const double* v) { return vtkIllustration::NonZeroVector(v, 3); }));
  table.push_back(
    vtkIllustrationNumberParameter(vtkCamera, "view_angle", ViewAngle).Greater(0).AtMost(179));
  table.push_back(vtkIllustrationBooleanParameter(vtkCamera, "parallel", ParallelProjection));
  table.push_back(
    vtkIllustrationNumberParameter(vtkCamera, "parallel_scale", ParallelScale).Greater(0));
}

//------------------------------------------------------------------------------
void vtkIllustrationView::GetParameters(vtkIllustration::ParameterTable& table)
{
  table.push_back(vtkIllustration::Parameter::Vector(
    "image_size", 2,
    [](vtkObject* o, const std::string&, double* v)
    {
      const int* s = static_cast<vtkIllustrationView*>(o)->GetImageSize();
      v[0] = s[0];
      v[1] = s[1];
    },
    [](vtkObject* o, const std::string&, const double* v)
    {
      static_cast<vtkIllustrationView*>(o)->SetImageSize(
        static_cast<int>(v[0]), static_cast<int>(v[1]));
    })
                    .Whole()
                    .AtLeast(1)
                    .AtMost(32768)
                    .Static());
  table.push_back(vtkIllustrationNumberParameter(vtkIllustrationView, "dpi", DPI)
                    .AtLeast(1)
                    .AtMost(10000)
                    .Static());
}

//------------------------------------------------------------------------------
const char* vtkIllustrationView::GetNamedViews()
{
  return "front, back, left, right, top, bottom, iso";
}

//------------------------------------------------------------------------------
bool vtkIllustrationView::GetNamedViewDirection(
  const char* name, const char* orientation, double towardsEye[3], double up[3])
{
  const std::string o = orientation ? orientation : "";
  if (!o.empty())
  {
    // Patient coordinates: LPS (DICOM: +x left, +y posterior, +z superior) or RAS (+x
    // right, +y anterior, +z superior). Side views have superior up; the superior and
    // inferior views have anterior up.
    if (o != "LPS" && o != "RAS")
    {
      return false;
    }
    const double s = o == "LPS" ? 1.0 : -1.0; // LPS axes are RAS axes with x, y negated
    struct Anatomical
    {
      const char* Name;
      double Direction[3]; // in LPS
      double Up[3];
    };
    const Anatomical views[] = { { "anterior", { 0, -1, 0 }, { 0, 0, 1 } },
      { "posterior", { 0, 1, 0 }, { 0, 0, 1 } }, { "left", { 1, 0, 0 }, { 0, 0, 1 } },
      { "right", { -1, 0, 0 }, { 0, 0, 1 } }, { "superior", { 0, 0, 1 }, { 0, -1, 0 } },
      { "inferior", { 0, 0, -1 }, { 0, -1, 0 } } };
    for (const Anatomical& v : views)
    {
      if (name && std::strcmp(name, v.Name) == 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          const double flip = k < 2 ? s : 1.0;
          towardsEye[k] = flip * v.Direction[k];
          up[k] = flip * v.Up[k];
        }
        return true;
      }
    }
    return false;
  }
  for (const NamedView& v : NamedViews)
  {
    if (name && std::strcmp(name, v.Name) == 0)
    {
      const double n = v.Direction[0] != 0 && v.Direction[1] != 0 ? 1.0 / std::sqrt(3.0) : 1.0;
      for (int k = 0; k < 3; ++k)
      {
        towardsEye[k] = n * v.Direction[k];
        up[k] = v.Up[k];
      }
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkIllustrationView::SetNamedView(const char* name, vtkDataObject* scene, bool parallel)
{
  double dir[3], up[3];
  return GetNamedViewDirection(name, nullptr, dir, up) &&
    this->FrameScene(dir, up, scene, parallel);
}

//------------------------------------------------------------------------------
bool vtkIllustrationView::CanLookAlong(const double towardsEye[3], const double viewUp[3])
{
  // (The up scaled to a largest component of 1: its length does not matter.)
  const double m = std::max({ std::fabs(viewUp[0]), std::fabs(viewUp[1]), std::fabs(viewUp[2]) });
  if (!(m > 0) || !std::isfinite(m))
  {
    return false;
  }
  const double up[3] = { viewUp[0] / m, viewUp[1] / m, viewUp[2] / m };
  const double* dir = towardsEye;
  const double dl = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  const double cross[3] = { up[1] * dir[2] - up[2] * dir[1], up[2] * dir[0] - up[0] * dir[2],
    up[0] * dir[1] - up[1] * dir[0] };
  return dl > 0 && std::isfinite(dl) &&
    cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2] > 1e-24 * dl * dl;
}

//------------------------------------------------------------------------------
bool vtkIllustrationView::FrameScene(
  const double towardsEye[3], const double viewUp[3], vtkDataObject* scene, bool parallel)
{
  if (!CanLookAlong(towardsEye, viewUp))
  {
    return false; // no direction, or an up along it
  }
  double dir[3] = { towardsEye[0], towardsEye[1], towardsEye[2] };
  const double dl = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  const double up[3] = { viewUp[0], viewUp[1], viewUp[2] };
  for (double& v : dir)
  {
    v /= dl;
  }
  double b[6] = { 0, 0, 0, 0, 0, 0 };
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(scene))
  {
    cds->GetBounds(b);
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(scene))
  {
    ds->GetBounds(b);
  }
  if (!vtkMath::AreBoundsInitialized(b) || !std::isfinite(b[0] + b[1] + b[2] + b[3] + b[4] + b[5]))
  {
    // An empty scene (or one without finite points): frame the unit cube.
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = -1.0;
      b[2 * k + 1] = 1.0;
    }
  }
  // Camera axes: right = up x back, true up = back x right (back = dir, towards viewer).
  const double* back = dir;
  double right[3] = { up[1] * back[2] - up[2] * back[1], up[2] * back[0] - up[0] * back[2],
    up[0] * back[1] - up[1] * back[0] };
  const double rl = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
  for (double& v : right)
  {
    v /= rl;
  }
  const double trueUp[3] = { back[1] * right[2] - back[2] * right[1],
    back[2] * right[0] - back[0] * right[2], back[0] * right[1] - back[1] * right[0] };
  const double c0[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  // Folds fn(acc, right, up, depth) over the finite points (see FoldPoints).
  auto foldPoints = [&](auto& acc, auto&& fn, auto&& merge)
  {
    FoldPoints(
      scene, acc,
      [&](auto& into, const double p[3])
      {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        {
          return; // not drawable: the scene stage refuses it
        }
        const double d[3] = { p[0] - c0[0], p[1] - c0[1], p[2] - c0[2] };
        fn(into, d[0] * right[0] + d[1] * right[1] + d[2] * right[2],
          d[0] * trueUp[0] + d[1] * trueUp[1] + d[2] * trueUp[2],
          d[0] * back[0] + d[1] * back[1] + d[2] * back[2]);
      },
      merge);
  };
  // Centre the projected extents, then fit them. The extents of (right, up, depth):
  // minima, then maxima.
  std::array<double, 6> extents = { HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  auto widen = [](std::array<double, 6>& e, const std::array<double, 6>& by)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[k] = std::min(e[k], by[k]);
      e[k + 3] = std::max(e[k + 3], by[k + 3]);
    }
  };
  foldPoints(
    extents,
    [&](std::array<double, 6>& e, double r, double u, double z) {
      widen(e, { r, u, z, r, u, z });
    },
    widen);
  double rMin = extents[0], uMin = extents[1], zMin = extents[2];
  double rMax = extents[3], uMax = extents[4], zMax = extents[5];
  if (!(rMax >= rMin))
  {
    rMin = uMin = -1;
    rMax = uMax = 1;
  }
  const double aspect = this->GetAspect();
  const double rc = 0.5 * (rMin + rMax), uc = 0.5 * (uMin + uMax);
  const double c[3] = { c0[0] + rc * right[0] + uc * trueUp[0],
    c0[1] + rc * right[1] + uc * trueUp[1], c0[2] + rc * right[2] + uc * trueUp[2] };
  const double viewAngle = 30.0;
  const double margin = 1.05;
  const double tanV = std::tan(0.5 * viewAngle * vtkMath::Pi() / 180.0);
  const double tanH = tanV * aspect;
  // A floor only where the extent is below what double precision resolves at the scene's
  // position (a model of 1e-12 units is framed as it is, not as a dot in a 1e-9 view).
  const double position = std::max({ std::fabs(c[0]), std::fabs(c[1]), std::fabs(c[2]) });
  const double floor = std::max(1e-290, 1e-12 * position);
  const double extent =
    std::max(floor, std::max(0.5 * (uMax - uMin), 0.5 * (rMax - rMin) / aspect));
  // Perspective: the distance at which every point lies inside the frustum.
  double dist = 0.0;
  foldPoints(
    dist,
    [&](double& d, double r, double u, double z)
    {
      d = std::max(d, z + margin * std::fabs(r - rc) / tanH);
      d = std::max(d, z + margin * std::fabs(u - uc) / tanV);
    },
    [](double& d, double by) { d = std::max(d, by); });
  dist = std::max(dist, margin * extent / tanV);
  double focal[3] = { c[0], c[1], c[2] };
  double eye[3] = { c[0] + dist * dir[0], c[1] + dist * dir[1], c[2] + dist * dir[2] };
  if (!parallel && extent > floor)
  {
    // Perspective: near parts look larger, so centring the parallel extents leaves the
    // drawing off-centre. Fit the projected points themselves: the camera's sideways
    // offset centres their image extents, its distance makes the larger extent fill the
    // frame less the margin. The points that can be extreme lie on the convex hulls of
    // the (right, depth) and (up, depth) projections: the extremes of right and of up in
    // thin slices of depth stand for them.
    const int bins = 4096;
    const double zSpan = std::max(zMax - zMin, 1e-300);
    struct Slice
    {
      double Lo[2] = { HUGE_VAL, HUGE_VAL }, Hi[2] = { -HUGE_VAL, -HUGE_VAL };
      double ZLo[2] = { 0, 0 }, ZHi[2] = { 0, 0 };
    };
    // A slice's extremes keep the first point met on ties (and so do their merges).
    auto extend = [](Slice& sl, int k, double lo, double zLo, double hi, double zHi)
    {
      if (lo < sl.Lo[k])
      {
        sl.Lo[k] = lo;
        sl.ZLo[k] = zLo;
      }
      if (hi > sl.Hi[k])
      {
        sl.Hi[k] = hi;
        sl.ZHi[k] = zHi;
      }
    };
    std::vector<Slice> slices(bins);
    foldPoints(
      slices,
      [&](std::vector<Slice>& into, double r, double u, double z)
      {
        const double at = std::min(static_cast<double>(bins - 1), (z - zMin) / zSpan * bins);
        Slice& sl = into[at > 0 ? static_cast<size_t>(at) : 0];
        extend(sl, 0, r, z, r, z);
        extend(sl, 1, u, z, u, z);
      },
      [&](std::vector<Slice>& into, const std::vector<Slice>& by)
      {
        for (size_t b = 0; b < into.size(); ++b)
        {
          for (int k = 0; k < 2; ++k)
          {
            extend(into[b], k, by[b].Lo[k], by[b].ZLo[k], by[b].Hi[k], by[b].ZHi[k]);
          }
        }
      });
    std::vector<std::array<double, 2>> pts[2]; // (lateral, depth) for right and up
    for (const Slice& sl : slices)
    {
      for (int k = 0; k < 2; ++k)
      {
        if (sl.Lo[k] <= sl.Hi[k])
        {
          pts[k].push_back({ sl.Lo[k], sl.ZLo[k] });
          pts[k].push_back({ sl.Hi[k], sl.ZHi[k] });
        }
      }
    }
    // Only their convex hulls' vertices can be extreme (a ratio of linear functions is
    // extreme at a vertex): Andrew's monotone chain keeps them.
    for (auto& set : pts)
    {
      if (set.size() < 3)
      {
        continue;
      }
      std::sort(set.begin(), set.end(),
        [](const std::array<double, 2>& a, const std::array<double, 2>& b)
        { return a[1] < b[1] || (a[1] == b[1] && a[0] < b[0]); });
      auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                     const std::array<double, 2>& b)
      { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
      std::vector<std::array<double, 2>> hull(2 * set.size());
      size_t h = 0;
      for (size_t i = 0; i < set.size(); ++i)
      {
        while (h >= 2 && cross(hull[h - 2], hull[h - 1], set[i]) <= 0)
        {
          --h;
        }
        hull[h++] = set[i];
      }
      for (size_t i = set.size() - 1, lower = h + 1; i-- > 0;)
      {
        while (h >= lower && cross(hull[h - 2], hull[h - 1], set[i]) <= 0)
        {
          --h;
        }
        hull[h++] = set[i];
      }
      hull.resize(h - 1);
      set.swap(hull);
    }
    // For the camera at depth cz, the sideways offset that centres axis k's image
    // extent, and that half extent (in units of the frame's half width or height).
    const double tans[2] = { tanH, tanV };
    auto centre = [&](int k, double cz, double& offset)
    {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const auto& q : pts[k])
      {
        lo = std::min(lo, q[0]);
        hi = std::max(hi, q[0]);
      }
      auto extremes = [&](double o, double& mx, double& mn)
      {
        mx = -HUGE_VAL;
        mn = HUGE_VAL;
        for (const auto& q : pts[k])
        {
          const double x = (q[0] - o) / ((cz - q[1]) * tans[k]);
          mx = std::max(mx, x);
          mn = std::min(mn, x);
        }
      };
      double mx, mn;
      for (int it = 0; it < 60; ++it)
      {
        const double o = 0.5 * (lo + hi);
        extremes(o, mx, mn);
        (mx + mn > 0 ? lo : hi) = o;
      }
      offset = 0.5 * (lo + hi);
      extremes(offset, mx, mn);
      return 0.5 * (mx - mn);
    };
    // (Just in front of the nearest point, at the scene's own scale: a model 1e-10
    // across is not seen from 1e-9 away, which made its view almost parallel.)
    double near = zMax + 1e-9 * std::max(extent, std::fabs(zMax)), far = dist;
    double offsets[2] = { rc, uc };
    auto halfExtent = [&](double cz, double o[2])
    { return std::max(centre(0, cz, o[0]), centre(1, cz, o[1])); };
    if (far > near && halfExtent(far, offsets) <= 1.0 / margin)
    {
      for (int it = 0; it < 60; ++it)
      {
        const double cz = 0.5 * (near + far);
        double o[2];
        (halfExtent(cz, o) > 1.0 / margin ? near : far) = cz;
      }
      halfExtent(far, offsets);
      for (int k = 0; k < 3; ++k)
      {
        focal[k] = c0[k] + offsets[0] * right[k] + offsets[1] * trueUp[k];
        eye[k] = focal[k] + far * back[k];
      }
    }
  }
  if (!std::isfinite(focal[0] + focal[1] + focal[2] + eye[0] + eye[1] + eye[2] + extent))
  {
    return false; // points so far apart that the framing camera overflows
  }
  // vtkCamera keeps its position at least 1e-20 from its focal point (it moves the
  // position back otherwise): a scene that needs a closer camera cannot be framed.
  if (!(std::sqrt(vtkMath::Distance2BetweenPoints(eye, focal)) > 2e-20))
  {
    return false;
  }
  vtkCamera* camera = this->Camera;
  camera->SetFocalPoint(focal);
  camera->SetPosition(eye);
  camera->SetViewUp(trueUp[0], trueUp[1], trueUp[2]);
  camera->SetViewAngle(viewAngle);
  camera->SetParallelProjection(parallel ? 1 : 0);
  camera->SetParallelScale(margin * extent);
  this->ResetClippingRange(b);
  return true;
}

//------------------------------------------------------------------------------
void vtkIllustrationView::ResetClippingRange(const double b[6])
{
  if (!b || !vtkMath::AreBoundsInitialized(b) ||
    !std::isfinite(b[0] + b[1] + b[2] + b[3] + b[4] + b[5]))
  {
    return; // nothing to frame: keep the clipping range
  }
  double pos[3], dop[3];
  this->Camera->GetPosition(pos);
  this->Camera->GetDirectionOfProjection(dop);
  double nearest = HUGE_VAL, farthest = -HUGE_VAL;
  for (int i = 0; i < 8; ++i)
  {
    const double p[3] = { b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)] };
    const double d = (p[0] - pos[0]) * dop[0] + (p[1] - pos[1]) * dop[1] + (p[2] - pos[2]) * dop[2];
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  // (At least a millionth of the distance: a flat scene seen edge on has no depth; not a
  // fixed 1e-6, which is far larger than a model 1e-20 across.)
  const double span = std::max(
    { farthest - nearest, 1e-6 * std::max(std::fabs(farthest), std::fabs(nearest)), 1e-300 });
  farthest += 0.01 * span;
  nearest = std::max(nearest - 0.01 * span, farthest * 1e-4);
  this->Camera->SetClippingRange(nearest, farthest);
}

//------------------------------------------------------------------------------
void vtkIllustrationView::SetDPI(double dpi)
{
  vtkIllustration::SetFiniteClamped(this, "DPI", this->DPI, dpi, 1.0, 10000.0);
}

//------------------------------------------------------------------------------
void vtkIllustrationView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "DPI: " << this->DPI << "\n";
}
