// SPDX-License-Identifier: BSD-3-Clause
// A scene surface made lean (no face normals, no vertex normals, no reuse) draws the same
// lines as a full one, array for array, also with a moved object; the extractor refuses
// smooth contours without vertex normals. Either surface holds no more memory than its
// points and faces need.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <string>

namespace
{
// A box, a ball and two plates with a seam between them (test::BoxBallPlates); with
// `doubles` the ball has double points (and so the surface), otherwise every point is a
// float.
vtkSmartPointer<vtkMultiBlockDataSet> Scene(bool doubles)
{
  auto scene = test::BoxBallPlates(40, 20);
  if (doubles)
  {
    auto* ball = vtkPolyData::SafeDownCast(scene->GetBlock(1));
    vtkNew<vtkPoints> exact;
    exact->SetDataTypeToDouble();
    exact->DeepCopy(ball->GetPoints());
    ball->SetPoints(exact);
  }
  return scene;
}

// Lines of the scene by a pipeline whose surface has the normals asked for.
struct Drawing
{
  test::Pipeline P;
  vtkNew<vtkIllustrationObjectHierarchy> Hierarchy;
  Drawing(vtkDataObject* scene, vtkCamera* camera, bool lean)
    : P(scene, camera, 400, 300)
  {
    this->P.Surface->SetComputeCellNormals(!lean);
    this->P.Surface->SetComputePointNormals(!lean);
    this->P.Surface->SetReuseUnchangedObjects(!lean);
    this->P.Extractor->SetObjectHierarchy(this->Hierarchy);
    this->P.Visibility->SetObjectHierarchy(this->Hierarchy);
  }
};

// The lean drawing of the scene is the full one's, also with an object moved; then the
// smooth contours.
void CheckScene(bool doubles)
{
  const double eye[3] = { 2, 3, 8 }, focal[3] = { 0, 0, -1 };
  auto camera = test::MakeCamera(eye, focal);
  auto scene = Scene(doubles);
  Drawing full(scene, camera, false), lean(scene, camera, true);
  full.P.Run();
  lean.P.Run();

  // The lean surface has neither normals array; the rest is the full one's.
  vtkPolyData* fs = full.P.Surface->GetOutput();
  vtkPolyData* ls = lean.P.Surface->GetOutput();
  CHECK(fs->GetCellData()->GetArray("Normals") != nullptr);
  CHECK(fs->GetPointData()->GetArray("Normals") != nullptr);
  CHECK(ls->GetCellData()->GetArray("Normals") == nullptr);
  CHECK(ls->GetPointData()->GetArray("Normals") == nullptr);
  CHECK_EQ(ls->GetNumberOfPolys(), fs->GetNumberOfPolys());
  CHECK_EQ(ls->GetPoints()->GetDataType(), doubles ? VTK_DOUBLE : VTK_FLOAT);
  CHECK(test::SameArray(
    ls->GetCellData()->GetArray("EdgeNeighbors"), fs->GetCellData()->GetArray("EdgeNeighbors")));
  CHECK(test::SameArray(
    ls->GetCellData()->GetArray("EdgeClasses"), fs->GetCellData()->GetArray("EdgeClasses")));

  // The points and connectivity, grown over the four objects, hold exactly the room they
  // need: float points one point to spare (Embree reads 16 bytes at the last), doubles none.
  for (vtkPolyData* surface : { fs, ls })
  {
    vtkDataArray* xyz = surface->GetPoints()->GetData();
    CHECK_EQ(xyz->GetSize(), 3 * (surface->GetNumberOfPoints() + (doubles ? 0 : 1)));
    vtkDataArray* conn = surface->GetPolys()->GetConnectivityArray();
    CHECK_EQ(conn->GetSize(), conn->GetNumberOfValues());
  }

  // Without reuse the filter holds nothing of its output: the output alone refers to its
  // arrays. With reuse, the filter keeps them for the next execution.
  // (The neighbours: the locator holds the connectivity, for its BVH.)
  CHECK_EQ(ls->GetCellData()->GetArray("EdgeNeighbors")->GetReferenceCount(), 1);
  CHECK(fs->GetCellData()->GetArray("EdgeNeighbors")->GetReferenceCount() > 1);

  // The face normals the extractor computes are the surface's, bit for bit: the same
  // feature lines, pieces and visibility.
  CHECK(full.P.Extractor->GetOutput()->GetNumberOfLines() > 50); // (creases and both silhouettes)
  CHECK(test::SameLines(lean.P.Extractor->GetOutput(), full.P.Extractor->GetOutput()));
  CHECK(test::SameLines(lean.P.Visibility->GetOutput(), full.P.Visibility->GetOutput()));

  // A moved object: its computed normals are turned as the stored ones are.
  const double turn[16] = { 0.8, -0.6, 0, 0.2, 0.6, 0.8, 0, -0.1, 0, 0, 1, 0.3, 0, 0, 0, 1 };
  CHECK_EQ(full.Hierarchy->SetTransform("right", turn), 1);
  CHECK_EQ(lean.Hierarchy->SetTransform("right", turn), 1);
  full.P.Run();
  lean.P.Run();
  CHECK(test::SameLines(lean.P.Extractor->GetOutput(), full.P.Extractor->GetOutput()));
  CHECK(test::SameLines(lean.P.Visibility->GetOutput(), full.P.Visibility->GetOutput()));

  // Smooth contours need the vertex normals: refused with a message, no lines.
  {
    vtkNew<test::ErrorCatcher> errors;
    errors->Watch(lean.P.Extractor);
    errors->Watch(lean.P.Extractor->GetExecutive());
    lean.P.Extractor->ExtractSmoothContoursOn();
    lean.P.Extractor->Update();
    CHECK(errors->Saw("no vertex normals"));
    CHECK(errors->Saw("ComputePointNormals"));
    CHECK_EQ(lean.P.Extractor->GetOutput()->GetNumberOfLines(), 0);
    // With them (and still without face normals) the smooth contours are the full ones.
    lean.P.Surface->ComputePointNormalsOn();
    full.P.Extractor->ExtractSmoothContoursOn();
    errors->Clear();
    lean.P.Run();
    full.P.Run();
    CHECK(errors->Messages.empty());
    CHECK(test::SameLines(lean.P.Extractor->GetOutput(), full.P.Extractor->GetOutput()));
  }
}
}

int TestLeanSurface(int, char*[])
{
  CheckScene(true);
  CheckScene(false);

  return test::Result("TestLeanSurface");
}
