// SPDX-License-Identifier: BSD-3-Clause
// vtkIllustrationView: never without a camera, the camera's own modification time,
// named views of an empty scene, clipping ranges from unusable bounds.
#include "IllustrationTestUtilities.h"

#include "vtkIllustrationView.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereSource.h"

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
  return test::Result("TestIllustrationView");
}
