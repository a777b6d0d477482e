// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationAnimation.h"

#include "vtkIllustrationGLTFReader.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationParameters.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffect.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIllustrativeEffectGroup.h"
#include "vtkKeyframeTrack.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"

#include "vtkCamera.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkIllustrationAnimation);
vtkCxxSetObjectMacro(vtkIllustrationAnimation, EffectFilter, vtkIllustrativeEffectFilter);
vtkCxxSetObjectMacro(vtkIllustrationAnimation, StyleFilter, vtkLineStyleFilter);
vtkCxxSetObjectMacro(vtkIllustrationAnimation, ObjectHierarchy, vtkIllustrationObjectHierarchy);
vtkCxxSetObjectMacro(vtkIllustrationAnimation, View, vtkIllustrationView);

namespace
{
struct Motion
{
  std::array<double, 3> T{ { 0, 0, 0 } };
  std::array<double, 4> R{ { 0, 0, 0, 1 } };
  std::array<double, 3> S{ { 1, 1, 1 } };
};

// A resolved track: what to do with its value at a time.
struct Binding
{
  vtkKeyframeTrack* Track;
  std::function<void(const double*)> Apply;
  // A further rule of the parameter (a view-up that is not zero, say): an interpolated
  // value that breaks it is an error, not a value silently dropped downstream.
  vtkIllustration::Parameter::Rule Check = nullptr;
};

// `value` clamped into the parameter's range (an interpolated overshoot).
void Clamp(const vtkIllustration::Parameter& p, double* v)
{
  for (int i = 0; i < p.Size; ++i)
  {
    double lo = p.Min, hi = p.Max;
    if (p.ExclusiveMin && std::isfinite(lo))
    {
      lo = std::nextafter(lo, HUGE_VAL);
    }
    if (p.ExclusiveMax && std::isfinite(hi))
    {
      hi = std::nextafter(hi, -HUGE_VAL);
    }
    v[i] = std::min(hi, std::max(lo, v[i]));
  }
}

// Set `p` on `target` to `value`, only when it differs (no needless Modified()).
void SetIfChanged(const vtkIllustration::Parameter& p, vtkObject* target, const std::string& node,
  const double* value)
{
  std::vector<double> now(static_cast<size_t>(p.Size)), v(value, value + p.Size);
  Clamp(p, v.data());
  p.Get(target, node, now.data());
  if (now != v)
  {
    p.Set(target, node, v.data());
  }
}

// Every named effect of a hierarchy.
void NamedEffects(vtkIllustrativeEffect* e, std::vector<vtkIllustrativeEffect*>& out, int depth)
{
  if (!e || depth > 256)
  {
    return;
  }
  if (e->GetName())
  {
    out.push_back(e);
  }
  if (auto* g = vtkIllustrativeEffectGroup::SafeDownCast(e))
  {
    for (int i = 0; i < g->GetNumberOfEffects(); ++i)
    {
      NamedEffects(g->GetEffect(i), out, depth + 1);
    }
  }
}

// A parameter of `table` by key, animatable, with `n` components; else a reason.
std::string Animatable(
  const vtkIllustration::ParameterTable& table, const std::string& key, int n, int& index)
{
  for (size_t i = 0; i < table.size(); ++i)
  {
    if (table[i].Key == key)
    {
      if (!table[i].Animatable)
      {
        return "'" + key + "' cannot be animated";
      }
      if (table[i].Size != n)
      {
        return "'" + key + "' has " + std::to_string(table[i].Size) + " component(s), the track " +
          std::to_string(n);
      }
      index = static_cast<int>(i);
      return std::string();
    }
  }
  std::string keys;
  for (const auto& p : table)
  {
    if (p.Animatable)
    {
      keys += (keys.empty() ? "" : ", ") + p.Key;
    }
  }
  return "unknown key '" + key + "' (animatable: " + keys + ")";
}

// Row-major T * R * S.
void Compose(const Motion& m, double out[16])
{
  const double x = m.R[0], y = m.R[1], z = m.R[2], w = m.R[3];
  const double r[9] = { 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 2 * (x * z - y * w),
    2 * (y * z + x * w), 1 - 2 * (x * x + y * y) };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      out[4 * i + j] = r[3 * i + j] * m.S[j];
    }
    out[4 * i + 3] = m.T[i];
  }
  out[12] = out[13] = out[14] = 0.0;
  out[15] = 1.0;
}
}

struct vtkIllustrationAnimation::Internals
{
  std::vector<vtkSmartPointer<vtkKeyframeTrack>> Tracks;
  std::map<std::string, Motion> Bases;
  std::vector<Binding> Bindings;
  std::map<std::string, Motion> Motions; // objects with motion tracks, at the current time
  std::vector<vtkSmartPointer<vtkIllustrationGLTFReader>> MeshSources;
};

//------------------------------------------------------------------------------
void vtkIllustrationAnimation::AddMeshSource(vtkIllustrationGLTFReader* reader)
{
  auto& sources = this->Impl->MeshSources;
  if (reader && std::find(sources.begin(), sources.end(), reader) == sources.end())
  {
    sources.emplace_back(reader);
    this->Modified();
  }
}

void vtkIllustrationAnimation::RemoveAllMeshSources()
{
  if (!this->Impl->MeshSources.empty())
  {
    this->Impl->MeshSources.clear();
    this->Modified();
  }
}

int vtkIllustrationAnimation::GetNumberOfMeshSources() const
{
  return static_cast<int>(this->Impl->MeshSources.size());
}

vtkIllustrationGLTFReader* vtkIllustrationAnimation::GetMeshSource(int i) const
{
  const auto& sources = this->Impl->MeshSources;
  return i >= 0 && i < static_cast<int>(sources.size()) ? sources[static_cast<size_t>(i)].Get()
                                                        : nullptr;
}

void vtkIllustrationAnimation::SetMeshSource(vtkIllustrationGLTFReader* reader)
{
  if (this->GetNumberOfMeshSources() == (reader ? 1 : 0) && this->GetMeshSource(0) == reader)
  {
    return;
  }
  this->Impl->MeshSources.clear();
  if (reader)
  {
    this->Impl->MeshSources.emplace_back(reader);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
vtkIllustrationAnimation::vtkIllustrationAnimation()
  : Impl(new Internals)
{
}

//------------------------------------------------------------------------------
vtkIllustrationAnimation::~vtkIllustrationAnimation()
{
  this->SetEffectFilter(nullptr);
  this->SetStyleFilter(nullptr);
  this->SetObjectHierarchy(nullptr);
  this->SetView(nullptr);
}

//------------------------------------------------------------------------------
int vtkIllustrationAnimation::AddTrack(vtkKeyframeTrack* track)
{
  if (!track)
  {
    return -1;
  }
  this->Impl->Tracks.emplace_back(track);
  this->Modified();
  return static_cast<int>(this->Impl->Tracks.size()) - 1;
}

int vtkIllustrationAnimation::GetNumberOfTracks() const
{
  return static_cast<int>(this->Impl->Tracks.size());
}

vtkKeyframeTrack* vtkIllustrationAnimation::GetTrack(int i) const
{
  return i >= 0 && i < this->GetNumberOfTracks() ? this->Impl->Tracks[i].Get() : nullptr;
}

vtkKeyframeTrack* vtkIllustrationAnimation::FindTrack(const char* target) const
{
  for (const auto& t : this->Impl->Tracks)
  {
    if (target && t->GetTarget() && std::string(t->GetTarget()) == target)
    {
      return t;
    }
  }
  return nullptr;
}

void vtkIllustrationAnimation::RemoveAllTracks()
{
  if (!this->Impl->Tracks.empty())
  {
    this->Impl->Tracks.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkIllustrationAnimation::SetObjectBase(
  const char* object, const double translation[3], const double rotation[4], const double scale[3])
{
  if (!object)
  {
    return;
  }
  Motion m;
  for (int k = 0; k < 3; ++k)
  {
    m.T[k] = translation ? translation[k] : 0.0;
    m.S[k] = scale ? scale[k] : 1.0;
  }
  for (int k = 0; rotation && k < 4; ++k)
  {
    m.R[k] = rotation[k];
  }
  this->Impl->Bases[object] = m;
  this->Modified();
}

//------------------------------------------------------------------------------
double vtkIllustrationAnimation::GetEffectiveEndTime() const
{
  if (this->EndTime >= this->StartTime)
  {
    return this->EndTime;
  }
  double end = this->StartTime;
  for (const auto& source : this->Impl->MeshSources)
  {
    end = std::max(end, source->GetDuration());
  }
  for (const auto& t : this->Impl->Tracks)
  {
    double range[2];
    if (t->GetTimeRange(range))
    {
      end = std::max(end, range[1]);
    }
  }
  return end;
}

int vtkIllustrationAnimation::GetNumberOfFrames() const
{
  const double duration = this->GetEffectiveEndTime() - this->StartTime;
  const double frames = std::floor(duration * this->FrameRate + 1e-9) + 1;
  // At most 2^30 frames (keys far in the future would overflow an int).
  return frames >= 1 ? static_cast<int>(std::min(frames, 1073741824.0)) : 1;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkIllustrationAnimation::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& track : this->Impl->Tracks)
  {
    t = std::max(t, track->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkIllustrationAnimation::Bind()
{
  Internals& impl = *this->Impl;
  impl.Bindings.clear();
  impl.Motions.clear();
  this->LastError.clear();
  for (const auto& trackPtr : impl.Tracks)
  {
    vtkKeyframeTrack* track = trackPtr;
    const std::string target = track->GetTarget() ? track->GetTarget() : "";
    const int n = track->GetNumberOfComponents();
    auto fail = [&](const std::string& why)
    {
      this->LastError =
        (target.empty() ? std::string("(a track without a target)") : target) + ": " + why;
      impl.Bindings.clear();
      impl.Motions.clear();
      return 0;
    };
    if (track->GetNumberOfKeys() == 0)
    {
      return fail("the track has no keys");
    }
    const size_t dot = target.find('.');
    const std::string section = target.substr(0, dot);
    const std::string rest = dot == std::string::npos ? "" : target.substr(dot + 1);
    auto bindTable = [&](vtkIllustration::ParameterTable table, vtkObject* object,
                       const std::string& key, const std::string& node) -> int
    {
      int index = -1;
      const std::string why = Animatable(table, key, n, index);
      if (!why.empty())
      {
        return fail(why);
      }
      const vtkIllustration::Parameter p = table[static_cast<size_t>(index)];
      vtkSmartPointer<vtkObject> keep = object;
      impl.Bindings.push_back(
        { track, [p, keep, node](const double* v) { SetIfChanged(p, keep, node, v); }, p.Extra });
      return 1;
    };
    if (section == "camera")
    {
      if (!this->View)
      {
        return fail("the animation has no view (SetView)");
      }
      vtkIllustration::ParameterTable table;
      vtkIllustrationView::GetCameraParameters(table);
      if (!bindTable(table, this->View->GetCamera(), rest, ""))
      {
        return 0;
      }
    }
    else if (section == "strokes")
    {
      if (!this->StyleFilter)
      {
        return fail("the animation has no style filter (SetStyleFilter)");
      }
      vtkIllustration::ParameterTable table;
      vtkLineStyleFilter::GetParameters(table);
      if (!bindTable(table, this->StyleFilter, rest, ""))
      {
        return 0;
      }
    }
    else if (section == "attributes")
    {
      const size_t last = rest.rfind('.');
      const std::string name = rest.substr(0, last),
                        which = last == std::string::npos ? "" : rest.substr(last + 1);
      if (!this->EffectFilter)
      {
        return fail("the animation has no effect filter (SetEffectFilter)");
      }
      if (name.empty() || (which != "base" && which != "max") || n != 1)
      {
        return fail("attribute tracks are attributes.NAME.base or attributes.NAME.max, one "
                    "component");
      }
      vtkSmartPointer<vtkIllustrativeEffectFilter> filter = this->EffectFilter;
      impl.Bindings.push_back({ track,
        [filter, name, which](const double* v)
        {
          double base = filter->GetAttributeBase(name.c_str());
          double max = filter->GetAttributeMaximum(name.c_str());
          (which == "base" ? base : max) = v[0];
          if (vtkIllustrativeEffectFilter::CheckAttributeRange(name.c_str(), base, max).empty() &&
            (base != filter->GetAttributeBase(name.c_str()) ||
              max != filter->GetAttributeMaximum(name.c_str())))
          {
            filter->SetAttributeRange(name.c_str(), base, max);
          }
        } });
    }
    else if (section == "effects")
    {
      if (!this->EffectFilter || !this->EffectFilter->GetEffect())
      {
        return fail("the animation has no effect filter with effects (SetEffectFilter)");
      }
      std::vector<vtkIllustrativeEffect*> effects;
      NamedEffects(this->EffectFilter->GetEffect(), effects, 0);
      vtkIllustrativeEffect* effect = nullptr;
      std::string key;
      for (vtkIllustrativeEffect* e : effects) // the longest name that the path starts with
      {
        const std::string name = e->GetName();
        if (rest.size() > name.size() + 1 && rest.compare(0, name.size(), name) == 0 &&
          rest[name.size()] == '.' &&
          (!effect || name.size() > std::string(effect->GetName()).size()))
        {
          effect = e;
          key = rest.substr(name.size() + 1);
        }
      }
      if (!effect)
      {
        return fail("no effect of that name in the effect hierarchy");
      }
      if (key.compare(0, 3, "fP[") == 0 && key.back() == ']')
      {
        const int node = std::atoi(key.substr(3).c_str());
        vtkPiecewiseFunction* f = effect->GetTransferFunction();
        if (!f || node < 0 || node >= f->GetSize() || n != 2)
        {
          return fail("fP tracks name an existing node of the effect's transfer function and "
                      "have two components [t, value]");
        }
        vtkSmartPointer<vtkPiecewiseFunction> fn = f;
        impl.Bindings.push_back({ track,
          [fn, node](const double* v)
          {
            double now[4];
            fn->GetNodeValue(node, now);
            double lo = 0, hi = 1, prev[4], next[4];
            if (node > 0)
            {
              fn->GetNodeValue(node - 1, prev);
              lo = prev[0];
            }
            if (node + 1 < fn->GetSize())
            {
              fn->GetNodeValue(node + 1, next);
              hi = next[0];
            }
            // The node stays between its neighbours, so that the order never changes.
            double t = std::min(hi, std::max(lo, v[0]));
            if (t == lo && node > 0)
            {
              t = std::nextafter(lo, HUGE_VAL);
            }
            if (t == hi && node + 1 < fn->GetSize())
            {
              t = std::nextafter(hi, -HUGE_VAL);
            }
            if (now[0] != t || now[1] != v[1])
            {
              now[0] = t;
              now[1] = v[1];
              fn->SetNodeValue(node, now);
            }
          } });
      }
      else
      {
        vtkIllustration::ParameterTable table;
        effect->GetParameters(table);
        if (!bindTable(table, effect, key, ""))
        {
          return 0;
        }
      }
    }
    else if (section == "styles")
    {
      const size_t last = rest.rfind('.');
      if (last == std::string::npos || !this->StyleFilter)
      {
        return fail("style tracks are styles.NAME.KEY and need a style filter");
      }
      const std::string name = rest.substr(0, last), key = rest.substr(last + 1);
      vtkLineStyle* style = name == "default" ? this->StyleFilter->GetDefaultStyle()
                                              : this->StyleFilter->GetObjectStyle(name.c_str());
      if (!style)
      {
        return fail("the object has no style of its own to animate");
      }
      vtkIllustration::ParameterTable table;
      vtkLineStyle::GetParameters(table);
      if (!bindTable(table, style, key, ""))
      {
        return 0;
      }
    }
    else if (section == "objects")
    {
      const size_t last = rest.rfind('.');
      const std::string name = last == std::string::npos ? "" : rest.substr(0, last);
      const std::string key = last == std::string::npos ? rest : rest.substr(last + 1);
      if (name.empty())
      {
        return fail("object tracks are objects.NAME.KEY");
      }
      if (key == "translation" || key == "rotation" || key == "scale")
      {
        if (!this->ObjectHierarchy)
        {
          return fail("the animation has no object hierarchy (SetObjectHierarchy)");
        }
        const bool rotation = key == "rotation";
        if (rotation != track->GetRotation() || n != (rotation ? 4 : 3))
        {
          return fail(rotation ? "a rotation track (SetRotation) of unit quaternions x, y, z, w"
                               : "three components");
        }
        impl.Motions[name]; // composed at each time from the base and the tracks
        Internals* in = &impl;
        impl.Bindings.push_back({ track,
          [in, name, key](const double* v)
          {
            Motion& mo = in->Motions[name];
            if (key == "translation")
            {
              std::copy(v, v + 3, mo.T.begin());
            }
            else if (key == "rotation")
            {
              std::copy(v, v + 4, mo.R.begin());
            }
            else
            {
              std::copy(v, v + 3, mo.S.begin());
            }
          } });
        continue;
      }
      if (!this->StyleFilter)
      {
        return fail("the animation has no style filter (SetStyleFilter)");
      }
      vtkIllustration::ParameterTable table;
      vtkLineStyleFilter::GetObjectParameters(table);
      if (!bindTable(table, this->StyleFilter, key, name))
      {
        return 0;
      }
    }
    else
    {
      return fail("unknown section '" + section +
        "' (use camera, strokes, attributes, effects, styles, objects)");
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationAnimation::SetTime(double time)
{
  if (!this->Bind())
  {
    vtkErrorMacro(<< "Cannot animate: " << this->LastError << ".");
    return 0;
  }
  Internals& impl = *this->Impl;
  // Motions start from their bases each time; their tracks then set what they drive.
  for (auto& kv : impl.Motions)
  {
    auto base = impl.Bases.find(kv.first);
    kv.second = base != impl.Bases.end() ? base->second : Motion();
  }
  std::vector<double> v;
  for (const Binding& b : impl.Bindings)
  {
    v.assign(static_cast<size_t>(b.Track->GetNumberOfComponents()), 0.0);
    if (b.Track->Evaluate(time, v.data()))
    {
      const std::string why = b.Check ? b.Check(v.data()) : std::string();
      if (!why.empty())
      {
        this->LastError = std::string(b.Track->GetTarget() ? b.Track->GetTarget() : "") + ": " +
          why + " at time " + std::to_string(time);
        vtkErrorMacro(<< "Cannot animate: " << this->LastError << ".");
        return 0;
      }
      b.Apply(v.data());
    }
  }
  for (const auto& kv : impl.Motions)
  {
    double m[16];
    Compose(kv.second, m);
    const std::string why = vtkIllustrationObjectHierarchy::CheckTransform(m);
    if (!why.empty())
    {
      this->LastError = "the transform of " + kv.first.substr(0, 200) + " " + why + " at time " +
        std::to_string(time);
      vtkErrorMacro(<< "Cannot animate: " << this->LastError << ".");
      return 0;
    }
    double now[16];
    const bool has = this->ObjectHierarchy->GetTransform(kv.first.c_str(), now);
    if (!has || !std::equal(m, m + 16, now))
    {
      this->ObjectHierarchy->SetTransform(kv.first.c_str(), m);
    }
  }
  for (const auto& source : this->Impl->MeshSources)
  {
    source->SetTime(time); // modified only when some object deforms
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationAnimation::SetFrame(int frame)
{
  if (this->AdvanceStyleFrame && this->StyleFilter)
  {
    this->StyleFilter->SetFrame(frame);
  }
  return this->SetTime(this->StartTime + frame / this->FrameRate);
}

//------------------------------------------------------------------------------
void vtkIllustrationAnimation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EffectFilter: " << this->EffectFilter << "\n";
  os << indent << "StyleFilter: " << this->StyleFilter << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "MeshSources: " << this->Impl->MeshSources.size() << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
  os << indent << "AdvanceStyleFrame: " << this->AdvanceStyleFrame << "\n";
  os << indent << "Tracks: " << this->Impl->Tracks.size() << "\n";
  for (const auto& t : this->Impl->Tracks)
  {
    os << indent.GetNextIndent() << (t->GetTarget() ? t->GetTarget() : "(no target)") << ": "
       << t->GetNumberOfKeys() << " keys\n";
  }
}
