// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationSceneReader.h"

#include "vtkIllustrationSceneFormat.h"

#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffect.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include "vtkKeyframeTrack.h"

#include <cstring>
#include <set>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkIllustrationSceneReader);
vtkCxxSetObjectMacro(vtkIllustrationSceneReader, EffectFilter, vtkIllustrativeEffectFilter);
vtkCxxSetObjectMacro(vtkIllustrationSceneReader, StyleFilter, vtkLineStyleFilter);
vtkCxxSetObjectMacro(vtkIllustrationSceneReader, ObjectHierarchy, vtkIllustrationObjectHierarchy);
vtkCxxSetObjectMacro(vtkIllustrationSceneReader, View, vtkIllustrationView);
vtkCxxSetObjectMacro(vtkIllustrationSceneReader, Animation, vtkIllustrationAnimation);
vtkCxxSetObjectMacro(vtkIllustrationSceneReader, DrawingWriter, vtkLineDrawingWriter);

namespace
{
using namespace vtkIllustrationSceneFormat;

// A document read and checked, not yet applied: settings on objects of its own.
struct Document
{
  vtkSmartPointer<vtkIllustrativeEffect> Effect;
  std::vector<std::pair<std::string, std::pair<double, double>>> Ranges;
  vtkSmartPointer<vtkColorTransferFunction> Colors;
  vtkNew<vtkLineStyleFilter> Styles; // default and per-object styles, stroke settings
  vtkNew<vtkIllustrationObjectHierarchy> Hierarchy;
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkIllustrationView> View;
  vtkNew<vtkIllustrationAnimation> Animation;
  vtkNew<vtkLineDrawingWriter> Labels; // "labels" settings
  std::string LabelFont;               // empty: not given
  int LabelAll = -1;                   // "labels.all"; -1: not given
  // Objects with a "label" key: name, text (empty: the object's own name).
  std::vector<std::pair<std::string, std::string>> Labelled;
  bool AnimationSection = false;
  bool LabelsSection = false;
  bool AttributesSection = false, EffectsSection = false, StylesSection = false;
  bool StrokesSection = false, CameraSection = false, ViewSection = false;
  bool ObjectsSection = false;
  bool ObjectSettings = false;  // per-object style settings (width, ..., morph_to)
  bool ObjectPlacement = false; // parents or transforms
  bool DefaultGiven = false;    // styles.default, a style or null
  // The object names the document gives settings for, with their key paths.
  std::vector<std::pair<std::string, std::string>> ObjectKeys;
};

std::set<std::string> TableKeys(const vtkIllustration::ParameterTable& table)
{
  std::set<std::string> keys;
  for (const auto& p : table)
  {
    keys.insert(p.Key.substr(0, p.Key.find('.')));
  }
  return keys;
}

void ReadAttributes(const json& a, Document& doc)
{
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
      const json& c = it.value().contains("colors") ? it.value()["colors"] : json();
      if (!c.is_array() || c.empty())
      {
        throw Failure(p + ".colors", "must be a non-empty array of [t, [r, g, b]]");
      }
      auto ctf = vtkSmartPointer<vtkColorTransferFunction>::New();
      for (size_t i = 0; i < c.size(); ++i)
      {
        const std::string q = p + ".colors[" + std::to_string(i) + "]";
        if (!c[i].is_array() || (c[i].size() != 2 && c[i].size() != 4) || !c[i][0].is_number() ||
          !c[i][1].is_array() || c[i][1].size() != 3)
        {
          throw Failure(q, "must be [t, [r, g, b]] or [t, [r, g, b], midpoint, sharpness]");
        }
        double shape[2] = { 0.5, 0.0 };
        for (size_t k = 2; k < c[i].size(); ++k)
        {
          if (!c[i][k].is_number() || !(c[i][k].get<double>() >= 0 && c[i][k].get<double>() <= 1))
          {
            throw Failure(q + "[" + std::to_string(k) + "]",
              std::string(k == 2 ? "midpoint" : "sharpness") + " must be a number in [0, 1]");
          }
          shape[k - 2] = c[i][k].get<double>();
        }
        const double t = c[i][0].get<double>();
        if (!(t >= 0 && t <= 1))
        {
          throw Failure(q + "[0]", "out of range (must be at least 0 and at most 1)");
        }
        double rgb[3];
        for (int k = 0; k < 3; ++k)
        {
          const std::string r = q + "[1][" + std::to_string(k) + "]";
          if (!c[i][1][k].is_number() ||
            !(c[i][1][k].get<double>() >= 0 && c[i][1][k].get<double>() <= 1))
          {
            throw Failure(r, "colour components are numbers in [0, 1]");
          }
          rgb[k] = c[i][1][k].get<double>();
        }
        ctf->AddRGBPoint(t, rgb[0], rgb[1], rgb[2], shape[0], shape[1]);
      }
      doc.Colors = ctf;
      continue;
    }
    Keys(it.value(), p, { "base", "max" });
    auto number = [&](const char* key, double fallback)
    {
      if (!it.value().contains(key))
      {
        return fallback;
      }
      const json& v = it.value()[key];
      if (!v.is_number())
      {
        throw Failure(p + "." + key, "must be a number");
      }
      return v.get<double>();
    };
    vtkNew<vtkIllustrativeEffectFilter> defaults;
    const double base = number("base", defaults->GetAttributeBase(it.key().c_str()));
    const double max = number("max", defaults->GetAttributeMaximum(it.key().c_str()));
    const std::string why =
      vtkIllustrativeEffectFilter::CheckAttributeRange(it.key().c_str(), base, max);
    if (!why.empty())
    {
      throw Failure(p, why);
    }
    doc.Ranges.push_back({ it.key(), { base, max } });
  }
}

void ReadStyles(const json& st, Document& doc)
{
  if (!st.is_object())
  {
    throw Failure("styles", "must be an object of object names to styles");
  }
  for (auto it = st.begin(); it != st.end(); ++it)
  {
    if (it.key() == "default" && it.value().is_null())
    {
      // No default style: the objects without a style of their own are drawn as plain
      // lines (what the writer stores for such a filter).
      doc.Styles->SetDefaultStyle(nullptr);
      doc.DefaultGiven = true;
      continue;
    }
    auto style = ReadStyle(it.value(), "styles." + it.key(), 0);
    if (it.key() == "default")
    {
      doc.Styles->SetDefaultStyle(style);
      doc.DefaultGiven = true;
    }
    else
    {
      doc.Styles->SetObjectStyle(it.key().c_str(), style);
      doc.ObjectKeys.emplace_back("styles." + it.key(), it.key());
    }
  }
}

void ReadObjects(const json& ob, Document& doc)
{
  if (!ob.is_object())
  {
    throw Failure("objects", "must be an object of object names to settings");
  }
  vtkIllustration::ParameterTable settings, placement;
  vtkLineStyleFilter::GetObjectParameters(settings);
  vtkIllustrationObjectHierarchy::GetParameters(placement);
  std::set<std::string> forSettings = TableKeys(placement), forPlacement = TableKeys(settings);
  for (const char* key : { "parent", "morph_to", "label" })
  {
    forSettings.insert(key);
    forPlacement.insert(key);
  }
  for (auto it = ob.begin(); it != ob.end(); ++it)
  {
    const std::string& name = it.key();
    const std::string p = "objects." + name;
    const json& o = it.value();
    doc.ObjectKeys.emplace_back(p, name);
    if (o.is_object() && o.contains("morph_to"))
    {
      doc.Styles->SetObjectMorph(name.c_str(), ReadStyle(o["morph_to"], p + ".morph_to", 0), 0.0);
    }
    else if (o.is_object() && o.contains("morph_weight"))
    {
      throw Failure(p + ".morph_weight", "needs a \"morph_to\" style");
    }
    ReadTable(o, p, settings, doc.Styles, name, forSettings);
    ReadTable(o, p, placement, doc.Hierarchy, name, forPlacement);
    if (o.contains("parent"))
    {
      const std::string parent = String(o["parent"], p + ".parent");
      if (doc.Hierarchy->IsWithin(parent.c_str(), name.c_str()))
      {
        throw Failure(p + ".parent", "would make the hierarchy a cycle");
      }
      doc.Hierarchy->SetParent(name.c_str(), parent.c_str());
    }
    if (o.contains("label"))
    {
      const json& l = o["label"];
      if (l.is_boolean() && l.get<bool>())
      {
        doc.Labelled.emplace_back(name, std::string());
      }
      else if (l.is_string())
      {
        const std::string text = String(l, p + ".label");
        if (text.empty() || text.size() > 1000)
        {
          throw Failure(p + ".label", "must be a text of 1 to 1000 bytes, or true");
        }
        doc.Labelled.emplace_back(name, text);
      }
      else
      {
        throw Failure(p + ".label", "must be the label's text, or true for the object's name");
      }
    }
    doc.ObjectSettings |= o.contains("width") || o.contains("saturation") ||
      o.contains("randomness") || o.contains("morph_to");
    doc.ObjectPlacement |= o.contains("parent");
    for (const std::string& key : TableKeys(placement))
    {
      doc.ObjectPlacement |= o.contains(key);
    }
  }
}

// The "labels" section: the label layer's settings.
void ReadLabels(const json& l, Document& doc)
{
  if (!l.is_object())
  {
    throw Failure("labels", "must be an object of label settings (side, size, font, color, all)");
  }
  vtkIllustration::ParameterTable table;
  vtkLineDrawingWriter::GetLabelParameters(table);
  ReadTable(l, "labels", table, doc.Labels, "", { "font", "all" });
  if (l.contains("font"))
  {
    doc.LabelFont = String(l["font"], "labels.font");
    if (doc.LabelFont.empty() || doc.LabelFont.size() > 200)
    {
      throw Failure("labels.font", "must be a font family of 1 to 200 bytes");
    }
  }
  if (l.contains("all"))
  {
    if (!l["all"].is_boolean())
    {
      throw Failure("labels.all", "must be true or false");
    }
    doc.LabelAll = l["all"].get<bool>() ? 1 : 0;
  }
  doc.LabelsSection = true;
}

// The "meshes" section: the mesh files of the scene, as paths (relative ones to the
// document's folder).
std::vector<std::string> ReadMeshList(const json& j)
{
  if (!j.is_array() || j.empty() || j.size() > 10000)
  {
    throw Failure("meshes", "must be an array of 1 to 10000 file names");
  }
  std::vector<std::string> names;
  for (size_t i = 0; i < j.size(); ++i)
  {
    if (!j[i].is_string() || j[i].get<std::string>().empty() ||
      j[i].get<std::string>().size() > 4096 ||
      j[i].get<std::string>().find('\0') != std::string::npos)
    {
      throw Failure("meshes[" + std::to_string(i) + "]", "must be a file name");
    }
    names.push_back(j[i].get<std::string>());
  }
  return names;
}

void ReadDocument(const json& j, Document& doc)
{
  Keys(j, "(top level)",
    { "version", "meshes", "attributes", "effects", "styles", "objects", "strokes", "camera",
      "view", "animation", "labels" });
  if (j.contains("meshes"))
  {
    ReadMeshList(j["meshes"]); // the files are read by the caller (ReadMeshFileNames)
  }
  if (j.contains("version"))
  {
    if (!j["version"].is_number() || j["version"].get<double>() != Version)
    {
      throw Failure("version", "unsupported version (this program reads version 1)");
    }
  }
  if (j.contains("attributes"))
  {
    ReadAttributes(j["attributes"], doc);
    doc.AttributesSection = true;
  }
  if (j.contains("effects"))
  {
    doc.Effect = ReadEffect(j["effects"], "effects", 0);
    doc.EffectsSection = true;
  }
  if (j.contains("styles"))
  {
    ReadStyles(j["styles"], doc);
    doc.StylesSection = true;
  }
  if (j.contains("objects"))
  {
    ReadObjects(j["objects"], doc);
    doc.ObjectsSection = true;
  }
  if (j.contains("strokes"))
  {
    vtkIllustration::ParameterTable table;
    vtkLineStyleFilter::GetParameters(table);
    ReadTable(j["strokes"], "strokes", table, doc.Styles, "", {});
    doc.StrokesSection = true;
  }
  if (j.contains("camera"))
  {
    ReadCamera(j["camera"], "camera", doc.Camera);
    doc.CameraSection = true;
  }
  if (j.contains("view"))
  {
    vtkIllustration::ParameterTable table;
    vtkIllustrationView::GetParameters(table);
    ReadTable(j["view"], "view", table, doc.View, "", {});
    doc.ViewSection = true;
  }
  if (j.contains("labels"))
  {
    ReadLabels(j["labels"], doc);
  }
  if (j.contains("animation"))
  {
    ReadAnimation(j["animation"], "animation", doc.Animation);
    doc.AnimationSection = true;
  }
}

// Copy the values of `table` from one object to another.
void CopyTable(const vtkIllustration::ParameterTable& table, vtkObject* from, vtkObject* to,
  const std::string& node)
{
  std::vector<double> v;
  for (const auto& p : table)
  {
    if (p.IsSet && !p.IsSet(from, node))
    {
      continue;
    }
    v.assign(static_cast<size_t>(p.Size), 0.0);
    p.Get(from, node, v.data());
    p.Set(to, node, v.data());
  }
}

// The per-object state of a style filter, copied: styles, morph targets, settings.
void CopyObjects(vtkLineStyleFilter* from, vtkLineStyleFilter* to, bool styles, bool settings)
{
  vtkIllustration::ParameterTable table;
  vtkLineStyleFilter::GetObjectParameters(table);
  for (int i = 0; i < from->GetNumberOfObjectSettings(); ++i)
  {
    const std::string name = from->GetObjectSettingsName(i);
    if (styles && from->GetObjectStyle(name.c_str()))
    {
      to->SetObjectStyle(name.c_str(), from->GetObjectStyle(name.c_str()));
    }
    if (settings)
    {
      if (vtkLineStyle* target = from->GetObjectMorphTarget(name.c_str()))
      {
        to->SetObjectMorph(name.c_str(), target, 0.0);
      }
      CopyTable(table, from, to, name);
    }
  }
}
}

//------------------------------------------------------------------------------
vtkIllustrationSceneReader::vtkIllustrationSceneReader() = default;

//------------------------------------------------------------------------------
vtkIllustrationSceneReader::~vtkIllustrationSceneReader()
{
  this->SetFileName(nullptr);
  this->SetInputString(nullptr);
  this->SetEffectFilter(nullptr);
  this->SetStyleFilter(nullptr);
  this->SetObjectHierarchy(nullptr);
  this->SetView(nullptr);
  this->SetAnimation(nullptr);
  this->SetDrawingWriter(nullptr);
}

//------------------------------------------------------------------------------
namespace
{
json Parse(bool fromString, const char* text, const char* file)
{
  if (fromString)
  {
    try
    {
      return json::parse(text ? text : "");
    }
    catch (const std::exception& e)
    {
      std::string what = e.what();
      throw Failure(
        "", "malformed JSON: " + (what.size() > 200 ? what.substr(0, 200) + "..." : what));
    }
  }
  if (!file || !*file)
  {
    throw Failure("", "no file name was given");
  }
  return ReadFile(file);
}
}

//------------------------------------------------------------------------------
int vtkIllustrationSceneReader::CheckObjectNames(vtkStringArray* objects)
{
  this->LastError.clear();
  std::set<std::string> known;
  for (vtkIdType i = 0; objects && i < objects->GetNumberOfValues(); ++i)
  {
    known.insert(objects->GetValue(i));
  }
  for (const auto& key : this->ObjectKeys)
  {
    bool found = known.count(key.second) != 0;
    for (auto it = known.begin(); !found && this->ObjectHierarchy && it != known.end(); ++it)
    {
      found = this->ObjectHierarchy->IsWithin(it->c_str(), key.second.c_str());
    }
    if (!found)
    {
      std::string some;
      int listed = 0;
      for (auto it = known.begin(); it != known.end() && listed < 3; ++it, ++listed)
      {
        some += (listed ? ", '" : "'") + it->substr(0, 60) + "'";
      }
      this->LastError = Failure::Cut(key.first) + ": no object of the scene is named '" +
        key.second.substr(0, 200) + "' or lies within it (the scene's objects: " + some +
        (known.size() > 3 ? ", ...)" : ")");
      return 0;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationSceneReader::Read()
{
  this->LastError.clear();
  this->HasEffects = this->HasStyles = this->HasCamera = this->HasView = false;
  this->HasAnimation = this->HasLabels = false;
  Document doc;
  // Sections that set some keys of a target keep its other settings: the document's
  // copies start from the targets' values.
  vtkIllustration::ParameterTable strokes, camera, view;
  vtkLineStyleFilter::GetParameters(strokes);
  vtkIllustrationView::GetCameraParameters(camera);
  vtkIllustrationView::GetParameters(view);
  if (this->StyleFilter)
  {
    CopyTable(strokes, this->StyleFilter, doc.Styles, "");
  }
  if (this->View)
  {
    CopyTable(camera, this->View->GetCamera(), doc.Camera, "");
    CopyTable(view, this->View, doc.View, "");
  }
  try
  {
    const json j = Parse(this->ReadFromInputString, this->InputString, this->FileName);
    ReadDocument(j, doc);
    auto refuse = [](bool has, const void* target, const char* section, const std::string& what,
                    const char* setter)
    {
      if (has && !target)
      {
        throw Failure(section,
          "the document has " + what + " but the reader has no target for " + "them (" + setter +
            ")");
      }
    };
    refuse(doc.AttributesSection || doc.EffectsSection, this->EffectFilter,
      doc.EffectsSection ? "effects" : "attributes", "effects or attribute ranges",
      "SetEffectFilter");
    refuse(doc.StylesSection || doc.ObjectSettings || doc.StrokesSection, this->StyleFilter,
      doc.StylesSection      ? "styles"
        : doc.StrokesSection ? "strokes"
                             : "objects",
      "styles or stroke settings", "SetStyleFilter");
    refuse(doc.ObjectPlacement, this->ObjectHierarchy, "objects", "parents or transforms",
      "SetObjectHierarchy");
    refuse(doc.CameraSection || doc.ViewSection, this->View, doc.CameraSection ? "camera" : "view",
      "a camera or view settings", "SetView");
    refuse(doc.AnimationSection, this->Animation, "animation", "an animation", "SetAnimation");
    refuse(doc.LabelsSection || !doc.Labelled.empty(), this->DrawingWriter,
      doc.LabelsSection ? "labels" : "objects", "labels", "SetDrawingWriter");
    if (doc.LabelAll == 0 && doc.Labelled.empty())
    {
      throw Failure("labels.all", "is false, but no object has a \"label\"");
    }
    if (doc.AnimationSection)
    {
      // The targets as they will be: the document's own stages where it has them.
      vtkNew<vtkIllustrativeEffectFilter> effects;
      effects->SetEffect(doc.EffectsSection ? doc.Effect.Get()
          : this->EffectFilter              ? this->EffectFilter->GetEffect()
                                            : nullptr);
      for (const auto& r : doc.Ranges)
      {
        effects->SetAttributeRange(r.first.c_str(), r.second.first, r.second.second);
      }
      vtkNew<vtkLineStyleFilter> styles;
      if (this->StyleFilter)
      {
        styles->SetDefaultStyle(this->StyleFilter->GetDefaultStyle());
        CopyObjects(this->StyleFilter, styles, true, true);
      }
      if (doc.DefaultGiven)
      {
        styles->SetDefaultStyle(doc.Styles->GetDefaultStyle());
      }
      CopyObjects(doc.Styles, styles, true, true);
      vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
      vtkNew<vtkIllustrationView> view;
      doc.Animation->SetEffectFilter(this->EffectFilter ? effects.Get() : nullptr);
      doc.Animation->SetStyleFilter(this->StyleFilter ? styles.Get() : nullptr);
      doc.Animation->SetObjectHierarchy(this->ObjectHierarchy ? hierarchy.Get() : nullptr);
      doc.Animation->SetView(this->View ? view.Get() : nullptr);
      const int bound = doc.Animation->Bind();
      doc.Animation->SetEffectFilter(nullptr);
      doc.Animation->SetStyleFilter(nullptr);
      doc.Animation->SetObjectHierarchy(nullptr);
      doc.Animation->SetView(nullptr);
      if (!bound)
      {
        std::string error = doc.Animation->GetLastError();
        for (int i = 0; i < doc.Animation->GetNumberOfTracks(); ++i)
        {
          const char* target = doc.Animation->GetTrack(i)->GetTarget();
          if (target && error.compare(0, std::strlen(target) + 1, std::string(target) + ":") == 0)
          {
            error = "animation.tracks[" + std::to_string(i) + "].target: " + error;
            break;
          }
        }
        throw std::runtime_error(error);
      }
    }
    if ((doc.StylesSection || doc.ObjectSettings) && !doc.DefaultGiven)
    {
      // A styled drawing: the objects without a style of their own are drawn clean.
      doc.Styles->SetDefaultStyle(vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("clean")));
      doc.DefaultGiven = true;
    }
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    return 0;
  }
  for (int i = 0; doc.AnimationSection && i < doc.Animation->GetNumberOfTracks(); ++i)
  {
    // "objects.NAME.KEY": NAME is an object too.
    const std::string target =
      doc.Animation->GetTrack(i)->GetTarget() ? doc.Animation->GetTrack(i)->GetTarget() : "";
    const size_t last = target.find_last_of('.');
    if (target.compare(0, 8, "objects.") == 0 && last != std::string::npos && last > 8)
    {
      doc.ObjectKeys.emplace_back(
        "animation.tracks[" + std::to_string(i) + "].target", target.substr(8, last - 8));
    }
  }
  this->ObjectKeys = doc.ObjectKeys;

  // ---- Apply: every check has passed. Each section replaces what it describes and
  // nothing else.
  if (this->EffectFilter && doc.EffectsSection)
  {
    this->EffectFilter->SetEffect(doc.Effect);
  }
  if (this->EffectFilter && doc.AttributesSection)
  {
    this->EffectFilter->RemoveAllAttributeRanges();
    for (const auto& r : doc.Ranges)
    {
      this->EffectFilter->SetAttributeRange(r.first.c_str(), r.second.first, r.second.second);
    }
    this->EffectFilter->SetColorTransferFunction(doc.Colors);
  }
  if (this->StyleFilter)
  {
    vtkLineStyleFilter* s = this->StyleFilter;
    if (doc.DefaultGiven)
    {
      s->SetDefaultStyle(doc.Styles->GetDefaultStyle());
    }
    if (doc.StylesSection || doc.ObjectsSection)
    {
      // Per-object styles come from "styles", per-object settings from "objects"; what
      // the document does not describe stays as it was.
      vtkNew<vtkLineStyleFilter> kept;
      CopyObjects(s, kept, !doc.StylesSection, !doc.ObjectsSection);
      s->RemoveAllObjectSettings();
      CopyObjects(kept, s, true, true);
      CopyObjects(doc.Styles, s, doc.StylesSection, doc.ObjectsSection);
    }
    if (doc.StrokesSection)
    {
      CopyTable(strokes, doc.Styles, s, "");
    }
  }
  if (this->ObjectHierarchy && doc.ObjectsSection)
  {
    this->ObjectHierarchy->DeepCopy(doc.Hierarchy);
  }
  if (this->View && doc.CameraSection)
  {
    CopyTable(camera, doc.Camera, this->View->GetCamera(), "");
  }
  if (this->View && doc.ViewSection)
  {
    CopyTable(view, doc.View, this->View, "");
  }
  this->HasEffects = doc.AttributesSection || doc.EffectsSection;
  this->HasStyles = doc.StylesSection || doc.ObjectSettings;
  this->HasCamera = doc.CameraSection;
  if (this->Animation && doc.AnimationSection)
  {
    vtkIllustrationAnimation* a = this->Animation;
    a->RemoveAllTracks();
    for (int i = 0; i < doc.Animation->GetNumberOfTracks(); ++i)
    {
      a->AddTrack(doc.Animation->GetTrack(i));
    }
    a->SetFrameRate(doc.Animation->GetFrameRate());
    a->SetStartTime(doc.Animation->GetStartTime());
    a->SetEndTime(doc.Animation->GetEndTime());
  }
  this->HasView = doc.ViewSection;
  this->HasAnimation = doc.AnimationSection;
  this->HasLabels = doc.LabelsSection || !doc.Labelled.empty();
  if (this->DrawingWriter && this->HasLabels)
  {
    vtkLineDrawingWriter* w = this->DrawingWriter;
    w->SetLabels(true);
    if (doc.LabelsSection)
    {
      vtkIllustration::ParameterTable table;
      vtkLineDrawingWriter::GetLabelParameters(table);
      CopyTable(table, doc.Labels, w, "");
      w->SetLabelFont(doc.LabelFont.empty() ? nullptr : doc.LabelFont.c_str());
    }
    w->RemoveAllObjectLabelTexts();
    w->RemoveAllLabelObjects();
    const bool all = doc.LabelAll >= 0 ? doc.LabelAll == 1 : doc.Labelled.empty();
    for (const auto& l : doc.Labelled)
    {
      if (!all)
      {
        w->AddLabelObject(l.first.c_str());
      }
      w->SetObjectLabelText(l.first.c_str(), l.second.empty() ? nullptr : l.second.c_str());
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationSceneReader::ReadCamera(vtkCamera* camera)
{
  this->LastError.clear();
  if (!camera)
  {
    this->LastError = "no camera to read into";
    return 0;
  }
  vtkNew<vtkCamera> read;
  try
  {
    const json j = Parse(this->ReadFromInputString, this->InputString, this->FileName);
    if (j.is_object() && j.contains("version") &&
      (!j["version"].is_number() || j["version"].get<double>() != Version))
    {
      throw Failure("version", "unsupported version (this program reads version 1)");
    }
    vtkIllustration::ParameterTable table;
    vtkIllustrationView::GetCameraParameters(table);
    ReadTable(j, "(camera)", table, read, "", { "version" });
    const std::string why = vtkIllustrationView::ValidateCamera(read);
    if (!why.empty())
    {
      throw Failure("", "degenerate camera: " + why);
    }
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    return 0;
  }
  vtkIllustration::ParameterTable table;
  vtkIllustrationView::GetCameraParameters(table);
  CopyTable(table, read, camera, "");
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationSceneReader::ReadMeshFileNames()
{
  this->LastError.clear();
  this->MeshFileNames.clear();
  try
  {
    const json j = Parse(this->ReadFromInputString, this->InputString, this->FileName);
    if (!j.is_object() || !j.contains("meshes"))
    {
      return 1;
    }
    std::string folder;
    if (!this->ReadFromInputString && this->FileName)
    {
      const std::string f = this->FileName;
      const size_t slash = f.find_last_of('/');
      folder = slash == std::string::npos ? std::string() : f.substr(0, slash + 1);
    }
    for (const std::string& name : ReadMeshList(j["meshes"]))
    {
      this->MeshFileNames.push_back(name[0] == '/' ? name : folder + name);
    }
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    this->MeshFileNames.clear();
    return 0;
  }
  return 1;
}

const char* vtkIllustrationSceneReader::GetMeshFileName(int i) const
{
  return i >= 0 && i < static_cast<int>(this->MeshFileNames.size())
    ? this->MeshFileNames[static_cast<size_t>(i)].c_str()
    : nullptr;
}

//------------------------------------------------------------------------------
vtkLineStyle* vtkIllustrationSceneReader::ReadStyle()
{
  this->LastError.clear();
  try
  {
    const json j = Parse(this->ReadFromInputString, this->InputString, this->FileName);
    auto style = vtkIllustrationSceneFormat::ReadStyle(j, "(style)", 0);
    style->Register(nullptr);
    return style;
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
  }
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkIllustrationSceneReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFromInputString: " << this->ReadFromInputString << "\n";
  os << indent << "EffectFilter: " << this->EffectFilter << "\n";
  os << indent << "StyleFilter: " << this->StyleFilter << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "Animation: " << this->Animation << "\n";
  os << indent << "DrawingWriter: " << this->DrawingWriter << "\n";
  os << indent << "HasLabels: " << this->HasLabels << "\n";
}
