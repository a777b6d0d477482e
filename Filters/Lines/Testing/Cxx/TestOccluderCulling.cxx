// SPDX-License-Identifier: BSD-3-Clause
// Occluder culling (vtkLineVisibilityFilter::CullOccluders): the BVHs hold only the
// triangles that can hide a line point, and the drawing is the same, array for array, as
// with every triangle, in perspective and parallel views, counting surfaces or not,
// with moved and context objects. Then what a culled build serves: the same rays again
// (no build), another view or moved objects (one whole build, kept), new occluders
// (culled again), and a view it cannot cull for (lines behind the eye: whole).
#include "IllustrationTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkInformation.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

namespace
{
// A wavy sheet of 2 x 240 x 240 triangles, its hills hiding one another when seen low.
vtkSmartPointer<vtkPolyData> Terrain()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2, -2, 0);
  plane->SetPoint1(2, -2, 0);
  plane->SetPoint2(-2, 2, 0);
  plane->SetResolution(240, 240);
  plane->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(plane->GetOutput());
  vtkPoints* pts = pd->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pts->GetPoint(i, x);
    x[2] = 0.25 * std::sin(3.1 * x[0]) * std::cos(2.3 * x[1]) + 0.1 * std::sin(7.0 * x[1]);
    pts->SetPoint(i, x);
  }
  return pd;
}

// The terrain and the box, ball and plates (the ball finely faceted) as named objects.
vtkSmartPointer<vtkMultiBlockDataSet> Scene()
{
  auto scene = test::BoxBallPlates(160, 80);
  scene->SetBlock(4, Terrain());
  scene->GetMetaData(4u)->Set(vtkCompositeDataSet::NAME(), "terrain");
  return scene;
}

// Two pipelines on one scene and hierarchy, the same but for culling.
struct Pair
{
  vtkNew<vtkIllustrationObjectHierarchy> Hierarchy;
  test::Pipeline Whole, Culled;
  Pair(vtkDataObject* scene, vtkCamera* camera)
    : Whole(scene, camera, 800, 600)
    , Culled(scene, camera, 800, 600)
  {
    for (test::Pipeline* p : { &this->Whole, &this->Culled })
    {
      p->Extractor->SetObjectHierarchy(this->Hierarchy);
      p->Visibility->SetObjectHierarchy(this->Hierarchy);
    }
    this->Culled.Visibility->CullOccludersOn();
  }
  void SetCamera(vtkCamera* camera)
  {
    this->Whole.View->SetCamera(camera);
    this->Culled.View->SetCamera(camera);
  }
  void SetQuantitative(bool on)
  {
    this->Whole.Visibility->SetComputeQuantitativeInvisibility(on);
    this->Culled.Visibility->SetComputeQuantitativeInvisibility(on);
  }
  vtkEmbreeOccluderLocator* Locator() { return this->Culled.Visibility->GetLocator(); }
  // Both drawn: the same pieces, and some of them hidden.
  void CheckSame(const char* what)
  {
    vtkPolyData* whole = this->Whole.Run();
    vtkPolyData* culled = this->Culled.Run();
    std::cerr << what << ": " << whole->GetNumberOfLines() << " pieces, "
              << this->Locator()->GetNumberOfTracedTriangles() << " of "
              << this->Locator()->GetNumberOfTriangles() << " triangles traced" << std::endl;
    CHECK(whole->GetNumberOfLines() > 100);
    CHECK(test::Length(whole, 0) > 0.0);
    CHECK(test::Length(whole, 1) > 0.0);
    if (!test::SameLines(culled, whole))
    {
      std::cerr << "  differs: " << what << std::endl;
      CHECK(false);
    }
  }
  vtkIdType Traced() { return this->Locator()->GetNumberOfTracedTriangles(); }
  vtkIdType All() { return this->Locator()->GetNumberOfTriangles(); }
  vtkIdType Builds() { return this->Locator()->GetNumberOfObjectBuilds(); }
};

// Six 110 x 110 sheets stacked closer than the merge distance (1e-7 of the diagonal), each a
// 0.3 to 0.9 of it above the one below, and short lines under them: a ray meets a chain
// of hits that one surface counted nearest first sees as two.
void CheckStackedSheets()
{
  vtkNew<vtkAppendPolyData> sheets;
  const double merge = 1e-7 * 2.0 * std::sqrt(2.0);
  unsigned int seed = 12345;
  auto uniform = [&seed](double lo, double hi)
  {
    seed = seed * 1103515245u + 12345u;
    return lo + (hi - lo) * ((seed >> 8) & 0xFFFF) / 65535.0;
  };
  double z = 0.0;
  for (int k = 0; k < 6; ++k)
  {
    vtkNew<vtkPlaneSource> sheet;
    sheet->SetResolution(110, 110);
    sheet->SetOrigin(-1, -1, 0);
    sheet->SetPoint1(1, -1, 0);
    sheet->SetPoint2(-1, 1, 0);
    sheet->SetCenter(uniform(-1e-3, 1e-3), uniform(-1e-3, 1e-3), z);
    z += uniform(0.3, 0.9) * merge;
    sheets->AddInputConnection(sheet->GetOutputPort());
  }
  sheets->Update();
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (int i = 0; i < 40; ++i)
  {
    const double x = uniform(-0.8, 0.8), y = uniform(-0.8, 0.8);
    const vtkIdType a = pts->InsertNextPoint(x, y, -0.5);
    const vtkIdType b =
      pts->InsertNextPoint(x + uniform(-0.05, 0.05), y + uniform(-0.05, 0.05), -0.5);
    const vtkIdType ids[2] = { a, b };
    cells->InsertNextCell(2, ids);
  }
  lines->SetPoints(pts);
  lines->SetLines(cells);
  const double eye[3] = { 0.01, 0.02, 5 }, focal[3] = { 0, 0, 0 };
  vtkNew<vtkIllustrationView> view;
  view->SetCamera(test::MakeCamera(eye, focal));
  view->SetImageSize(800, 800);
  vtkNew<vtkLineVisibilityFilter> whole, culled;
  for (vtkLineVisibilityFilter* f : { whole.Get(), culled.Get() })
  {
    f->SetInputData(lines);
    f->SetOccluderData(sheets->GetOutput());
    f->SetView(view);
    f->ComputeQuantitativeInvisibilityOn();
    f->SetMinimumPieceLength(0);
  }
  culled->CullOccludersOn();
  whole->Update();
  culled->Update();
  CHECK(culled->GetLocator()->GetNumberOfTracedTriangles() <
    culled->GetLocator()->GetNumberOfTriangles() / 4);
  CHECK(whole->GetOutput()->GetNumberOfLines() >= 40);
  CHECK(test::SameLines(culled->GetOutput(), whole->GetOutput()));
}

// Shear a block's points in place (coordinate `to` += k * coordinate `from`), and say so.
void Shear(vtkMultiBlockDataSet* scene, unsigned int block, double k, int to, int from)
{
  auto* pd = vtkPolyData::SafeDownCast(scene->GetBlock(block));
  vtkPoints* pts = pd->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pts->GetPoint(i, x);
    x[to] += k * x[from];
    pts->SetPoint(i, x);
  }
  pts->Modified();
  pd->Modified();
  scene->Modified();
}

vtkSmartPointer<vtkCamera> Parallel(const double eye[3], const double focal[3], double scale)
{
  auto camera = test::MakeCamera(eye, focal);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(scale);
  return camera;
}
}

int TestOccluderCulling(int, char*[])
{
  auto scene = Scene();
  const double low[3] = { 1.5, -5.5, 1.6 }, focal[3] = { 0, 0, -0.5 };
  auto camera = test::MakeCamera(low, focal);
  Pair pair(scene, camera);

  // ---- The same drawing, from far fewer triangles.
  pair.CheckSame("perspective");
  const vtkIdType firstTraced = pair.Traced();
  CHECK(firstTraced > 0);
  CHECK(firstTraced < pair.All() / 2);
  const vtkIdType objects = pair.Builds(); // one per object
  CHECK_EQ(objects, 5);
  pair.SetQuantitative(true);
  pair.CheckSame("perspective, surfaces counted");
  CHECK_EQ(pair.Traced(), firstTraced); // (the same rays: the same BVHs)

  const double side[3] = { -6, 2.5, 2.0 };
  {
    Pair ortho(scene, Parallel(side, focal, 2.2));
    ortho.CheckSame("parallel");
    CHECK(ortho.Traced() < ortho.All() / 2);
    ortho.SetQuantitative(true);
    ortho.CheckSame("parallel, surfaces counted");

    // Moved objects and a context object: culled where they are placed.
    Pair moved(scene, Parallel(side, focal, 2.2));
    const double lift[16] = { 0.8, -0.6, 0, 0.3, 0.6, 0.8, 0, -0.2, 0, 0, 1, 0.6, 0, 0, 0, 1 };
    CHECK_EQ(moved.Hierarchy->SetTransform("ball", lift), 1);
    moved.Hierarchy->SetOccludes("box", false);
    moved.CheckSame("moved ball, context box");
    CHECK(moved.Traced() < moved.All() / 2);
    Pair movedLow(scene, camera);
    CHECK_EQ(movedLow.Hierarchy->SetTransform("ball", lift), 1);
    movedLow.Hierarchy->SetOccludes("box", false);
    movedLow.SetQuantitative(true);
    movedLow.CheckSame("moved ball, context box, perspective, surfaces counted");
  }

  // ---- What the culled BVHs serve. Back to the first view, from a fresh culled build.
  Pair again(scene, camera);
  again.CheckSame("perspective, again");
  const vtkIdType culledTraced = again.Traced();
  CHECK_EQ(culledTraced, firstTraced);
  vtkIdType builds = again.Builds();
  // The same rays (a setting that changes neither lines nor view): nothing built.
  again.Whole.Visibility->SetMinimumPieceLength(0.25);
  again.Culled.Visibility->SetMinimumPieceLength(0.25);
  again.CheckSame("same rays");
  CHECK_EQ(again.Builds(), builds);
  CHECK_EQ(again.Traced(), culledTraced);
  // Another view: one whole build, then none for the next move.
  const double other[3] = { -2.0, -5.0, 2.2 };
  again.SetCamera(test::MakeCamera(other, focal));
  again.CheckSame("another view");
  CHECK_EQ(again.Builds(), builds + objects);
  CHECK_EQ(again.Traced(), again.All());
  builds = again.Builds();
  again.SetCamera(camera);
  again.CheckSame("back to the first view");
  CHECK_EQ(again.Builds(), builds);
  CHECK_EQ(again.Traced(), again.All());

  // New occluders (the ball deformed): culled again, as the view asks.
  Shear(scene, 1, 0.2, 1, 0);
  builds = again.Builds();
  again.CheckSame("deformed ball");
  CHECK_EQ(again.Builds(), builds + 1); // (the others keep their whole BVHs)
  CHECK(again.Traced() < again.All());

  // Moved objects after a culled build: whole BVHs.
  const double shift[16] = { 1, 0, 0, 0.4, 0, 1, 0, 0, 0, 0, 1, 0.2, 0, 0, 0, 1 };
  CHECK_EQ(again.Hierarchy->SetTransform("box", shift), 1);
  again.CheckSame("moved box");
  CHECK_EQ(again.Traced(), again.All());

  // A fresh culled build; the occluders modified without a change (the same lines, the
  // same rays): every object keeps its culled BVH; an object's occluding flag changes no
  // BVH; the ball deformed again changes its lines, so the objects are culled again.
  {
    Pair same(scene, camera);
    same.CheckSame("perspective, a fresh pair");
    const vtkIdType first = same.Builds();
    Shear(scene, 1, 0.0, 0, 1); // (modified, the same points)
    same.CheckSame("modified, not changed");
    CHECK_EQ(same.Builds(), first);
    CHECK(same.Traced() < same.All() / 2);
    same.Hierarchy->SetOccludes("left", false);
    same.CheckSame("a context plate");
    CHECK_EQ(same.Builds(), first);
    CHECK(same.Traced() < same.All() / 2);
    Shear(scene, 1, 0.1, 0, 1);
    same.CheckSame("deformed ball, same view");
    CHECK(same.Builds() > first);
    CHECK(same.Traced() < same.All() / 2);
  }

  // ---- Occluders of fewer than 65,536 faces are not culled: the box, ball and plates
  // alone.
  {
    auto small = test::BoxBallPlates(160, 80);
    Pair few(small, camera);
    few.Culled.Run();
    CHECK(few.All() < 65536);
    CHECK_EQ(few.Traced(), few.All());
  }

  // ---- A view it cannot cull for: the eye among the hills, lines behind it.
  {
    const double inside[3] = { 0.3, -0.5, 0.45 }, ahead[3] = { 0.3, 2.0, 0.1 };
    Pair among(scene, test::MakeCamera(inside, ahead));
    among.CheckSame("eye among the hills");
    CHECK_EQ(among.Traced(), among.All());
  }

  // ---- A projection that does not meet at the camera's position (an explicit matrix
  // centred 2 units behind it): whole BVHs.
  {
    auto offAxis = test::MakeCamera(low, focal);
    vtkNew<vtkMatrix4x4> shift, centred;
    shift->SetElement(2, 3, -2.0);
    vtkMatrix4x4::Multiply4x4(
      offAxis->GetProjectionTransformMatrix(800.0 / 600, -1, 1), shift, centred);
    offAxis->SetExplicitProjectionTransformMatrix(centred);
    offAxis->UseExplicitProjectionTransformMatrixOn();
    Pair explicitly(scene, offAxis);
    explicitly.CheckSame("explicit projection, centred behind the eye");
    CHECK_EQ(explicitly.Traced(), explicitly.All());
  }

  // ---- Far from the origin: projected about the eye, the same drawing still culled.
  {
    auto far = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    far->DeepCopy(scene);
    const double offset[3] = { 3e6, -1e6, 2e6 };
    for (unsigned int b = 0; b < far->GetNumberOfBlocks(); ++b)
    {
      vtkPoints* bp = vtkPolyData::SafeDownCast(far->GetBlock(b))->GetPoints();
      vtkNew<vtkPoints> shifted;
      shifted->SetDataTypeToDouble();
      shifted->SetNumberOfPoints(bp->GetNumberOfPoints());
      for (vtkIdType i = 0; i < bp->GetNumberOfPoints(); ++i)
      {
        double x[3];
        bp->GetPoint(i, x);
        shifted->SetPoint(i, x[0] + offset[0], x[1] + offset[1], x[2] + offset[2]);
      }
      vtkPolyData::SafeDownCast(far->GetBlock(b))->SetPoints(shifted);
    }
    const double farLow[3] = { low[0] + offset[0], low[1] + offset[1], low[2] + offset[2] };
    const double farFocal[3] = { focal[0] + offset[0], focal[1] + offset[1], focal[2] + offset[2] };
    Pair distant(far, test::MakeCamera(farLow, farFocal));
    distant.CheckSame("3e6 from the origin");
    CHECK(distant.Traced() < distant.All() / 2);
  }

  CheckStackedSheets();
  return test::Result("TestOccluderCulling");
}
