// SPDX-License-Identifier: BSD-3-Clause
// Scene documents: every example file reads, writes and reads again to equal settings;
// what was read is what the file says; every error names the key path of the offending
// value and leaves the targets unchanged; nesting is bounded; camera and style
// documents; a drawing made from a document equals the one made from the document
// written back.
#include "IllustrationTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationMeshReader.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationSceneReader.h"
#include "vtkIllustrationSceneWriter.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkImplicitBoolean.h"
#include "vtkImplicitFunctionEffect.h"
#include "vtkKeyframeTrack.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSphere.h"
#include "vtkSphereEffect.h"
#include "vtkTransform.h"

#include <dirent.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace
{
// The stages a document configures.
struct Targets
{
  vtkNew<vtkIllustrativeEffectFilter> Effects;
  vtkNew<vtkLineStyleFilter> Styles;
  vtkNew<vtkIllustrationObjectHierarchy> Hierarchy;
  vtkNew<vtkIllustrationView> View;

  template <typename T>
  void Attach(T* io)
  {
    io->SetEffectFilter(this->Effects);
    io->SetStyleFilter(this->Styles);
    io->SetObjectHierarchy(this->Hierarchy);
    io->SetView(this->View);
  }
  int Read(const std::string& text, std::string* error = nullptr)
  {
    vtkNew<vtkIllustrationSceneReader> r;
    this->Attach(r.Get());
    r->ReadFromInputStringOn();
    r->SetInputString(text.c_str());
    const int ok = r->Read();
    if (error)
    {
      *error = r->GetLastError();
    }
    return ok;
  }
  std::string Write()
  {
    vtkNew<vtkIllustrationSceneWriter> w;
    this->Attach(w.Get());
    const char* text = w->GetDocument();
    CHECK(text != nullptr);
    return text ? text : "";
  }
};

std::string Slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> JsonFiles(const std::string& dir)
{
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string name = e->d_name;
      if (name.size() > 5 && name.substr(name.size() - 5) == ".json")
      {
        files.push_back(dir + "/" + name);
      }
    }
    closedir(d);
  }
  return files;
}

// The error of reading `text` into fresh targets (which must stay unchanged).
std::string ErrorOf(const std::string& text)
{
  Targets t;
  vtkNew<vtkSphereEffect> before;
  t.Effects->SetEffect(before);
  t.Styles->SetObjectWidth("kept", 0.5);
  std::string error;
  CHECK_EQ(t.Read(text, &error), 0);
  CHECK(t.Effects->GetEffect() == before.Get());
  CHECK_EQ(t.Styles->GetObjectWidth("kept"), 0.5);
  return error;
}

void ExpectError(const std::string& text, const std::string& path)
{
  const std::string error = ErrorOf(text);
  if (error.compare(0, path.size() + 1, path + ":") != 0)
  {
    std::cerr << "expected an error at '" << path << "', got '" << error << "'" << std::endl;
    ++test::Failures();
  }
}

std::string Nested(int levels)
{
  std::string doc = "{\"effects\": ";
  for (int i = 0; i < levels; ++i)
  {
    doc += "{\"type\": \"group\", \"children\": [";
  }
  doc += "{\"type\": \"sphere\", \"radius\": 1}";
  for (int i = 0; i < levels; ++i)
  {
    doc += "]}";
  }
  return doc + "}";
}
}

int TestSceneDocument(int, char*[])
{
  // ---- Every example document: read -> write -> read -> write gives the same text.
  const std::string src = ILLUSTRATION_SOURCE_DIR;
  std::vector<std::string> files = JsonFiles(src + "/Examples/Effects");
  for (const std::string& f : JsonFiles(src + "/Examples/Styles"))
  {
    files.push_back(f);
  }
  CHECK(files.size() >= 14);
  for (const std::string& file : files)
  {
    Targets a;
    std::string error;
    if (!a.Read(Slurp(file), &error))
    {
      std::cerr << file << ": " << error << std::endl;
      ++test::Failures();
      continue;
    }
    const std::string once = a.Write();
    Targets b;
    CHECK(b.Read(once, &error) == 1);
    const std::string twice = b.Write();
    if (once != twice)
    {
      std::cerr << file << ": written back, the document reads differently" << std::endl;
      ++test::Failures();
    }
  }

  // ---- What is read is what the file says.
  {
    Targets t;
    CHECK(t.Read(Slurp(src + "/Examples/Effects/foot_joints.json")) == 1);
    auto* root = vtkIllustrativeEffectGroup::SafeDownCast(t.Effects->GetEffect());
    CHECK(root != nullptr);
    CHECK(root && root->GetNumberOfEffects() > 5);
    CHECK(t.Effects->GetNumberOfAttributeRanges() >= 1);
  }
  {
    Targets t;
    const std::string doc = R"({"version": 1,
      "view": {"image_size": [640, 480], "dpi": 150},
      "camera": {"position": [0, 0, 10], "focal_point": [0, 0, 0], "view_angle": 20},
      "strokes": {"hidden": "faint", "line_width": 2.5},
      "attributes": {"Width": {"base": 0.5, "max": 4}},
      "effects": {"type": "sphere", "name": "ball", "center": [1, 2, 3], "radius": 2,
                  "attribute": ["Width", "Saturation"], "fP": [[0, 1], [1, 0]], "scope": ["arm", 3]},
      "styles": {"default": "sketchy", "arm": {"base": "clean", "width": 3}},
      "objects": {"arm": {"parent": "body", "width": 0.5, "saturation": 0.25,
                          "transform": [1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
                  "leg": {"morph_to": "sketchy", "morph_weight": 0.75, "color": [0.5, 0, 1]}}})";
    std::string error;
    CHECK(t.Read(doc, &error) == 1);
    CHECK_EQ(error, std::string());
    CHECK_EQ(t.View->GetImageSize()[0], 640);
    CHECK_EQ(t.View->GetDPI(), 150.0);
    CHECK_EQ(t.View->GetCamera()->GetViewAngle(), 20.0);
    CHECK_EQ(t.Styles->GetHiddenLineMode(), static_cast<int>(vtkLineStyleFilter::HIDDEN_FAINT));
    CHECK_EQ(t.Styles->GetLineWidth(), 2.5);
    CHECK_EQ(t.Effects->GetAttributeMaximum("Width"), 4.0);
    auto* ball = vtkSphereEffect::SafeDownCast(t.Effects->GetEffect());
    CHECK(ball != nullptr);
    if (ball)
    {
      CHECK_EQ(std::string(ball->GetName()), std::string("ball"));
      CHECK_EQ(ball->GetRadius(), 2.0);
      CHECK_EQ(ball->GetCenter()[2], 3.0);
      CHECK_EQ(ball->GetNumberOfAttributes(), 2);
      CHECK_EQ(ball->GetNumberOfScopeNames(), 1);
      CHECK_EQ(ball->GetScopeId(0), 3);
    }
    CHECK(t.Styles->GetDefaultStyle() != nullptr);
    CHECK(t.Styles->GetObjectStyle("arm") && t.Styles->GetObjectStyle("arm")->GetWidth() == 3.0);
    CHECK_EQ(t.Styles->GetObjectWidth("arm"), 0.5);
    CHECK_EQ(t.Styles->GetObjectSaturation("arm"), 0.25);
    CHECK_EQ(t.Styles->GetObjectMorphWeight("leg"), 0.75);
    CHECK(t.Styles->GetObjectMorphTarget("leg") != nullptr);
    double rgb[3];
    CHECK(t.Styles->GetObjectColor("leg", rgb) && rgb[0] == 0.5 && rgb[1] == 0 && rgb[2] == 1);
    CHECK(!t.Styles->GetObjectColor("arm", rgb));
    CHECK_EQ(std::string(t.Hierarchy->GetParent("arm")), std::string("body"));
    double m[16];
    CHECK(t.Hierarchy->GetTransform("arm", m));
    CHECK_EQ(m[3], 2.0);
    // Round trip of everything above.
    const std::string once = t.Write();
    Targets u;
    CHECK(u.Read(once, &error) == 1);
    CHECK_EQ(u.Write(), once);
  }

  // ---- Errors name the key path, and change nothing.
  const std::string sphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1})";
  auto group = [&](const std::string& child)
  { return R"({"version": 1, "effects": {"type": "group", "children": [)" + child + "]}}"; };
  ExpectError(group(R"({"type": "sphere", "radius": -1})"), "effects.children[0].radius");
  ExpectError(group(R"({"type": "sphere"})"), "effects.children[0].radius");
  ExpectError(
    group(R"({"type": "sphere", "radius": 1, "colour": 1})"), "effects.children[0].colour");
  ExpectError(
    group(R"({"type": "sphere", "radius": 1, "center": "middle"})"), "effects.children[0].center");
  ExpectError(group(R"({"type": "fog"})"), "effects.children[0].type");
  ExpectError(
    R"({"effects": {"type": "group", "blend": "mean", "children": []}})", "effects.blend");
  ExpectError(group(R"({"type": "sphere", "radius": 1, "fP": [[0.5, 1], [0.2, 0]]})"),
    "effects.children[0].fP[1][0]");
  ExpectError(
    group(R"({"type": "plane_sweep", "direction": [0, 0, 0]})"), "effects.children[0].direction");
  ExpectError(
    group(R"({"type": "box", "bounds": [0, 1, 2, 1, 0, 1]})"), "effects.children[0].bounds");
  ExpectError(
    group(R"({"type": "camera", "position": [0, 0, 1]})"), "effects.children[0].focal_point");
  ExpectError(
    group(
      R"({"type": "camera", "position": [0, 0, 1], "focal_point": [0, 0, 0], "view_angle": 200})"),
    "effects.children[0].view_angle");
  ExpectError(group(R"({"type": "lit_volume", "light": {"position": [0, 0, 1], "cone_angle": 0}})"),
    "effects.children[0].light.cone_angle");
  ExpectError(group(R"({"type": "lit_volume", "light": {"position": [0, 0, 1], "colour": 1}})"),
    "effects.children[0].light.colour");
  ExpectError(group(R"({"type": "implicit", "function": {"type": "sphere", "radius": 0}})"),
    "effects.children[0].function.radius");
  ExpectError(
    group(
      R"({"type": "implicit", "function": {"type": "union", "functions": [{"type": "torus"}]}})"),
    "effects.children[0].function.functions[0].type");
  ExpectError(R"({"version": 2, "effects": )" + sphere + "}", "version");
  ExpectError(R"({"attributes": {"Saturation": {"base": 0, "max": 3}}, "effects": )" + sphere + "}",
    "attributes.Saturation");
  ExpectError(R"({"attributes": {"Color": {"colors": [[0, [0, 0, 2]]]}}})",
    "attributes.Color.colors[0][1][2]");
  ExpectError(R"({"styles": {"arm": {"base": "sketchy", "interpolation": "wobbly"}}})",
    "styles.arm.interpolation");
  ExpectError(R"({"styles": {"arm": {"strokes": 2.5}}})", "styles.arm.strokes");
  ExpectError(R"({"styles": {"arm": "fuzzy"}})", "styles.arm");
  ExpectError(
    R"({"styles": {"arm": {"morph": {"from": "clean", "to": "sketchy", "weight": 0.5}}}})",
    "styles.arm.morph");
  ExpectError(R"({"objects": {"a": {"parent": "b"}, "b": {"parent": "a"}}})", "objects.b.parent");
  ExpectError(R"({"objects": {"a": {"morph_weight": 0.5}}})", "objects.a.morph_weight");
  ExpectError(R"({"objects": {"a": {"width": -1}}})", "objects.a.width");
  ExpectError(R"({"objects": {"a": {"color": [0, 2, 0]}}})", "objects.a.color");
  ExpectError(R"({"objects": {"a": {"color": [0, 0]}}})", "objects.a.color");
  ExpectError(
    R"({"objects": {"a": {"transform": [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}})",
    "objects.a.transform");
  ExpectError(R"({"camera": {"position": [1, 1, 1], "focal_point": [1, 1, 1]}})", "camera");
  ExpectError(R"({"view": {"image_size": [0, 10]}})", "view.image_size");
  ExpectError(R"({"strokes": {"hidden": "dotted"}})", "strokes.hidden");
  ExpectError(R"({"effect": {}})", "(top level).effect");
  CHECK(ErrorOf(R"({"effects": [)").find("malformed JSON") == 0);
  CHECK(ErrorOf(R"({"effects": )" + sphere + R"(} {"second": 1})").find("malformed JSON") == 0);
  // Nesting is bounded: 256 levels read, 300 are refused with a reason, not a crash.
  {
    Targets t;
    CHECK(t.Read(Nested(255)) == 1);
    CHECK(ErrorOf(Nested(300)).find("nested deeper than 256") != std::string::npos);
  }

  // ---- A section replaces what it describes and nothing else.
  {
    Targets t;
    vtkNew<vtkSphereEffect> lens;
    t.Effects->SetEffect(lens);
    t.Effects->SetAttributeRange("Width", 0.5, 4);
    vtkNew<vtkLineStyle> mine;
    t.Styles->SetDefaultStyle(mine);
    t.Styles->SetObjectStyle("arm", mine);
    t.Styles->SetObjectWidth("arm", 0.25);
    t.Styles->SetLineWidth(3.5);
    t.Hierarchy->SetParent("arm", "body");
    t.View->SetImageSize(640, 480);
    t.View->GetCamera()->SetViewAngle(20);
    // A camera alone: position and focal point change, the view angle stays.
    CHECK(t.Read(R"({"camera": {"position": [0, 0, 9], "focal_point": [0, 0, 0]}})") == 1);
    CHECK(t.Effects->GetEffect() == lens.Get());
    CHECK_EQ(t.Effects->GetAttributeMaximum("Width"), 4.0);
    CHECK(t.Styles->GetDefaultStyle() == mine.Get());
    CHECK(t.Styles->GetObjectStyle("arm") == mine.Get());
    CHECK_EQ(t.Styles->GetObjectWidth("arm"), 0.25);
    CHECK_EQ(t.Styles->GetLineWidth(), 3.5);
    CHECK(t.Hierarchy->GetParent("arm") != nullptr);
    CHECK_EQ(t.View->GetImageSize()[0], 640);
    CHECK_EQ(t.View->GetCamera()->GetViewAngle(), 20.0);
    CHECK_EQ(t.View->GetCamera()->GetPosition()[2], 9.0);
    // Strokes: the keys given; view: the keys given.
    CHECK(t.Read(R"({"strokes": {"hidden": "faint"}, "view": {"dpi": 300}})") == 1);
    CHECK_EQ(t.Styles->GetHiddenLineMode(), static_cast<int>(vtkLineStyleFilter::HIDDEN_FAINT));
    CHECK_EQ(t.Styles->GetLineWidth(), 3.5);
    CHECK_EQ(t.View->GetDPI(), 300.0);
    CHECK_EQ(t.View->GetImageSize()[0], 640);
    // Styles replace the styles, not the per-object settings or the hierarchy.
    CHECK(t.Read(R"({"styles": {"default": "sketchy"}})") == 1);
    CHECK(t.Styles->GetDefaultStyle() != mine.Get());
    CHECK(t.Styles->GetObjectStyle("arm") == nullptr);
    CHECK_EQ(t.Styles->GetObjectWidth("arm"), 0.25);
    CHECK(t.Hierarchy->GetParent("arm") != nullptr);
    CHECK(t.Effects->GetEffect() == lens.Get());
    // Objects replace the per-object settings and the hierarchy, not the styles.
    t.Styles->SetObjectStyle("leg", mine);
    CHECK(t.Read(R"({"objects": {"leg": {"saturation": 0.5}}})") == 1);
    CHECK(t.Styles->GetObjectStyle("leg") == mine.Get());
    CHECK_EQ(t.Styles->GetObjectSaturation("leg"), 0.5);
    CHECK_EQ(t.Styles->GetObjectWidth("arm"), -1.0);
    CHECK(t.Hierarchy->GetParent("arm") == nullptr);
    // Attributes alone keep the effect hierarchy.
    CHECK(t.Read(R"({"attributes": {"Saturation": {"base": 0.2, "max": 1}}})") == 1);
    CHECK(t.Effects->GetEffect() == lens.Get());
    CHECK_EQ(t.Effects->GetNumberOfAttributeRanges(), 1);
    // "default": null: no default style, and none is made up.
    CHECK(t.Read(R"({"styles": {"default": null, "arm": "sketchy"}})") == 1);
    CHECK(t.Styles->GetDefaultStyle() == nullptr);
    CHECK(t.Styles->GetObjectStyle("arm") != nullptr);
    const std::string written = t.Write();
    CHECK(written.find("\"default\": null") != std::string::npos);
    Targets back;
    CHECK(back.Read(written) == 1);
    CHECK(back.Styles->GetDefaultStyle() == nullptr);
    CHECK(back.Styles->GetObjectStyle("arm") != nullptr);
  }

  // ---- A section for a target the reader does not have is refused.
  {
    auto refused = [](const std::string& text, bool effects, bool styles, bool hierarchy, bool view,
                     const std::string& path)
    {
      Targets t;
      vtkNew<vtkIllustrationSceneReader> r;
      r->SetEffectFilter(effects ? t.Effects.Get() : nullptr);
      r->SetStyleFilter(styles ? t.Styles.Get() : nullptr);
      r->SetObjectHierarchy(hierarchy ? t.Hierarchy.Get() : nullptr);
      r->SetView(view ? t.View.Get() : nullptr);
      r->ReadFromInputStringOn();
      r->SetInputString(text.c_str());
      CHECK_EQ(r->Read(), 0);
      const std::string error = r->GetLastError();
      if (error.compare(0, path.size() + 1, path + ":") != 0)
      {
        std::cerr << "expected an error at '" << path << "', got '" << error << "'" << std::endl;
        ++test::Failures();
      }
    };
    refused(R"({"camera": {"position": [0, 0, 9], "focal_point": [0, 0, 0]}})", true, true, true,
      false, "camera");
    refused(R"({"view": {"dpi": 72}})", true, true, true, false, "view");
    refused(R"({"objects": {"a": {"parent": "b"}}})", true, true, false, true, "objects");
    refused(R"({"objects": {"a": {"width": 2}}})", true, false, true, true, "objects");
    refused(R"({"attributes": {"Width": {"max": 2}}})", false, true, true, true, "attributes");
  }

  // ---- The writer refuses what the reader could not read back, naming the key path.
  {
    auto writeError = [](Targets& t)
    {
      vtkNew<vtkIllustrationSceneWriter> w;
      t.Attach(w.Get());
      CHECK(w->GetDocument() == nullptr);
      return std::string(w->GetLastError());
    };
    auto startsWith = [](const std::string& text, const std::string& path)
    {
      const bool ok = text.compare(0, path.size() + 1, path + ":") == 0;
      if (!ok)
      {
        std::cerr << "expected an error at '" << path << "', got '" << text << "'" << std::endl;
      }
      return ok;
    };
    {
      Targets t;
      vtkNew<vtkIllustrativeEffectGroup> root;
      vtkNew<vtkImplicitFunctionEffect> empty;
      root->AddEffect(empty);
      t.Effects->SetEffect(root);
      CHECK(startsWith(writeError(t), "effects.children[0].function"));
      vtkNew<vtkImplicitBoolean> none;
      empty->SetFunction(none);
      CHECK(startsWith(writeError(t), "effects.children[0].function.functions"));
      vtkNew<vtkSphere> ball;
      vtkNew<vtkTransform> move;
      move->Translate(1, 0, 0);
      ball->SetTransform(move);
      empty->SetFunction(ball);
      CHECK(startsWith(writeError(t), "effects.children[0].function"));
      ball->SetTransform(static_cast<vtkAbstractTransform*>(nullptr));
      empty->SetAttribute(nullptr);
      CHECK(startsWith(writeError(t), "effects.children[0].attribute"));
    }
    {
      Targets t;
      t.View->GetCamera()->SetPosition(0, 0, 0);
      t.View->GetCamera()->SetFocalPoint(0, 0, 0);
      CHECK(startsWith(writeError(t), "camera"));
    }
    {
      Targets t;
      vtkNew<vtkLineStyle> wild;
      wild->AddControlVertex(0.5, std::nan(""));
      t.Styles->SetObjectStyle("arm", wild);
      CHECK(startsWith(writeError(t), "styles.arm.control_vertices[0]"));
      t.Styles->SetObjectStyle("arm", nullptr);
      t.Styles->SetObjectStyle("default", wild);
      CHECK(startsWith(writeError(t), "styles.default"));
    }
    // Transfer functions keep their segment shapes.
    {
      Targets t;
      vtkNew<vtkSphereEffect> lens;
      vtkNew<vtkPiecewiseFunction> fp;
      fp->AddPoint(0, 0, 0.25, 0.5);
      fp->AddPoint(1, 1);
      lens->SetTransferFunction(fp);
      t.Effects->SetEffect(lens);
      vtkNew<vtkColorTransferFunction> colors;
      colors->AddRGBPoint(0, 1, 0, 0, 0.75, 0.25);
      colors->AddRGBPoint(1, 0, 0, 1);
      t.Effects->SetColorTransferFunction(colors);
      Targets back;
      CHECK(back.Read(t.Write()) == 1);
      double node[6];
      back.Effects->GetEffect()->GetTransferFunction()->GetNodeValue(0, node);
      CHECK_EQ(node[2], 0.25);
      CHECK_EQ(node[3], 0.5);
      back.Effects->GetColorTransferFunction()->GetNodeValue(0, node);
      CHECK_EQ(node[4], 0.75);
      CHECK_EQ(node[5], 0.25);
    }
  }

  // ---- The animation section: tracks read, bound against the document, written back.
  {
    const std::string doc = R"({"effects": {"type": "sphere", "name": "lens", "radius": 1,
        "fP": [[0, 0], [1, 1]]},
      "styles": {"default": "sketchy"},
      "animation": {"fps": 12, "start": 0, "end": 2, "tracks": [
        {"target": "effects.lens.radius", "keys": [{"time": 0, "value": 0.5},
          {"time": 2, "value": 1.5, "tension": 0.5}]},
        {"target": "effects.lens.fP[1]", "interpolation": "linear",
         "keys": [{"time": 0, "value": [1, 1]}, {"time": 1, "value": [0.8, 0.6]}]},
        {"target": "objects.bone.rotation", "interpolation": "linear",
         "keys": [{"time": 0, "value": [0, 0, 0, 1]}, {"time": 1, "value": [0, 1, 0, 0]}]},
        {"target": "camera.position", "keys": [{"time": 0, "value": [0, 0, 5]},
          {"time": 1, "value": [5, 0, 0], "interpolation": "hermite", "in": [1, 0, 0],
           "out": [0, 0, 0]}]},
        {"target": "styles.default.amplitude", "keys": [{"time": 0, "value": 0.5}]}]}})";
    Targets t;
    vtkNew<vtkIllustrationAnimation> animation;
    auto read =
      [&](Targets& into, vtkIllustrationAnimation* a, const std::string& text, std::string* error)
    {
      vtkNew<vtkIllustrationSceneReader> r;
      into.Attach(r.Get());
      r->SetAnimation(a);
      r->ReadFromInputStringOn();
      r->SetInputString(text.c_str());
      const int ok = r->Read();
      if (error)
      {
        *error = r->GetLastError();
      }
      return ok;
    };
    std::string error;
    CHECK(read(t, animation, doc, &error) == 1);
    CHECK_EQ(error, std::string());
    CHECK_EQ(animation->GetNumberOfTracks(), 5);
    CHECK_EQ(animation->GetFrameRate(), 12.0);
    CHECK_EQ(animation->GetNumberOfFrames(), 25);
    CHECK(animation->FindTrack("objects.bone.rotation")->GetRotation());
    vtkKeyframeTrack* radius = animation->FindTrack("effects.lens.radius");
    double tcb[3];
    radius->GetKeyTCB(1, tcb);
    CHECK_EQ(tcb[0], 0.5);
    // Bound to the stages read: setting a time sets the effect read.
    animation->SetEffectFilter(t.Effects);
    animation->SetStyleFilter(t.Styles);
    animation->SetObjectHierarchy(t.Hierarchy);
    animation->SetView(t.View);
    CHECK(animation->SetTime(2.0) == 1);
    CHECK_EQ(vtkSphereEffect::SafeDownCast(t.Effects->GetEffect())->GetRadius(), 1.5);
    double node[4];
    t.Effects->GetEffect()->GetTransferFunction()->GetNodeValue(1, node);
    CHECK_EQ(node[0], 0.8);
    CHECK_EQ(node[1], 0.6);
    // Written back and read again: the same document.
    vtkNew<vtkIllustrationSceneWriter> w;
    t.Attach(w.Get());
    w->SetAnimation(animation);
    const std::string written = w->GetDocument();
    Targets again;
    vtkNew<vtkIllustrationAnimation> back;
    CHECK(read(again, back, written, &error) == 1);
    vtkNew<vtkIllustrationSceneWriter> w2;
    again.Attach(w2.Get());
    w2->SetAnimation(back);
    CHECK_EQ(std::string(w2->GetDocument()), written);
    // Errors name the key path and change nothing.
    auto animationError = [&](const std::string& text, const std::string& path)
    {
      Targets fresh;
      vtkNew<vtkIllustrationAnimation> a;
      std::string why;
      CHECK_EQ(read(fresh, a, text, &why), 0);
      CHECK_EQ(a->GetNumberOfTracks(), 0);
      if (why.compare(0, path.size() + 1, path + ":") != 0)
      {
        std::cerr << "expected an error at '" << path << "', got '" << why << "'" << std::endl;
        ++test::Failures();
      }
    };
    const std::string lens = R"({"effects": {"type": "sphere", "name": "lens", "radius": 1},
      "animation": {"tracks": [)";
    animationError(
      lens + R"({"target": "effects.lense.radius", "keys": [{"time": 0, "value": 1}]}]}})",
      "animation.tracks[0].target");
    animationError(lens + R"({"target": "effects.lens.radius", "keys": [{"time": 1, "value": 1},
      {"time": 0, "value": 2}]}]}})",
      "animation.tracks[0].keys[1].time");
    animationError(lens + R"({"target": "effects.lens.radius", "keys": [{"time": 0, "value": 1,
      "tension": 3}]}]}})",
      "animation.tracks[0].keys[0].tension");
    animationError(
      lens + R"({"target": "effects.lens.center", "keys": [{"time": 0, "value": [1, 2]}]}]}})",
      "animation.tracks[0].target");
    animationError(
      lens + R"({"target": "objects.a.rotation", "keys": [{"time": 0, "value": [0, 0, 0, 0]}]}]}})",
      "animation.tracks[0].keys[0].value");
    animationError(R"({"animation": {"fps": 0}})", "animation.fps");
    // A document with an animation for a reader without one is refused.
    {
      Targets fresh;
      std::string why;
      CHECK_EQ(fresh.Read(lens +
                   R"({"target": "effects.lens.radius", "keys": [{"time": 0, "value": 1}]}]}})",
                 &why),
        0);
      CHECK(why.compare(0, 10, "animation:") == 0);
    }
  }

  // ---- Camera and style documents.
  {
    const std::string file = "TestSceneDocument_cam_" + std::to_string(getpid()) + ".json";
    std::ofstream(file) << R"({"position": [3, 2, 1], "focal_point": [0, 0, 0], "parallel": true,
                             "parallel_scale": 4})";
    vtkNew<vtkIllustrationSceneReader> r;
    r->SetFileName(file.c_str());
    vtkNew<vtkCamera> cam;
    CHECK(r->ReadCamera(cam) == 1);
    CHECK_EQ(cam->GetParallelScale(), 4.0);
    CHECK_EQ(cam->GetParallelProjection(), 1);
    std::ofstream(file) << R"({"position": [3, 2, 1], "focal_point": [0, 0, 0], "zoom": 2})";
    CHECK(r->ReadCamera(cam) == 0);
    CHECK(std::string(r->GetLastError()).find("zoom") != std::string::npos);
    std::ofstream(file)
      << R"({"version": 1, "base": "sketchy", "strokes": 2, "color": [0.2, 0.2, 0.6]})";
    vtkLineStyle* style = r->ReadStyle();
    CHECK(style != nullptr);
    if (style)
    {
      CHECK_EQ(style->GetNumberOfStrokes(), 2);
      style->Delete();
    }
    r->SetFileName("no/such/file.json");
    CHECK(r->ReadStyle() == nullptr);
    std::remove(file.c_str());
  }

  // ---- Labels: the "labels" section and the objects' "label" keys go to the drawing
  // writer, replace its label settings, and are written back as they were read.
  {
    auto readLabels = [](vtkLineDrawingWriter* into, const std::string& text, std::string* error)
    {
      vtkNew<vtkIllustrationSceneReader> r;
      vtkNew<vtkLineStyleFilter> styles;
      vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
      r->SetStyleFilter(styles);
      r->SetObjectHierarchy(hierarchy);
      r->SetDrawingWriter(into);
      r->ReadFromInputStringOn();
      r->SetInputString(text.c_str());
      const int ok = r->Read();
      *error = r->GetLastError();
      return ok;
    };
    const std::string doc = R"({"labels": {"side": "left", "size": 15, "font": "serif",
      "color": [0.2, 0.3, 0.4]},
      "objects": {"caudate": {"label": "Nucleus caudatus", "width": 2},
                  "putamen": {"label": true}}})";
    vtkNew<vtkLineDrawingWriter> w;
    w->AddLabelObject("stale");
    w->SetObjectLabelText("stale", "gone");
    std::string error;
    CHECK(readLabels(w, doc, &error) == 1);
    CHECK_EQ(error, std::string());
    CHECK(w->GetLabels());
    CHECK_EQ(w->GetLabelSide(), static_cast<int>(vtkLineDrawingWriter::LABELS_LEFT));
    CHECK_EQ(w->GetLabelFontSize(), 15.0);
    CHECK_EQ(std::string(w->GetLabelFont()), std::string("serif"));
    double rgb[3];
    w->GetLabelColor(rgb);
    CHECK(w->GetLabelColorIsSet() && rgb[0] == 0.2 && rgb[1] == 0.3 && rgb[2] == 0.4);
    // Only the objects with a "label" are labelled, and the section replaced the old ones.
    CHECK_EQ(w->GetNumberOfLabelObjects(), 2);
    CHECK(w->IsLabelObject("caudate") && w->IsLabelObject("putamen") && !w->IsLabelObject("stale"));
    CHECK_EQ(std::string(w->GetObjectLabelText("caudate")), std::string("Nucleus caudatus"));
    CHECK(w->GetObjectLabelText("putamen") == nullptr && w->GetObjectLabelText("stale") == nullptr);
    // Written back (with the style settings beside the label) and read again: equal.
    vtkNew<vtkIllustrationSceneWriter> sw;
    vtkNew<vtkLineStyleFilter> styles;
    styles->SetObjectWidth("caudate", 2);
    sw->SetStyleFilter(styles);
    sw->SetDrawingWriter(w);
    const std::string written = sw->GetDocument();
    CHECK(written.find("\"label\": \"Nucleus caudatus\"") != std::string::npos);
    CHECK(written.find("\"all\": false") != std::string::npos);
    vtkNew<vtkLineDrawingWriter> back;
    CHECK(readLabels(back, written, &error) == 1);
    vtkNew<vtkIllustrationSceneWriter> sw2;
    sw2->SetStyleFilter(styles);
    sw2->SetDrawingWriter(back);
    CHECK_EQ(std::string(sw2->GetDocument()), written);
    // "all": every object labelled, the texts kept; without a colour the background's.
    vtkNew<vtkLineDrawingWriter> all;
    CHECK(readLabels(all, R"({"labels": {"all": true}, "objects": {"caudate": {"label": "C"}}})",
            &error) == 1);
    CHECK(all->GetLabels() && all->GetNumberOfLabelObjects() == 0);
    CHECK_EQ(std::string(all->GetObjectLabelText("caudate")), std::string("C"));
    CHECK(!all->GetLabelColorIsSet());
    // A "labels" section alone labels every object; a writer without labels writes none.
    vtkNew<vtkLineDrawingWriter> section;
    CHECK(readLabels(section, R"({"labels": {}})", &error) == 1 && section->GetLabels());
    vtkNew<vtkLineDrawingWriter> none;
    vtkNew<vtkIllustrationSceneWriter> sw3;
    sw3->SetDrawingWriter(none);
    CHECK(std::string(sw3->GetDocument()).find("labels") == std::string::npos);
    // Errors name the key path and leave the writer as it was.
    auto labelError = [&](const std::string& text, const std::string& path)
    {
      vtkNew<vtkLineDrawingWriter> fresh;
      std::string why;
      CHECK_EQ(readLabels(fresh, text, &why), 0);
      CHECK(!fresh->GetLabels());
      if (why.compare(0, path.size() + 1, path + ":") != 0)
      {
        std::cerr << "expected an error at '" << path << "', got '" << why << "'" << std::endl;
        ++test::Failures();
      }
    };
    labelError(R"({"labels": {"side": "up"}})", "labels.side");
    labelError(R"({"labels": {"size": 0}})", "labels.size");
    labelError(R"({"labels": {"color": [0, 2, 0]}})", "labels.color");
    labelError(R"({"labels": {"font": ""}})", "labels.font");
    labelError(R"({"labels": {"all": 1}})", "labels.all");
    labelError(R"({"labels": {"all": false}})", "labels.all");
    labelError(R"({"labels": {"gap": 3}})", "labels.gap");
    labelError(R"({"labels": []})", "labels");
    labelError(R"({"objects": {"caudate": {"label": 3}}})", "objects.caudate.label");
    labelError(R"({"objects": {"caudate": {"label": false}}})", "objects.caudate.label");
    labelError(R"({"objects": {"caudate": {"label": ""}}})", "objects.caudate.label");
    // A document with labels needs a writer to put them in.
    Targets t;
    CHECK_EQ(t.Read(R"({"labels": {}})", &error), 0);
    CHECK(error.compare(0, 7, "labels:") == 0);
  }

  // ---- A drawing from a document equals the drawing from the document written back.
  {
    vtkNew<vtkIllustrationMeshReader> mesh;
    mesh->SetFileName((src + "/Examples/Data/foot_bones_26.ply").c_str());
    mesh->Update();
    CHECK(mesh->GetNumberOfTriangles() == 4204);
    std::string svgs[2];
    std::string document = Slurp(src + "/Examples/Effects/foot_joints.json");
    for (int k = 0; k < 2; ++k)
    {
      Targets t;
      CHECK(t.Read(document) == 1);
      t.View->SetImageSize(500, 400);
      CHECK(t.View->SetNamedView("iso", mesh->GetOutput(), false));
      test::Pipeline p(mesh->GetOutput(), t.View->GetCamera(), 500, 400);
      t.Effects->SetInputConnection(p.Visibility->GetOutputPort());
      t.Effects->SetSurfaceConnection(p.Surface->GetOutputPort());
      t.Effects->SetView(p.View);
      t.Styles->SetInputConnection(t.Effects->GetOutputPort());
      t.Styles->SetView(p.View);
      vtkNew<vtkLineDrawingWriter> writer;
      writer->SetInputConnection(t.Styles->GetOutputPort());
      writer->SetView(p.View);
      const std::string file = "TestSceneDocument_" + std::to_string(getpid()) + ".svg";
      writer->SetFileName(file.c_str());
      writer->Write();
      CHECK_EQ(writer->GetErrorCode(), 0ul);
      svgs[k] = Slurp(file);
      std::remove(file.c_str());
      document = t.Write();
    }
    CHECK(!svgs[0].empty() && svgs[0] == svgs[1]);
  }
  return test::Result("TestSceneDocument");
}
