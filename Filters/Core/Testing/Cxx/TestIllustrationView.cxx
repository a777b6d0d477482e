// SPDX-License-Identifier: BSD-3-Clause
// vtkIllustrationView: never without a camera, the camera's own modification time,
// named views of an empty scene and of points too far apart, clipping ranges from
// unusable bounds.
#include "IllustrationTestUtilities.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkIllustrationProjection.h"
#include "vtkIllustrationView.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>

int TestIllustrationView(int, char*[])
{
  // SetCamera(nullptr) gives the view a default camera of its own.
  {
    vtkNew<vtkIllustrationView> view;
    vtkNew<vtkCamera> mine;
    mine->SetPosition(0, 0, 10);
    view->SetCamera(mine);
    CHECK(view->GetCamera() == mine.Get());
    const vtkMTimeType before = view->GetMTime();
    view->SetCamera(nullptr);
    CHECK(view->GetCamera() != nullptr);
    CHECK(view->GetCamera() != mine.Get());
    CHECK(view->GetMTime() > before);
    CHECK(view->Validate().empty()); // VTK's default camera is usable
    CHECK(view->GetPixelsPerWorldUnit() > 0);
    view->SetCamera(mine);
    CHECK_EQ(mine->GetReferenceCount(), 2); // held by the view and by vtkNew
  }

  // The camera's modification time leaves out the image size and DPI.
  {
    vtkNew<vtkIllustrationView> view;
    const vtkMTimeType camera = view->GetCameraMTime();
    view->SetImageSize(640, 480);
    view->SetDPI(300);
    CHECK_EQ(view->GetCameraMTime(), camera);
    CHECK(view->GetMTime() > camera);
    view->GetCamera()->Azimuth(10);
    CHECK(view->GetCameraMTime() > camera);
    const vtkMTimeType moved = view->GetCameraMTime();
    vtkNew<vtkCamera> other;
    view->SetCamera(other); // replacing the camera counts, even by an older one
    CHECK(view->GetCameraMTime() > moved);
  }

  // A named view of an empty scene frames the unit cube with a finite camera.
  {
    vtkNew<vtkIllustrationView> view;
    vtkNew<vtkMultiBlockDataSet> empty;
    CHECK(view->SetNamedView("iso", empty, false));
    CHECK(view->Validate().empty());
    double p[3], range[2];
    view->GetCamera()->GetPosition(p);
    view->GetCamera()->GetClippingRange(range);
    CHECK(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
    CHECK(
      std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] > 0 && range[1] > range[0]);
    vtkNew<vtkPolyData> nothing;
    CHECK(view->SetNamedView("front", nothing, true));
    CHECK(view->Validate().empty());
    CHECK(!view->SetNamedView("sideways", nothing, false));
    CHECK(!view->SetNamedView(nullptr, nothing, false));
  }

  // Points too far apart to frame (the camera that sees them would overflow) are refused,
  // the camera left as it was; points 1e300 apart are framed with a finite camera.
  // CanLookAlong says when a direction and an up make a view.
  {
    for (const double far : { 1.7e308, 1e300 })
    {
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      points->InsertNextPoint(-far, -far, -far);
      points->InsertNextPoint(far, far, far);
      points->InsertNextPoint(far, -far, 0);
      vtkNew<vtkPolyData> huge;
      huge->SetPoints(points);
      for (const bool parallel : { false, true })
      {
        vtkNew<vtkIllustrationView> view;
        view->GetCamera()->SetPosition(1, 2, 3);
        const bool framed = view->SetNamedView("iso", huge, parallel);
        double p[3], f[3];
        view->GetCamera()->GetPosition(p);
        view->GetCamera()->GetFocalPoint(f);
        CHECK(std::isfinite(p[0] + p[1] + p[2] + f[0] + f[1] + f[2]));
        CHECK_EQ(framed, far < 1e305);
        if (!framed)
        {
          CHECK_EQ(p[0], 1.0);
          CHECK_EQ(p[2], 3.0);
        }
      }
    }
    // Tiny scenes: framed at their own scale (the camera's offsets scale with them) down to
    // where vtkCamera's least distance (1e-20) would move the camera; refused below.
    {
      double unit[3] = { 0, 0, 0 };
      for (const double size : { 1.0, 1e-12, 1e-18, 1e-25 })
      {
        vtkNew<vtkPoints> points;
        points->SetDataTypeToDouble();
        points->InsertNextPoint(0, 0, 0);
        points->InsertNextPoint(size, 0, 0);
        points->InsertNextPoint(0, size, 0);
        points->InsertNextPoint(0, 0, size);
        vtkNew<vtkPolyData> tiny;
        tiny->SetPoints(points);
        vtkNew<vtkIllustrationView> view;
        const bool framed = view->SetNamedView("iso", tiny, false);
        CHECK_EQ(framed, size > 1e-20);
        if (framed)
        {
          double p[3];
          view->GetCamera()->GetPosition(p);
          for (int k = 0; k < 3; ++k)
          {
            if (size == 1.0)
            {
              unit[k] = p[k];
            }
            CHECK_NEAR(p[k] / size, unit[k], 1e-6);
          }
        }
      }
    }
    const double z[3] = { 0, 0, 1 }, y[3] = { 0, 1, 0 }, zero[3] = { 0, 0, 0 };
    const double inf[3] = { 0, HUGE_VAL, 0 }, nearlyZ[3] = { 1e-13, 0, 1 };
    CHECK(vtkIllustrationView::CanLookAlong(z, y));
    CHECK(!vtkIllustrationView::CanLookAlong(z, z));
    CHECK(!vtkIllustrationView::CanLookAlong(z, nearlyZ));
    CHECK(!vtkIllustrationView::CanLookAlong(zero, y));
    CHECK(!vtkIllustrationView::CanLookAlong(z, zero));
    CHECK(!vtkIllustrationView::CanLookAlong(z, inf));
    CHECK(!vtkIllustrationView::CanLookAlong(inf, y));
    const double shortUp[3] = { 0, 1e-13, 0 }; // (the up's length does not matter)
    CHECK(vtkIllustrationView::CanLookAlong(z, shortUp));
  }

  // A named view frames a real scene; unusable bounds leave the clipping range as it is.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(2);
    sphere->Update();
    vtkNew<vtkIllustrationView> view;
    CHECK(view->SetNamedView("front", sphere->GetOutput(), false));
    double f[3], range[2];
    view->GetCamera()->GetFocalPoint(f);
    CHECK_NEAR(f[0], 0, 1e-9);
    CHECK_NEAR(f[1], 0, 1e-9);
    view->GetCamera()->GetClippingRange(range);
    const double uninitialized[6] = { 1, -1, 1, -1, 1, -1 };
    view->ResetClippingRange(uninitialized);
    const double nan = std::nan("");
    const double notFinite[6] = { 0, nan, 0, 1, 0, 1 };
    view->ResetClippingRange(notFinite);
    double after[2];
    view->GetCamera()->GetClippingRange(after);
    CHECK_EQ(after[0], range[0]);
    CHECK_EQ(after[1], range[1]);
  }

  // Named views frame the projected points themselves: the drawing is centred and its
  // larger extent leaves the 5 % margin (1 / 1.05 of the frame) in perspective as in
  // parallel, for a scene whose near parts look larger (a long box and a ball off to one
  // side, seen from an oblique view).
  {
    vtkNew<vtkCubeSource> bar;
    bar->SetBounds(-4, 4, -0.5, 0.5, -1, 1);
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(3, 2, 1.5);
    ball->SetRadius(1.5);
    ball->SetThetaResolution(64);
    ball->SetPhiResolution(32);
    vtkNew<vtkAppendPolyData> scene;
    scene->AddInputConnection(bar->GetOutputPort());
    scene->AddInputConnection(ball->GetOutputPort());
    scene->Update();
    vtkPolyData* pd = scene->GetOutput();
    for (const char* name : { "iso", "front", "left", "top" })
    {
      for (bool parallel : { false, true })
      {
        vtkNew<vtkIllustrationView> view;
        view->SetImageSize(800, 500);
        CHECK(view->SetNamedView(name, pd, parallel));
        vtkIllustration::Projection proj(view);
        double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
        for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
        {
          double p[3], x, y;
          pd->GetPoint(i, p);
          CHECK(proj.ToImage(p, x, y));
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
          y0 = std::min(y0, y);
          y1 = std::max(y1, y);
        }
        const double tol = 0.5; // pixels
        CHECK_NEAR(x0, 800 - x1, tol);
        CHECK_NEAR(y0, 500 - y1, tol);
        const double fill = std::max((x1 - x0) / 800, (y1 - y0) / 500);
        CHECK_NEAR(fill, 1 / 1.05, 1e-3);
        if (std::fabs(x0 - (800 - x1)) > tol || std::fabs(y0 - (500 - y1)) > tol)
        {
          std::cerr << name << (parallel ? " parallel" : " perspective") << ": margins " << x0
                    << " / " << 800 - x1 << ", " << y0 << " / " << 500 - y1 << std::endl;
        }
      }
    }
  }
  // Anatomical views: from where the eye looks, with which way up, in LPS and RAS; the
  // patient's left lies on the image's right in an anterior view.
  {
    struct Expect
    {
      const char* Name;
      double Eye[3], Up[3]; // in LPS
    };
    const Expect expect[] = { { "anterior", { 0, -1, 0 }, { 0, 0, 1 } },
      { "posterior", { 0, 1, 0 }, { 0, 0, 1 } }, { "left", { 1, 0, 0 }, { 0, 0, 1 } },
      { "right", { -1, 0, 0 }, { 0, 0, 1 } }, { "superior", { 0, 0, 1 }, { 0, -1, 0 } },
      { "inferior", { 0, 0, -1 }, { 0, -1, 0 } } };
    for (const Expect& e : expect)
    {
      double dir[3], up[3], dirRAS[3], upRAS[3];
      CHECK(vtkIllustrationView::GetNamedViewDirection(e.Name, "LPS", dir, up));
      CHECK(vtkIllustrationView::GetNamedViewDirection(e.Name, "RAS", dirRAS, upRAS));
      for (int k = 0; k < 3; ++k)
      {
        CHECK_EQ(dir[k], e.Eye[k]);
        CHECK_EQ(up[k], e.Up[k]);
        CHECK_EQ(dirRAS[k], (k < 2 ? -1 : 1) * e.Eye[k]);
        CHECK_EQ(upRAS[k], (k < 2 ? -1 : 1) * e.Up[k]);
      }
    }
    double dir[3], up[3];
    CHECK(!vtkIllustrationView::GetNamedViewDirection("anterior", nullptr, dir, up));
    CHECK(!vtkIllustrationView::GetNamedViewDirection("front", "LPS", dir, up));
    CHECK(!vtkIllustrationView::GetNamedViewDirection("anterior", "XYZ", dir, up));
    CHECK(vtkIllustrationView::GetNamedViewDirection("iso", "", dir, up));
    CHECK_NEAR(dir[0], 1 / std::sqrt(3.0), 1e-15);
    // A point on the patient's left (+x in LPS) projects right of one on the right.
    vtkNew<vtkPoints> two;
    two->InsertNextPoint(1, 0, 0);
    two->InsertNextPoint(-1, 0, 0.5);
    vtkNew<vtkPolyData> pair;
    pair->SetPoints(two);
    vtkNew<vtkIllustrationView> view;
    view->SetImageSize(400, 400);
    CHECK(vtkIllustrationView::GetNamedViewDirection("anterior", "LPS", dir, up));
    CHECK(view->FrameScene(dir, up, pair, true));
    const vtkIllustration::Projection proj(view);
    double lx, ly, rx, ry;
    CHECK(proj.ToImage(two->GetPoint(0), lx, ly) && proj.ToImage(two->GetPoint(1), rx, ry));
    CHECK(lx > rx && ry < ly); // left on the right; the superior point higher
    const double along[3] = { 0, -2, 0 };
    CHECK(!view->FrameScene(dir, along, pair, true)); // up along the direction
    const double zero[3] = { 0, 0, 0 };
    CHECK(!view->FrameScene(zero, up, pair, true));
  }
  // ---- Framing a large data set goes over its points in parallel runs: the camera is
  // the one of the same points in blocks of 10,000 (each framed on one thread, in
  // order), to the bit, perspective and parallel, float and double points. Seen along z,
  // the points tie often (integer x and y, fine depths): which of two equal extremes a
  // depth slice keeps is the first met, in parallel too.
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    const vtkIdType n = 300000, block = 10000;
    vtkNew<vtkPoints> all;
    all->SetDataType(type);
    vtkNew<vtkMultiBlockDataSet> blocks;
    for (vtkIdType b = 0; b < n / block; ++b)
    {
      vtkNew<vtkPoints> part;
      part->SetDataType(type);
      for (vtkIdType i = b * block; i < (b + 1) * block; ++i)
      {
        const double x[3] = { static_cast<double>((i * 7919) % 41),
          static_cast<double>((i * 104729) % 37), 1e-4 * static_cast<double>((i * 13) % 99991) };
        all->InsertNextPoint(x);
        part->InsertNextPoint(x);
      }
      vtkNew<vtkPolyData> pd;
      pd->SetPoints(part);
      blocks->SetBlock(static_cast<unsigned int>(b), pd);
    }
    vtkNew<vtkPolyData> whole;
    whole->SetPoints(all);
    for (int c = 0; c < 4; ++c)
    {
      const bool parallel = c % 2 == 1;
      const double dir[3] = { c < 2 ? 1.0 : 0.0, c < 2 ? 0.7 : 0.0, c < 2 ? 0.4 : 1.0 };
      const double up[3] = { 0, 1, 0 };
      vtkNew<vtkIllustrationView> one, many;
      one->SetImageSize(640, 480);
      many->SetImageSize(640, 480);
      CHECK(one->FrameScene(dir, up, whole, parallel));
      CHECK(many->FrameScene(dir, up, blocks, parallel));
      vtkCamera* a = one->GetCamera();
      vtkCamera* b = many->GetCamera();
      for (int k = 0; k < 3; ++k)
      {
        CHECK_EQ(a->GetPosition()[k], b->GetPosition()[k]);
        CHECK_EQ(a->GetFocalPoint()[k], b->GetFocalPoint()[k]);
      }
      CHECK_EQ(a->GetParallelScale(), b->GetParallelScale());
      CHECK_EQ(a->GetViewAngle(), b->GetViewAngle());
    }
  }
  return test::Result("TestIllustrationView");
}
