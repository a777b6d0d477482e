// SPDX-License-Identifier: BSD-3-Clause
// Line styles (paper 001): interpolation methods, strokes, tool angle, morphing,
// reproducible randomness, per-object inheritance, seamless closed paths, and path
// reconstruction: a box passing in front of a long line never moves its visible parts.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIntArray.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPoints.h"
#include "vtkSphereEffect.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace
{
// Polylines (one per entry) with ObjectId and, optionally, ObjectNames.
vtkSmartPointer<vtkPolyData> Lines(const std::vector<std::vector<std::array<double, 3>>>& lines,
  const std::vector<int>& objects = {}, const std::vector<std::string>& names = {})
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> obj;
  obj->SetName("ObjectId");
  for (size_t l = 0; l < lines.size(); ++l)
  {
    std::vector<vtkIdType> ids;
    for (const auto& p : lines[l])
    {
      ids.push_back(pts->InsertNextPoint(p.data()));
    }
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    obj->InsertNextValue(objects.empty() ? 0 : objects[l]);
  }
  pd->SetPoints(pts);
  pd->SetLines(cells);
  pd->GetCellData()->AddArray(obj);
  if (!names.empty())
  {
    vtkNew<vtkStringArray> n;
    n->SetName("ObjectNames");
    for (const auto& s : names)
    {
      n->InsertNextValue(s);
    }
    pd->GetFieldData()->AddArray(n);
  }
  return pd;
}

std::vector<std::array<double, 3>> Segment(double x0, double y0, double x1, double y1, int n)
{
  std::vector<std::array<double, 3>> p;
  for (int i = 0; i <= n; ++i)
  {
    const double t = static_cast<double>(i) / n;
    p.push_back({ x0 + t * (x1 - x0), y0 + t * (y1 - y0), 0.0 });
  }
  return p;
}

vtkSmartPointer<vtkCamera> FrontCamera()
{
  const double eye[3] = { 0, 0, 30 }, focal[3] = { 0, 0, 0 };
  auto cam = test::MakeCamera(eye, focal);
  cam->ParallelProjectionOn();
  cam->SetParallelScale(12);
  return cam;
}

// lines -> chainer -> visibility (against `occluder`, may be empty) -> strokes.
// Hidden strokes are kept (dashed) so that tests can count them.
struct StylePipeline
{
  vtkNew<vtkIllustrationView> View;
  vtkNew<vtkFeatureLineChainer> Chainer;
  vtkNew<vtkLineVisibilityFilter> Visibility;
  vtkNew<vtkLineStyleFilter> Strokes;
  StylePipeline(vtkPolyData* lines, vtkPolyData* occluder, vtkCamera* cam)
  {
    this->View->SetCamera(cam);
    this->View->SetImageSize(800, 800);
    this->Chainer->SetInputData(lines);
    this->Visibility->SetInputConnection(this->Chainer->GetOutputPort());
    this->Visibility->SetOccluderData(occluder);
    this->Visibility->SetView(this->View);
    this->Strokes->SetInputConnection(this->Visibility->GetOutputPort());
    this->Strokes->SetView(this->View);
    this->Strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_DASHED);
  }
  vtkPolyData* Run()
  {
    this->Strokes->Update();
    return this->Strokes->GetOutput();
  }
};

double Deriv2(vtkLineStyle* s, double at, double h, bool left, bool cyclic)
{
  if (left)
  {
    return (s->Evaluate(at, cyclic) - 2 * s->Evaluate(at - h, cyclic) +
             s->Evaluate(at - 2 * h, cyclic)) /
      (h * h);
  }
  return (s->Evaluate(at + 2 * h, cyclic) - 2 * s->Evaluate(at + h, cyclic) +
           s->Evaluate(at, cyclic)) /
    (h * h);
}
}

int TestLineStyles(int, char*[])
{
  // ---- Interpolation methods.
  {
    vtkNew<vtkLineStyle> s;
    const double cv[][2] = { { 0.0, 0.0 }, { 0.25, 2.0 }, { 0.5, -1.0 }, { 1.0, 3.0 } };
    for (const auto& c : cv)
    {
      s->AddControlVertex(c[0], c[1]);
    }
    // Polyline: the control polygon itself.
    for (const auto& c : cv)
    {
      CHECK_NEAR(s->Evaluate(c[0], false), c[1], 1e-12);
    }
    CHECK_NEAR(s->Evaluate(0.125, false), 1.0, 1e-12);
    CHECK_NEAR(s->Evaluate(0.75, false), 1.0, 1e-12);
    // Chordal spline: through every control vertex, C1 there.
    s->SetInterpolation(vtkLineStyle::CHORDAL_SPLINE);
    for (const auto& c : cv)
    {
      CHECK_NEAR(s->Evaluate(c[0], false), c[1], 1e-12);
    }
    for (double at : { 0.25, 0.5 })
    {
      const double h = 1e-6;
      const double dl = (s->Evaluate(at, false) - s->Evaluate(at - h, false)) / h;
      const double dr = (s->Evaluate(at + h, false) - s->Evaluate(at, false)) / h;
      CHECK_NEAR(dl, dr, 1e-3);
    }
    // B-spline: inside the convex hull of the control values, ends interpolated, C2.
    vtkNew<vtkLineStyle> b;
    b->SetInterpolation(vtkLineStyle::BSPLINE);
    const double values[] = { 0.0, 4.0, -2.0, 3.0, 1.0 };
    for (int i = 0; i < 5; ++i)
    {
      b->AddControlVertex(i / 4.0, values[i]);
    }
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int i = 0; i <= 1000; ++i)
    {
      const double v = b->Evaluate(i / 1000.0, false);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    CHECK(lo >= -2.0 - 1e-12 && hi <= 4.0 + 1e-12);
    CHECK(hi - lo > 1.0); // and it does deviate
    CHECK_NEAR(b->Evaluate(0.0, false), 0.0, 1e-12);
    CHECK_NEAR(b->Evaluate(1.0, false), 1.0, 1e-12);
    for (int knot = 1; knot < 6; ++knot) // open: 6 spans
    {
      const double at = knot / 6.0, h = 1e-4;
      const double l = Deriv2(b, at, h, true, false), r = Deriv2(b, at, h, false, false);
      CHECK_NEAR(l, r, 1e-2 * std::max(1.0, std::fabs(l))); // a C1 kink would differ by O(|f''|)
    }
    for (int knot = 0; knot < 5; ++knot) // cyclic: 5 spans, seam included
    {
      const double at = knot / 5.0 + (knot == 0 ? 1.0 : 0.0), h = 1e-4;
      const double l = Deriv2(b, at, h, true, true),
                   r = Deriv2(b, at == 1.0 ? 0.0 : at, h, false, true);
      CHECK_NEAR(l, r, 1e-2 * std::max(1.0, std::fabs(l)));
    }
    CHECK_NEAR(b->Evaluate(0.0, true), b->Evaluate(1.0 - 1e-12, true), 1e-9);
  }

  // ---- Morphing.
  {
    vtkSmartPointer<vtkLineStyle> a = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy"));
    vtkNew<vtkLineStyle> b;
    b->SetInterpolation(vtkLineStyle::CHORDAL_SPLINE);
    b->AddControlVertex(0.0, 2.0);
    b->AddControlVertex(0.5, -2.0);
    b->SetNumberOfStrokes(1);
    for (double w : { 0.0, 1.0 })
    {
      auto m = vtk::TakeSmartPointer(vtkLineStyle::Morph(a, b, w));
      vtkLineStyle* ref = w == 0.0 ? a.Get() : b.GetPointer();
      CHECK(m != nullptr);
      CHECK_EQ(m->GetNumberOfControlVertices(), ref->GetNumberOfControlVertices());
      for (int i = 0; i <= 200; ++i)
      {
        CHECK_NEAR(m->Evaluate(i / 200.0, true), ref->Evaluate(i / 200.0, true), 0.0);
      }
      CHECK_EQ(m->GetNumberOfStrokes(), ref->GetNumberOfStrokes());
    }
    auto half = vtk::TakeSmartPointer(vtkLineStyle::Morph(a, b, 0.5));
    CHECK(half && half->GetNumberOfControlVertices() == a->GetNumberOfControlVertices());
    CHECK_NEAR(half->GetWidth(), 0.5 * (a->GetWidth() + b->GetWidth()), 1e-12);
    vtkNew<vtkLineStyle> poly; // POLYLINE: cannot morph into a chordal spline
    CHECK(vtkLineStyle::Morph(a, poly, 0.5) == nullptr);
    CHECK(
      std::string(vtkLineStyle::GetLastMorphError()).find("interpolation") != std::string::npos);
  }

  auto cam = FrontCamera();
  vtkNew<vtkPolyData> nothing;

  // ---- Overshoot ends scale with the stroke (at most a quarter of its length each), and
  // paths shorter than MinimumPathLength are left out, styled or plain. 800 px show 24
  // units: 33.3 px a unit.
  {
    auto lines =
      Lines({ Segment(-8, 0, 2, 0, 10), Segment(0, 3, 0.06, 3, 1), Segment(0, 6, 0.3, 6, 2) },
        { 0, 0, 0 });
    StylePipeline p(lines, nothing, cam);
    vtkNew<vtkLineStyle> s;
    s->SetLineEnd(vtkLineStyle::OVERSHOOT);
    s->SetOvershoot(5.0);
    p.Strokes->SetDefaultStyle(s);
    // The image length of each stroke, by the y of its image (which path it is).
    auto lengths = [](vtkPolyData* out)
    {
      std::map<long, double> byRow;
      vtkIdType n;
      const vtkIdType* ids;
      for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids);)
      {
        double len = 0, a[3], b[3];
        for (vtkIdType i = 1; i < n; ++i)
        {
          out->GetPoint(ids[i - 1], a);
          out->GetPoint(ids[i], b);
          len += std::hypot(b[0] - a[0], b[1] - a[1]);
        }
        out->GetPoint(ids[0], a);
        byRow[std::lround(a[1])] += len;
      }
      return byRow;
    };
    const double ppu = 800.0 / 24.0;
    auto byRow = lengths(p.Run());
    CHECK_EQ(byRow.size(), 3u);
    const long r0 = std::lround(400.0), r1 = std::lround(400 - 3 * ppu),
               r2 = std::lround(400 - 6 * ppu);
    CHECK_NEAR(byRow[r0], 10 * ppu + 2 * 5.0, 0.05); // long: the full 5 px at each end
    CHECK_NEAR(byRow[r1], 0.06 * ppu * 1.5, 0.01);   // 2 px: a quarter at each end
    CHECK_NEAR(byRow[r2], 0.3 * ppu * 1.5, 0.01);    // 10 px: 2.5 px at each end
    CHECK_EQ(p.Strokes->GetNumberOfDroppedPaths(), 0);
    p.Strokes->SetMinimumPathLength(5.0);
    byRow = lengths(p.Run());
    CHECK(byRow.size() == 2u && byRow.count(r0) && byRow.count(r2) && !byRow.count(r1));
    CHECK_EQ(p.Strokes->GetNumberOfDroppedPaths(), 1);
    p.Strokes->SetDefaultStyle(nullptr); // plain lines: the same rule
    byRow = lengths(p.Run());
    CHECK(byRow.size() == 2u && byRow.count(r0) && byRow.count(r2) && !byRow.count(r1));
    CHECK_NEAR(byRow[r0], 10 * ppu, 0.05);
  }

  // ---- Strokes: count, lateral spacing, tool angle.
  {
    // Two paths that do not touch (the vertical one misses the horizontal's vertices).
    auto lines = Lines({ Segment(-8, 0, 2, 0, 10), Segment(3.5, -8, 3.5, 8, 16) }, { 0, 0 });
    StylePipeline p(lines, nothing, cam);
    vtkNew<vtkLineStyle> s;
    s->SetNumberOfStrokes(3);
    s->SetStrokeSpacing(2.0);
    p.Strokes->SetDefaultStyle(s);
    vtkPolyData* out = p.Run();
    CHECK_EQ(out->GetNumberOfLines(), 6);
    auto perStroke = test::CountCells(out, "StrokeIndex");
    CHECK(perStroke[0] == 2 && perStroke[1] == 2 && perStroke[2] == 2);
    // The horizontal path projects to y = 400 - 0: its strokes lie 2 px apart.
    std::set<long> rows;
    vtkDataArray* path = out->GetPointData()->GetArray("PathId");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      if (path->GetComponent(i, 0) == 0)
      {
        rows.insert(std::lround(x[1] * 1000));
      }
    }
    CHECK(rows.size() == 3 && rows.count(398000) && rows.count(400000) && rows.count(402000));
    // Calligraphy 1 with a horizontal nib: no width along horizontal strokes, full along
    // vertical ones.
    s->SetNumberOfStrokes(1);
    s->SetCalligraphy(1.0);
    s->SetToolAngle(0.0);
    s->SetWidth(4.0);
    s->SetLineEnd(vtkLineStyle::BUTT);
    out = p.Run();
    vtkDataArray* width = out->GetPointData()->GetArray("Width");
    path = out->GetPointData()->GetArray("PathId");
    double horizontal = 0, vertical = HUGE_VAL;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      if (path->GetComponent(i, 0) == 0)
      {
        horizontal = std::max(horizontal, width->GetComponent(i, 0));
      }
      else
      {
        vertical = std::min(vertical, width->GetComponent(i, 0));
      }
    }
    CHECK_NEAR(horizontal, 0.0, 1e-9);
    CHECK_NEAR(vertical, 4.0, 1e-9);
  }

  // ---- Randomness: reproducible, zero at e0 = 0, per frame, bounded.
  {
    auto lines = Lines({ Segment(-8, 2, 8, 2, 32) }, { 0 });
    StylePipeline p(lines, nothing, cam);
    vtkSmartPointer<vtkLineStyle> s = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy"));
    s->SetNumberOfStrokes(1);
    s->SetLineEnd(vtkLineStyle::ROUND);
    p.Strokes->SetDefaultStyle(s);
    auto points = [&]()
    {
      std::vector<double> v;
      vtkPolyData* out = p.Run();
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      {
        double x[3];
        out->GetPoint(i, x);
        v.push_back(x[0]);
        v.push_back(x[1]);
      }
      return v;
    };
    const auto coherent = points();
    s->SetRandomness(0.0);
    p.Strokes->SetFrame(7);
    CHECK(points() == coherent); // e0 = 0: the frame changes nothing
    s->SetRandomness(3.0);
    const auto f7 = points();
    p.Strokes->Modified();
    CHECK(points() == f7); // same frame, same strokes
    p.Strokes->SetFrame(8);
    const auto f8 = points();
    CHECK(f8 != f7);
    CHECK_EQ(f8.size(), coherent.size());
    double worst = 0;
    for (size_t i = 1; i < f8.size(); i += 2)
    {
      worst = std::max(worst, std::fabs(f8[i] - coherent[i]));
    }
    CHECK(worst > 0.1 && worst <= 2 * 3.0 + 1e-9); // CV moves plus end moves, each <= e0
    // An effect can drive e0 point by point: a Randomness of 0 is coherent, one of 3 px
    // the same as e0 = 3 on the style.
    {
      vtkNew<vtkSphereEffect> everywhere;
      everywhere->SetAttribute("Randomness");
      everywhere->SetRadius(1000);
      vtkNew<vtkPiecewiseFunction> level;
      everywhere->SetTransferFunction(level);
      vtkNew<vtkIllustrativeEffectFilter> effects;
      effects->SetInputConnection(p.Visibility->GetOutputPort());
      effects->SetEffect(everywhere);
      effects->SetAttributeRange("Randomness", 0.0, 3.0);
      p.Strokes->SetInputConnection(effects->GetOutputPort());
      level->AddPoint(0, 0);
      level->AddPoint(1, 0);
      CHECK(points() == coherent);
      level->RemoveAllPoints();
      level->AddPoint(0, 1);
      level->AddPoint(1, 1);
      CHECK(points() == f8);
      p.Strokes->SetInputConnection(p.Visibility->GetOutputPort());
    }
    // Only chosen objects: randomness set per object.
    s->SetRandomness(0.0);
    p.Strokes->SetObjectRandomness("0", 3.0);
    CHECK(points() != coherent);
  }

  // ---- Objects: inheritance of width and style; width 0 hides an object.
  {
    auto lines =
      Lines({ Segment(-8, -4, 8, -4, 8), Segment(-8, 4, 8, 4, 8), Segment(-8, 0, 8, 0, 8) },
        { 0, 1, 2 }, { "wheel", "car", "road" });
    StylePipeline p(lines, nothing, cam);
    vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
    CHECK(hierarchy->SetParent("wheel", "car"));
    CHECK(hierarchy->SetParent("car", "vehicle"));
    hierarchy->GlobalWarningDisplayOff();
    CHECK(!hierarchy->SetParent("vehicle", "wheel")); // a cycle is refused
    hierarchy->GlobalWarningDisplayOn();
    CHECK(hierarchy->IsWithin("wheel", "vehicle") && !hierarchy->IsWithin("road", "vehicle"));
    p.Strokes->SetObjectHierarchy(hierarchy);
    p.Strokes->SetObjectWidth("car", 0.5);
    p.Strokes->SetObjectWidth("road", 0.0);
    vtkNew<vtkLineStyle> thick;
    thick->SetWidth(4.0);
    p.Strokes->SetObjectStyle("car", thick);
    vtkPolyData* out = p.Run();
    auto objects = test::CountCells(out, "ObjectId");
    CHECK_EQ(objects[2], 0); // the road vanished
    CHECK_EQ(objects[0], 1);
    CHECK_EQ(objects[1], 1);
    vtkDataArray* width = out->GetPointData()->GetArray("Width");
    vtkDataArray* obj = out->GetPointData()->GetArray("ObjectId");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      CHECK_NEAR(width->GetComponent(i, 0), 2.0, 1e-9); // the wheel inherits the car's
      (void)obj;
    }
    p.Strokes->SetObjectWidth("road", 1.0); // reappears cleanly
    out = p.Run();
    CHECK_EQ(test::CountCells(out, "ObjectId")[2], 1);

    // Colours per object (a material's base colour): inherited like widths, in place of
    // the style's colour (styled objects) and of LineColor (plain ones).
    p.Strokes->SetObjectColor("vehicle", 0.8, 0.1, 0.2);
    p.Strokes->SetObjectColor("road", 0.0, 2.0, -1.0); // clamped to [0, 1]
    p.Strokes->GlobalWarningDisplayOff();
    p.Strokes->SetObjectColor("road", std::nan(""), 0, 0); // refused, kept
    p.Strokes->GlobalWarningDisplayOn();
    double rgb[3];
    CHECK(p.Strokes->GetObjectColor("road", rgb) && rgb[0] == 0 && rgb[1] == 1 && rgb[2] == 0);
    CHECK(!p.Strokes->GetObjectColor("wheel", rgb)); // its own: none
    p.Strokes->SetObjectStyle("road", nullptr);
    auto colourOf = [](vtkPolyData* o, int object)
    {
      vtkDataArray* c = o->GetPointData()->GetArray("Color");
      vtkDataArray* id = o->GetPointData()->GetArray("ObjectId");
      std::array<double, 3> v = { -1, -1, -1 };
      for (vtkIdType i = 0; c && i < o->GetNumberOfPoints(); ++i)
      {
        if (static_cast<int>(id->GetComponent(i, 0)) == object)
        {
          std::array<double, 3> x = { c->GetComponent(i, 0), c->GetComponent(i, 1),
            c->GetComponent(i, 2) };
          CHECK(v[0] < 0 || v == x); // one colour along the object
          v = x;
        }
      }
      return v;
    };
    out = p.Run();
    const std::array<double, 3> red = { 0.8f, 0.1f, 0.2f }, green = { 0, 1, 0 };
    CHECK(colourOf(out, 0) == red); // the wheel inherits the vehicle's
    CHECK(colourOf(out, 1) == red);
    CHECK(colourOf(out, 2) == green);
    // An effect's Color array still decides.
    p.Visibility->Update();
    vtkNew<vtkPolyData> coloured;
    coloured->ShallowCopy(p.Visibility->GetOutput());
    vtkNew<vtkDoubleArray> blue;
    blue->SetName("Color");
    blue->SetNumberOfComponents(3);
    for (vtkIdType i = 0; i < coloured->GetNumberOfPoints(); ++i)
    {
      blue->InsertNextTuple3(0, 0, 1);
    }
    coloured->GetPointData()->AddArray(blue);
    p.Strokes->SetInputData(coloured);
    out = p.Run();
    CHECK(colourOf(out, 1) == (std::array<double, 3>{ 0, 0, 1 }));
    CHECK(colourOf(out, 2) == (std::array<double, 3>{ 0, 0, 1 }));
    p.Strokes->SetInputConnection(p.Visibility->GetOutputPort());
  }

  // ---- Style morphing per object, and driven by an effect (StyleMorph).
  {
    auto lines = Lines({ Segment(-8, 1, 8, 1, 24) }, { 0 }, { "part" });
    StylePipeline p(lines, nothing, cam);
    auto sketchy = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy"));
    vtkNew<vtkLineStyle> calm;
    calm->SetInterpolation(vtkLineStyle::CHORDAL_SPLINE);
    calm->AddControlVertex(0.0, 0.0);
    calm->SetNumberOfStrokes(3);
    auto coords = [&](vtkPolyData* out)
    {
      std::vector<double> v;
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      {
        double x[3];
        out->GetPoint(i, x);
        v.push_back(x[0]);
        v.push_back(x[1]);
      }
      return v;
    };
    p.Strokes->SetDefaultStyle(calm);
    const auto calmStrokes = coords(p.Run());
    p.Strokes->SetDefaultStyle(sketchy);
    const auto sketchyStrokes = coords(p.Run());
    p.Strokes->SetDefaultStyle(calm);
    p.Strokes->SetObjectMorph("part", sketchy, 0.0);
    CHECK(coords(p.Run()) == calmStrokes);
    p.Strokes->SetObjectMorph("part", sketchy, 1.0);
    CHECK(coords(p.Run()) == sketchyStrokes);
    p.Strokes->SetObjectMorph("part", sketchy, 0.5);
    const auto halfway = coords(p.Run());
    CHECK(halfway != calmStrokes && halfway != sketchyStrokes);
    // An effect drives the weight: StyleMorph = 1 everywhere gives the target.
    vtkNew<vtkSphereEffect> everywhere;
    everywhere->SetAttribute("StyleMorph");
    everywhere->SetRadius(1000);
    vtkNew<vtkPiecewiseFunction> one;
    one->AddPoint(0, 1);
    one->AddPoint(1, 1);
    everywhere->SetTransferFunction(one);
    vtkNew<vtkIllustrativeEffectFilter> effects;
    effects->SetInputConnection(p.Visibility->GetOutputPort());
    effects->SetEffect(everywhere);
    p.Strokes->SetInputConnection(effects->GetOutputPort());
    CHECK(coords(p.Run()) == sketchyStrokes);
    // Styles of different interpolations cannot morph: a clear error, no strokes.
    vtkNew<vtkLineStyle> poly;
    p.Strokes->SetObjectMorph("part", poly, 0.5);
    p.Strokes->GlobalWarningDisplayOff();
    CHECK_EQ(p.Run()->GetNumberOfLines(), 0);
    p.Strokes->GlobalWarningDisplayOn();
  }

  // ---- A closed path has no seam.
  {
    std::vector<std::array<double, 3>> circle;
    for (int i = 0; i <= 64; ++i)
    {
      const double a = 2 * M_PI * (i % 64) / 64.0;
      circle.push_back({ 6 * std::cos(a), 6 * std::sin(a), 0.0 });
    }
    auto lines = Lines({ circle }, { 0 });
    StylePipeline p(lines, nothing, cam);
    for (int interp :
      { vtkLineStyle::POLYLINE, vtkLineStyle::BSPLINE, vtkLineStyle::CHORDAL_SPLINE })
    {
      vtkSmartPointer<vtkLineStyle> s =
        vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy"));
      s->SetInterpolation(interp);
      s->SetNumberOfStrokes(1);
      s->SetAmplitude(3.0);
      p.Strokes->SetDefaultStyle(s);
      vtkPolyData* out = p.Run();
      CHECK_EQ(out->GetNumberOfLines(), 1);
      double a[3], b[3];
      out->GetPoint(0, a);
      out->GetPoint(out->GetNumberOfPoints() - 1, b);
      CHECK_NEAR(std::hypot(a[0] - b[0], a[1] - b[1]), 0.0, 1e-9);
    }
  }

  // ---- Path reconstruction: a box passes in front of a long line. In every frame the
  // visible pieces lie on the strokes of the unoccluded frame, point for point.
  {
    auto lines = Lines({ Segment(-10, 1, 10, 1, 40) }, { 0 });
    vtkSmartPointer<vtkLineStyle> s = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy"));
    s->SetAmplitude(2.0);
    StylePipeline free(lines, nothing, cam);
    free.Strokes->SetDefaultStyle(s);
    vtkNew<vtkPolyData> reference;
    reference->DeepCopy(free.Run());
    std::map<int, std::vector<std::array<double, 2>>> refStrokes; // by stroke index
    {
      vtkIdType n;
      const vtkIdType* ids;
      vtkDataArray* k = reference->GetCellData()->GetArray("StrokeIndex");
      vtkIdType c = 0;
      for (reference->GetLines()->InitTraversal(); reference->GetLines()->GetNextCell(n, ids); ++c)
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          double x[3];
          reference->GetPoint(ids[i], x);
          refStrokes[static_cast<int>(k->GetComponent(c, 0))].push_back({ x[0], x[1] });
        }
      }
    }
    const int strokes = s->GetNumberOfStrokes();
    CHECK(strokes >= 2);
    CHECK_EQ(static_cast<int>(refStrokes.size()), strokes);
    for (double boxX : { -6.0, 0.5, 5.0 })
    {
      vtkNew<vtkCubeSource> box;
      box->SetBounds(boxX - 1.5, boxX + 1.5, -3, 3, 2, 4);
      box->Update();
      StylePipeline framed(lines, box->GetOutput(), cam);
      framed.Strokes->SetDefaultStyle(s);
      vtkPolyData* out = framed.Run();
      vtkDataArray* vis = out->GetCellData()->GetArray("Visible");
      vtkDataArray* k = out->GetCellData()->GetArray("StrokeIndex");
      auto counts = test::CountCells(out, "Visible");
      // Each stroke: two visible pieces, one hidden.
      CHECK(counts[0] >= strokes && counts[1] >= 2 * strokes);
      vtkIdType n;
      const vtkIdType* ids;
      vtkIdType c = 0;
      int interior = 0;
      for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
      {
        const auto& ref = refStrokes[static_cast<int>(k->GetComponent(c, 0))];
        for (vtkIdType i = 0; i < n; ++i)
        {
          double x[3];
          out->GetPoint(ids[i], x);
          // Distance to the reference stroke polyline, and to its nearest vertex.
          double line = HUGE_VAL, vertex = HUGE_VAL;
          for (size_t j = 0; j < ref.size(); ++j)
          {
            vertex = std::min(vertex, std::hypot(x[0] - ref[j][0], x[1] - ref[j][1]));
            if (j + 1 < ref.size())
            {
              const double ax = ref[j][0], ay = ref[j][1], bx = ref[j + 1][0], by = ref[j + 1][1];
              const double l2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
              const double u = l2 > 0
                ? std::min(
                    1.0, std::max(0.0, ((x[0] - ax) * (bx - ax) + (x[1] - ay) * (by - ay)) / l2))
                : 0.0;
              line = std::min(
                line, std::hypot(x[0] - (ax + u * (bx - ax)), x[1] - (ay + u * (by - ay))));
            }
          }
          CHECK(line < 1e-9);
          if (i > 0 && i + 1 < n)
          {
            CHECK(vertex < 1e-9); // interior points are the reference's own samples
            ++interior;
          }
        }
      }
      CHECK(interior > 100);
      (void)vis;
    }
  }

  // ---- Hidden lines per object: two lines behind a box, dashed by the filter's mode; one
  // object's own mode (inherited from a group above it) omits or fades its hidden lines.
  {
    auto lines = Lines(
      { Segment(-8, 0, 8, 0, 16), Segment(-8, 2, 8, 2, 16) }, { 0, 1 }, { "first", "second" });
    vtkNew<vtkCubeSource> box;
    box->SetBounds(-2, 2, -3, 3, 2, 4);
    box->Update();
    StylePipeline p(lines, box->GetOutput(), cam);
    vtkNew<vtkIllustrationObjectHierarchy> h;
    h->SetParent("second", "group");
    p.Strokes->SetObjectHierarchy(h);
    auto hidden = [](vtkPolyData* out, int object, bool& dashed, bool& faint)
    {
      vtkDataArray* vis = out->GetCellData()->GetArray("Visible");
      vtkDataArray* obj = out->GetCellData()->GetArray("ObjectId");
      vtkDataArray* dash = out->GetCellData()->GetArray("Dash");
      vtkDataArray* op = out->GetPointData()->GetArray("Opacity");
      int count = 0;
      dashed = faint = false;
      vtkIdType n;
      const vtkIdType* ids;
      vtkIdType c = 0;
      for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
      {
        if (vis->GetComponent(c, 0) == 0 && obj->GetComponent(c, 0) == object)
        {
          ++count;
          dashed |= dash && dash->GetComponent(c, 0) > 0;
          faint |= op && op->GetComponent(ids[0], 0) < 0.5;
        }
      }
      return count;
    };
    bool dashed = false, faint = false;
    vtkPolyData* out = p.Run();
    CHECK(hidden(out, 0, dashed, faint) > 0 && dashed && !faint);
    CHECK(hidden(out, 1, dashed, faint) > 0 && dashed && !faint);
    p.Strokes->SetObjectHiddenLineMode("group", vtkLineStyleFilter::HIDDEN_OMIT);
    CHECK_EQ(p.Strokes->GetObjectHiddenLineMode("group"), vtkLineStyleFilter::HIDDEN_OMIT);
    CHECK_EQ(p.Strokes->GetObjectHiddenLineMode("second"), -1);
    out = p.Run();
    CHECK(hidden(out, 0, dashed, faint) > 0 && dashed);
    CHECK_EQ(hidden(out, 1, dashed, faint), 0);
    p.Strokes->SetObjectHiddenLineMode("second", vtkLineStyleFilter::HIDDEN_FAINT);
    out = p.Run();
    CHECK(hidden(out, 1, dashed, faint) > 0 && faint && !dashed);
    CHECK(hidden(out, 0, dashed, faint) > 0 && dashed && !faint);
    // Dashed and faint together; hidden strokes half as wide as visible ones.
    p.Strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_DASHED_FAINT);
    p.Strokes->SetHiddenWidthFactor(0.5);
    out = p.Run();
    CHECK(hidden(out, 0, dashed, faint) > 0 && dashed && faint);
    vtkDataArray* vis = out->GetCellData()->GetArray("Visible");
    vtkDataArray* obj = out->GetCellData()->GetArray("ObjectId");
    vtkDataArray* width = out->GetPointData()->GetArray("Width");
    double visibleWidth = -1, hiddenWidth = -1;
    vtkIdType n;
    const vtkIdType* ids;
    vtkIdType c = 0;
    for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
    {
      if (obj->GetComponent(c, 0) == 0)
      {
        (vis->GetComponent(c, 0) ? visibleWidth : hiddenWidth) = width->GetComponent(ids[0], 0);
      }
    }
    CHECK(visibleWidth > 0);
    CHECK_NEAR(hiddenWidth, 0.5 * 0.75 * visibleWidth, 1e-6); // faint's x0.75, then x0.5

    // Lines seen through a context object (Visible 2, as vtkLineVisibilityFilter marks
    // them behind a box that does not occlude) are drawn even when hidden lines are
    // omitted, keep their class, and take their own opacity and width factors.
    vtkNew<vtkPolyData> glass;
    glass->DeepCopy(p.Visibility->GetOutput());
    for (vtkDataArray* a :
      { glass->GetCellData()->GetArray("Visible"), glass->GetPointData()->GetArray("Visible") })
    {
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        a->SetComponent(i, 0, a->GetComponent(i, 0) == 0 ? 2 : 1);
      }
    }
    vtkNew<vtkLineStyleFilter> through;
    through->SetInputData(glass);
    through->SetView(p.View);
    through->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_OMIT);
    through->SetThroughContextOpacity(0.4);
    through->SetThroughContextWidthFactor(2.0);
    through->Update();
    vtkPolyData* seen = through->GetOutput();
    vis = seen->GetCellData()->GetArray("Visible");
    vtkDataArray* opacity = seen->GetPointData()->GetArray("Opacity");
    width = seen->GetPointData()->GetArray("Width");
    CHECK(opacity != nullptr);
    int plainStrokes = 0, throughStrokes = 0, wrong = 0;
    c = 0;
    for (seen->GetLines()->InitTraversal(); opacity && seen->GetLines()->GetNextCell(n, ids); ++c)
    {
      const bool behind = vis->GetComponent(c, 0) == vtkIllustration::VISIBLE_THROUGH_CONTEXT;
      (behind ? throughStrokes : plainStrokes)++;
      for (vtkIdType k = 0; k < n; ++k)
      {
        wrong += std::fabs(opacity->GetComponent(ids[k], 0) - (behind ? 0.4 : 1.0)) > 1e-6;
        wrong +=
          std::fabs(width->GetComponent(ids[k], 0) - (behind ? 2.0 : 1.0) * visibleWidth) > 1e-6;
      }
    }
    CHECK(plainStrokes > 0 && throughStrokes > 0);
    CHECK_EQ(wrong, 0);
    CHECK_EQ(through->GetNumberOfDroppedPaths(), 0);
  }

  // ---- Determinism: two runs give the same strokes.
  {
    auto lines = Lines({ Segment(-8, 0, 8, 3, 20) }, { 0 });
    StylePipeline a(lines, nothing, cam), b(lines, nothing, cam);
    vtkSmartPointer<vtkLineStyle> s = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy"));
    s->SetRandomness(1.0);
    a.Strokes->SetDefaultStyle(s);
    b.Strokes->SetDefaultStyle(s);
    vtkPolyData* oa = a.Run();
    vtkPolyData* ob = b.Run();
    CHECK_EQ(oa->GetNumberOfPoints(), ob->GetNumberOfPoints());
    for (vtkIdType i = 0; i < std::min(oa->GetNumberOfPoints(), ob->GetNumberOfPoints()); ++i)
    {
      double x[3], y[3];
      oa->GetPoint(i, x);
      ob->GetPoint(i, y);
      CHECK(x[0] == y[0] && x[1] == y[1]);
    }
  }
  // ---- The hand's variation (Irregularity, Pressure, EndVariation): non-periodic, bounded,
  // different for each stroke, and the same in every frame.
  {
    auto lines = Lines({ Segment(-8, 0, 8, 0, 64) }, { 0 });
    StylePipeline p(lines, nothing, cam);
    // The strokes' points by stroke, in image coordinates.
    auto strokesOf = [&](vtkLineStyle* style, int frame)
    {
      p.Strokes->SetDefaultStyle(style);
      p.Strokes->SetFrame(frame);
      vtkPolyData* out = p.Run();
      std::map<int, std::vector<std::array<double, 3>>> byStroke; // x, y, width
      vtkDataArray* k = out->GetCellData()->GetArray("StrokeIndex");
      vtkDataArray* w = out->GetPointData()->GetArray("Width");
      vtkIdType n;
      const vtkIdType* ids;
      vtkIdType c = 0;
      for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          double x[3];
          out->GetPoint(ids[i], x);
          byStroke[static_cast<int>(k->GetComponent(c, 0))].push_back(
            { x[0], x[1], w->GetComponent(ids[i], 0) });
        }
      }
      return byStroke;
    };
    vtkNew<vtkLineStyle> plain;
    const auto straight = strokesOf(plain, 0);
    CHECK_EQ(straight.size(), size_t(1));
    const double y0 = straight.at(0).front()[1], xStart = straight.at(0).front()[0],
                 xEnd = straight.at(0).back()[0];
    // The deviation of a stroke at image x (linear between its points).
    auto offsetAt = [&](const std::vector<std::array<double, 3>>& pts, double x)
    {
      for (size_t i = 0; i + 1 < pts.size(); ++i)
      {
        if ((pts[i][0] - x) * (pts[i + 1][0] - x) <= 0 && pts[i + 1][0] != pts[i][0])
        {
          const double u = (x - pts[i][0]) / (pts[i + 1][0] - pts[i][0]);
          return pts[i][1] + u * (pts[i + 1][1] - pts[i][1]) - y0;
        }
      }
      return std::nan("");
    };
    // A repeating style alone repeats every period; with Irregularity it does not, and
    // stays within about the irregularity of the style's own curve.
    vtkNew<vtkLineStyle> wave;
    wave->AddControlVertex(0.0, 0.0);
    wave->AddControlVertex(0.5, 2.0);
    wave->SetInterpolation(vtkLineStyle::CHORDAL_SPLINE);
    wave->SetPeriod(60.0);
    auto periodicity = [&](const std::vector<std::array<double, 3>>& pts, double& largest)
    {
      double worst = 0.0;
      largest = 0.0;
      for (double x = xStart + 20; x + 60 < xEnd - 20; x += 3.7)
      {
        const double a = offsetAt(pts, x), b = offsetAt(pts, x + 60);
        worst = std::max(worst, std::fabs(a - b));
        largest = std::max(largest, std::fabs(a));
      }
      return worst;
    };
    double largest = 0.0;
    CHECK(periodicity(strokesOf(wave, 0).at(0), largest) < 0.05); // sampling error only
    wave->SetIrregularity(3.0);
    const auto irregular = strokesOf(wave, 0);
    CHECK(periodicity(irregular.at(0), largest) > 1.0);
    CHECK(largest < 2.0 + 3.0 + 0.05);
    // Coherent: another frame gives the same strokes (Randomness is 0).
    const auto frame7 = strokesOf(wave, 7);
    CHECK(frame7 == irregular);
    // Two strokes of one line wander differently (not parallel copies).
    wave->SetNumberOfStrokes(2);
    wave->SetStrokeSpacing(0.0);
    const auto two = strokesOf(wave, 0);
    CHECK_EQ(two.size(), size_t(2));
    double apart = 0.0;
    for (double x = xStart + 20; x < xEnd - 20; x += 5)
    {
      apart = std::max(apart, std::fabs(offsetAt(two.at(0), x) - offsetAt(two.at(1), x)));
    }
    CHECK(apart > 1.0);
    // Pressure: the width swells and thins within its bounds, lighter at the ends.
    vtkNew<vtkLineStyle> pen;
    pen->SetWidth(2.0);
    pen->SetPressure(0.8);
    const auto pressed = strokesOf(pen, 0).at(0);
    double wMin = HUGE_VAL, wMax = 0.0;
    for (const auto& q : pressed)
    {
      wMin = std::min(wMin, q[2]);
      wMax = std::max(wMax, q[2]);
    }
    CHECK(wMax - wMin > 0.5);
    CHECK(wMin >= 2.0 * (1 - 0.45 * 0.8) * (1 - 0.5 * 0.8) - 1e-6);
    CHECK(wMax <= 2.0 * (1 + 0.45 * 0.8) + 1e-6);
    CHECK(pressed.front()[2] < pressed[pressed.size() / 2][2] || pressed.front()[2] < 1.2);
    CHECK(strokesOf(pen, 3).at(0) == pressed);
    // EndVariation: the strokes of one line start and end at different places, each
    // within the variation of the path's ends.
    vtkNew<vtkLineStyle> ends;
    ends->SetNumberOfStrokes(4);
    ends->SetStrokeSpacing(0.0);
    ends->SetEndVariation(10.0);
    const auto varied = strokesOf(ends, 0);
    CHECK_EQ(varied.size(), size_t(4));
    std::set<double> starts, finishes;
    for (const auto& kv : varied)
    {
      const double a = kv.second.front()[0], b = kv.second.back()[0];
      CHECK(std::fabs(a - xStart) <= 10.0 + 1e-6 && std::fabs(b - xEnd) <= 10.0 + 1e-6);
      starts.insert(std::round(a * 100));
      finishes.insert(std::round(b * 100));
    }
    CHECK_EQ(starts.size(), size_t(4));
    CHECK_EQ(finishes.size(), size_t(4));
    CHECK(strokesOf(ends, 9) == varied);
  }

  // ---- Dashes far below a pixel are drawn at the shortest dash (0.25 output units): a
  // bounded number of strokes, not an endless loop or all of memory.
  {
    auto lines = Lines({ Segment(-8, 1, 8, 1, 24) }, { 0 }, { "part" });
    StylePipeline p(lines, nothing, cam);
    vtkNew<vtkLineStyle> dashed;
    dashed->SetDash(1e-20, 1e-20);
    p.Strokes->SetDefaultStyle(dashed);
    vtkPolyData* out = p.Run();
    double b[6];
    out->GetBounds(b);
    const double length = b[1] - b[0]; // the horizontal line, in pixels
    CHECK(out->GetNumberOfLines() > 0);
    CHECK(out->GetNumberOfLines() <= static_cast<vtkIdType>(length / 0.5) + 2);
  }
  return test::Result("TestLineStyles");
}
