// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): re-evaluating a 3-effect hierarchy (plane sweep, sphere, lit
// volume, blended by max) on 100k line points, then exporting. Prints JSON with
// evaluations per second and the export time per format.
//
//   BenchmarkEffects [--points N] [--evaluations N] [--threads N]
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyleFilter.h"
#include "vtkLitVolumeEffect.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSweepEffect.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSphereEffect.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

int main(int argc, char* argv[])
{
  long numPoints = 100000, evaluations = 50;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--points")
    {
      numPoints = std::atol(argv[i + 1]);
    }
    else if (a == "--evaluations")
    {
      evaluations = std::atol(argv[i + 1]);
    }
    else if (a == "--threads")
    {
      vtkSMPTools::Initialize(std::atoi(argv[i + 1]));
    }
  }
  // 1000 latitude-like rings on a unit sphere, with normals and two objects.
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> objects;
  objects->SetName("ObjectId");
  vtkNew<vtkCellArray> cells;
  const long rings = 1000, perRing = std::max(2L, numPoints / rings);
  for (long r = 0; r < rings; ++r)
  {
    const double phi = M_PI * (r + 0.5) / rings;
    std::vector<vtkIdType> ids;
    for (long k = 0; k < perRing; ++k)
    {
      const double theta = 2 * M_PI * k / (perRing - 1);
      const double p[3] = { std::sin(phi) * std::cos(theta), std::cos(phi),
        std::sin(phi) * std::sin(theta) };
      ids.push_back(pts->InsertNextPoint(p));
      normals->InsertNextTuple(p);
      objects->InsertNextValue(r % 2);
    }
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  lines->SetPoints(pts);
  lines->SetLines(cells);
  lines->GetPointData()->AddArray(objects);
  lines->GetPointData()->SetNormals(normals);

  vtkNew<vtkPlaneSweepEffect> sweep;
  sweep->SetDirection(0, 1, 0);
  vtkNew<vtkPiecewiseFunction> falling;
  falling->AddPoint(0, 1);
  falling->AddPoint(1, 0);
  vtkNew<vtkSphereEffect> sphere;
  sphere->SetCenter(0.5, 0.5, 0.5);
  sphere->SetRadius(0.8);
  sphere->SetTransferFunction(falling);
  vtkNew<vtkLight> light;
  light->SetPosition(-1, 2, 1);
  vtkNew<vtkLitVolumeEffect> lit;
  lit->SetLight(light);
  lit->SetAttribute("Saturation");
  vtkNew<vtkIllustrativeEffectGroup> root;
  root->AddEffect(sweep);
  root->AddEffect(sphere);
  root->AddEffect(lit);
  vtkNew<vtkIllustrativeEffectFilter> filter;
  filter->SetInputData(lines);
  filter->SetEffect(root);
  filter->Update();

  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  for (long e = 0; e < evaluations; ++e)
  {
    sphere->SetRadius(0.8 + 0.001 * e); // a parameter change: the filter re-executes
    filter->Update();
  }
  const double evalSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

  vtkNew<vtkIllustrationView> view;
  view->GetCamera()->SetPosition(2, 2, 4);
  view->GetCamera()->SetFocalPoint(0, 0, 0);
  vtkNew<vtkLineStyleFilter> strokes; // the lines as they are, in image space
  strokes->SetInputConnection(filter->GetOutputPort());
  strokes->SetView(view);
  vtkNew<vtkLineDrawingWriter> writer;
  writer->SetInputConnection(strokes->GetOutputPort());
  writer->SetView(view);
  std::printf(
    "{\"points\": %lld, \"threads\": %d, \"evaluations\": %ld, \"seconds_per_evaluation\": %.5f, "
    "\"evaluations_per_second\": %.1f",
    static_cast<long long>(lines->GetNumberOfPoints()), vtkSMPTools::GetEstimatedNumberOfThreads(),
    evaluations, evalSeconds / evaluations, evaluations / evalSeconds);
  for (const char* ext : { "svg", "pdf", "png" })
  {
    const std::string path =
      "/tmp/illustration-bench-effects-" + std::to_string(getpid()) + "." + ext;
    writer->SetFileName(path.c_str());
    auto t = Clock::now();
    writer->Write();
    const double s = std::chrono::duration<double>(Clock::now() - t).count();
    std::remove(path.c_str());
    std::printf(", \"export_%s_seconds\": %.4f", ext, s);
  }
  std::printf("}\n");
  return 0;
}
