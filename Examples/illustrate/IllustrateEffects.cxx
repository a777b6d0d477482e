// SPDX-License-Identifier: BSD-3-Clause
#include "IllustrateEffects.h"

#include "vtkBoxEffect.h"
#include "vtkCamera.h"
#include "vtkCameraEffect.h"
#include "vtkColorTransferFunction.h"
#include "vtkCylinder.h"
#include "vtkDepthCueEffect.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkImplicitBoolean.h"
#include "vtkImplicitFunctionEffect.h"
#include "vtkLight.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkLitVolumeEffect.h"
#include "vtkBox.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneSweepEffect.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"
#include "vtkSphereEffect.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

namespace illustrate
{
namespace
{
using json = nlohmann::json;

// A failure at a key path.
struct Failure : std::runtime_error
{
  Failure(const std::string& path, const std::string& what)
    : std::runtime_error(path + ": " + what)
  {
  }
};

void Keys(const json& j, const std::string& path, const std::set<std::string>& allowed)
{
  if (!j.is_object())
  {
    throw Failure(path, "must be an object");
  }
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    if (!allowed.count(it.key()))
    {
      throw Failure(path + "." + it.key(), "unknown key");
    }
  }
}

double Number(const json& j, const std::string& path, double lo = -HUGE_VAL, double hi = HUGE_VAL,
  bool openLow = false)
{
  if (!j.is_number())
  {
    throw Failure(path, "must be a number");
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi || (openLow && v == lo))
  {
    std::string range = openLow ? "greater than " + std::to_string(lo) : "at least " + std::to_string(lo);
    if (hi < HUGE_VAL)
    {
      range += " and at most " + std::to_string(hi);
    }
    throw Failure(path, "out of range (must be " + (lo > -HUGE_VAL ? range : "finite") + ")");
  }
  return v;
}

void Vector(const json& j, const std::string& path, double* out, size_t n)
{
  if (!j.is_array() || j.size() != n)
  {
    throw Failure(path, "must be an array of " + std::to_string(n) + " numbers");
  }
  for (size_t i = 0; i < n; ++i)
  {
    out[i] = Number(j[i], path + "[" + std::to_string(i) + "]");
  }
}

std::string String(const json& j, const std::string& path)
{
  if (!j.is_string())
  {
    throw Failure(path, "must be a string");
  }
  return j.get<std::string>();
}

bool Bool(const json& j, const std::string& path)
{
  if (!j.is_boolean())
  {
    throw Failure(path, "must be true or false");
  }
  return j.get<bool>();
}

vtkSmartPointer<vtkPiecewiseFunction> TransferFunction(const json& j, const std::string& path)
{
  if (!j.is_array() || j.empty())
  {
    throw Failure(path, "must be a non-empty array of [t, value] pairs");
  }
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  f->AllowDuplicateScalarsOff();
  double last = -HUGE_VAL;
  for (size_t i = 0; i < j.size(); ++i)
  {
    const std::string p = path + "[" + std::to_string(i) + "]";
    double tv[2];
    Vector(j[i], p, tv, 2);
    if (tv[0] < 0 || tv[0] > 1)
    {
      throw Failure(p + "[0]", "t must lie in [0, 1]");
    }
    if (tv[0] <= last)
    {
      throw Failure(p + "[0]", "t must increase from pair to pair");
    }
    last = tv[0];
    f->AddPoint(tv[0], tv[1]);
  }
  return f;
}

vtkSmartPointer<vtkImplicitFunction> Implicit(const json& j, const std::string& path)
{
  if (!j.is_object() || !j.contains("type"))
  {
    throw Failure(path, "must be an object with a \"type\"");
  }
  const std::string type = String(j["type"], path + ".type");
  if (type == "plane")
  {
    Keys(j, path, { "type", "origin", "normal" });
    auto f = vtkSmartPointer<vtkPlane>::New();
    double o[3] = { 0, 0, 0 }, n[3] = { 0, 0, 1 };
    if (j.contains("origin"))
    {
      Vector(j["origin"], path + ".origin", o, 3);
    }
    if (j.contains("normal"))
    {
      Vector(j["normal"], path + ".normal", n, 3);
    }
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(l > 0))
    {
      throw Failure(path + ".normal", "must not be zero");
    }
    f->SetOrigin(o);
    f->SetNormal(n[0] / l, n[1] / l, n[2] / l);
    return f;
  }
  if (type == "sphere")
  {
    Keys(j, path, { "type", "center", "radius" });
    auto f = vtkSmartPointer<vtkSphere>::New();
    double c[3] = { 0, 0, 0 };
    if (j.contains("center"))
    {
      Vector(j["center"], path + ".center", c, 3);
    }
    f->SetCenter(c);
    f->SetRadius(j.contains("radius") ? Number(j["radius"], path + ".radius", 0, HUGE_VAL, true) : 1.0);
    return f;
  }
  if (type == "cylinder")
  {
    Keys(j, path, { "type", "center", "axis", "radius" });
    auto f = vtkSmartPointer<vtkCylinder>::New();
    double c[3] = { 0, 0, 0 }, a[3] = { 0, 1, 0 };
    if (j.contains("center"))
    {
      Vector(j["center"], path + ".center", c, 3);
    }
    if (j.contains("axis"))
    {
      Vector(j["axis"], path + ".axis", a, 3);
    }
    f->SetCenter(c);
    f->SetAxis(a);
    f->SetRadius(j.contains("radius") ? Number(j["radius"], path + ".radius", 0, HUGE_VAL, true) : 1.0);
    return f;
  }
  if (type == "box")
  {
    Keys(j, path, { "type", "bounds" });
    auto f = vtkSmartPointer<vtkBox>::New();
    double b[6];
    if (!j.contains("bounds"))
    {
      throw Failure(path + ".bounds", "missing");
    }
    Vector(j["bounds"], path + ".bounds", b, 6);
    f->SetBounds(b);
    return f;
  }
  if (type == "union" || type == "intersection" || type == "difference")
  {
    Keys(j, path, { "type", "functions" });
    if (!j.contains("functions") || !j["functions"].is_array() || j["functions"].empty())
    {
      throw Failure(path + ".functions", "must be a non-empty array of functions");
    }
    auto f = vtkSmartPointer<vtkImplicitBoolean>::New();
    f->SetOperationType(type == "union" ? vtkImplicitBoolean::VTK_UNION : (type == "intersection" ? vtkImplicitBoolean::VTK_INTERSECTION : vtkImplicitBoolean::VTK_DIFFERENCE));
    for (size_t i = 0; i < j["functions"].size(); ++i)
    {
      f->AddFunction(Implicit(j["functions"][i], path + ".functions[" + std::to_string(i) + "]"));
    }
    return f;
  }
  throw Failure(path + ".type", "unknown function type '" + type +
      "' (use plane, sphere, cylinder, box, union, intersection, difference)");
}

// A style: a library name, or an object whose "base" names the library style to start
// from and whose other keys set its parameters.
vtkSmartPointer<vtkLineStyle> Style(const json& j, const std::string& path)
{
  if (j.is_string())
  {
    auto s = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle(j.get<std::string>().c_str()));
    if (!s)
    {
      throw Failure(path, "unknown style '" + j.get<std::string>() + "' (use " + vtkLineStyle::GetNamedStyles() + ")");
    }
    return s;
  }
  Keys(j, path, { "base", "morph", "interpolation", "mapping", "period", "amplitude", "control_vertices",
    "strokes", "stroke_spacing", "stroke_phase", "tool_angle", "calligraphy", "line_end", "taper_length",
    "overshoot", "dash", "width", "color", "randomness" });
  vtkSmartPointer<vtkLineStyle> s;
  if (j.contains("morph"))
  {
    // {"from": STYLE, "to": STYLE, "weight": w}: paper 001's style morphing.
    const json& m = j["morph"];
    const std::string mp = path + ".morph";
    Keys(m, mp, { "from", "to", "weight" });
    if (!m.contains("from") || !m.contains("to") || !m.contains("weight"))
    {
      throw Failure(mp, "needs \"from\", \"to\" and \"weight\"");
    }
    auto from = Style(m["from"], mp + ".from");
    auto to = Style(m["to"], mp + ".to");
    const double w = Number(m["weight"], mp + ".weight", 0, 1);
    s = vtk::TakeSmartPointer(vtkLineStyle::Morph(from, to, w));
    if (!s)
    {
      throw Failure(mp, vtkLineStyle::GetLastMorphError());
    }
    if (j.contains("base"))
    {
      throw Failure(path + ".base", "a style is either a morph or built on a base, not both");
    }
  }
  else if (j.contains("base"))
  {
    s = Style(j["base"], path + ".base");
  }
  else
  {
    s = vtkSmartPointer<vtkLineStyle>::New();
  }
  auto choice = [&](const char* key, std::initializer_list<const char*> names) {
    const std::string v = String(j[key], path + "." + key);
    int i = 0;
    std::string all;
    for (const char* n : names)
    {
      if (v == n)
      {
        return i;
      }
      all += (i ? ", " : "") + std::string(n);
      ++i;
    }
    throw Failure(path + "." + key, "unknown value '" + v + "' (use " + all + ")");
  };
  if (j.contains("interpolation"))
  {
    s->SetInterpolation(choice("interpolation", { "polyline", "bspline", "chordal_spline" }));
  }
  if (j.contains("mapping"))
  {
    s->SetMapping(choice("mapping", { "stretch", "repeat" }));
  }
  if (j.contains("line_end"))
  {
    s->SetLineEnd(choice("line_end", { "butt", "round", "tapered", "overshoot" }));
  }
  if (j.contains("period"))
  {
    s->SetPeriod(Number(j["period"], path + ".period", 0, HUGE_VAL, true));
  }
  if (j.contains("amplitude"))
  {
    s->SetAmplitude(Number(j["amplitude"], path + ".amplitude"));
  }
  if (j.contains("control_vertices"))
  {
    const json& cv = j["control_vertices"];
    if (!cv.is_array())
    {
      throw Failure(path + ".control_vertices", "must be an array of [s, v] pairs");
    }
    s->RemoveAllControlVertices();
    for (size_t i = 0; i < cv.size(); ++i)
    {
      const std::string p = path + ".control_vertices[" + std::to_string(i) + "]";
      double sv[2];
      Vector(cv[i], p, sv, 2);
      if (sv[0] < 0 || sv[0] > 1)
      {
        throw Failure(p + "[0]", "s must lie in [0, 1]");
      }
      s->AddControlVertex(sv[0], sv[1]);
    }
  }
  if (j.contains("strokes"))
  {
    s->SetNumberOfStrokes(static_cast<int>(Number(j["strokes"], path + ".strokes", 1, 16)));
  }
  if (j.contains("stroke_spacing"))
  {
    s->SetStrokeSpacing(Number(j["stroke_spacing"], path + ".stroke_spacing", 0, 1000));
  }
  if (j.contains("stroke_phase"))
  {
    s->SetStrokePhase(Number(j["stroke_phase"], path + ".stroke_phase"));
  }
  if (j.contains("tool_angle"))
  {
    s->SetToolAngle(Number(j["tool_angle"], path + ".tool_angle"));
  }
  if (j.contains("calligraphy"))
  {
    s->SetCalligraphy(Number(j["calligraphy"], path + ".calligraphy", 0, 1));
  }
  if (j.contains("taper_length"))
  {
    s->SetTaperLength(Number(j["taper_length"], path + ".taper_length", 0));
  }
  if (j.contains("overshoot"))
  {
    s->SetOvershoot(Number(j["overshoot"], path + ".overshoot", 0));
  }
  if (j.contains("dash"))
  {
    double d[2];
    Vector(j["dash"], path + ".dash", d, 2);
    if (d[0] < 0 || d[1] < 0)
    {
      throw Failure(path + ".dash", "lengths must not be negative");
    }
    s->SetDash(d);
  }
  if (j.contains("width"))
  {
    s->SetWidth(Number(j["width"], path + ".width", 0, 1000));
  }
  if (j.contains("color"))
  {
    double c[3];
    Vector(j["color"], path + ".color", c, 3);
    for (int k = 0; k < 3; ++k)
    {
      if (c[k] < 0 || c[k] > 1)
      {
        throw Failure(path + ".color[" + std::to_string(k) + "]", "colour components lie in [0, 1]");
      }
    }
    s->SetColor(c);
  }
  if (j.contains("randomness"))
  {
    s->SetRandomness(Number(j["randomness"], path + ".randomness", 0));
  }
  return s;
}

vtkSmartPointer<vtkIllustrativeEffect> Effect(const json& j, const std::string& path, vtkCamera* viewCamera)
{
  if (!j.is_object())
  {
    throw Failure(path, "must be an object");
  }
  if (!j.contains("type"))
  {
    throw Failure(path + ".type", "missing");
  }
  const std::string type = String(j["type"], path + ".type");
  static const std::set<std::string> common = { "type", "name", "attribute", "weight", "fP", "scope" };
  auto allowed = [&](std::set<std::string> own) {
    own.insert(common.begin(), common.end());
    Keys(j, path, own);
  };
  vtkSmartPointer<vtkIllustrativeEffect> effect;
  if (type == "group")
  {
    allowed({ "blend", "children" });
    auto g = vtkSmartPointer<vtkIllustrativeEffectGroup>::New();
    if (j.contains("blend"))
    {
      const std::string blend = String(j["blend"], path + ".blend");
      int found = -1;
      for (int b = vtkIllustrativeEffectGroup::MAX; b <= vtkIllustrativeEffectGroup::REPLACE; ++b)
      {
        if (blend == vtkIllustrativeEffectGroup::GetBlendFunctionName(b))
        {
          found = b;
        }
      }
      if (found < 0)
      {
        throw Failure(path + ".blend",
          "unknown blend function '" + blend + "' (use max, min, sum, multiply, average, weighted_average, replace)");
      }
      g->SetBlendFunction(found);
    }
    if (!j.contains("children") || !j["children"].is_array())
    {
      throw Failure(path + ".children", "must be an array of effects");
    }
    for (size_t i = 0; i < j["children"].size(); ++i)
    {
      g->AddEffect(Effect(j["children"][i], path + ".children[" + std::to_string(i) + "]", viewCamera));
    }
    effect = g;
  }
  else if (type == "plane_sweep")
  {
    allowed({ "origin", "direction", "segment" });
    auto e = vtkSmartPointer<vtkPlaneSweepEffect>::New();
    double v[3];
    if (j.contains("origin"))
    {
      Vector(j["origin"], path + ".origin", v, 3);
      e->SetOrigin(v);
    }
    if (j.contains("direction"))
    {
      Vector(j["direction"], path + ".direction", v, 3);
      if (v[0] == 0 && v[1] == 0 && v[2] == 0)
      {
        throw Failure(path + ".direction", "must not be zero");
      }
      e->SetDirection(v);
    }
    if (j.contains("segment"))
    {
      double s[2];
      Vector(j["segment"], path + ".segment", s, 2);
      e->SetSegment(s[0], s[1]);
    }
    effect = e;
  }
  else if (type == "sphere")
  {
    allowed({ "center", "radius" });
    auto e = vtkSmartPointer<vtkSphereEffect>::New();
    double c[3];
    if (j.contains("center"))
    {
      Vector(j["center"], path + ".center", c, 3);
      e->SetCenter(c);
    }
    if (!j.contains("radius"))
    {
      throw Failure(path + ".radius", "missing");
    }
    e->SetRadius(Number(j["radius"], path + ".radius", 0, HUGE_VAL, true));
    effect = e;
  }
  else if (type == "box")
  {
    allowed({ "bounds", "mode", "distance_scale" });
    auto e = vtkSmartPointer<vtkBoxEffect>::New();
    double b[6];
    if (!j.contains("bounds"))
    {
      throw Failure(path + ".bounds", "missing");
    }
    Vector(j["bounds"], path + ".bounds", b, 6);
    for (int k = 0; k < 3; ++k)
    {
      if (!(b[2 * k + 1] > b[2 * k]))
      {
        throw Failure(path + ".bounds", "must be [xmin, xmax, ymin, ymax, zmin, zmax] with min < max");
      }
    }
    e->SetBounds(b);
    if (j.contains("mode"))
    {
      const std::string mode = String(j["mode"], path + ".mode");
      if (mode != "ray" && mode != "surface_distance")
      {
        throw Failure(path + ".mode", "must be \"ray\" or \"surface_distance\"");
      }
      e->SetMode(mode == "ray" ? vtkBoxEffect::RAY : vtkBoxEffect::SURFACE_DISTANCE);
    }
    if (j.contains("distance_scale"))
    {
      e->SetDistanceScale(Number(j["distance_scale"], path + ".distance_scale", 0, HUGE_VAL, true));
    }
    effect = e;
  }
  else if (type == "implicit")
  {
    allowed({ "function", "offset", "distance_scale" });
    auto e = vtkSmartPointer<vtkImplicitFunctionEffect>::New();
    if (!j.contains("function"))
    {
      throw Failure(path + ".function", "missing");
    }
    e->SetFunction(Implicit(j["function"], path + ".function"));
    if (j.contains("offset"))
    {
      e->SetOffset(Number(j["offset"], path + ".offset"));
    }
    if (j.contains("distance_scale"))
    {
      const double s = Number(j["distance_scale"], path + ".distance_scale");
      if (s == 0)
      {
        throw Failure(path + ".distance_scale", "must not be zero");
      }
      e->SetDistanceScale(s);
    }
    effect = e;
  }
  else if (type == "camera")
  {
    allowed({ "position", "focal_point", "view_up", "view_angle", "parallel", "parallel_scale", "aspect",
      "outside", "use_clipping_range" });
    auto e = vtkSmartPointer<vtkCameraEffect>::New();
    vtkNew<vtkCamera> cam;
    double v[3];
    if (!j.contains("position") || !j.contains("focal_point"))
    {
      throw Failure(path + (j.contains("position") ? ".focal_point" : ".position"), "missing");
    }
    Vector(j["position"], path + ".position", v, 3);
    cam->SetPosition(v);
    Vector(j["focal_point"], path + ".focal_point", v, 3);
    cam->SetFocalPoint(v);
    if (j.contains("view_up"))
    {
      Vector(j["view_up"], path + ".view_up", v, 3);
      cam->SetViewUp(v);
    }
    if (j.contains("view_angle"))
    {
      cam->SetViewAngle(Number(j["view_angle"], path + ".view_angle", 0, 180, true));
    }
    if (j.contains("parallel"))
    {
      cam->SetParallelProjection(Bool(j["parallel"], path + ".parallel"));
    }
    if (j.contains("parallel_scale"))
    {
      cam->SetParallelScale(Number(j["parallel_scale"], path + ".parallel_scale", 0, HUGE_VAL, true));
    }
    if (j.contains("aspect"))
    {
      e->SetAspect(Number(j["aspect"], path + ".aspect", 0, HUGE_VAL, true));
    }
    if (j.contains("outside"))
    {
      e->SetOutsideValue(Number(j["outside"], path + ".outside", 0, 1));
    }
    if (j.contains("use_clipping_range"))
    {
      e->SetUseClippingRange(Bool(j["use_clipping_range"], path + ".use_clipping_range"));
    }
    e->SetEffectCamera(cam);
    effect = e;
  }
  else if (type == "lit_volume")
  {
    allowed({ "light", "mode" });
    auto e = vtkSmartPointer<vtkLitVolumeEffect>::New();
    if (!j.contains("light"))
    {
      throw Failure(path + ".light", "missing");
    }
    const json& l = j["light"];
    const std::string lp = path + ".light";
    Keys(l, lp, { "position", "focal_point", "positional", "cone_angle" });
    vtkNew<vtkLight> light;
    double v[3] = { 0, 0, 0 };
    if (!l.contains("position"))
    {
      throw Failure(lp + ".position", "missing");
    }
    Vector(l["position"], lp + ".position", v, 3);
    light->SetPosition(v);
    v[0] = v[1] = v[2] = 0;
    if (l.contains("focal_point"))
    {
      Vector(l["focal_point"], lp + ".focal_point", v, 3);
    }
    light->SetFocalPoint(v);
    light->SetPositional(l.contains("positional") ? Bool(l["positional"], lp + ".positional") : false);
    if (l.contains("cone_angle"))
    {
      light->SetConeAngle(Number(l["cone_angle"], lp + ".cone_angle", 0, 180, true));
    }
    e->SetLight(light);
    if (j.contains("mode"))
    {
      const std::string mode = String(j["mode"], path + ".mode");
      if (mode != "lambert" && mode != "angle")
      {
        throw Failure(path + ".mode", "must be \"lambert\" or \"angle\"");
      }
      e->SetMode(mode == "lambert" ? vtkLitVolumeEffect::LAMBERT : vtkLitVolumeEffect::ANGLE);
    }
    effect = e;
  }
  else if (type == "depth_cue")
  {
    allowed({ "range" });
    auto e = vtkSmartPointer<vtkDepthCueEffect>::New();
    (void)viewCamera; // the effect filter gives the view
    if (j.contains("range"))
    {
      double r[2];
      Vector(j["range"], path + ".range", r, 2);
      e->SetRange(r[0], r[1]);
    }
    effect = e;
  }
  else
  {
    throw Failure(path + ".type", "unknown effect type '" + type +
        "' (use group, plane_sweep, sphere, box, implicit, camera, lit_volume, depth_cue)");
  }

  if (j.contains("name"))
  {
    effect->SetName(String(j["name"], path + ".name").c_str());
  }
  else
  {
    effect->SetName(path.c_str());
  }
  if (j.contains("attribute"))
  {
    // One attribute, or several driven by the same influence.
    const json& a = j["attribute"];
    std::vector<std::string> names;
    if (a.is_array())
    {
      for (size_t i = 0; i < a.size(); ++i)
      {
        names.push_back(String(a[i], path + ".attribute[" + std::to_string(i) + "]"));
      }
    }
    else
    {
      names.push_back(String(a, path + ".attribute"));
    }
    if (names.empty())
    {
      throw Failure(path + ".attribute", "must name at least one attribute");
    }
    effect->SetAttribute(nullptr);
    for (const std::string& n : names)
    {
      if (n.empty())
      {
        throw Failure(path + ".attribute", "must not be empty");
      }
      effect->AddAttribute(n.c_str());
    }
  }
  if (j.contains("weight"))
  {
    effect->SetWeight(Number(j["weight"], path + ".weight", 0));
  }
  if (j.contains("fP"))
  {
    effect->SetTransferFunction(TransferFunction(j["fP"], path + ".fP"));
  }
  if (j.contains("scope"))
  {
    const json& s = j["scope"];
    if (!s.is_array())
    {
      throw Failure(path + ".scope", "must be an array of object names or ids");
    }
    for (size_t i = 0; i < s.size(); ++i)
    {
      const std::string p = path + ".scope[" + std::to_string(i) + "]";
      if (s[i].is_string())
      {
        effect->AddScopeObject(s[i].get<std::string>().c_str());
      }
      else if (s[i].is_number_integer() && s[i].get<long long>() >= 0)
      {
        effect->AddScopeObjectId(static_cast<int>(s[i].get<long long>()));
      }
      else
      {
        throw Failure(p, "must be an object name or a non-negative id");
      }
    }
  }
  return effect;
}
}

//------------------------------------------------------------------------------
bool ReadJsonFile(const std::string& path, json& j, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open the file";
    return false;
  }
  try
  {
    in >> j;
  }
  catch (const std::exception& e)
  {
    error = std::string("malformed JSON: ") + e.what();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// The "attributes" and "effects" sections.
void ApplyEffects(const json& j, vtkCamera* viewCamera, vtkIllustrativeEffectFilter* filter)
{
  {
    Keys(j, "(top level)", { "version", "attributes", "effects", "styles", "objects" });
    if (j.contains("version") && Number(j["version"], "version") != 1)
    {
      throw Failure("version", "unsupported version (this program reads version 1)");
    }
    if (j.contains("attributes"))
    {
      const json& a = j["attributes"];
      if (!a.is_object())
      {
        throw Failure("attributes", "must be an object");
      }
      for (auto it = a.begin(); it != a.end(); ++it)
      {
        const std::string p = "attributes." + it.key();
        if (it.key() == "Color")
        {
          Keys(it.value(), p, { "colors" });
          if (!it.value().contains("colors") || !it.value()["colors"].is_array() || it.value()["colors"].empty())
          {
            throw Failure(p + ".colors", "must be a non-empty array of [t, [r, g, b]]");
          }
          auto ctf = vtkSmartPointer<vtkColorTransferFunction>::New();
          const json& c = it.value()["colors"];
          for (size_t i = 0; i < c.size(); ++i)
          {
            const std::string q = p + ".colors[" + std::to_string(i) + "]";
            if (!c[i].is_array() || c[i].size() != 2)
            {
              throw Failure(q, "must be [t, [r, g, b]]");
            }
            const double t = Number(c[i][0], q + "[0]", 0, 1);
            double rgb[3];
            Vector(c[i][1], q + "[1]", rgb, 3);
            for (int k = 0; k < 3; ++k)
            {
              if (rgb[k] < 0 || rgb[k] > 1)
              {
                throw Failure(q + "[1][" + std::to_string(k) + "]", "colour components lie in [0, 1]");
              }
            }
            ctf->AddRGBPoint(t, rgb[0], rgb[1], rgb[2]);
          }
          filter->SetColorTransferFunction(ctf);
          continue;
        }
        Keys(it.value(), p, { "base", "max" });
        const double base = it.value().contains("base") ? Number(it.value()["base"], p + ".base", 0)
                                                        : filter->GetAttributeBase(it.key().c_str());
        const double max = it.value().contains("max") ? Number(it.value()["max"], p + ".max", 0)
                                                      : filter->GetAttributeMaximum(it.key().c_str());
        if ((it.key() == "Saturation" || it.key() == "Opacity") && (base > 1 || max > 1))
        {
          throw Failure(p, "Saturation and Opacity lie in [0, 1]");
        }
        filter->SetAttributeRange(it.key().c_str(), base, max);
      }
    }
    if (j.contains("effects"))
    {
      filter->SetEffect(Effect(j["effects"], "effects", viewCamera));
    }
    else if (!j.contains("styles") && !j.contains("objects"))
    {
      throw Failure("effects", "missing");
    }
  }
}
//------------------------------------------------------------------------------
// The "styles" and "objects" sections; `found`: styles or per-object settings.
void ApplyStyles(const json& j, vtkLineStyleFilter* strokes, vtkIllustrationObjectHierarchy* hierarchy,
  bool& found)
{
  found = false;
  {
    if (j.contains("styles"))
    {
      found = true;
      const json& st = j["styles"];
      if (!st.is_object())
      {
        throw Failure("styles", "must be an object of object names to styles");
      }
      for (auto it = st.begin(); it != st.end(); ++it)
      {
        auto style = Style(it.value(), "styles." + it.key());
        if (it.key() == "default")
        {
          strokes->SetDefaultStyle(style);
        }
        else
        {
          strokes->SetObjectStyle(it.key().c_str(), style);
        }
      }
    }
    if (j.contains("objects"))
    {
      const json& ob = j["objects"];
      if (!ob.is_object())
      {
        throw Failure("objects", "must be an object of object names to settings");
      }
      for (auto it = ob.begin(); it != ob.end(); ++it)
      {
        const std::string p = "objects." + it.key();
        Keys(it.value(), p, { "parent", "width", "saturation", "randomness", "morph_to", "morph_weight" });
        const json& o = it.value();
        found |= o.contains("width") || o.contains("saturation") || o.contains("randomness") ||
          o.contains("morph_to");
        if (o.contains("morph_to"))
        {
          const double w = o.contains("morph_weight") ? Number(o["morph_weight"], p + ".morph_weight", 0, 1) : 0.0;
          strokes->SetObjectMorph(it.key().c_str(), Style(o["morph_to"], p + ".morph_to"), w);
        }
        else if (o.contains("morph_weight"))
        {
          throw Failure(p + ".morph_weight", "needs a \"morph_to\" style");
        }
        if (o.contains("parent"))
        {
          if (!hierarchy->SetParent(it.key().c_str(), String(o["parent"], p + ".parent").c_str()))
          {
            throw Failure(p + ".parent", "would make the hierarchy a cycle");
          }
        }
        if (o.contains("width"))
        {
          strokes->SetObjectWidth(it.key().c_str(), Number(o["width"], p + ".width", 0));
        }
        if (o.contains("saturation"))
        {
          strokes->SetObjectSaturation(it.key().c_str(), Number(o["saturation"], p + ".saturation", 0, 1));
        }
        if (o.contains("randomness"))
        {
          strokes->SetObjectRandomness(it.key().c_str(), Number(o["randomness"], p + ".randomness", 0));
        }
      }
    }
  }
}
}

//------------------------------------------------------------------------------
bool ReadSceneFile(const std::string& path, vtkCamera* viewCamera, vtkIllustrativeEffectFilter* effects,
  vtkLineStyleFilter* strokes, vtkIllustrationObjectHierarchy* hierarchy, bool& hasEffects,
  bool& hasStyles, std::string& error)
{
  json j;
  if (!ReadJsonFile(path, j, error))
  {
    return false;
  }
  try
  {
    ApplyStyles(j, strokes, hierarchy, hasStyles);
    ApplyEffects(j, viewCamera, effects);
    hasEffects = j.contains("effects") || j.contains("attributes");
  }
  catch (const Failure& f)
  {
    error = f.what();
    return false;
  }
  catch (const std::exception& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkLineStyle* MakeStyle(const std::string& nameOrFile, std::string& error)
{
  if (vtkLineStyle* named = vtkLineStyle::NewNamedStyle(nameOrFile.c_str()))
  {
    return named;
  }
  json j;
  std::string why;
  if (!ReadJsonFile(nameOrFile, j, why))
  {
    error = why == "cannot open the file"
      ? "'" + nameOrFile + "' is neither a style (" + std::string(vtkLineStyle::GetNamedStyles()) +
        ") nor a readable style file"
      : nameOrFile + ": " + why;
    return nullptr;
  }
  try
  {
    auto s = Style(j, "(style)");
    s->Register(nullptr);
    return s;
  }
  catch (const Failure& f)
  {
    error = nameOrFile + ": " + f.what();
  }
  return nullptr;
}
}
