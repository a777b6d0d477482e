// SPDX-License-Identifier: BSD-3-Clause
// Misuse of the stylization classes gives errors, never a crash or a hang: an effect in
// two places of a hierarchy, null cameras and lights, arrays shorter than their data,
// views that zoom in without bound; per-object settings modify the filter only when
// they change.
#include "IllustrationTestUtilities.h"

#include "vtkCameraEffect.h"
#include "vtkCellArray.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkFieldData.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkLitVolumeEffect.h"
#include "vtkPoints.h"
#include "vtkSphereEffect.h"
#include "vtkStringArray.h"

#include <cmath>
#include <functional>

namespace
{
// One straight polyline along x from -10 to 10 (n segments), object 0.
vtkSmartPointer<vtkPolyData> Line(int n)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  std::vector<vtkIdType> ids;
  for (int i = 0; i <= n; ++i)
  {
    ids.push_back(pts->InsertNextPoint(-10.0 + 20.0 * i / n, 0, 0));
  }
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  vtkNew<vtkIntArray> obj;
  obj->SetName("ObjectId");
  obj->InsertNextValue(0);
  pd->SetPoints(pts);
  pd->SetLines(cells);
  pd->GetCellData()->AddArray(obj);
  return pd;
}

vtkSmartPointer<vtkLineStyle> Wavy()
{
  auto style = vtkSmartPointer<vtkLineStyle>::New();
  style->AddControlVertex(0.0, 0.0);
  style->AddControlVertex(0.5, 1.0);
  style->AddControlVertex(1.0, 0.0);
  style->SetInterpolation(vtkLineStyle::CHORDAL_SPLINE);
  return style;
}
}

int TestStylizationMisuse(int, char*[])
{
  vtkNew<test::ErrorCatcher> errors;

  // ---- One effect in two places of a hierarchy is refused when prepared (it keeps
  // the scope it resolves, so a second place would silently change the first).
  {
    auto lines = Line(4);
    vtkNew<vtkSphereEffect> sphere;
    sphere->SetRadius(5);
    sphere->SetName("lens");
    vtkNew<vtkIllustrativeEffectGroup> root, a, b;
    a->AddEffect(sphere);
    b->AddEffect(sphere);
    root->AddEffect(a);
    root->AddEffect(b);
    CHECK(!root->Prepare(lines, nullptr));
    CHECK(std::string(root->GetLastError()).find("lens") != std::string::npos);
    CHECK(std::string(root->GetLastError()).find("twice") != std::string::npos);
    // Twice in the same group too.
    vtkNew<vtkIllustrativeEffectGroup> twice;
    twice->AddEffect(sphere);
    twice->AddEffect(sphere);
    CHECK(!twice->Prepare(lines, nullptr));
    // Once is fine, and preparing again is fine.
    vtkNew<vtkIllustrativeEffectGroup> once;
    once->AddEffect(sphere);
    CHECK(once->Prepare(lines, nullptr));
    CHECK(once->Prepare(lines, nullptr));
    // Through the filter: an error, no output claimed.
    vtkNew<vtkIllustrativeEffectFilter> filter;
    filter->SetInputData(lines);
    filter->SetEffect(root);
    errors->Watch(filter);
    errors->Watch(filter->GetExecutive());
    filter->Update();
    CHECK(errors->Saw("twice"));
    errors->Clear();
  }

  // ---- Null cameras and lights are replaced by defaults of the effect's own.
  {
    vtkNew<vtkCameraEffect> camera;
    camera->SetEffectCamera(nullptr);
    CHECK(camera->GetEffectCamera() != nullptr);
    vtkNew<vtkCamera> mine;
    camera->SetEffectCamera(mine);
    CHECK(camera->GetEffectCamera() == mine.Get());
    camera->SetEffectCamera(nullptr);
    CHECK(camera->GetEffectCamera() != mine.Get() && camera->GetEffectCamera() != nullptr);
    vtkIllustration::ParameterTable table;
    camera->GetParameters(table);
    CHECK(!table.empty());
    for (const auto& p : table)
    {
      std::vector<double> v(static_cast<size_t>(std::max(1, p.Size)), 0.0);
      p.Get(camera, p.Key, v.data()); // reads the default camera, never a null one
    }
    vtkNew<vtkLitVolumeEffect> lit;
    lit->SetLight(nullptr);
    CHECK(lit->GetLight() != nullptr);
    vtkNew<vtkLight> light;
    lit->SetLight(light);
    CHECK(lit->GetLight() == light.Get());
    lit->SetLight(nullptr);
    CHECK(lit->GetLight() != nullptr && lit->GetLight() != light.Get());
    CHECK(lit->Prepare(Line(2), nullptr));
  }

  // ---- Arrays shorter than their data are refused by every stage that reads them.
  {
    vtkNew<vtkFeatureLineChainer> chainer;
    chainer->SetInputData(Line(10));
    chainer->Update();
    vtkNew<vtkPolyData> cut;
    cut->DeepCopy(chainer->GetOutput());
    cut->GetPointData()->GetArray("PathId")->SetNumberOfTuples(3);
    vtkNew<vtkIllustrationView> view;
    const double eye[3] = { 0, 0, 30 }, focal[3] = { 0, 0, 0 };
    view->SetCamera(test::MakeCamera(eye, focal));
    vtkNew<vtkLineStyleFilter> strokes;
    strokes->SetInputData(cut);
    strokes->SetView(view);
    strokes->SetDefaultStyle(Wavy());
    errors->Watch(strokes);
    errors->Watch(strokes->GetExecutive());
    strokes->Update();
    CHECK(errors->Saw("PathId"));
    CHECK_EQ(strokes->GetOutput()->GetNumberOfPoints(), 0);
    errors->Clear();

    vtkNew<vtkIllustrativeEffectFilter> effects;
    effects->SetInputData(cut);
    errors->Watch(effects);
    errors->Watch(effects->GetExecutive());
    effects->Update();
    CHECK(errors->Saw("PathId"));
    errors->Clear();

    vtkNew<vtkPolyData> shortCells;
    shortCells->DeepCopy(Line(10));
    shortCells->GetCellData()->GetArray("ObjectId")->SetNumberOfTuples(0);
    vtkNew<vtkFeatureLineChainer> chainer2;
    chainer2->SetInputData(shortCells);
    errors->Watch(chainer2);
    errors->Watch(chainer2->GetExecutive());
    chainer2->Update();
    CHECK(errors->Saw("ObjectId"));
    errors->Clear();

    vtkNew<vtkLineVisibilityFilter> visibility;
    visibility->SetInputData(cut);
    visibility->SetOccluderData(vtkNew<vtkPolyData>());
    visibility->SetView(view);
    errors->Watch(visibility);
    errors->Watch(visibility->GetExecutive());
    visibility->Update();
    CHECK(errors->Saw("PathId"));
    errors->Clear();
  }

  // ---- A view zoomed in without bound: the samples per path stay bounded.
  {
    vtkNew<vtkFeatureLineChainer> chainer;
    chainer->SetInputData(Line(10));
    vtkNew<vtkIllustrationView> view;
    const double eye[3] = { 0, 0, 30 }, focal[3] = { 0, 0, 0 };
    auto camera = test::MakeCamera(eye, focal);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(1e-7); // 20 units of line are 1e11 pixels long
    view->SetCamera(camera);
    view->SetImageSize(800, 800);
    vtkNew<vtkLineStyleFilter> strokes;
    strokes->SetInputConnection(chainer->GetOutputPort());
    strokes->SetView(view);
    strokes->SetDefaultStyle(Wavy());
    strokes->Update();
    const vtkIdType n = strokes->GetOutput()->GetNumberOfPoints();
    CHECK(n > 0);
    CHECK(n < 2000000);
  }

  // ---- A per-object setting whose name is no object of the scene, no object number and
  // no node of the hierarchy applies to nothing: a warning names it, once.
  {
    vtkNew<vtkFeatureLineChainer> chainer;
    chainer->SetInputData(Line(10));
    chainer->Update();
    vtkNew<vtkPolyData> lines;
    lines->ShallowCopy(chainer->GetOutput());
    vtkNew<vtkStringArray> names;
    names->SetName("ObjectNames");
    names->InsertNextValue("bone");
    names->InsertNextValue("skin");
    lines->GetFieldData()->AddArray(names);
    vtkNew<vtkIllustrationView> view;
    const double eye[3] = { 0, 0, 30 }, focal[3] = { 0, 0, 0 };
    view->SetCamera(test::MakeCamera(eye, focal));
    view->SetImageSize(400, 400);
    vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
    hierarchy->SetParent("bone", "skeleton");
    vtkNew<vtkLineStyleFilter> strokes;
    strokes->SetInputData(lines);
    strokes->SetView(view);
    strokes->SetObjectHierarchy(hierarchy);
    strokes->SetObjectWidth("skin", 2.0);         // an object
    strokes->SetObjectWidth("1", 2.0);            // an object's number
    strokes->SetObjectColor("skeleton", 1, 0, 0); // a node of the hierarchy
    errors->Clear();
    errors->Watch(strokes);
    strokes->Update();
    CHECK(errors->Messages.empty());
    strokes->SetObjectWidth("bnoe", 2.0);
    strokes->Update();
    CHECK_EQ(errors->Messages.size(), static_cast<size_t>(1));
    CHECK(errors->Saw("'bnoe'"));
    CHECK(errors->Saw("applies to nothing"));
    CHECK(!errors->Saw("skin") && !errors->Saw("skeleton"));
    CHECK(strokes->GetOutput()->GetNumberOfPoints() > 0); // (a warning: the strokes are drawn)
    strokes->Modified();
    strokes->Update();
    CHECK_EQ(errors->Messages.size(), static_cast<size_t>(1)); // once
    // "01" and "7" are no object's number ("1" is; there are two objects).
    strokes->SetObjectWidth("01", 2.0);
    strokes->SetObjectWidth("7", 2.0);
    strokes->Update();
    CHECK_EQ(errors->Messages.size(), static_cast<size_t>(2));
    CHECK(errors->Saw("'01', '7'"));
  }

  // ---- Per-object settings modify the filter only when they change.
  {
    vtkNew<vtkLineStyleFilter> strokes;
    auto style = Wavy();
    strokes->SetObjectWidth("bone", 2.0);
    vtkMTimeType t = strokes->GetMTime();
    strokes->SetObjectWidth("bone", 2.0);
    CHECK_EQ(strokes->GetMTime(), t);
    strokes->SetObjectWidth("bone", 3.0);
    CHECK(strokes->GetMTime() > t);
    t = strokes->GetMTime();
    strokes->SetObjectStyle("bone", style);
    CHECK(strokes->GetMTime() > t);
    t = strokes->GetMTime();
    strokes->SetObjectStyle("bone", style);
    strokes->SetObjectSaturation("bone", 5.0); // clamped to 1 ...
    t = strokes->GetMTime();
    strokes->SetObjectSaturation("bone", 1.0); // ... so this is no change
    CHECK_EQ(strokes->GetMTime(), t);
    strokes->SetObjectMorph("bone", style, 0.5);
    t = strokes->GetMTime();
    strokes->SetObjectMorphWeight("bone", 0.5);
    strokes->SetObjectRandomness("bone", -1.0); // clamped to 0 ...
    t = strokes->GetMTime();
    strokes->SetObjectRandomness("bone", 0.0); // ... no change
    CHECK_EQ(strokes->GetMTime(), t);

    // One kind of setting removed from every object, the others kept.
    strokes->SetObjectColor("bone", 1, 0, 0);
    strokes->SetObjectWidth("skin", 0.5);
    t = strokes->GetMTime();
    strokes->RemoveAllObjectWidths();
    CHECK(strokes->GetMTime() > t);
    CHECK_EQ(strokes->GetObjectWidth("bone"), -1.0);
    CHECK_EQ(strokes->GetObjectWidth("skin"), -1.0);
    double rgb[3] = { 0, 0, 0 };
    CHECK(strokes->GetObjectColor("bone", rgb) && rgb[0] == 1.0);
    CHECK(strokes->GetObjectStyle("bone") == style);
    t = strokes->GetMTime();
    strokes->RemoveAllObjectWidths(); // nothing left to remove: no change
    CHECK_EQ(strokes->GetMTime(), t);
    strokes->RemoveAllObjectColors();
    CHECK(!strokes->GetObjectColor("bone", rgb));
    CHECK_EQ(strokes->GetObjectSaturation("bone"), 1.0);
    strokes->RemoveAllObjectSaturations();
    CHECK_EQ(strokes->GetObjectSaturation("bone"), -1.0);
    strokes->SetObjectHiddenLineMode("bone", vtkLineStyleFilter::HIDDEN_DASHED);
    strokes->RemoveAllObjectHiddenLineModes();
    CHECK_EQ(strokes->GetObjectHiddenLineMode("bone"), -1);
    CHECK(strokes->GetObjectStyle("bone") == style);
  }

  // ---- NaN (and, for settings without a range, infinity) is refused by every numeric
  // setter: an error naming the setting, the value and the modification time kept.
  {
    const double nan = std::nan(""), inf = HUGE_VAL;
    auto refused = [&](vtkObject* o, const char* name, double bad,
                     const std::function<void(double)>& set, const std::function<double()>& get)
    {
      errors->Clear();
      errors->Watch(o);
      const double before = get();
      const vtkMTimeType t = o->GetMTime();
      set(bad);
      CHECK(errors->Saw(name));
      CHECK(get() == before);
      CHECK_EQ(o->GetMTime(), t);
    };
    vtkNew<vtkLineStyle> s;
    vtkNew<vtkLineStyleFilter> f;
    vtkNew<vtkCameraEffect> c;
    vtkNew<vtkSphereEffect> e;
    vtkNew<vtkLineVisibilityFilter> vis;
    vtkNew<vtkFeatureLineExtractor> ext;
#define REFUSED(obj, Name, bad)                                                                    \
  refused(                                                                                         \
    obj, #Name, bad, [&](double value) { obj->Set##Name(value); },                                 \
    [&]() { return obj->Get##Name(); })
    for (double bad : { nan })
    {
      REFUSED(s, Period, bad);
      REFUSED(s, StrokeSpacing, bad);
      REFUSED(s, Calligraphy, bad);
      REFUSED(s, TaperLength, bad);
      REFUSED(s, Overshoot, bad);
      REFUSED(s, Width, bad);
      REFUSED(s, Randomness, bad);
      REFUSED(f, SampleSpacing, bad);
      REFUSED(c, Aspect, bad);
      REFUSED(c, OutsideValue, bad);
      REFUSED(e, Weight, bad);
      REFUSED(vis, SampleSpacing, bad);
      REFUSED(vis, Tolerance, bad);
      REFUSED(vis, MinimumPieceLength, bad);
      REFUSED(vis, RelativeOffset, bad);
      REFUSED(ext, CreaseAngle, bad);
    }
    REFUSED(s, Amplitude, nan);
    REFUSED(s, StrokePhase, nan);
    REFUSED(s, ToolAngle, nan);
#undef REFUSED
    refused(
      s, "Dash", inf, [&](double v) { s->SetDash(2.0, v); }, [&]() { return s->GetDash()[1]; });
    refused(
      s, "Color", nan, [&](double v) { s->SetColor(v, 0, 0); }, [&]() { return s->GetColor()[0]; });
    // Infinity is clamped where there is a range, as VTK's clamped setters do.
    s->SetWidth(inf);
    CHECK_EQ(s->GetWidth(), 1000.0);
    s->SetToolAngle(-inf); // far beyond any angle that draws differently
    CHECK_EQ(s->GetToolAngle(), -1e6);
    s->SetStrokePhase(1e308);
    CHECK_EQ(s->GetStrokePhase(), 1e3);
    s->SetAmplitude(inf);
    CHECK_EQ(s->GetAmplitude(), 1e4);
    s->SetDash(-1, 1e300);
    CHECK(s->GetDash()[0] == 0 && s->GetDash()[1] == 1e6);
  }
  return test::Result("TestStylizationMisuse");
}
