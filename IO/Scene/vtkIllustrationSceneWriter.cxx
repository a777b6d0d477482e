// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationSceneWriter.h"

#include "vtkIllustrationSceneFormat.h"

#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationFiles.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffect.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"

#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

vtkStandardNewMacro(vtkIllustrationSceneWriter);
vtkCxxSetObjectMacro(vtkIllustrationSceneWriter, EffectFilter, vtkIllustrativeEffectFilter);
vtkCxxSetObjectMacro(vtkIllustrationSceneWriter, StyleFilter, vtkLineStyleFilter);
vtkCxxSetObjectMacro(vtkIllustrationSceneWriter, ObjectHierarchy, vtkIllustrationObjectHierarchy);
vtkCxxSetObjectMacro(vtkIllustrationSceneWriter, View, vtkIllustrationView);
vtkCxxSetObjectMacro(vtkIllustrationSceneWriter, Animation, vtkIllustrationAnimation);
vtkCxxSetObjectMacro(vtkIllustrationSceneWriter, DrawingWriter, vtkLineDrawingWriter);

namespace
{
using namespace vtkIllustrationSceneFormat;

ordered_json Attributes(vtkIllustrativeEffectFilter* f)
{
  ordered_json a = ordered_json::object();
  for (int i = 0; i < f->GetNumberOfAttributeRanges(); ++i)
  {
    const char* name = f->GetAttributeRangeName(i);
    const double base = f->GetAttributeBase(name), max = f->GetAttributeMaximum(name);
    const std::string why = vtkIllustrativeEffectFilter::CheckAttributeRange(name, base, max);
    if (!why.empty())
    {
      throw Failure(std::string("attributes.") + name, "cannot be stored: " + why);
    }
    a[name] = { { "base", base }, { "max", max } };
  }
  if (vtkColorTransferFunction* ctf = f->GetColorTransferFunction())
  {
    ordered_json colors = ordered_json::array();
    for (int i = 0; i < ctf->GetSize(); ++i)
    {
      double node[6];
      ctf->GetNodeValue(i, node);
      const std::string at = "attributes.Color.colors[" + std::to_string(i) + "]";
      for (int k = 0; k < 6; ++k)
      {
        if (!(node[k] >= 0 && node[k] <= 1))
        {
          throw Failure(at,
            "cannot be stored: t, the colour components, midpoint and "
            "sharpness must lie in [0, 1]");
        }
      }
      ordered_json entry = { node[0], { node[1], node[2], node[3] } };
      if (node[4] != 0.5 || node[5] != 0.0)
      {
        entry.push_back(node[4]);
        entry.push_back(node[5]);
      }
      colors.push_back(entry);
    }
    if (colors.empty())
    {
      throw Failure("attributes.Color.colors", "cannot be stored: the colour map has no colours");
    }
    a["Color"] = { { "colors", colors } };
  }
  return a;
}

// The "objects" section: parents, transforms and per-object settings.
ordered_json Objects(vtkLineStyleFilter* styles, vtkIllustrationObjectHierarchy* hierarchy,
  vtkLineDrawingWriter* drawing)
{
  // Labelled objects: the writer's label objects or, when it labels every object, those
  // with a text of their own (a text without a label object is not stored).
  std::map<std::string, std::string> labels; // name -> text (empty: true)
  if (drawing && drawing->GetLabels())
  {
    if (drawing->GetNumberOfLabelObjects() > 0)
    {
      for (int i = 0; i < drawing->GetNumberOfLabelObjects(); ++i)
      {
        const char* text = drawing->GetObjectLabelText(drawing->GetLabelObject(i));
        labels[drawing->GetLabelObject(i)] = text ? text : "";
      }
    }
    else
    {
      for (int i = 0; i < drawing->GetNumberOfObjectLabelTexts(); ++i)
      {
        const char* name = drawing->GetObjectLabelTextObject(i);
        labels[name] = drawing->GetObjectLabelText(name);
      }
    }
  }
  std::set<std::string> names;
  for (const auto& l : labels)
  {
    names.insert(l.first);
  }
  for (int i = 0; styles && i < styles->GetNumberOfObjectSettings(); ++i)
  {
    names.insert(styles->GetObjectSettingsName(i));
  }
  for (int i = 0; hierarchy && i < hierarchy->GetNumberOfNodes(); ++i)
  {
    names.insert(hierarchy->GetNodeName(i));
  }
  vtkIllustration::ParameterTable settings, placement;
  vtkLineStyleFilter::GetObjectParameters(settings);
  vtkIllustrationObjectHierarchy::GetParameters(placement);
  ordered_json objects = ordered_json::object();
  for (const std::string& name : names)
  {
    ordered_json o = ordered_json::object();
    if (hierarchy)
    {
      if (const char* parent = hierarchy->GetParent(name.c_str()))
      {
        o["parent"] = parent;
      }
      WriteTable(o, "objects." + name, placement, hierarchy, name);
    }
    if (styles)
    {
      if (vtkLineStyle* target = styles->GetObjectMorphTarget(name.c_str()))
      {
        o["morph_to"] = WriteStyle(target, "objects." + name + ".morph_to");
      }
      WriteTable(o, "objects." + name, settings, styles, name);
    }
    const auto label = labels.find(name);
    if (label != labels.end())
    {
      if (label->second.empty())
      {
        o["label"] = true;
      }
      else
      {
        o["label"] = label->second;
      }
    }
    if (!o.empty())
    {
      objects[name] = o;
    }
  }
  return objects;
}

ordered_json MakeDocument(vtkIllustrativeEffectFilter* effects, vtkLineStyleFilter* styles,
  vtkIllustrationObjectHierarchy* hierarchy, vtkIllustrationView* view,
  vtkIllustrationAnimation* animation, vtkLineDrawingWriter* drawing)
{
  ordered_json j = ordered_json::object();
  j["version"] = Version;
  if (view)
  {
    vtkIllustration::ParameterTable table;
    vtkIllustrationView::GetParameters(table);
    ordered_json v = ordered_json::object();
    WriteTable(v, "view", table, view, "");
    j["view"] = v;
    j["camera"] = WriteCamera(view->GetCamera(), "camera");
  }
  if (styles)
  {
    vtkIllustration::ParameterTable table;
    vtkLineStyleFilter::GetParameters(table);
    ordered_json s = ordered_json::object();
    WriteTable(s, "strokes", table, styles, "");
    j["strokes"] = s;
  }
  if (effects)
  {
    ordered_json a = Attributes(effects);
    if (!a.empty())
    {
      j["attributes"] = a;
    }
    if (effects->GetEffect())
    {
      j["effects"] = WriteEffect(effects->GetEffect(), "effects", 0);
    }
  }
  if (styles)
  {
    ordered_json st = ordered_json::object();
    if (styles->GetDefaultStyle())
    {
      st["default"] = WriteStyle(styles->GetDefaultStyle(), "styles.default");
    }
    bool objectStyles = false, objectSettings = false;
    for (int i = 0; i < styles->GetNumberOfObjectSettings(); ++i)
    {
      const char* name = styles->GetObjectSettingsName(i);
      objectSettings = true;
      if (vtkLineStyle* style = styles->GetObjectStyle(name))
      {
        if (std::strcmp(name, "default") == 0)
        {
          throw Failure("styles.default",
            "cannot be stored: an object named \"default\" "
            "cannot have a style of its own in a scene document "
            "(the name stands for the default style)");
        }
        st[name] = WriteStyle(style, std::string("styles.") + name);
        objectStyles = true;
      }
    }
    if (!styles->GetDefaultStyle() && (objectStyles || objectSettings))
    {
      // Said explicitly: without it the reader would draw the other objects "clean".
      st["default"] = nullptr;
    }
    if (!st.empty())
    {
      j["styles"] = st;
    }
  }
  ordered_json objects = Objects(styles, hierarchy, drawing);
  if (!objects.empty())
  {
    j["objects"] = objects;
  }
  if (drawing && drawing->GetLabels())
  {
    vtkIllustration::ParameterTable table;
    vtkLineDrawingWriter::GetLabelParameters(table);
    ordered_json l = ordered_json::object();
    WriteTable(l, "labels", table, drawing, "");
    l["font"] = drawing->GetLabelFont();
    l["all"] = drawing->GetNumberOfLabelObjects() == 0;
    j["labels"] = l;
  }
  if (animation)
  {
    j["animation"] = WriteAnimation(animation, "animation");
  }
  return j;
}
}

//------------------------------------------------------------------------------
vtkIllustrationSceneWriter::vtkIllustrationSceneWriter() = default;

//------------------------------------------------------------------------------
vtkIllustrationSceneWriter::~vtkIllustrationSceneWriter()
{
  this->SetFileName(nullptr);
  this->SetEffectFilter(nullptr);
  this->SetStyleFilter(nullptr);
  this->SetObjectHierarchy(nullptr);
  this->SetView(nullptr);
  this->SetAnimation(nullptr);
  this->SetDrawingWriter(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkIllustrationSceneWriter::GetDocument()
{
  this->LastError.clear();
  try
  {
    this->Document = MakeDocument(this->EffectFilter, this->StyleFilter, this->ObjectHierarchy,
                       this->View, this->Animation, this->DrawingWriter)
                       .dump(2) +
      "\n";
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    return nullptr;
  }
  return this->Document.c_str();
}

//------------------------------------------------------------------------------
int vtkIllustrationSceneWriter::Write()
{
  const std::string file = this->FileName ? this->FileName : "";
  if (file.empty())
  {
    this->LastError = "no file name was given";
    return 0;
  }
  const char* text = this->GetDocument();
  if (!text)
  {
    return 0;
  }
  const std::string temp = vtkIllustration::TemporaryFileName(file);
  {
    std::ofstream os(temp, std::ios::out | std::ios::trunc);
    os << text;
    os.close();
    if (!os)
    {
      std::remove(temp.c_str());
      this->LastError = file + ": cannot write (" + std::strerror(errno) + ")";
      return 0;
    }
  }
  if (std::rename(temp.c_str(), file.c_str()) != 0)
  {
    this->LastError = file + ": cannot write (" + std::strerror(errno) + ")";
    std::remove(temp.c_str());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkIllustrationSceneWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "EffectFilter: " << this->EffectFilter << "\n";
  os << indent << "StyleFilter: " << this->StyleFilter << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "Animation: " << this->Animation << "\n";
  os << indent << "DrawingWriter: " << this->DrawingWriter << "\n";
}
