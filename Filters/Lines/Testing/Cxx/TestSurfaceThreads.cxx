// SPDX-License-Identifier: BSD-3-Clause
// The scene surface and the feature lines do not depend on the number of threads: a
// scene large enough to be split among threads (a sphere of 300 k faces with its points
// shuffled, a fan, a fin of three faces on one edge, duplicated points) gives the same
// arrays, bit for bit, with one thread as with several; so does the scene with a patch
// of the sphere wound the wrong way (its vertex normals are then summed again, oriented).
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

namespace
{
// The sphere, its point ids shuffled (so the faces of a range of vertices are spread
// over the whole face list), with `flipped` the faces of one patch reversed.
vtkSmartPointer<vtkPolyData> ShuffledSphere(bool flipped)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(500);
  source->SetPhiResolution(302);
  source->Update();
  vtkPolyData* sphere = source->GetOutput();
  const vtkIdType np = sphere->GetNumberOfPoints();
  std::vector<vtkIdType> order(static_cast<size_t>(np));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 random(7);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<vtkIdType> where(static_cast<size_t>(np));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(i, sphere->GetPoint(order[i]));
    where[order[i]] = i;
  }
  vtkNew<vtkCellArray> polys;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType c = 0;
  for (sphere->GetPolys()->InitTraversal(); sphere->GetPolys()->GetNextCell(n, ids); ++c)
  {
    vtkIdType t[3] = { where[ids[0]], where[ids[1]], where[ids[2]] };
    double x[3];
    points->GetPoint(t[0], x);
    if (flipped && x[0] > 0.3 && x[1] > 0.1) // a patch wound against its neighbours
    {
      std::swap(t[1], t[2]);
    }
    polys->InsertNextCell(3, t);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

// A fan of 40 faces around one vertex, a fin (three faces on one edge) and two faces
// with their own copies of a shared edge's points (welded).
vtkSmartPointer<vtkPolyData> Odd()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  const vtkIdType centre = points->InsertNextPoint(3, 0, 0.3);
  for (int i = 0; i < 40; ++i)
  {
    const double a = 2 * M_PI * i / 40;
    points->InsertNextPoint(3 + std::cos(a), std::sin(a), 0);
  }
  for (vtkIdType i = 0; i < 40; ++i)
  {
    const vtkIdType t[3] = { centre, 1 + i, 1 + (i + 1) % 40 };
    polys->InsertNextCell(3, t);
  }
  const vtkIdType a = points->InsertNextPoint(-3, 0, 0), b = points->InsertNextPoint(-3, 1, 0);
  for (const std::array<double, 3>& x :
    { std::array<double, 3>{ -4, 0, 0 }, { -3, 0, 1 }, { -2, 0, -1 } })
  {
    const vtkIdType t[3] = { a, b, points->InsertNextPoint(x.data()) };
    polys->InsertNextCell(3, t);
  }
  const vtkIdType p[6] = { points->InsertNextPoint(0, 3, 0), points->InsertNextPoint(1, 3, 0),
    points->InsertNextPoint(0, 4, 0), points->InsertNextPoint(0, 4, 0),
    points->InsertNextPoint(1, 3, 0), points->InsertNextPoint(1, 4, 0.5) };
  polys->InsertNextCell(3, p);
  polys->InsertNextCell(3, p + 3);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

struct Made
{
  vtkSmartPointer<vtkPolyData> Surface, Lines;
};

Made Make(vtkDataObject* scene, vtkCamera* camera, int threads)
{
  vtkSMPTools::Initialize(threads);
  test::Extract extract;
  extract.SetInputData(scene);
  extract.SetCamera(camera);
  extract->ExtractSmoothContoursOn(); // (reads the vertex normals)
  extract->Update();
  Made m;
  m.Surface = vtkSmartPointer<vtkPolyData>::New();
  m.Surface->DeepCopy(extract.GetSurfaceOutput());
  m.Lines = vtkSmartPointer<vtkPolyData>::New();
  m.Lines->DeepCopy(extract->GetOutput());
  return m;
}

// The scene made with one thread and with several.
void Check(bool flipped)
{
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetNumberOfBlocks(2);
  scene->SetBlock(0, ShuffledSphere(flipped));
  scene->SetBlock(1, Odd());
  const double eye[3] = { 2, 5, 9 }, focal[3] = { 0, 0, 0 };
  auto camera = test::MakeCamera(eye, focal);

  const Made one = Make(scene, camera, 1);
  CHECK_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 1);
  CHECK(one.Surface->GetNumberOfPolys() > 2 * 65536 * 2); // split among threads
  CHECK(one.Lines->GetNumberOfLines() > 100);
  // The reversed patch, the fin and the open edges are in the classes.
  vtkDataArray* classes = one.Surface->GetCellData()->GetArray("EdgeClasses");
  CHECK(classes != nullptr);
  int flip = 0, nonManifold = 0, boundary = 0;
  for (vtkIdType i = 0; classes && i < classes->GetNumberOfValues(); ++i)
  {
    const int c = static_cast<int>(classes->GetVariantValue(i).ToInt());
    flip += (c & vtkSceneSurfaceFilter::FLIP) && !(c & vtkSceneSurfaceFilter::NON_MANIFOLD);
    nonManifold += (c & vtkSceneSurfaceFilter::NON_MANIFOLD) != 0;
    boundary += (c & vtkSceneSurfaceFilter::BOUNDARY) != 0;
  }
  if (flipped)
  {
    CHECK(flip > 100);
  }
  else
  {
    CHECK_EQ(flip, 0);
  }
  CHECK_EQ(nonManifold, 3);
  CHECK(boundary > 40);

  for (int threads : { 2, 3, 8 })
  {
    const Made many = Make(scene, camera, threads);
    if (std::thread::hardware_concurrency() > 1)
    {
      CHECK(vtkSMPTools::GetEstimatedNumberOfThreads() > 1);
    }
    CHECK(test::SamePolyData(many.Surface, one.Surface));
    CHECK(test::SameLines(many.Lines, one.Lines));
  }
  vtkSMPTools::Initialize(0);
}
}

int TestSurfaceThreads(int, char*[])
{
  Check(false);
  Check(true);
  return test::Result("TestSurfaceThreads");
}
