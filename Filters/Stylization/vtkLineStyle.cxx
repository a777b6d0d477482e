// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineStyle.h"

#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkLineStyle);

namespace
{
thread_local std::string MorphError;

double Wrap01(double s)
{
  s -= std::floor(s);
  return s >= 1.0 ? 0.0 : s;
}
}

//------------------------------------------------------------------------------
void vtkLineStyle::GetParameters(vtkIllustration::ParameterTable& table)
{
  using C = vtkLineStyle;
  table.push_back(vtkIllustrationChoiceParameter(
    C, "interpolation", Interpolation, "polyline", "bspline", "chordal_spline"));
  table.push_back(vtkIllustrationChoiceParameter(C, "mapping", Mapping, "stretch", "repeat"));
  table.push_back(vtkIllustrationNumberParameter(C, "period", Period).AtLeast(1e-3).AtMost(1e6));
  table.push_back(
    vtkIllustrationNumberParameter(C, "amplitude", Amplitude).AtLeast(-1e4).AtMost(1e4));
  table.push_back(vtkIllustrationNumberParameter(C, "strokes", NumberOfStrokes)
                    .AtLeast(1)
                    .AtMost(16)
                    .Whole()
                    .Static());
  table.push_back(
    vtkIllustrationNumberParameter(C, "stroke_spacing", StrokeSpacing).AtLeast(0).AtMost(1000));
  table.push_back(
    vtkIllustrationNumberParameter(C, "stroke_phase", StrokePhase).AtLeast(-1e3).AtMost(1e3));
  table.push_back(
    vtkIllustrationNumberParameter(C, "tool_angle", ToolAngle).AtLeast(-1e6).AtMost(1e6));
  table.push_back(
    vtkIllustrationNumberParameter(C, "calligraphy", Calligraphy).AtLeast(0).AtMost(1));
  table.push_back(vtkIllustrationChoiceParameter(
    C, "line_end", LineEnd, "butt", "round", "tapered", "overshoot"));
  table.push_back(
    vtkIllustrationNumberParameter(C, "taper_length", TaperLength).AtLeast(0).AtMost(1e6));
  table.push_back(vtkIllustrationNumberParameter(C, "overshoot", Overshoot).AtLeast(0).AtMost(1e6));
  table.push_back(vtkIllustrationVectorParameter(C, "dash", 2, Dash).AtLeast(0).AtMost(1e6));
  table.push_back(vtkIllustrationNumberParameter(C, "width", Width).AtLeast(0).AtMost(1000));
  table.push_back(vtkIllustrationVectorParameter(C, "color", 3, Color).AtLeast(0).AtMost(1));
  table.push_back(
    vtkIllustrationNumberParameter(C, "randomness", Randomness).AtLeast(0).AtMost(1e6));
  table.push_back(
    vtkIllustrationNumberParameter(C, "irregularity", Irregularity).AtLeast(0).AtMost(1e4));
  table.push_back(vtkIllustrationNumberParameter(C, "pressure", Pressure).AtLeast(0).AtMost(1));
  table.push_back(
    vtkIllustrationNumberParameter(C, "end_variation", EndVariation).AtLeast(0).AtMost(1e4));
}

//------------------------------------------------------------------------------
void vtkLineStyle::AddControlVertex(double s, double v)
{
  s = std::min(1.0, std::max(0.0, s));
  const auto it = std::upper_bound(this->S.begin(), this->S.end(), s);
  const size_t at = static_cast<size_t>(it - this->S.begin());
  this->S.insert(this->S.begin() + at, s);
  this->V.insert(this->V.begin() + at, v);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkLineStyle::RemoveAllControlVertices()
{
  if (!this->S.empty())
  {
    this->S.clear();
    this->V.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLineStyle::GetControlVertex(int i, double cv[2]) const
{
  if (i < 0 || i >= static_cast<int>(this->S.size()))
  {
    cv[0] = cv[1] = 0.0;
    return;
  }
  cv[0] = this->S[i];
  cv[1] = this->V[i];
}

//------------------------------------------------------------------------------
double vtkLineStyle::Evaluate(double s, bool cyclic) const
{
  return EvaluateValues(this->S, this->V, this->Interpolation, s, cyclic);
}

//------------------------------------------------------------------------------
double vtkLineStyle::EvaluateValues(const std::vector<double>& S, const std::vector<double>& V,
  int interpolation, double s, bool cyclic)
{
  const size_t n = S.size();
  if (n == 0)
  {
    return 0.0;
  }
  if (n == 1)
  {
    return V[0];
  }
  if (cyclic)
  {
    s = Wrap01(s);
  }
  else
  {
    s = std::min(1.0, std::max(0.0, s));
  }

  if (interpolation == BSPLINE)
  {
    // Uniform cubic B-spline function over the control values.
    auto B = [](double t, double w[4])
    {
      const double it = 1.0 - t;
      w[0] = it * it * it / 6.0;
      w[1] = (3 * t * t * t - 6 * t * t + 4) / 6.0;
      w[2] = (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6.0;
      w[3] = t * t * t / 6.0;
    };
    double w[4];
    if (cyclic)
    {
      const double u = s * n;
      const size_t j = std::min(n - 1, static_cast<size_t>(u));
      B(u - j, w);
      double v = 0;
      for (int k = 0; k < 4; ++k)
      {
        v += w[k] * V[(j + n - 1 + k) % n]; // span j runs between values j and j+1
      }
      return v;
    }
    // Open: end values tripled, so the curve starts at V[0] and ends at V[n-1].
    auto P = [&](long i)
    { return V[static_cast<size_t>(std::min<long>(std::max<long>(i - 2, 0), n - 1))]; };
    const size_t spans = n + 1;
    const double u = s * spans;
    const size_t j = std::min(spans - 1, static_cast<size_t>(u));
    B(u - j, w);
    double v = 0;
    for (int k = 0; k < 4; ++k)
    {
      v += w[k] * P(static_cast<long>(j) + k);
    }
    return v;
  }

  // Find the segment [i, i+1] holding s (on a cyclic style, the last segment wraps to
  // the first vertex at s + 1).
  const bool wraps = cyclic && (s < S[0] || s >= S[n - 1]);
  size_t i = 0;
  double s0, s1, v0, v1;
  if (!cyclic && s <= S[0])
  {
    return V[0];
  }
  if (!cyclic && s >= S[n - 1])
  {
    return V[n - 1];
  }
  double x = s;
  if (wraps)
  {
    i = n - 1;
    s0 = S[n - 1];
    s1 = S[0] + 1.0;
    v0 = V[n - 1];
    v1 = V[0];
    if (x < S[0])
    {
      x += 1.0;
    }
  }
  else
  {
    i = static_cast<size_t>(std::upper_bound(S.begin(), S.end(), s) - S.begin()) - 1;
    i = std::min(i, n - 2);
    s0 = S[i];
    s1 = S[i + 1];
    v0 = V[i];
    v1 = V[i + 1];
  }
  const double h = s1 - s0;
  if (!(h > 0))
  {
    return v1;
  }
  const double t = (x - s0) / h;
  if (interpolation == POLYLINE)
  {
    return v0 + t * (v1 - v0);
  }
  // Chordal spline: cubic Hermite with Bessel tangents from neighbouring chords.
  auto vertex = [&](long k, double& sk, double& vk)
  {
    if (cyclic)
    {
      const long m = static_cast<long>(n);
      const long w = ((k % m) + m) % m;
      sk = S[static_cast<size_t>(w)] + std::floor(static_cast<double>(k) / m);
      vk = V[static_cast<size_t>(w)];
      return true;
    }
    if (k < 0 || k >= static_cast<long>(n))
    {
      return false;
    }
    sk = S[static_cast<size_t>(k)];
    vk = V[static_cast<size_t>(k)];
    return true;
  };
  auto tangent = [&](long k)
  {
    double sp = 0, vp = 0, sc = 0, vc = 0, sn = 0, vn = 0;
    vertex(k, sc, vc);
    const bool hasPrev = vertex(k - 1, sp, vp);
    const bool hasNext = vertex(k + 1, sn, vn);
    if (hasPrev && hasNext && sc > sp && sn > sc)
    {
      const double dl = (vc - vp) / (sc - sp), dr = (vn - vc) / (sn - sc);
      return (dl * (sn - sc) + dr * (sc - sp)) / (sn - sp);
    }
    if (hasNext && sn > sc)
    {
      return (vn - vc) / (sn - sc);
    }
    if (hasPrev && sc > sp)
    {
      return (vc - vp) / (sc - sp);
    }
    return 0.0;
  };
  const long k0 = static_cast<long>(i);
  const double m0 = tangent(k0) * h, m1 = tangent(k0 + 1) * h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * v0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * v1 +
    (t3 - t2) * m1;
}

//------------------------------------------------------------------------------
void vtkLineStyle::DeepCopy(vtkLineStyle* o)
{
  if (!o || o == this)
  {
    return;
  }
  this->S = o->S;
  this->V = o->V;
  this->Interpolation = o->Interpolation;
  this->Mapping = o->Mapping;
  this->Period = o->Period;
  this->Amplitude = o->Amplitude;
  this->NumberOfStrokes = o->NumberOfStrokes;
  this->StrokeSpacing = o->StrokeSpacing;
  this->StrokePhase = o->StrokePhase;
  this->ToolAngle = o->ToolAngle;
  this->Calligraphy = o->Calligraphy;
  this->LineEnd = o->LineEnd;
  this->TaperLength = o->TaperLength;
  this->Overshoot = o->Overshoot;
  this->Dash[0] = o->Dash[0];
  this->Dash[1] = o->Dash[1];
  this->Width = o->Width;
  for (int k = 0; k < 3; ++k)
  {
    this->Color[k] = o->Color[k];
  }
  this->Randomness = o->Randomness;
  this->Irregularity = o->Irregularity;
  this->Pressure = o->Pressure;
  this->EndVariation = o->EndVariation;
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkLineStyle::GetNamedStyles()
{
  return "clean, sketchy, pen, calligraphic, dashed";
}

//------------------------------------------------------------------------------
vtkLineStyle* vtkLineStyle::NewNamedStyle(const char* name)
{
  const std::string n = name ? name : "";
  vtkLineStyle* s = vtkLineStyle::New();
  if (n == "clean")
  {
    s->SetLineEnd(ROUND);
  }
  else if (n == "sketchy")
  {
    // A quick hand drawing: two strokes that waver irregularly (a faint repeating wobble
    // under a non-periodic one), swell and thin with the pressure of the hand, and start
    // and end at different places, some past the corners and some short of them.
    s->SetInterpolation(CHORDAL_SPLINE);
    s->SetMapping(REPEAT);
    s->SetPeriod(70.0);
    const double cv[][2] = { { 0.0, 0.0 }, { 0.18, 0.9 }, { 0.41, -0.5 }, { 0.63, 0.7 },
      { 0.86, -0.8 } };
    for (const auto& c : cv)
    {
      s->AddControlVertex(c[0], c[1]);
    }
    s->SetAmplitude(0.3);
    s->SetNumberOfStrokes(2);
    s->SetStrokeSpacing(1.0);
    s->SetWidth(0.8);
    s->SetLineEnd(OVERSHOOT);
    s->SetOvershoot(5.0);
    s->SetIrregularity(1.2);
    s->SetPressure(0.5);
    s->SetEndVariation(6.0);
  }
  else if (n == "pen")
  {
    // An ink pen: one stroke, a slight unsteadiness, pressure that swells the line and
    // lightens it where the pen is set down and lifted, ends not quite at the corners.
    s->SetPeriod(90.0);
    s->SetWidth(1.4);
    s->SetLineEnd(ROUND);
    s->SetIrregularity(0.5);
    s->SetPressure(0.6);
    s->SetEndVariation(2.0);
  }
  else if (n == "calligraphic")
  {
    s->SetCalligraphy(0.85);
    s->SetToolAngle(35.0);
    s->SetWidth(3.0);
    s->SetLineEnd(TAPERED);
    s->SetTaperLength(15.0);
    s->SetIrregularity(0.3);
    s->SetPressure(0.3);
  }
  else if (n == "dashed")
  {
    s->SetDash(8.0, 5.0);
    s->SetLineEnd(BUTT);
  }
  else
  {
    s->Delete();
    return nullptr;
  }
  return s;
}

//------------------------------------------------------------------------------
const char* vtkLineStyle::GetLastMorphError()
{
  return MorphError.c_str();
}

//------------------------------------------------------------------------------
vtkLineStyle* vtkLineStyle::Morph(vtkLineStyle* a, vtkLineStyle* b, double w)
{
  MorphError.clear();
  if (!a || !b)
  {
    MorphError = "both a source and a target style are needed";
    return nullptr;
  }
  if (a->Interpolation != b->Interpolation)
  {
    MorphError = "styles with different interpolation methods cannot be morphed";
    return nullptr;
  }
  vtkLineStyle* out = vtkLineStyle::New();
  if (w <= 0.0)
  {
    out->DeepCopy(a);
    return out;
  }
  if (w >= 1.0)
  {
    out->DeepCopy(b);
    return out;
  }
  // Spare vertices: insert, on the poorer style's own curve, at the s of the richer
  // style's extra vertices (by rank), until both have as many.
  std::vector<double> sa = a->S, va = a->V, sb = b->S, vb = b->V;
  auto pad =
    [](std::vector<double>& s, std::vector<double>& v, const std::vector<double>& other, int interp)
  {
    while (s.size() < other.size())
    {
      // Split the longest gap (in s) at its middle; the value comes from the curve.
      size_t best = 0;
      double gap = -1;
      for (size_t i = 0; i + 1 < s.size(); ++i)
      {
        if (s[i + 1] - s[i] > gap)
        {
          gap = s[i + 1] - s[i];
          best = i;
        }
      }
      if (s.empty())
      {
        s.push_back(0.0);
        v.push_back(0.0);
        continue;
      }
      if (s.size() == 1 || gap <= 0)
      {
        const double at = s.size() == 1 ? (s[0] < 0.5 ? 1.0 : 0.0) : 0.5;
        const double val = vtkLineStyle::EvaluateValues(s, v, interp, at, false);
        const auto it = std::upper_bound(s.begin(), s.end(), at);
        const size_t k = static_cast<size_t>(it - s.begin());
        s.insert(s.begin() + k, at);
        v.insert(v.begin() + k, val);
        continue;
      }
      const double at = 0.5 * (s[best] + s[best + 1]);
      const double val = vtkLineStyle::EvaluateValues(s, v, interp, at, false);
      s.insert(s.begin() + best + 1, at);
      v.insert(v.begin() + best + 1, val);
    }
  };
  pad(sa, va, sb, a->Interpolation);
  pad(sb, vb, sa, a->Interpolation);
  out->DeepCopy(a);
  out->S.resize(sa.size());
  out->V.resize(sa.size());
  auto lerp = [w](double x, double y) { return x + w * (y - x); };
  for (size_t i = 0; i < sa.size(); ++i)
  {
    out->S[i] = lerp(sa[i], sb[i]);
    out->V[i] = lerp(va[i], vb[i]);
  }
  out->Period = lerp(a->Period, b->Period);
  out->Amplitude = lerp(a->Amplitude, b->Amplitude);
  out->StrokeSpacing = lerp(a->StrokeSpacing, b->StrokeSpacing);
  out->StrokePhase = lerp(a->StrokePhase, b->StrokePhase);
  out->ToolAngle = lerp(a->ToolAngle, b->ToolAngle);
  out->Calligraphy = lerp(a->Calligraphy, b->Calligraphy);
  out->TaperLength = lerp(a->TaperLength, b->TaperLength);
  out->Overshoot = lerp(a->Overshoot, b->Overshoot);
  out->Dash[0] = lerp(a->Dash[0], b->Dash[0]);
  out->Dash[1] = lerp(a->Dash[1], b->Dash[1]);
  out->Width = lerp(a->Width, b->Width);
  for (int k = 0; k < 3; ++k)
  {
    out->Color[k] = lerp(a->Color[k], b->Color[k]);
  }
  out->Randomness = lerp(a->Randomness, b->Randomness);
  out->Irregularity = lerp(a->Irregularity, b->Irregularity);
  out->Pressure = lerp(a->Pressure, b->Pressure);
  out->EndVariation = lerp(a->EndVariation, b->EndVariation);
  // Discrete parameters switch half-way.
  const vtkLineStyle* nearer = w < 0.5 ? a : b;
  out->Mapping = nearer->Mapping;
  out->NumberOfStrokes = nearer->NumberOfStrokes;
  out->LineEnd = nearer->LineEnd;
  return out;
}

//------------------------------------------------------------------------------
void vtkLineStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* interp[] = { "polyline", "bspline", "chordal_spline" };
  static const char* ends[] = { "butt", "round", "tapered", "overshoot" };
  os << indent << "Interpolation: " << interp[this->Interpolation] << "\n";
  os << indent << "ControlVertices:";
  for (size_t i = 0; i < this->S.size(); ++i)
  {
    os << " (" << this->S[i] << ", " << this->V[i] << ")";
  }
  os << "\n"
     << indent << "Mapping: " << (this->Mapping == STRETCH ? "stretch" : "repeat")
     << " Period: " << this->Period << " Amplitude: " << this->Amplitude << "\n";
  os << indent << "NumberOfStrokes: " << this->NumberOfStrokes
     << " StrokeSpacing: " << this->StrokeSpacing << " StrokePhase: " << this->StrokePhase << "\n";
  os << indent << "ToolAngle: " << this->ToolAngle << " Calligraphy: " << this->Calligraphy << "\n";
  os << indent << "LineEnd: " << ends[this->LineEnd] << " TaperLength: " << this->TaperLength
     << " Overshoot: " << this->Overshoot << "\n";
  os << indent << "Dash: " << this->Dash[0] << " " << this->Dash[1] << " Width: " << this->Width
     << " Randomness: " << this->Randomness << "\n";
  os << indent << "Irregularity: " << this->Irregularity << " Pressure: " << this->Pressure
     << " EndVariation: " << this->EndVariation << "\n";
  os << indent << "Color: " << this->Color[0] << " " << this->Color[1] << " " << this->Color[2]
     << "\n";
}
