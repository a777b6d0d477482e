// SPDX-License-Identifier: BSD-3-Clause
// A scene surface made lean (no face normals, no vertex normals, no reuse) draws the same
// lines as a full one, array for array, also with a moved object; the extractor refuses
// smooth contours without vertex normals; the locator traces float points with room to
// spare in place and builds again when they change.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkFloatArray.h"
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
    vtkNew<vtkCellArray> tris;
    tris->Use32BitStorage();
    const vtkIdType tri[3] = { 0, 1, 2 };
    tris->InsertNextCell(3, tri);
    vtkNew<vtkPolyData> sheet;
    sheet->SetPoints(pts);
    sheet->SetPolys(tris);
    vtkNew<vtkEmbreeOccluderLocator> own;
    own->SetDataSet(sheet);
    own->Update();
    const double dir[3] = { 0, 0, 1 }, below[3] = { -0.5, -0.5, -1 }, beyond[3] = { 0.5, 0.5, -1 },
                 far[3] = { 3.5, 0.2, -1 };
    auto hits = [&](const double* p0)
    { return own->Occluders(p0, dir, 0.0, HUGE_VAL, nullptr, 0, false, 0.0, -1, nullptr); };
    CHECK_EQ(hits(below), 1);
    CHECK_EQ(hits(beyond), 0);
    vtkIdType builds = own->GetNumberOfObjectBuilds();
    pts->SetPoint(0, 1, 1, 0); // the triangle now covers the other half
    pts->Modified();
    sheet->Modified();
    own->Update();
    CHECK_EQ(own->GetNumberOfObjectBuilds(), ++builds);
    CHECK_EQ(hits(below), 0);
    CHECK_EQ(hits(beyond), 1);

    xyz->SetValue(0, -1.0f); // back, in place, only the data set told
    xyz->SetValue(1, -1.0f);
    sheet->Modified();
    own->Update();
    CHECK_EQ(own->GetNumberOfObjectBuilds(), ++builds);
    CHECK_EQ(hits(below), 1);
    CHECK_EQ(hits(beyond), 0);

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
    CHECK_EQ(hits(below), 1);
    CHECK_EQ(hits(far), 1);
  }
  return test::Result("TestLeanSurface");
}
