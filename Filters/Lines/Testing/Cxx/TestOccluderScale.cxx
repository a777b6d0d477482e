// SPDX-License-Identifier: BSD-3-Clause
// Visibility does not depend on the units a scene is modelled in: a sphere behind a box,
// scaled from 1e-25 to 1e17, hides the same share of its lines (Embree's single-precision
// tests would overflow or vanish at either end without the locator's scaling). Occluders
// with a coordinate that is not a finite number are refused with a message, and arrays
// the locator traces in place are followed however they change: edited through the
// points, in place with only the data set told, or reallocated without Modified().
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkFloatArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>

namespace
{
vtkSmartPointer<vtkPolyData> Scaled(vtkPolyDataAlgorithm* source, double s, bool doubles)
{
  vtkNew<vtkTransform> t;
  t->Scale(s, s, s);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputConnection(source->GetOutputPort());
  f->SetTransform(t);
  f->SetOutputPointsPrecision(
    doubles ? vtkAlgorithm::DOUBLE_PRECISION : vtkAlgorithm::SINGLE_PRECISION);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

// The visible and hidden shares of the lines' length for the scene scaled by `s`.
void Shares(double s, bool doubles, double& visible, double& hidden)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, -3);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(0.2, 1.2, -0.5, 0.5, -0.5, 0.5);
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetBlock(0, Scaled(box, s, doubles));
  scene->SetBlock(1, Scaled(sphere, s, doubles));
  const double eye[3] = { 0.5 * s, 1.0 * s, 10 * s }, focal[3] = { 0, 0, -1.0 * s };
  auto camera = test::MakeCamera(eye, focal);
  test::Pipeline p(scene, camera, 600, 600);
  vtkPolyData* out = p.Run();
  const double v = test::Length(out, 1), h = test::Length(out, 0);
  visible = v / (v + h);
  hidden = h / (v + h);
}
}

int TestOccluderScale(int, char*[])
{
  for (bool doubles : { false, true })
  {
    double unitVisible = 0, unitHidden = 0;
    Shares(1.0, doubles, unitVisible, unitHidden);
    CHECK(unitHidden > 0.05 && unitVisible > 0.5);
    for (double s : { 1e-25, 1e-16, 1e-9, 1e7, 1e13, 1e17 })
    {
      double v = 0, h = 0;
      Shares(s, doubles, v, h);
      const bool same = std::fabs(h - unitHidden) < 0.01;
      if (!same)
      {
        std::cerr << "scale " << s << (doubles ? " (doubles)" : " (floats)") << ": hidden share "
                  << h << ", " << unitHidden << " at unit scale" << std::endl;
      }
      CHECK(same);
    }
  }

  // A coordinate that is not a finite number: refused, with the point named.
  {
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(0, std::nan(""), 0);
    vtkNew<vtkCellArray> tris;
    const vtkIdType t[3] = { 0, 1, 2 };
    tris->InsertNextCell(3, t);
    vtkNew<vtkPolyData> bad;
    bad->SetPoints(pts);
    bad->SetPolys(tris);
    vtkNew<vtkEmbreeOccluderLocator> locator;
    vtkNew<test::ErrorCatcher> errors;
    errors->Watch(locator);
    locator->SetDataSet(bad);
    locator->Update();
    CHECK(errors->Saw("point 2") && errors->Saw("not a finite number"));
    CHECK(std::string(locator->GetLastError()).find("not a finite number") != std::string::npos);
  }

  // The locator traces float points with a spare value in place (as a scene surface's).
  // Whatever way they change, the BVH is built again from the new positions: the VTK
  // idiom (vtkPoints::SetPoint, then the points' Modified), the data set alone modified,
  // or the array grown (and so moved) by a new point.
  {
    vtkNew<vtkFloatArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->Allocate(3 * 4);
    xyz->SetNumberOfTuples(3);
    const float corners[9] = { -1, -1, 0, 1, -1, 0, -1, 1, 0 };
    for (vtkIdType i = 0; i < 9; ++i)
    {
      xyz->SetValue(i, corners[i]);
    }
    CHECK(xyz->GetSize() > 9);
    vtkNew<vtkPoints> pts;
    pts->SetData(xyz);
    const vtkIdType tri[3] = { 0, 1, 2 };
    auto sheet = test::OneTriangle(pts, tri);
    vtkCellArray* tris = sheet->GetPolys();
    vtkNew<vtkEmbreeOccluderLocator> own;
    own->SetDataSet(sheet);
    own->Update();
    const double below[3] = { -0.5, -0.5, -1 }, beyond[3] = { 0.5, 0.5, -1 },
                 far[3] = { 3.5, 0.2, -1 };
    CHECK_EQ(test::OccludedAlongZ(own, below), 1);
    CHECK_EQ(test::OccludedAlongZ(own, beyond), 0);
    vtkIdType builds = own->GetNumberOfObjectBuilds();
    pts->SetPoint(0, 1, 1, 0); // the triangle now covers the other half
    pts->Modified();
    sheet->Modified();
    own->Update();
    CHECK_EQ(own->GetNumberOfObjectBuilds(), ++builds);
    CHECK_EQ(test::OccludedAlongZ(own, below), 0);
    CHECK_EQ(test::OccludedAlongZ(own, beyond), 1);

    xyz->SetValue(0, -1.0f); // back, in place, only the data set told
    xyz->SetValue(1, -1.0f);
    sheet->Modified();
    own->Update();
    CHECK_EQ(own->GetNumberOfObjectBuilds(), ++builds);
    CHECK_EQ(test::OccludedAlongZ(own, below), 1);
    CHECK_EQ(test::OccludedAlongZ(own, beyond), 0);

    const float* before = xyz->GetPointer(0);
    const double more[3][3] = { { 3, 0, 0 }, { 4, 0, 0 }, { 3.5, 1, 0 } };
    for (const auto& p : more)
    {
      pts->InsertNextPoint(p);
    }
    const vtkIdType second[3] = { 3, 4, 5 };
    tris->InsertNextCell(3, second);
    sheet->Modified();
    own->Update();
    CHECK(xyz->GetPointer(0) != before || xyz->GetSize() != 12); // (grown: moved or resized)
    CHECK_EQ(own->GetNumberOfObjectBuilds(), ++builds);
    CHECK_EQ(test::OccludedAlongZ(own, below), 1);
    CHECK_EQ(test::OccludedAlongZ(own, far), 1);
  }

  // Float points and 32-bit triangles traced in place, grown (and so reallocated) with
  // no Modified() at all: the next Update() builds from where they are now.
  {
    vtkNew<vtkPoints> pts; // (float)
    vtkNew<vtkCellArray> tris;
    tris->Use32BitStorage();
    auto square = [&](double x0, double z)
    {
      const vtkIdType first = pts->GetNumberOfPoints();
      pts->InsertNextPoint(x0, -1, z);
      pts->InsertNextPoint(x0 + 1, -1, z);
      pts->InsertNextPoint(x0 + 1, 1, z);
      pts->InsertNextPoint(x0, 1, z);
      const vtkIdType a[3] = { first, first + 1, first + 2 },
                      b[3] = { first, first + 2, first + 3 };
      tris->InsertNextCell(3, a);
      tris->InsertNextCell(3, b);
    };
    square(0, 0);
    vtkNew<vtkPolyData> sheet;
    sheet->SetPoints(pts);
    sheet->SetPolys(tris);
    vtkNew<vtkEmbreeOccluderLocator> locator;
    locator->SetDataSet(sheet);
    locator->Update();
    const double under[3] = { 0.5, 0, -1 }, beside[3] = { 5.5, 0, -1 };
    CHECK_EQ(test::OccludedAlongZ(locator, under), 1);
    CHECK_EQ(test::OccludedAlongZ(locator, beside), 0);
    for (int i = 1; i <= 200; ++i)
    {
      square(5.0 * i, 0.0); // the arrays grow far beyond their first buffers
    }
    locator->Update();
    CHECK_EQ(test::OccludedAlongZ(locator, under), 1);
    CHECK_EQ(test::OccludedAlongZ(locator, beside), 1);
  }
  return test::Result("TestOccluderScale");
}
