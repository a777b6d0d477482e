// SPDX-License-Identifier: BSD-3-Clause
// SUGGESTIVE_CONTOUR lines (DeCarlo et al. 2003): on a torus they lie where the analytic
// radial curvature is zero, on faces that face the viewer; a sphere has none; a bump on
// a sphere seen from the side gets them around the bump only; the real femur and bunny
// get some, and the curvature is not computed again for another camera.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"

#include <cmath>

namespace
{
// A torus about z (ring radius R, tube radius r) on a grid, consistently wound.
vtkSmartPointer<vtkPolyData> Torus(double R, double r, int nu, int nv)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      pts->InsertNextPoint(
        (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return static_cast<vtkIdType>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const vtkIdType a[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType b[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      cells->InsertNextCell(3, a);
      cells->InsertNextCell(3, b);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  return pd;
}

// Suggestive contours only; `exact`: the thresholds for smooth analytic surfaces (the
// defaults are for scanned ones, whose noise they keep out).
void Only(test::Pipeline& p, bool exact = true)
{
  if (exact)
  {
    p.Extractor->SetSuggestiveContourDerivative(1.0);
    p.Extractor->SetSuggestiveContourAngle(15.0);
  }
  p.Extractor->ExtractContoursOff();
  p.Extractor->ExtractCreasesOff();
  p.Extractor->ExtractBoundariesOff();
  p.Extractor->ExtractBordersOff();
  p.Extractor->ExtractNonManifoldOff();
  p.Extractor->ExtractSuggestiveContoursOn();
}
}

int TestSuggestiveContours(int, char*[])
{
  // ---- Torus: kr = (k1 (w.e1)^2 + k2 (w.ephi)^2) / |w|^2 with k1 = 1/r along the tube and
  // k2 = cos u / (R + r cos u) around the axis; every line point is a zero of it.
  {
    const double R = 1.0, r = 0.4, eye[3] = { 0, -4, 2 }, focal[3] = { 0, 0, 0 },
                 up[3] = { 0, 0, 1 };
    test::Pipeline p(Torus(R, r, 200, 100), test::MakeCamera(eye, focal, up));
    Only(p);
    p.Extractor->Update();
    vtkPolyData* out = p.Extractor->GetOutput();
    CHECK(out->GetNumberOfCells() > 20);
    CHECK_EQ(test::CountCells(out, "EdgeType")[vtkFeatureLineExtractor::SUGGESTIVE_CONTOUR],
      static_cast<int>(out->GetNumberOfCells()));
    // The analytic radial curvature at a point of the torus (projected onto it), the
    // normal's agreement with the view, and the unit radial direction.
    auto analytic = [&](const double q[3], double& vnOut, double wdir[3])
    {
      const double phi = std::atan2(q[1], q[0]);
      double n[3] = { q[0] - R * std::cos(phi), q[1] - R * std::sin(phi), q[2] };
      const double ln = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& c : n)
      {
        c /= ln;
      }
      const double x[3] = { R * std::cos(phi) + r * n[0], R * std::sin(phi) + r * n[1], r * n[2] };
      const double rho = std::hypot(x[0], x[1]);
      const double ephi[3] = { -std::sin(phi), std::cos(phi), 0 };
      const double e1[3] = { ephi[1] * n[2] - ephi[2] * n[1], ephi[2] * n[0] - ephi[0] * n[2],
        ephi[0] * n[1] - ephi[1] * n[0] };
      double v[3] = { eye[0] - x[0], eye[1] - x[1], eye[2] - x[2] };
      const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (double& c : v)
      {
        c /= lv;
      }
      const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
      vnOut = vn;
      const double w[3] = { v[0] - vn * n[0], v[1] - vn * n[1], v[2] - vn * n[2] };
      const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      for (int k = 0; k < 3; ++k)
      {
        wdir[k] = w[k] / std::sqrt(ww);
      }
      const double a = w[0] * e1[0] + w[1] * e1[1] + w[2] * e1[2];
      const double b = w[0] * ephi[0] + w[1] * ephi[1] + w[2] * ephi[2];
      const double cosu = (rho - R) / r;
      return (a * a / r + b * b * cosu / (R + r * cosu)) / ww;
    };
    double worst = 0;
    int back = 0, rising = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3], wdir[3], vn = 0, vn2 = 0, w2[3];
      out->GetPoint(i, x);
      const double kr = analytic(x, vn, wdir);
      back += vn <= 0 ? 1 : 0;
      worst = std::max(worst, std::fabs(kr) * r);
      // The derivative along the radial direction is positive: the definition's other half.
      const double h = 1e-3;
      const double ahead[3] = { x[0] + h * wdir[0], x[1] + h * wdir[1], x[2] + h * wdir[2] };
      rising += analytic(ahead, vn2, w2) > kr ? 1 : 0;
    }
    CHECK(rising >= 0.9 * out->GetNumberOfPoints());
    CHECK(worst < 0.01);
    CHECK_EQ(back, 0);
    // Another camera: other lines, no new curvature (the same cached tensors give the
    // same lines as a fresh pipeline).
    p.View->GetCamera()->Elevation(-20);
    p.View->GetCamera()->OrthogonalizeViewUp();
    p.Extractor->Update();
    const vtkIdType moved = p.Extractor->GetOutput()->GetNumberOfCells();
    test::Pipeline fresh(Torus(R, r, 200, 100), p.View->GetCamera());
    Only(fresh);
    fresh.Extractor->Update();
    CHECK_EQ(fresh.Extractor->GetOutput()->GetNumberOfCells(), moved);
  }

  // ---- A sphere has positive radial curvature everywhere: none. With a Gaussian bump,
  // seen from the side, lines appear around the bump and nowhere else.
  {
    vtkNew<vtkSphereSource> ball;
    ball->SetThetaResolution(160);
    ball->SetPhiResolution(160);
    ball->Update();
    auto sphere = vtkSmartPointer<vtkPolyData>::New();
    sphere->DeepCopy(ball->GetOutput());
    const double eye[3] = { 0, -6, 0 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
    {
      test::Pipeline p(sphere, test::MakeCamera(eye, focal, up));
      Only(p);
      p.Extractor->Update();
      CHECK_EQ(p.Extractor->GetOutput()->GetNumberOfCells(), 0);
    }
    // The bump on the +x side (seen from -y, it stands out of the outline's right half).
    const double sigma = 0.2;
    vtkPoints* pts = sphere->GetPoints();
    for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
    {
      double x[3];
      pts->GetPoint(i, x);
      const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      const double angle = std::acos(std::max(-1.0, std::min(1.0, x[0] / l)));
      const double h = 1.0 + 0.3 * std::exp(-angle * angle / (2 * sigma * sigma));
      pts->SetPoint(i, x[0] / l * 0.5 * h, x[1] / l * 0.5 * h, x[2] / l * 0.5 * h);
    }
    const double side[3] = { 1.5, -6, 0.5 };
    test::Pipeline p(sphere, test::MakeCamera(side, focal, up));
    Only(p);
    p.Extractor->Update();
    vtkPolyData* out = p.Extractor->GetOutput();
    CHECK(out->GetNumberOfCells() > 10);
    double farthest = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      farthest = std::max(farthest, std::acos(std::max(-1.0, std::min(1.0, x[0] / l))));
    }
    CHECK(farthest < 4 * sigma); // around the bump, where the sphere's curvature changes
  }

  // ---- Real meshes draw some, chained like contours.
  const std::string data = test::DataDir();
  if (!test::Exists(data + "/anatomy/femur_proximal.ply"))
  {
    std::cerr << "shared data not found at " << data << "; real-mesh checks skipped" << std::endl;
    return test::Failures() ? EXIT_FAILURE : 125;
  }
  for (const char* file : { "/anatomy/femur_proximal.ply", "/meshes/stanford_bunny.ply" })
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName((data + file).c_str());
    reader->Update();
    double b[6];
    reader->GetOutput()->GetBounds(b);
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    const double eye[3] = { c[0], c[1], c[2] + 3 * (b[5] - b[4] + b[1] - b[0]) };
    test::Pipeline p(reader->GetOutput(), test::MakeCamera(eye, c));
    Only(p, false);
    p.Run();
    auto types = test::CountCells(p.Chainer->GetOutput(), "EdgeType");
    CHECK(types[vtkFeatureLineExtractor::SUGGESTIVE_CONTOUR] > 5);
  }
  return test::Result("TestSuggestiveContours");
}
