// SPDX-License-Identifier: BSD-3-Clause
// The animation engine: tracks bound by path set the stages so that VTK's pipeline
// re-executes only what changed (effects-only, camera-only and rigid-motion frames,
// counted), keys are hit, overshoots are clamped, bad targets name their path.
#include "IllustrationTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCubeSource.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkInformation.h"
#include "vtkKeyframeTrack.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereEffect.h"
#include "vtkSphereSource.h"

#include <cstring>
#include <map>
#include <vector>

namespace
{
enum
{
  SURFACE,
  EXTRACT,
  CHAIN,
  VISIBILITY,
  EFFECTS,
  STYLE
};

struct Scene
{
  vtkSmartPointer<vtkMultiBlockDataSet> Data = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  Scene()
  {
    vtkNew<vtkCubeSource> cube;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.3, 0.2, -1.5);
    sphere->SetRadius(0.8);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    cube->Update();
    sphere->Update();
    this->Data->SetBlock(0, cube->GetOutput());
    this->Data->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "box");
    this->Data->SetBlock(1, sphere->GetOutput());
    this->Data->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "ball");
  }
};

struct Frames
{
  Scene S;
  test::Pipeline Lines;
  vtkNew<vtkIllustrationObjectHierarchy> Objects;
  vtkNew<vtkSphereEffect> Lens;
  vtkNew<vtkIllustrativeEffectFilter> Effects;
  vtkNew<vtkLineStyle> Style;
  vtkNew<vtkLineStyleFilter> Strokes;
  vtkNew<vtkIllustrationAnimation> Animation;
  std::map<vtkObject*, int> Runs;
  vtkNew<vtkCallbackCommand> Count;

  explicit Frames(vtkCamera* camera)
    : Lines(S.Data, camera, 400, 300)
  {
    this->Lines.Extractor->SetObjectHierarchy(this->Objects);
    this->Lines.Visibility->SetObjectHierarchy(this->Objects);
    this->Lens->SetName("lens");
    this->Lens->SetRadius(1.0);
    this->Effects->SetInputConnection(this->Lines.Visibility->GetOutputPort());
    this->Effects->SetSurfaceConnection(this->Lines.Surface->GetOutputPort());
    this->Effects->SetObjectHierarchy(this->Objects);
    this->Effects->SetView(this->Lines.View);
    this->Effects->SetEffect(this->Lens);
    this->Strokes->SetInputConnection(this->Effects->GetOutputPort());
    this->Strokes->SetView(this->Lines.View);
    this->Strokes->SetObjectHierarchy(this->Objects);
    this->Strokes->SetDefaultStyle(this->Style);
    this->Animation->SetEffectFilter(this->Effects);
    this->Animation->SetStyleFilter(this->Strokes);
    this->Animation->SetObjectHierarchy(this->Objects);
    this->Animation->SetView(this->Lines.View);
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
      this->Lines.Visibility, this->Effects, this->Strokes };
  }
  std::vector<int> Draw(int frame)
  {
    this->Runs.clear();
    CHECK_EQ(this->Animation->SetFrame(frame), 1);
    this->Strokes->Update();
    std::vector<int> runs;
    for (vtkAlgorithm* a : this->Stages())
    {
      runs.push_back(this->Runs[a]);
    }
    return runs;
  }
};

std::vector<int> Only(std::initializer_list<int> stages)
{
  return test::Only(stages, 6);
}

vtkSmartPointer<vtkKeyframeTrack> Track(const char* target, int n, bool rotation = false)
{
  auto t = vtkSmartPointer<vtkKeyframeTrack>::New();
  t->SetTarget(target);
  t->SetRotation(rotation);
  if (!rotation)
  {
    t->SetNumberOfComponents(n);
  }
  return t;
}

}

int TestAnimation(int, char*[])
{
  const double eye[3] = { 2, 3, 8 }, focal[3] = { 0, 0, -0.5 };

  // ---- An effect-only animation: only the effect and style stages run.
  {
    Frames f(test::MakeCamera(eye, focal));
    auto radius = Track("effects.lens.radius", 1);
    radius->AddKey(0.0, 0.5);
    radius->AddKey(1.0, 1.5);
    radius->AddKey(2.0, 0.7);
    f.Animation->AddTrack(radius);
    f.Animation->SetFrameRate(4);
    CHECK_EQ(f.Animation->GetNumberOfFrames(), 9);
    f.Draw(0);
    CHECK_EQ(f.Lens->GetRadius(), 0.5);
    for (int k = 1; k < 9; ++k)
    {
      CHECK_RUNS(f.Draw(k), Only({ EFFECTS, STYLE }));
    }
    CHECK_EQ(f.Lens->GetRadius(), 0.7); // the last key, exactly
    f.Draw(4);
    CHECK_EQ(f.Lens->GetRadius(), 1.5);
    // Nothing changes between two draws of one frame: nothing runs but the style stage's
    // frame (unchanged too, so nothing at all).
    CHECK_RUNS(f.Draw(4), Only({}));
  }

  // ---- A camera-only animation: contours and rays, no scene stage, no BVH build.
  {
    Frames f(test::MakeCamera(eye, focal));
    auto position = Track("camera.position", 3);
    const double a[3] = { 2, 3, 8 }, b[3] = { -3, 2, 7 }, c[3] = { -6, 1, 2 };
    position->AddKey(0.0, a);
    position->AddKey(1.0, b);
    position->AddKey(2.0, c);
    f.Animation->AddTrack(position);
    f.Animation->AdvanceStyleFrameOff();
    f.Draw(0);
    vtkEmbreeOccluderLocator* locator = f.Lines.Visibility->GetLocator();
    const vtkIdType builds = locator->GetNumberOfObjectBuilds();
    for (int k = 1; k <= 48; k += 7)
    {
      CHECK_RUNS(f.Draw(k), Only({ EXTRACT, CHAIN, VISIBILITY, EFFECTS, STYLE }));
    }
    CHECK_EQ(locator->GetNumberOfObjectBuilds(), builds);
    f.Draw(24); // time 1: the middle key
    const double* p = f.Lines.View->GetCamera()->GetPosition();
    CHECK_EQ(p[0], b[0]);
    CHECK_EQ(p[1], b[1]);
    CHECK_EQ(p[2], b[2]);
  }

  // ---- Rigid motion of one object: no scene stage, no BVH build, one commit a frame.
  {
    Frames f(test::MakeCamera(eye, focal));
    auto move = Track("objects.ball.translation", 3);
    auto turn = Track("objects.ball.rotation", 4, true);
    const double t0[3] = { 0, 0, 0 }, t1[3] = { 1, 0.5, 0 };
    move->AddKey(0.0, t0);
    move->AddKey(1.0, t1);
    const double s = std::sqrt(0.5);
    const double q0[4] = { 0, 0, 0, 1 }, q1[4] = { 0, s, 0, s };
    turn->AddKey(0.0, q0, vtkKeyframeTrack::LINEAR);
    turn->AddKey(1.0, q1, vtkKeyframeTrack::LINEAR);
    f.Animation->AddTrack(move);
    f.Animation->AddTrack(turn);
    f.Animation->AdvanceStyleFrameOff();
    f.Draw(0);
    vtkEmbreeOccluderLocator* locator = f.Lines.Visibility->GetLocator();
    const vtkIdType builds = locator->GetNumberOfObjectBuilds();
    for (int k = 1; k <= 24; k += 5)
    {
      const vtkIdType commits = locator->GetNumberOfSceneCommits();
      CHECK_RUNS(f.Draw(k), Only({ EXTRACT, CHAIN, VISIBILITY, EFFECTS, STYLE }));
      CHECK_EQ(locator->GetNumberOfSceneCommits(), commits + 1);
    }
    CHECK_EQ(locator->GetNumberOfObjectBuilds(), builds);
    f.Draw(24); // time 1: translated and turned 90 degrees about y
    double m[16];
    CHECK(f.Objects->GetTransform("ball", m));
    CHECK_NEAR(m[3], 1.0, 1e-12);
    CHECK_NEAR(m[7], 0.5, 1e-12);
    CHECK_NEAR(m[0], 0.0, 1e-12); // x axis goes to -z
    CHECK_NEAR(m[8], -1.0, 1e-12);
  }

  // ---- Overshoot is clamped to the parameter's range; bad targets name their path.
  {
    Frames f(test::MakeCamera(eye, focal));
    auto radius = Track("effects.lens.radius", 1);
    radius->SetKeyTCB(radius->AddKey(0.0, 0.01), 0, 0, 0);
    radius->AddKey(1.0, 0.01);
    radius->AddKey(1.1, 3.0); // a spline from 0.01 to 0.01 that dips below 0 before rising
    f.Animation->AddTrack(radius);
    bool positive = true;
    for (double t = 0; t <= 1.1; t += 0.01)
    {
      CHECK_EQ(f.Animation->SetTime(t), 1);
      positive &= f.Lens->GetRadius() > 0;
    }
    CHECK(positive);
    // A value that breaks its parameter's rule on the way (a view-up through zero) stops
    // the animation with an error naming the track, not a frame silently left as it was.
    {
      vtkNew<vtkIllustrationAnimation> a;
      a->SetView(f.Lines.View);
      auto up = Track("camera.view_up", 3);
      const double u0[3] = { 0, 1, 0 }, u1[3] = { 0, -1, 0 };
      up->AddKey(0.0, u0, vtkKeyframeTrack::LINEAR);
      up->AddKey(1.0, u1, vtkKeyframeTrack::LINEAR);
      a->AddTrack(up);
      CHECK_EQ(a->SetTime(0.25), 1);
      a->GlobalWarningDisplayOff();
      CHECK_EQ(a->SetTime(0.5), 0);
      a->GlobalWarningDisplayOn();
      CHECK(std::string(a->GetLastError()).find("camera.view_up") == 0);
    }
    // An object's line colour is keyframed like any style setting: styles and writing.
    auto colour = Track("objects.ball.color", 3);
    const double black[3] = { 0, 0, 0 }, red[3] = { 1, 0, 0 };
    colour->AddKey(0.0, black, vtkKeyframeTrack::LINEAR);
    colour->AddKey(1.0, red, vtkKeyframeTrack::LINEAR);
    f.Animation->AddTrack(colour);
    f.Draw(0);
    CHECK_RUNS(f.Draw(12), Only({ EFFECTS, STYLE }));
    double rgb[3];
    CHECK(f.Strokes->GetObjectColor("ball", rgb));
    CHECK_NEAR(rgb[0], 0.5, 1e-12);
    CHECK_EQ(rgb[1], 0.0);
    for (const char* bad : { "effects.nolens.radius", "effects.lens.colour", "camera.zoom",
           "objects.ball.rotation", "sideways.x", "styles.ball.width" })
    {
      vtkNew<vtkIllustrationAnimation> a;
      a->SetEffectFilter(f.Effects);
      a->SetStyleFilter(f.Strokes);
      a->SetObjectHierarchy(f.Objects);
      a->SetView(f.Lines.View);
      auto t = Track(bad, 1);
      t->AddKey(0, 1.0);
      a->AddTrack(t);
      CHECK_EQ(a->Bind(), 0);
      CHECK(
        std::string(a->GetLastError()).compare(0, std::strlen(bad) + 1, std::string(bad) + ":") ==
        0);
    }
  }
  return test::Result("TestAnimation");
}
