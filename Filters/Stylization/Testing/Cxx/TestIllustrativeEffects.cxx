// SPDX-License-Identifier: BSD-3-Clause
// Spatial illustrative effects: exact values of every effect on constructed geometry,
// every blend function, f_P, scope, attribute ranges, and that changing an effect
// re-executes only the effect filter.
#include "IllustrationTestUtilities.h"

#include "vtkBoxEffect.h"
#include "vtkCallbackCommand.h"
#include "vtkCameraEffect.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkCubeSource.h"
#include "vtkDepthCueEffect.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkImplicitFunctionEffect.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLitVolumeEffect.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneSweepEffect.h"
#include "vtkPoints.h"
#include "vtkSphereEffect.h"
#include "vtkStringArray.h"

#include <vector>

namespace
{
// A polyline through the given points; ObjectId per point; names "left", "right".
vtkSmartPointer<vtkPolyData> Line(const std::vector<std::array<double, 3>>& pts,
  const std::vector<int>& objects = {}, const std::vector<std::array<double, 3>>& normals = {})
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  std::vector<vtkIdType> ids;
  for (const auto& p : pts)
  {
    ids.push_back(points->InsertNextPoint(p.data()));
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  pd->SetPoints(points);
  pd->SetLines(lines);
  vtkNew<vtkIntArray> obj;
  obj->SetName("ObjectId");
  for (size_t i = 0; i < pts.size(); ++i)
  {
    obj->InsertNextValue(objects.empty() ? 0 : objects[i]);
  }
  pd->GetPointData()->AddArray(obj);
  if (!normals.empty())
  {
    vtkNew<vtkFloatArray> n;
    n->SetName("Normals");
    n->SetNumberOfComponents(3);
    for (const auto& v : normals)
    {
      n->InsertNextTuple(v.data());
    }
    pd->GetPointData()->SetNormals(n);
  }
  vtkNew<vtkStringArray> names;
  names->SetName("ObjectNames");
  names->InsertNextValue("left");
  names->InsertNextValue("right");
  pd->GetFieldData()->AddArray(names);
  return pd;
}

// t of one effect at a point, through Prepare() on the given lines.
double T(
  vtkIllustrativeEffect* e, vtkPolyData* lines, const double x[3], const double n[3] = nullptr)
{
  const double zero[3] = { 0, 0, 0 };
  CHECK(e->Prepare(lines, nullptr) == 1);
  return e->ComputeT(x, n ? n : zero);
}

vtkSmartPointer<vtkPiecewiseFunction> Constant(double v)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AddPoint(0.0, v);
  f->AddPoint(1.0, v);
  return f;
}
}

int TestIllustrativeEffects(int, char*[])
{
  auto lines = Line({ { 0, 0, 0 }, { 0, 0, 10 } });

  // Plane sweep: active segment from the lines, t linear along the ray.
  {
    vtkNew<vtkPlaneSweepEffect> e;
    e->SetOrigin(5, 5, -3);
    e->SetDirection(0, 0, 2); // normalised
    for (double z : { 0.0, 2.5, 5.0, 10.0 })
    {
      const double x[3] = { 3, -1, z };
      CHECK_NEAR(T(e, lines, x), z / 10.0, 1e-12);
    }
    CHECK_NEAR(e->GetActiveSegment()[0], 3.0, 1e-12);
    CHECK_NEAR(e->GetActiveSegment()[1], 13.0, 1e-12);
    e->SetSegment(5.0, 9.0); // distances from the origin at z = -3: z from 2 to 6
    const double a[3] = { 0, 0, 4 }, b[3] = { 0, 0, -7 }, c[3] = { 0, 0, 50 };
    CHECK_NEAR(T(e, lines, a), 0.5, 1e-12);
    CHECK_NEAR(T(e, lines, b), 0.0, 1e-12);
    CHECK_NEAR(T(e, lines, c), 1.0, 1e-12);
    e->SetDirection(0, 0, 0);
    CHECK_EQ(e->Prepare(lines, nullptr), 0);
    CHECK(std::string(e->GetLastError()).find("direction") != std::string::npos);
  }
  // Sphere: radial.
  {
    vtkNew<vtkSphereEffect> e;
    e->SetCenter(1, 2, 3);
    e->SetRadius(4);
    const double a[3] = { 1, 2, 3 }, b[3] = { 1, 5, 3 }, c[3] = { 1 + 10, 2, 3 };
    CHECK_NEAR(T(e, lines, a), 0.0, 1e-12);
    CHECK_NEAR(T(e, lines, b), 0.75, 1e-12);
    CHECK_NEAR(T(e, lines, c), 1.0, 1e-12);
    e->SetRadius(0);
    CHECK_EQ(e->Prepare(lines, nullptr), 0);
  }
  // Box: along the ray from the centre, and distance to the surface.
  {
    vtkNew<vtkBoxEffect> e;
    e->SetBounds(-1, 1, -2, 2, -1, 1);
    const double a[3] = { 0.5, 0.4, 0 }, b[3] = { 0.1, 1.5, 0.2 }, c[3] = { 3, 0, 0 };
    CHECK_NEAR(T(e, lines, a), 0.5, 1e-12);
    CHECK_NEAR(T(e, lines, b), 0.75, 1e-12);
    CHECK_NEAR(T(e, lines, c), 1.0, 1e-12);
    e->SetMode(vtkBoxEffect::SURFACE_DISTANCE);
    e->SetDistanceScale(2.0);
    const double d[3] = { 2, 0, 0 }, f[3] = { 2, 3, 0 };
    CHECK_NEAR(T(e, lines, a), 0.0, 1e-12);
    CHECK_NEAR(T(e, lines, d), 0.5, 1e-12);
    CHECK_NEAR(T(e, lines, f), std::sqrt(2.0) / 2.0, 1e-12);
  }
  // Implicit function: a plane's signed distance over a scale.
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0, 0, 1);
    plane->SetNormal(0, 0, 1);
    vtkNew<vtkImplicitFunctionEffect> e;
    e->SetFunction(plane);
    e->SetDistanceScale(4);
    const double a[3] = { 7, 7, 3 }, b[3] = { 0, 0, -1 }, c[3] = { 0, 0, 9 };
    CHECK_NEAR(T(e, lines, a), 0.5, 1e-12);
    CHECK_NEAR(T(e, lines, b), 0.0, 1e-12);
    CHECK_NEAR(T(e, lines, c), 1.0, 1e-12);
    CHECK(!e->IsThreadSafe());
  }
  // Camera: relative 2D position in the effect camera's frustum; outside value.
  {
    vtkNew<vtkCamera> cam;
    cam->SetPosition(0, 0, 10);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(90);
    vtkNew<vtkCameraEffect> e;
    e->SetEffectCamera(cam);
    e->SetOutsideValue(0.75);
    const double a[3] = { 0, 0, 0 }, b[3] = { 4, 0, 0 }, c[3] = { 1, -3, 4 }, d[3] = { 20, 0, 0 },
                 f[3] = { 0, 0, 20 };
    CHECK_NEAR(T(e, lines, a), 0.0, 1e-9);
    CHECK_NEAR(T(e, lines, b), 0.4, 1e-9);
    CHECK_NEAR(T(e, lines, c), 0.5, 1e-9);   // |v| = 3 / 6 beats |u| = 1 / 6
    CHECK_NEAR(T(e, lines, d), 0.75, 1e-12); // beside the frustum
    CHECK_NEAR(T(e, lines, f), 0.75, 1e-12); // behind the camera
    // A 2D influence: constant along a line of sight.
    const double g[3] = { 2, 0, 5 };
    CHECK_NEAR(T(e, lines, g), 0.4, 1e-9);
  }
  // Lit volume: Lambert and angle, directional and spot lights.
  {
    vtkNew<vtkLight> light;
    light->SetPosition(0, 0, 1);
    light->SetFocalPoint(0, 0, 0);
    light->PositionalOff();
    vtkNew<vtkLitVolumeEffect> e;
    e->SetLight(light);
    const double x[3] = { 3, 4, 5 };
    const double up[3] = { 0, 0, 1 }, tilted[3] = { 1, 0, 1 }, down[3] = { 0, 0, -1 },
                 side[3] = { 1, 0, 0 };
    CHECK_NEAR(T(e, lines, x, up), 1.0, 1e-12);
    CHECK_NEAR(T(e, lines, x, tilted), std::sqrt(0.5), 1e-12);
    CHECK_NEAR(T(e, lines, x, down), 0.0, 1e-12);
    e->SetMode(vtkLitVolumeEffect::ANGLE);
    CHECK_NEAR(T(e, lines, x, side), 0.5, 1e-12);
    CHECK_NEAR(T(e, lines, x, tilted), 0.75, 1e-12);
    CHECK_NEAR(T(e, lines, x, down), 0.0, 1e-12);
    e->SetMode(vtkLitVolumeEffect::LAMBERT);
    light->PositionalOn();
    light->SetPosition(0, 0, 10);
    light->SetConeAngle(30);
    const double inCone[3] = { 0, 0, 0 }, outCone[3] = { 10, 0, 0 };
    CHECK_NEAR(T(e, lines, inCone, up), 1.0, 1e-12);
    CHECK_NEAR(T(e, lines, outCone, up), 0.0, 1e-12);
    light->SetConeAngle(90); // a point light: (10,0,0) sees it at 45 degrees
    CHECK_NEAR(T(e, lines, outCone, up), std::sqrt(0.5), 1e-12);
  }
  // Depth cue: along the view direction between near and far.
  {
    vtkNew<vtkCamera> cam;
    cam->SetPosition(0, 0, 20);
    cam->SetFocalPoint(0, 0, 0);
    vtkNew<vtkIllustrationView> view;
    view->SetCamera(cam);
    vtkNew<vtkDepthCueEffect> e;
    auto depth = [&](const double x[3])
    {
      const double zero[3] = { 0, 0, 0 };
      CHECK(e->Prepare(lines, nullptr, nullptr, view) == 1);
      return e->ComputeT(x, zero);
    };
    const double a[3] = { 1, 1, 10 }, b[3] = { 0, 0, 0 };
    CHECK_NEAR(depth(a), 0.0, 1e-12); // the lines span depth 10..20
    CHECK_NEAR(depth(b), 1.0, 1e-12);
    const double c[3] = { 0, 0, 5 };
    CHECK_NEAR(depth(c), 0.5, 1e-12);
    e->SetRange(5, 25);
    CHECK_NEAR(depth(a), 0.25, 1e-12);
    // Without a view the depth cue cannot be evaluated.
    CHECK_EQ(e->Prepare(lines, nullptr), 0);
  }
  // f_P: piecewise linear, exact at and between nodes, clamped outside [0, 1].
  {
    vtkNew<vtkSphereEffect> e;
    e->SetRadius(10);
    vtkNew<vtkPiecewiseFunction> f;
    f->AddPoint(0.0, 1.0);
    f->AddPoint(0.5, 0.2);
    f->AddPoint(1.0, 0.0);
    e->SetTransferFunction(f);
    CHECK(e->Prepare(lines, nullptr));
    CHECK_NEAR(e->MapT(0.0), 1.0, 1e-12);
    CHECK_NEAR(e->MapT(0.25), 0.6, 1e-12);
    CHECK_NEAR(e->MapT(0.5), 0.2, 1e-12);
    CHECK_NEAR(e->MapT(0.75), 0.1, 1e-12);
    CHECK_NEAR(e->MapT(2.0), 0.0, 1e-12);
    vtkNew<vtkSphereEffect> identity;
    CHECK(identity->Prepare(lines, nullptr));
    CHECK_NEAR(identity->MapT(0.3), 0.3, 1e-15);
  }
  // Blend functions on two constant effects (0.2 and 0.6; weights 1 and 3 where used).
  {
    struct Case
    {
      int Blend;
      double Expected;
    };
    const Case cases[] = { { vtkIllustrativeEffectGroup::MAX, 0.6 },
      { vtkIllustrativeEffectGroup::MIN, 0.2 }, { vtkIllustrativeEffectGroup::SUM, 0.8 },
      { vtkIllustrativeEffectGroup::MULTIPLY, 0.12 }, { vtkIllustrativeEffectGroup::AVERAGE, 0.4 },
      { vtkIllustrativeEffectGroup::REPLACE, 0.6 } };
    auto a = vtkSmartPointer<vtkSphereEffect>::New();
    a->SetTransferFunction(Constant(0.2));
    auto b = vtkSmartPointer<vtkSphereEffect>::New();
    b->SetTransferFunction(Constant(0.6));
    const double x[3] = { 0, 0, 0 }, n[3] = { 0, 0, 1 };
    for (const Case& c : cases)
    {
      vtkNew<vtkIllustrativeEffectGroup> g;
      g->AddEffect(a);
      g->AddEffect(b);
      g->SetBlendFunction(c.Blend);
      CHECK(g->Prepare(lines, nullptr));
      double v = -1;
      CHECK(g->Evaluate("Width", 0, x, n, v));
      CHECK_NEAR(v, c.Expected, 1e-12);
      double unused;
      CHECK(!g->Evaluate("Saturation", 0, x, n, unused)); // nothing drives it
    }
    // SUM clamps; WEIGHTED_AVERAGE weighs by the children's weights.
    vtkNew<vtkIllustrativeEffectGroup> g;
    auto c = vtkSmartPointer<vtkSphereEffect>::New();
    c->SetTransferFunction(Constant(0.7));
    g->AddEffect(b);
    g->AddEffect(c);
    g->SetBlendFunction(vtkIllustrativeEffectGroup::SUM);
    CHECK(g->Prepare(lines, nullptr));
    double v;
    CHECK(g->Evaluate("Width", 0, x, n, v));
    CHECK_NEAR(v, 1.0, 1e-12);
    vtkNew<vtkIllustrativeEffectGroup> w;
    auto a1 = vtkSmartPointer<vtkSphereEffect>::New();
    a1->SetTransferFunction(Constant(0.2));
    auto b3 = vtkSmartPointer<vtkSphereEffect>::New();
    b3->SetTransferFunction(Constant(0.6));
    b3->SetWeight(3.0);
    w->AddEffect(a1);
    w->AddEffect(b3);
    w->SetBlendFunction(vtkIllustrativeEffectGroup::WEIGHTED_AVERAGE);
    CHECK(w->Prepare(lines, nullptr));
    CHECK(w->Evaluate("Width", 0, x, n, v));
    CHECK_NEAR(v, (0.2 * 1 + 0.6 * 3) / 4.0, 1e-12);
    // MIN ignores a child that does not drive the attribute (not taken as 0).
    vtkNew<vtkIllustrativeEffectGroup> m;
    auto sat = vtkSmartPointer<vtkSphereEffect>::New();
    sat->SetTransferFunction(Constant(0.0));
    sat->SetAttribute("Saturation");
    m->AddEffect(a);
    m->AddEffect(sat);
    m->SetBlendFunction(vtkIllustrativeEffectGroup::MIN);
    CHECK(m->Prepare(lines, nullptr));
    CHECK(m->Evaluate("Width", 0, x, n, v));
    CHECK_NEAR(v, 0.2, 1e-12);
  }
  // The filter: attribute ranges, scope by name, colour, errors.
  {
    auto two = Line({ { 0, 0, 0 }, { 0, 0, 5 }, { 0, 0, 10 }, { 1, 0, 0 } }, { 0, 0, 0, 1 });
    vtkNew<vtkPlaneSweepEffect> sweep;
    sweep->SetDirection(0, 0, 1);
    sweep->SetSegment(0, 10);
    vtkNew<vtkSphereEffect> sphere;
    sphere->SetCenter(1, 0, 0);
    sphere->SetRadius(2);
    sphere->SetAttribute("Saturation");
    sphere->AddScopeObject("right");
    vtkNew<vtkIllustrativeEffectGroup> root;
    root->AddEffect(sweep);
    root->AddEffect(sphere);
    vtkNew<vtkIllustrativeEffectFilter> filter;
    filter->SetInputData(two);
    filter->SetEffect(root);
    filter->SetAttributeRange("Width", 0.5, 4.5);
    filter->Update();
    vtkDataArray* width = filter->GetOutput()->GetPointData()->GetArray("Width");
    vtkDataArray* saturation = filter->GetOutput()->GetPointData()->GetArray("Saturation");
    CHECK(width && saturation);
    if (width && saturation)
    {
      CHECK_NEAR(width->GetComponent(0, 0), 0.5, 1e-6);
      CHECK_NEAR(width->GetComponent(1, 0), 2.5, 1e-6);
      CHECK_NEAR(width->GetComponent(2, 0), 4.5, 1e-6);
      // Saturation: only "right" (point 3, at the sphere's centre: t = 0) is influenced.
      CHECK_NEAR(saturation->GetComponent(0, 0), 0.15, 1e-6);
      CHECK_NEAR(saturation->GetComponent(3, 0), 0.15, 1e-6);
    }
    vtkNew<vtkPiecewiseFunction> falling;
    falling->AddPoint(0, 1);
    falling->AddPoint(1, 0);
    sphere->SetTransferFunction(falling);
    filter->Update();
    saturation = filter->GetOutput()->GetPointData()->GetArray("Saturation");
    CHECK_NEAR(saturation->GetComponent(3, 0), 1.0, 1e-6);
    CHECK_NEAR(saturation->GetComponent(0, 0), 0.15, 1e-6); // "left": out of scope

    // One effect can drive several attributes with the same influence.
    {
      vtkNew<vtkPlaneSweepEffect> both;
      both->SetDirection(0, 0, 1);
      both->SetSegment(0, 10);
      both->AddAttribute("Opacity");
      CHECK_EQ(both->GetNumberOfAttributes(), 2);
      vtkNew<vtkIllustrativeEffectFilter> f2;
      f2->SetInputData(two);
      f2->SetEffect(both);
      f2->Update();
      vtkDataArray* w2 = f2->GetOutput()->GetPointData()->GetArray("Width");
      vtkDataArray* o2 = f2->GetOutput()->GetPointData()->GetArray("Opacity");
      CHECK(w2 && o2);
      if (w2 && o2)
      {
        CHECK_NEAR(w2->GetComponent(1, 0), 0.3 + 2.7 * 0.5, 1e-6);
        CHECK_NEAR(o2->GetComponent(1, 0), 0.15 + 0.85 * 0.5, 1e-6);
      }
    }

    // Colour through a transfer function.
    vtkNew<vtkColorTransferFunction> ctf;
    ctf->AddRGBPoint(0, 0, 0, 1);
    ctf->AddRGBPoint(1, 1, 0, 0);
    sweep->SetAttribute("Color");
    filter->SetColorTransferFunction(ctf);
    filter->Update();
    vtkDataArray* color = filter->GetOutput()->GetPointData()->GetArray("Color");
    CHECK(color && color->GetNumberOfComponents() == 3);
    if (color)
    {
      CHECK_NEAR(color->GetComponent(0, 2), 1.0, 1e-6);
      CHECK_NEAR(color->GetComponent(2, 0), 1.0, 1e-6);
    }
    // A scope naming a node of the object hierarchy covers its sub-tree.
    vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
    hierarchy->SetParent("right", "limb");
    hierarchy->SetParent("limb", "body");
    sphere->RemoveAllScopeObjects();
    sphere->AddScopeObject("body");
    filter->SetObjectHierarchy(hierarchy);
    filter->Update();
    saturation = filter->GetOutput()->GetPointData()->GetArray("Saturation");
    CHECK(saturation != nullptr);
    if (saturation)
    {
      CHECK_NEAR(saturation->GetComponent(3, 0), 1.0, 1e-6);  // "right", below "body"
      CHECK_NEAR(saturation->GetComponent(0, 0), 0.15, 1e-6); // "left" is not
    }
    hierarchy->SetParent("left", "body"); // the hierarchy changing re-executes the filter
    filter->Update();
    saturation = filter->GetOutput()->GetPointData()->GetArray("Saturation");
    CHECK(saturation && saturation->GetComponent(0, 0) > 0.15);

    // An unknown object in a scope is an error naming it.
    sphere->AddScopeObject("middle");
    filter->GlobalWarningDisplayOff();
    filter->Update();
    CHECK(filter->GetOutput()->GetPointData()->GetArray("Saturation") == nullptr);
    filter->GlobalWarningDisplayOn();
  }
  // Changing an effect re-executes only the effect filter.
  {
    vtkNew<vtkCubeSource> cube;
    const double eye[3] = { 3, 2.5, 2 }, focal[3] = { 0, 0, 0 };
    auto cam = test::MakeCamera(eye, focal);
    test::Pipeline p(nullptr, cam);
    p.Surface->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkSphereEffect> sphere;
    sphere->SetCenter(0.5, 0.5, 0.5);
    vtkNew<vtkIllustrativeEffectFilter> effects;
    effects->SetInputConnection(p.Visibility->GetOutputPort());
    effects->SetSurfaceConnection(p.Surface->GetOutputPort());
    effects->SetEffect(sphere);
    std::map<vtkObject*, int> runs;
    vtkNew<vtkCallbackCommand> count;
    count->SetClientData(&runs);
    count->SetCallback([](vtkObject* caller, unsigned long, void* data, void*)
      { ++(*static_cast<std::map<vtkObject*, int>*>(data))[caller]; });
    for (vtkAlgorithm* a :
      std::vector<vtkAlgorithm*>{ cube, p.Surface, p.Extractor, p.Chainer, p.Visibility, effects })
    {
      a->AddObserver(vtkCommand::EndEvent, count);
    }
    effects->Update();
    CHECK_EQ(runs[effects], 1);
    CHECK_EQ(runs[p.Visibility], 1);
    sphere->SetRadius(0.5);
    effects->Update();
    vtkNew<vtkPiecewiseFunction> f;
    f->AddPoint(0, 1);
    f->AddPoint(1, 0);
    sphere->SetTransferFunction(f);
    effects->Update();
    f->AddPoint(0.5, 0.9); // editing f_P counts as a change too
    effects->Update();
    CHECK_EQ(runs[effects], 4);
    CHECK_EQ(runs[p.Visibility], 1);
    CHECK_EQ(runs[p.Chainer], 1);
    CHECK_EQ(runs[p.Extractor], 1);
    CHECK_EQ(runs[p.Surface], 1);
    CHECK_EQ(runs[cube], 1);
    vtkDataArray* width = effects->GetOutput()->GetPointData()->GetArray("Width");
    CHECK(width != nullptr);
    if (width)
    {
      // The near corner (0.5, 0.5, 0.5) is the sphere's centre: full width there.
      double best = 0;
      for (vtkIdType i = 0; i < width->GetNumberOfTuples(); ++i)
      {
        best = std::max(best, width->GetComponent(i, 0));
      }
      CHECK_NEAR(best, 3.0, 1e-6);
    }
  }
  return test::Result("TestIllustrativeEffects");
}
