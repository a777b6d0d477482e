// SPDX-License-Identifier: BSD-3-Clause
// The scene stage and the occluder BVHs redo only the objects that changed: a deforming
// object is analysed and built again alone, and the output is the same, array for array,
// as a full execution's (seams between objects included).
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> Labelled(vtkPolyData* pd, double label)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(pd);
  vtkNew<vtkDoubleArray> part;
  part->SetName("part");
  part->SetNumberOfValues(out->GetNumberOfCells());
  part->Fill(label);
  out->GetCellData()->AddArray(part);
  return out;
}

// Four objects: a box, a ball, and two plates that meet along an open edge (a seam),
// each with its own part label.
vtkSmartPointer<vtkMultiBlockDataSet> Scene()
{
  auto scene = test::BoxBallPlates(32, 16);
  for (unsigned int i = 0; i < 4; ++i)
  {
    scene->SetBlock(i, Labelled(vtkPolyData::SafeDownCast(scene->GetBlock(i)), i));
  }
  return scene;
}

// Move an object's own points (as a skinned mesh deforms), in place.
void Deform(vtkMultiBlockDataSet* scene, unsigned int block, double scale, const double shift[3])
{
  auto* pd = vtkPolyData::SafeDownCast(scene->GetBlock(block));
  vtkPoints* pts = pd->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pts->GetPoint(i, x);
    for (int k = 0; k < 3; ++k)
    {
      x[k] = scale * x[k] + shift[k];
    }
    pts->SetPoint(i, x);
  }
  pts->Modified();
  pd->Modified();
  scene->Modified();
}

// Whether two scene-stage outputs are the same, array for array.
bool SameSurface(vtkPolyData* a, vtkPolyData* b)
{
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints() &&
    a->GetNumberOfPolys() == b->GetNumberOfPolys() &&
    test::SameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData()) &&
    test::SameArray(a->GetPolys()->GetConnectivityArray(), b->GetPolys()->GetConnectivityArray()) &&
    test::SameArray(a->GetPolys()->GetOffsetsArray(), b->GetPolys()->GetOffsetsArray());
  for (vtkFieldData* fa : { static_cast<vtkFieldData*>(a->GetPointData()),
         static_cast<vtkFieldData*>(a->GetCellData()), a->GetFieldData() })
  {
    vtkFieldData* fb = fa == a->GetPointData() ? static_cast<vtkFieldData*>(b->GetPointData())
      : fa == a->GetCellData()                 ? static_cast<vtkFieldData*>(b->GetCellData())
                                               : b->GetFieldData();
    same &= fa->GetNumberOfArrays() == fb->GetNumberOfArrays();
    for (int i = 0; i < fa->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* x = fa->GetAbstractArray(i);
      same &= test::SameArray(x, fb->GetAbstractArray(x->GetName()));
    }
  }
  return same;
}

// The scene stage of `scene` made from scratch.
vtkSmartPointer<vtkPolyData> Fresh(vtkDataObject* scene, const char* labels)
{
  vtkNew<vtkSceneSurfaceFilter> f;
  f->SetInputData(scene);
  f->SetLabelArrayName(labels);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

int CountSeams(vtkPolyData* pd)
{
  vtkDataArray* classes = pd->GetCellData()->GetArray("EdgeClasses");
  int seams = 0;
  for (vtkIdType i = 0; i < classes->GetNumberOfValues(); ++i)
  {
    seams +=
      (static_cast<int>(classes->GetComponent(i / 3, i % 3)) & vtkSceneSurfaceFilter::SEAM) ? 1 : 0;
  }
  return seams;
}

// The drawing a fresh pipeline makes of the scene has the same lines and lengths.
void CheckDrawing(test::Pipeline& p, vtkMultiBlockDataSet* scene, vtkCamera* camera)
{
  vtkNew<vtkMultiBlockDataSet> copy;
  copy->DeepCopy(scene);
  test::Pipeline r(copy, camera, 400, 300);
  r.Surface->SetLabelArrayName(p.Surface->GetLabelArrayName());
  vtkPolyData* expected = r.Run();
  vtkPolyData* got = p.Visibility->GetOutput();
  CHECK_EQ(got->GetNumberOfLines(), expected->GetNumberOfLines());
  CHECK_EQ(got->GetNumberOfPoints(), expected->GetNumberOfPoints());
  CHECK_NEAR(test::Length(got, 1), test::Length(expected, 1), 1e-12 * test::Length(expected, 1));
  CHECK_NEAR(test::Length(got, 0), test::Length(expected, 0), 1e-12 * test::Length(expected, 0));
}
}

int TestSceneIncremental(int, char*[])
{
  const double eye[3] = { 2, 3, 8 }, focal[3] = { 0, 0, -1 };
  auto camera = test::MakeCamera(eye, focal);
  auto scene = Scene();
  test::Pipeline p(scene, camera, 400, 300);
  p.Surface->SetLabelArrayName("part");
  vtkEmbreeOccluderLocator* locator = p.Visibility->GetLocator();
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 4);
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 4);
  const int seams = CountSeams(p.Surface->GetOutput());
  CHECK_EQ(seams, 2 * 8); // the plates' shared edge, 8 segments, seen from both sides
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, "part")));
  CheckDrawing(p, scene, camera);

  // The ball deforms: it alone is analysed and its BVH alone is built again.
  const double up[3] = { 0.1, 0.3, 0 };
  Deform(scene, 1, 1.2, up);
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 1);
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 5);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, "part")));
  CheckDrawing(p, scene, camera);

  // One plate moves off the other: the seam opens; back again, it closes.
  const double back[3] = { 0, 0, -0.5 }, forth[3] = { 0, 0, 0.5 };
  Deform(scene, 3, 1.0, back);
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 1);
  CHECK_EQ(CountSeams(p.Surface->GetOutput()), 0);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, "part")));
  CheckDrawing(p, scene, camera);
  Deform(scene, 3, 1.0, forth);
  p.Run();
  CHECK_EQ(CountSeams(p.Surface->GetOutput()), seams);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, "part")));
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 7);

  // A new data set with the same content: analysed again, but its BVH is kept.
  auto box = vtkSmartPointer<vtkPolyData>::New();
  box->DeepCopy(scene->GetBlock(0));
  scene->SetBlock(0, box);
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 1);
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 7);

  // The objects in another order: every object copied, the drawing the same.
  {
    vtkSmartPointer<vtkDataObject> b0 = scene->GetBlock(0), b1 = scene->GetBlock(1);
    scene->SetBlock(0, b1);
    scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "ball");
    scene->SetBlock(1, b0);
    scene->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "box");
  }
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 0);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, "part")));
  CheckDrawing(p, scene, camera);

  // Double-precision points on one object make the output double: the copied objects
  // are converted exactly.
  {
    auto* ball = vtkPolyData::SafeDownCast(scene->GetBlock(0));
    vtkNew<vtkPoints> dbl;
    dbl->SetDataTypeToDouble();
    dbl->DeepCopy(ball->GetPoints());
    ball->SetPoints(dbl);
    scene->Modified();
  }
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 1);
  CHECK_EQ(p.Surface->GetOutput()->GetPoints()->GetDataType(), VTK_DOUBLE);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, "part")));
  CheckDrawing(p, scene, camera);

  // Another label array, or reuse turned off: everything again.
  p.Surface->SetLabelArrayName(nullptr);
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 4);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, nullptr)));
  p.Surface->ReuseUnchangedObjectsOff();
  Deform(scene, 2, 1.0, up);
  p.Run();
  CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 4);
  CHECK(SameSurface(p.Surface->GetOutput(), Fresh(scene, nullptr)));
  CheckDrawing(p, scene, camera);

  // The locator traces a data set's own 32-bit connectivity (no copy): changed in place,
  // the BVH is built again from the new triangles, not kept as if nothing had changed.
  {
    vtkNew<vtkPoints> pts;
    for (double x : { -1.0, 1.0 })
    {
      for (double y : { -1.0, 1.0 })
      {
        pts->InsertNextPoint(x, y, 0.0); // 0 (-1,-1), 1 (-1,1), 2 (1,-1), 3 (1,1)
      }
    }
    const vtkIdType left[3] = { 0, 1, 3 }, other[3] = { 0, 2, 3 };
    auto sheet = test::OneTriangle(pts, left); // (32-bit cells, as a scene surface's)
    vtkCellArray* tris = sheet->GetPolys();
    vtkNew<vtkEmbreeOccluderLocator> own;
    own->SetDataSet(sheet);
    own->Update();
    const double inLeft[3] = { -0.5, 0.5, -1 }, inRight[3] = { 0.5, -0.5, -1 };
    CHECK_EQ(test::OccludedAlongZ(own, inLeft), 1);
    CHECK_EQ(test::OccludedAlongZ(own, inRight), 0);
    const vtkIdType builds = own->GetNumberOfObjectBuilds();
    vtkDataArray* conn = tris->GetConnectivityArray();
    CHECK(conn->GetDataType() == VTK_TYPE_INT32);
    for (int k = 0; k < 3; ++k)
    {
      conn->SetComponent(k, 0, static_cast<double>(other[k]));
    }
    conn->Modified();
    sheet->Modified();
    own->Update();
    CHECK_EQ(own->GetNumberOfObjectBuilds(), builds + 1);
    CHECK_EQ(test::OccludedAlongZ(own, inLeft), 0);
    CHECK_EQ(test::OccludedAlongZ(own, inRight), 1);
  }
  return test::Result("TestSceneIncremental");
}
