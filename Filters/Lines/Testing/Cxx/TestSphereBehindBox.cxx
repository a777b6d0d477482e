// SPDX-License-Identifier: BSD-3-Clause
// A sphere behind a box (parallel view along -Z): the sphere's lines are hidden exactly
// where the box covers them, the visibility changes lie on the box's outline to a small
// fraction of a pixel, PathParameter stays that of the unbroken path, and quantitative
// invisibility counts the box's two faces.
#include "IllustrationTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkFieldData.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"

#include <algorithm>

int TestSphereBehindBox(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, -3);
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(0.2, 1.2, -0.5, 0.5, -0.5, 0.5);
  sphere->Update();
  box->Update();
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetBlock(0, box->GetOutput());
  scene->SetBlock(1, sphere->GetOutput());

  const double eye[3] = { 0, 0, 10 }, focal[3] = { 0, 0, 0 };
  auto camera = test::MakeCamera(eye, focal);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(2.0);
  const int size = 1024;
  const double worldPerPixel = 2.0 * 2.0 / size;
  test::Pipeline p(scene, camera, size, size);
  p.Visibility->ComputeQuantitativeInvisibilityOn();
  p.Visibility->SetTolerance(0.01);
  vtkPolyData* out = p.Run();

  vtkDataArray* object = out->GetPointData()->GetArray("ObjectId");
  vtkDataArray* visible = out->GetPointData()->GetArray("Visible");
  vtkDataArray* qi = out->GetPointData()->GetArray("QuantitativeInvisibility");
  vtkDataArray* param = out->GetPointData()->GetArray("PathParameter");
  vtkDataArray* pathId = out->GetPointData()->GetArray("PathId");
  CHECK(object && visible && qi && param && pathId);
  if (!object || !visible || !qi || !param || !pathId)
  {
    return test::Result("TestSphereBehindBox");
  }

  // Signed distance (world x/y) of a point's image to the box's footprint outline:
  // negative inside.
  auto boxDistance = [](const double x[3])
  {
    const double dx = std::max(0.2 - x[0], x[0] - 1.2);
    const double dy = std::max(-0.5 - x[1], x[1] - 0.5);
    if (dx > 0 || dy > 0)
    {
      return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    }
    return std::max(dx, dy);
  };

  int sphereVisible = 0, sphereHidden = 0, transitions = 0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType c = 0;
  for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      out->GetPoint(ids[i], x);
      if (object->GetComponent(ids[i], 0) != 1)
      {
        continue;
      }
      // The sphere's poles lie on Z, so its silhouette is its equator (z = -3), where
      // rays graze the sphere itself: none of them may be taken for occluded.
      const bool front = x[2] > -3.0 - 1e-9;
      const double d = boxDistance(x);
      const int v = static_cast<int>(visible->GetComponent(ids[i], 0));
      if (front && d > 2 * worldPerPixel)
      {
        CHECK_EQ(v, 1);
      }
      if (d < -2 * worldPerPixel)
      {
        CHECK_EQ(v, 0);
        if (front)
        {
          CHECK_EQ(static_cast<int>(qi->GetComponent(ids[i], 0)), 2);
        }
      }
      (v ? sphereVisible : sphereHidden)++;
    }
    // A piece that ends near the box's outline ends on it, to a small fraction of a pixel.
    if (object->GetComponent(ids[0], 0) == 1)
    {
      for (vtkIdType end : { ids[0], ids[n - 1] })
      {
        double x[3];
        out->GetPoint(end, x);
        const double d = boxDistance(x);
        if (std::fabs(d) < 3 * worldPerPixel)
        {
          ++transitions;
          CHECK(std::fabs(d) < 0.05 * worldPerPixel);
        }
      }
    }
  }
  CHECK(sphereVisible > 0);
  CHECK(sphereHidden > 0);
  // The sphere's silhouette crosses the box outline twice (y = +-0.5 at x = 0.866):
  // each crossing gives two piece ends.
  CHECK(transitions >= 4);

  // Points at a piece boundary share their PathParameter with the neighbouring piece
  // of the same path, and the parameter grows along each piece.
  vtkIdType lastEnd = -1;
  c = 0;
  for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
  {
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      CHECK(param->GetComponent(ids[i + 1], 0) >= param->GetComponent(ids[i], 0));
    }
    if (lastEnd >= 0 && pathId->GetComponent(lastEnd, 0) == pathId->GetComponent(ids[0], 0))
    {
      CHECK_NEAR(param->GetComponent(lastEnd, 0), param->GetComponent(ids[0], 0), 1e-12);
      double a[3], b[3];
      out->GetPoint(lastEnd, a);
      out->GetPoint(ids[0], b);
      CHECK_NEAR(a[0], b[0], 1e-12);
      CHECK_NEAR(a[1], b[1], 1e-12);
    }
    lastEnd = ids[n - 1];
  }

  // Moving the camera re-traces without rebuilding the BVH.
  camera->SetPosition(0.1, 0, 10);
  p.Run();
  CHECK_EQ(p.Visibility->GetBuildSeconds(), 0.0);
  CHECK(p.Visibility->GetNumberOfRays() > 0);

  // A transform that scales the box to nothing hides it: no lines of its own, and it hides
  // none of the sphere's; scaled back, everything is as before (no BVH is rebuilt).
  auto count = [](vtkPolyData* pd, int which, int& hidden)
  {
    vtkDataArray* obj = pd->GetPointData()->GetArray("ObjectId");
    vtkDataArray* vis = pd->GetPointData()->GetArray("Visible");
    int points = 0;
    hidden = 0;
    for (vtkIdType i = 0; obj && vis && i < pd->GetNumberOfPoints(); ++i)
    {
      if (obj->GetComponent(i, 0) == which)
      {
        ++points;
        hidden += vis->GetComponent(i, 0) == 0 ? 1 : 0;
      }
    }
    return points;
  };
  camera->SetPosition(0, 0, 10);
  vtkNew<vtkIllustrationObjectHierarchy> h;
  p.Extractor->SetObjectHierarchy(h);
  p.Visibility->SetObjectHierarchy(h);
  int hiddenBefore = 0, boxHidden = 0;
  const int spherePoints = count(p.Run(), 1, hiddenBefore);
  const int boxPoints = count(p.Visibility->GetOutput(), 0, boxHidden);
  CHECK(hiddenBefore > 0 && boxPoints > 0);
  const double nothing[16] = { 0, 0, 0, 0.7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 };
  CHECK_EQ(vtkIllustrationObjectHierarchy::CheckTransform(nothing), std::string());
  const char* boxName = vtkStringArray::SafeDownCast(
    p.Surface->GetOutput()->GetFieldData()->GetAbstractArray("ObjectNames"))
                          ->GetValue(0)
                          .c_str();
  CHECK_EQ(h->SetTransform(boxName, nothing), 1);
  CHECK(h->IsHidden(boxName));
  int hiddenNow = 0;
  CHECK_EQ(count(p.Run(), 0, boxHidden), 0);
  CHECK(count(p.Visibility->GetOutput(), 1, hiddenNow) > 0);
  CHECK_EQ(hiddenNow, 0);
  CHECK_EQ(p.Visibility->GetBuildSeconds(), 0.0);
  // Flattened in one direction only is singular without hiding: refused.
  const double flat[16] = { 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  CHECK(!vtkIllustrationObjectHierarchy::CheckTransform(flat).empty());
  vtkNew<test::ErrorCatcher> errors;
  errors->Watch(h);
  CHECK_EQ(h->SetTransform(boxName, flat), 0);
  CHECK(errors->Saw("invertible"));
  h->RemoveAllTransforms();
  CHECK(!h->IsHidden(boxName));

  // A context box (occludes off, inherited from a group above it) hides none of the
  // sphere's lines but still its own back edges; its lines are still drawn.
  h->SetParent(boxName, "glass");
  h->SetOccludes("glass", false);
  CHECK(!h->GetOccludes(boxName) && h->GetOccludesSetting(boxName) == -1);
  CHECK(h->GetOccludes("Object 1"));
  int boxHiddenBefore = 0;
  h->SetOccludes("glass", true);
  const int boxAll = count(p.Run(), 0, boxHiddenBefore);
  CHECK(boxHiddenBefore > 0);
  h->SetOccludes("glass", false);
  CHECK(count(p.Run(), 1, hiddenNow) > 0);
  CHECK_EQ(hiddenNow, 0);
  int boxHiddenNow = 0;
  CHECK_EQ(count(p.Visibility->GetOutput(), 0, boxHiddenNow), boxAll);
  CHECK_EQ(boxHiddenNow, boxHiddenBefore);
  // The sphere's lines behind the glass box are classified as seen through a context
  // object (Visible 2): the same points, split at the same places, that the occluding box
  // hid; the box's own lines never are (it hides its own back edges).
  auto through = [](vtkPolyData* pd, int which)
  {
    vtkDataArray* obj = pd->GetPointData()->GetArray("ObjectId");
    vtkDataArray* vis = pd->GetPointData()->GetArray("Visible");
    int points = 0;
    for (vtkIdType i = 0; obj && vis && i < pd->GetNumberOfPoints(); ++i)
    {
      points += obj->GetComponent(i, 0) == which &&
          vis->GetComponent(i, 0) == vtkIllustration::VISIBLE_THROUGH_CONTEXT
        ? 1
        : 0;
    }
    return points;
  };
  CHECK_EQ(count(p.Visibility->GetOutput(), 1, hiddenNow), spherePoints);
  CHECK_EQ(through(p.Visibility->GetOutput(), 1), hiddenBefore);
  CHECK_EQ(through(p.Visibility->GetOutput(), 0), 0);
  // The cells carry the class of their points.
  {
    vtkPolyData* out = p.Visibility->GetOutput();
    vtkDataArray* visC = out->GetCellData()->GetArray("Visible");
    vtkDataArray* visP = out->GetPointData()->GetArray("Visible");
    int mismatched = 0, throughCells = 0;
    for (vtkIdType c = 0; visC && c < out->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      out->GetCellPoints(c, n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        mismatched += visP->GetComponent(ids[k], 0) != visC->GetComponent(c, 0) ? 1 : 0;
      }
      throughCells += visC->GetComponent(c, 0) == 2 ? 1 : 0;
    }
    CHECK_EQ(mismatched, 0);
    CHECK(throughCells > 0);
  }
  h->RemoveOccludes("glass");
  CHECK(h->GetOccludes(boxName));

  // Not visible (inherited): like scaled to nothing, no lines and hiding nothing.
  h->SetVisibility("glass", false);
  CHECK(
    h->IsHidden(boxName) && !h->GetVisibility(boxName) && h->GetVisibilitySetting(boxName) == -1);
  CHECK_EQ(count(p.Run(), 0, boxHiddenNow), 0);
  CHECK(count(p.Visibility->GetOutput(), 1, hiddenNow) > 0);
  CHECK_EQ(hiddenNow, 0);
  h->RemoveVisibility("glass");
  CHECK(!h->IsHidden(boxName));
  CHECK_EQ(count(p.Run(), 0, boxHiddenNow), boxAll);
  CHECK_EQ(count(p.Run(), 1, hiddenNow), spherePoints);
  CHECK_EQ(hiddenNow, hiddenBefore);
  CHECK_EQ(count(p.Visibility->GetOutput(), 0, boxHidden), boxPoints);
  return test::Result("TestSphereBehindBox");
}
