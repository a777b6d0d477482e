// SPDX-License-Identifier: BSD-3-Clause
// What a frame recomputes, decided by VTK's pipeline alone: a camera move re-runs the
// view-dependent stages but not the scene stage and builds no BVH; an effect change
// re-runs effects, styles and writing only; a style change styles and writing only; a
// transform that moves one object rigidly re-commits the instances without rebuilding
// any BVH, and draws what moving the mesh itself draws.
#include "IllustrationTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCubeSource.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkInformation.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereEffect.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <unistd.h>

namespace
{
// Every stage of a drawing, with execution counts.
struct Frame
{
  test::Pipeline Lines;
  vtkNew<vtkIllustrationObjectHierarchy> Objects;
  vtkNew<vtkSphereEffect> Sphere;
  vtkNew<vtkIllustrativeEffectFilter> Effects;
  vtkNew<vtkLineStyle> Style;
  vtkNew<vtkLineStyleFilter> Strokes;
  vtkNew<vtkLineDrawingWriter> Writer;
  std::map<vtkObject*, int> Runs;
  vtkNew<vtkCallbackCommand> Count;

  Frame(vtkDataObject* scene, vtkCamera* camera, const std::string& file)
    : Lines(scene, camera, 400, 300)
  {
    this->Lines.Extractor->SetObjectHierarchy(this->Objects);
    this->Lines.Visibility->SetObjectHierarchy(this->Objects);
    this->Sphere->SetCenter(0.5, 0.5, 0.5);
    this->Effects->SetInputConnection(this->Lines.Visibility->GetOutputPort());
    this->Effects->SetSurfaceConnection(this->Lines.Surface->GetOutputPort());
    this->Effects->SetObjectHierarchy(this->Objects);
    this->Effects->SetView(this->Lines.View);
    this->Effects->SetEffect(this->Sphere);
    this->Strokes->SetInputConnection(this->Effects->GetOutputPort());
    this->Strokes->SetView(this->Lines.View);
    this->Strokes->SetObjectHierarchy(this->Objects);
    this->Strokes->SetDefaultStyle(this->Style);
    this->Writer->SetInputConnection(this->Strokes->GetOutputPort());
    this->Writer->SetView(this->Lines.View);
    this->Writer->SetFileName(file.c_str());
    this->Count->SetClientData(&this->Runs);
    this->Count->SetCallback([](vtkObject* caller, unsigned long, void* data, void*)
      { ++(*static_cast<std::map<vtkObject*, int>*>(data))[caller]; });
    for (vtkAlgorithm* a : this->Stages())
    {
      a->AddObserver(vtkCommand::EndEvent, this->Count);
    }
  }
  std::vector<vtkAlgorithm*> Stages()
  {
    return { this->Lines.Surface, this->Lines.Extractor, this->Lines.Chainer,
      this->Lines.Visibility, this->Effects, this->Strokes, this->Writer };
  }
  // Runs since the last call, per stage, in pipeline order.
  std::vector<int> Draw()
  {
    this->Runs.clear();
    this->Writer->Write();
    CHECK_EQ(this->Writer->GetErrorCode(), 0ul);
    std::vector<int> runs;
    for (vtkAlgorithm* a : this->Stages())
    {
      runs.push_back(this->Runs[a]);
    }
    runs[6] = runs[6] > 0 ? 1 : 0; // vtkWriter::Write() reports its end twice
    return runs;
  }
};

std::vector<int> Only(std::initializer_list<int> stages)
{
  return test::Only(stages, 7);
}

enum
{
  SURFACE,
  EXTRACT,
  CHAIN,
  VISIBILITY,
  EFFECTS,
  STYLE,
  WRITE
};

vtkSmartPointer<vtkMultiBlockDataSet> TwoObjects(double sphereX)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(sphereX, 0.2, -1.5);
  sphere->SetRadius(0.8);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  cube->Update();
  sphere->Update();
  auto scene = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  scene->SetBlock(0, cube->GetOutput());
  scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "box");
  scene->SetBlock(1, sphere->GetOutput());
  scene->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "ball");
  return scene;
}
}

int TestPipelineReexecution(int, char*[])
{
  const std::string file = "TestPipelineReexecution_" + std::to_string(getpid()) + ".svg";
  const double eye[3] = { 2, 3, 8 }, focal[3] = { 0, 0, -0.5 };
  auto camera = test::MakeCamera(eye, focal);
  auto scene = TwoObjects(0.3);
  Frame f(scene, camera, file);
  CHECK_RUNS(f.Draw(), Only({ SURFACE, EXTRACT, CHAIN, VISIBILITY, EFFECTS, STYLE, WRITE }));
  vtkEmbreeOccluderLocator* locator = f.Lines.Visibility->GetLocator();
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 2); // one BVH per object
  CHECK_RUNS(f.Draw(), Only({ WRITE }));           // nothing changed: Write() always writes

  // A camera move: everything after the scene stage, no BVH built.
  camera->Azimuth(20);
  CHECK_RUNS(f.Draw(), Only({ EXTRACT, CHAIN, VISIBILITY, EFFECTS, STYLE, WRITE }));
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 2);

  // A new image size: contours and chains stay (they depend on the camera only).
  f.Lines.View->SetImageSize(500, 300);
  {
    const std::vector<int> runs = f.Draw();
    CHECK_EQ(runs[SURFACE], 0);
    CHECK_EQ(runs[EXTRACT], 0);
    CHECK_EQ(runs[CHAIN], 0);
    CHECK_EQ(runs[STYLE], 1);
    CHECK_EQ(runs[WRITE], 1);
  }
  f.Lines.View->SetImageSize(400, 300);
  f.Draw();

  // An effect parameter: effects, styles, writing.
  f.Sphere->SetRadius(0.7);
  CHECK_RUNS(f.Draw(), Only({ EFFECTS, STYLE, WRITE }));

  // A style parameter or a per-object setting: styles and writing.
  f.Style->SetAmplitude(0.5);
  CHECK_RUNS(f.Draw(), Only({ STYLE, WRITE }));
  f.Strokes->SetObjectWidth("ball", 0.5);
  CHECK_RUNS(f.Draw(), Only({ STYLE, WRITE }));

  // A rigid move of one object: no scene stage, no BVH built, one top-level commit.
  const vtkIdType commits = locator->GetNumberOfSceneCommits();
  vtkNew<vtkTransform> shift;
  shift->Translate(0.9, 0, 0);
  CHECK(f.Objects->SetTransform("ball", shift->GetMatrix()) == 1);
  CHECK_RUNS(f.Draw(), Only({ EXTRACT, CHAIN, VISIBILITY, EFFECTS, STYLE, WRITE }));
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 2);
  CHECK_EQ(locator->GetNumberOfSceneCommits(), commits + 1);

  // ... and it draws what moving the sphere's own points draws: the same lines, the same
  // visible and hidden lengths.
  vtkPolyData* moved = f.Lines.Visibility->GetOutput();
  auto reference = TwoObjects(1.2);
  test::Pipeline r(reference, camera, 400, 300);
  vtkPolyData* expected = r.Run();
  CHECK_EQ(f.Lines.Extractor->GetOutput()->GetNumberOfLines(),
    r.Extractor->GetOutput()->GetNumberOfLines());
  CHECK_NEAR(test::Length(moved, 1), test::Length(expected, 1), 1e-6 * test::Length(expected, 1));
  CHECK_NEAR(test::Length(moved, 0), test::Length(expected, 0), 1e-6 * test::Length(expected, 0));
  CHECK(test::Length(moved, 0) > 0);
  CHECK_EQ(moved->GetNumberOfLines(), expected->GetNumberOfLines());
  // The occluders' extent is measured on the placed triangles, as on the moved points.
  CHECK_NEAR(locator->GetDiagonal(), r.Visibility->GetLocator()->GetDiagonal(),
    1e-6 * r.Visibility->GetLocator()->GetDiagonal());

  // A parent's transform moves its children; taking it away brings them back.
  CHECK(f.Objects->SetParent("ball", "group") == 1);
  CHECK(f.Objects->SetTransform("ball", static_cast<vtkMatrix4x4*>(nullptr)) == 1);
  CHECK(f.Objects->SetTransform("group", shift->GetMatrix()) == 1);
  f.Draw();
  CHECK_NEAR(test::Length(f.Lines.Visibility->GetOutput(), 1), test::Length(expected, 1),
    1e-6 * test::Length(expected, 1));
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 2);
  f.Objects->RemoveAllTransforms();
  f.Draw();
  test::Pipeline original(scene, camera, 400, 300);
  CHECK_NEAR(test::Length(f.Lines.Visibility->GetOutput(), 1), test::Length(original.Run(), 1),
    1e-9 * test::Length(original.Run(), 1));

  // A changed mesh runs the scene stage again; the box is the same as before, so only
  // the moved ball's BVH is built.
  f.Lines.Surface->SetInputData(TwoObjects(0.0));
  CHECK_RUNS(f.Draw(), Only({ SURFACE, EXTRACT, CHAIN, VISIBILITY, EFFECTS, STYLE, WRITE }));
  CHECK_EQ(locator->GetNumberOfObjectBuilds(), 3);
  std::remove(file.c_str());
  return test::Result("TestPipelineReexecution");
}
