// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineStyleFilter.h"

#include "vtkIllustrationSetters.h"

#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationMessages.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationProjection.h"
#include "vtkIllustrationView.h"
#include "vtkLineStyle.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkLineStyleFilter);
vtkCxxSetObjectMacro(vtkLineStyleFilter, View, vtkIllustrationView);
vtkCxxSetObjectMacro(vtkLineStyleFilter, ObjectHierarchy, vtkIllustrationObjectHierarchy);

namespace
{
// Reproducible pseudo-random numbers in [-1, 1] from a seed and an index.
double Random(uint64_t seed, uint64_t i)
{
  uint64_t z = seed + 0x9e3779b97f4a7c15ull * (i + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

uint64_t Seed(int object, int path, int frame, int stroke)
{
  uint64_t h = 1469598103934665603ull;
  for (int v : { object, path, frame, stroke })
  {
    h = (h ^ static_cast<uint32_t>(v)) * 0x100000001b3ull;
  }
  return h;
}

// The seed of a stroke's hand-drawn variation (Irregularity, Pressure, EndVariation),
// which does not depend on the frame.
uint64_t HandSeed(int object, int path, int stroke, int what)
{
  return Seed(object, path, std::numeric_limits<int>::min() + what, stroke);
}

// Smooth value noise in [-1, 1]: random values at whole x joined by a Catmull-Rom cubic
// (C1; it overshoots its knots by at most a quarter, hence the scale 0.8). With
// period > 0 it repeats every `period` knots (closed paths).
double Noise(uint64_t seed, double x, int64_t period)
{
  if (!(std::fabs(x) < 1e15))
  {
    return 0.0;
  }
  const double f = std::floor(x), u = x - f;
  const int64_t j = static_cast<int64_t>(f);
  auto knot = [&](int64_t i)
  {
    if (period > 0)
    {
      i %= period;
      i += i < 0 ? period : 0;
    }
    return 0.8 * Random(seed, static_cast<uint64_t>(i) + (uint64_t(1) << 62));
  };
  const double p0 = knot(j - 1), p1 = knot(j), p2 = knot(j + 1), p3 = knot(j + 2);
  return 0.5 *
    (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u +
      (3 * (p1 - p2) + p3 - p0) * u * u * u);
}

// Stroke attributes keep float precision.
inline double F32(double v)
{
  return static_cast<double>(static_cast<float>(v));
}

// A point of a reconstructed path with the attributes the strokes need.
struct Node
{
  double T;      // PathParameter
  double X[3];   // world position
  bool Boundary; // a cut made by visibility (not a vertex of the path)
  double Width;  // < 0: none
  double Saturation;
  double Opacity;
  double Randomness; // < 0: none (use the object's)
  double Color[3];
};

// Visible below is a vtkIllustration::VisibilityClasses value: 0 hidden, 1 visible, 2
// visible through a context object.
struct Interval
{
  double A, B;
  unsigned char Visible;
};

struct Stroke
{
  int Path, Index, Object, LineEnd;
  unsigned char Visible;
  double Dash[2] = { 0.0, 0.0 };
  std::vector<double> X, Y, W, Sat, Op, R, G, B;
};

// An object's settings after inheritance; Style is null for an object drawn as its
// lines are.
struct ResolvedObject
{
  vtkLineStyle* Style;
  double Width, Saturation, Randomness;
  vtkLineStyle* MorphTarget;
  double MorphWeight;
  double Color[3]; // Color[0] < 0: none (the style's colour, or LineColor)
  int HiddenMode;  // how its hidden lines are drawn
};

// Grid samples of one path at most (about 400,000 pixels of path at the default spacing).
constexpr size_t MaxSamplesPerPath = size_t(1) << 18;

// The shortest dash or gap, in output units, and the most dashes in one visibility
// interval (a path of MaxSamplesPerPath samples at the widest spacing holds fewer).
constexpr double MinimumDash = 0.25;
constexpr double MaxDashesPerInterval = 1 << 22;

// A visibility piece of a path.
struct Piece
{
  vtkIdType Cell;
  std::vector<vtkIdType> Ids;
  unsigned char Visible;
};

// The input arrays the strokes read.
struct Arrays
{
  vtkDataArray *PathId, *Parameter, *VisibleC, *VisibleP, *ObjectC, *ObjectP, *Length, *Closed;
  vtkDataArray *Width, *Saturation, *Opacity, *Color, *Randomness, *Morph;
  double ColorScale = 1.0;
  vtkStringArray* Names;

  explicit Arrays(vtkPolyData* input)
  {
    vtkPointData* pd = input->GetPointData();
    vtkCellData* cd = input->GetCellData();
    this->PathId = pd->GetArray(vtkIllustration::PathIdArray);
    this->Parameter = pd->GetArray(vtkIllustration::PathParameterArray);
    this->VisibleC = cd->GetArray(vtkIllustration::VisibleArray);
    this->VisibleP = pd->GetArray(vtkIllustration::VisibleArray);
    this->ObjectC = cd->GetArray(vtkIllustration::ObjectIdArray);
    this->ObjectP = pd->GetArray(vtkIllustration::ObjectIdArray);
    this->Length = cd->GetArray(vtkIllustration::PathLengthArray);
    this->Closed = cd->GetArray(vtkIllustration::ClosedArray);
    this->Width = pd->GetArray(vtkIllustration::WidthArray);
    this->Saturation = pd->GetArray(vtkIllustration::SaturationArray);
    this->Opacity = pd->GetArray(vtkIllustration::OpacityArray);
    this->Color = vtkIllustration::GetColorArray(pd, this->ColorScale);
    // An effect may drive the randomness point by point (output units).
    this->Randomness = pd->GetArray(vtkIllustration::RandomnessArray);
    this->Morph = pd->GetArray(vtkIllustration::StyleMorphArray);
    this->Names = vtkStringArray::SafeDownCast(
      input->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray));
  }

  // The object of a line cell: its cell ObjectId, else its first point's, else 0.
  int ObjectOf(vtkIdType cell, const vtkIdType* ids) const
  {
    return this->ObjectC ? static_cast<int>(this->ObjectC->GetComponent(cell, 0))
      : this->ObjectP    ? static_cast<int>(this->ObjectP->GetComponent(ids[0], 0))
                         : 0;
  }

  // Every object the lines belong to.
  std::set<int> Objects(vtkPolyData* input) const
  {
    std::set<int> objects;
    vtkIdType n;
    const vtkIdType* ids;
    vtkIdType cell = input->GetNumberOfVerts();
    vtkCellArray* lines = input->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++cell)
    {
      if (n > 0)
      {
        objects.insert(this->ObjectOf(cell, ids));
        if (this->ObjectP)
        {
          objects.insert(static_cast<int>(this->ObjectP->GetComponent(ids[0], 0)));
        }
      }
    }
    return objects;
  }

  // The piece's visibility class (any other nonzero value is visible).
  unsigned char IsVisible(vtkIdType cell, vtkIdType n, const vtkIdType* ids) const
  {
    const double v = this->VisibleC ? this->VisibleC->GetComponent(cell, 0)
      : this->VisibleP              ? this->VisibleP->GetComponent(ids[n / 2], 0)
                                    : 1.0;
    return static_cast<unsigned char>(vtkIllustration::VisibilityClassOf(v));
  }
};

// The pieces of the input, grouped by path.
struct Paths
{
  std::map<int, std::vector<Piece>> Pieces;
  std::map<int, double> Length;
  std::map<int, bool> Closed;
  std::map<int, int> Object;

  void Collect(vtkPolyData* input, const Arrays& in)
  {
    vtkIdType n;
    const vtkIdType* ids;
    vtkIdType cell = input->GetNumberOfVerts();
    vtkCellArray* lines = input->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++cell)
    {
      if (n < 2)
      {
        continue;
      }
      const int path = static_cast<int>(in.PathId->GetComponent(ids[0], 0));
      this->Pieces[path].push_back(
        { cell, std::vector<vtkIdType>(ids, ids + n), in.IsVisible(cell, n, ids) });
      double len = 0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        len = std::max(len, in.Parameter->GetComponent(ids[k], 0));
      }
      double& L = this->Length[path];
      L = std::max(L, in.Length ? in.Length->GetComponent(cell, 0) : len);
      L = std::max(L, len);
      this->Closed[path] = in.Closed ? in.Closed->GetComponent(cell, 0) != 0 : false;
      this->Object[path] = in.ObjectOf(cell, ids);
    }
  }
};

// The length in output units of every path's image (all its pieces, hidden ones too):
// what MinimumPathLength is measured against.
std::map<int, double> ImageLengths(
  vtkPolyData* input, const Arrays& in, const vtkIllustration::Projection& proj)
{
  std::map<int, double> lengths;
  if (!in.PathId)
  {
    return lengths;
  }
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* lines = input->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
  {
    if (n < 1)
    {
      continue;
    }
    double& length = lengths[static_cast<int>(in.PathId->GetComponent(ids[0], 0))];
    double last[2] = { 0, 0 };
    bool have = false;
    for (vtkIdType j = 0; j < n; ++j)
    {
      double x[3], px, py;
      input->GetPoint(ids[j], x);
      const bool ok = proj.ToImage(x, px, py);
      if (ok && have)
      {
        length += std::hypot(px - last[0], py - last[1]);
      }
      last[0] = px;
      last[1] = py;
      have = ok;
    }
  }
  return lengths;
}

// ---- Styled paths: each path reconstructed, styled, sampled, and its visible (and
// hidden) intervals cut out, one path per task.
struct StylePaths
{
  vtkPolyData* input;
  const std::vector<int>& pathIds;
  const Paths& P;
  const std::map<int, ResolvedObject>& resolved;
  const std::map<int, vtkLineStyle*>& pathStyle;
  const Arrays& A;
  const vtkIllustration::Projection& proj;
  double ppw, step;
  int frame;
  const std::map<int, double>& ImageLength;
  double MinimumLength;
  std::vector<std::vector<Stroke>>& Results;
  vtkIllustration::AbortCheck& Abort;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const auto& paths = this->P.Pieces;
    const auto& pathLength = this->P.Length;
    const auto& pathClosed = this->P.Closed;
    const auto& pathObject = this->P.Object;
    vtkDataArray* paramP = this->A.Parameter;
    vtkDataArray* widthP = this->A.Width;
    vtkDataArray* satP = this->A.Saturation;
    vtkDataArray* opP = this->A.Opacity;
    vtkDataArray* colorP = this->A.Color;
    vtkDataArray* randomP = this->A.Randomness;
    const double colorScale = this->A.ColorScale;
    for (vtkIdType pi = begin; pi < end && !this->Abort(); ++pi)
    {
      const int path = pathIds[pi];
      std::vector<Piece> pieces = paths.at(path);
      const double L = pathLength.at(path);
      const bool closed = pathClosed.at(path);
      const int object = pathObject.at(path);
      const ResolvedObject& ro = resolved.at(object);
      vtkLineStyle* style = pathStyle.at(path);
      if (!style || !(L > 0) || ro.Width <= 0)
      {
        continue; // a point-like path, or an object drawn with width 0
      }
      const auto image = this->ImageLength.find(path);
      const double imageLength = image == this->ImageLength.end() ? HUGE_VAL : image->second;
      if (imageLength < this->MinimumLength)
      {
        continue; // a speck of scanner noise, say
      }
      std::sort(pieces.begin(), pieces.end(),
        [&](const Piece& a, const Piece& b)
        {
          const double ta = paramP->GetComponent(a.Ids.front(), 0),
                       tb = paramP->GetComponent(b.Ids.front(), 0);
          return ta < tb || (ta == tb && a.Cell < b.Cell);
        });

      // ---- Reconstruct the whole path.
      std::vector<Node> nodes;
      std::vector<Interval> intervals;
      const double eps = 1e-12 * L; // relative: a path of 1e-14 units is still a path
      for (const Piece& piece : pieces)
      {
        const size_t n = piece.Ids.size();
        for (size_t k = 0; k < n; ++k)
        {
          const vtkIdType id = piece.Ids[k];
          Node node;
          node.T = paramP->GetComponent(id, 0);
          input->GetPoint(id, node.X);
          const bool end = k == 0 || k + 1 == n;
          node.Boundary = end && node.T > eps && node.T < L - eps;
          node.Width = widthP ? widthP->GetComponent(id, 0) : -1.0;
          node.Saturation = satP ? satP->GetComponent(id, 0) : 1.0;
          node.Opacity = opP ? opP->GetComponent(id, 0) : 1.0;
          node.Randomness = randomP ? std::max(0.0, randomP->GetComponent(id, 0)) : -1.0;
          for (int c = 0; c < 3; ++c)
          {
            node.Color[c] = colorP ? colorP->GetComponent(id, c) * colorScale
              : ro.Color[0] >= 0   ? ro.Color[c]
                                   : style->GetColor()[c];
          }
          if (!nodes.empty() && node.T <= nodes.back().T + eps)
          {
            nodes.back().Boundary = nodes.back().Boundary && node.Boundary;
            continue;
          }
          nodes.push_back(node);
        }
        intervals.push_back({ paramP->GetComponent(piece.Ids.front(), 0),
          paramP->GetComponent(piece.Ids.back(), 0), piece.Visible });
      }
      if (nodes.size() < 2)
      {
        continue;
      }
      auto nodeAt = [&](double t)
      {
        // Interpolated node at parameter t (clamped to the path).
        t = std::min(nodes.back().T, std::max(nodes.front().T, t));
        size_t i = static_cast<size_t>(std::upper_bound(nodes.begin(), nodes.end(), t,
                                         [](double v, const Node& n) { return v < n.T; }) -
          nodes.begin());
        i = std::min(std::max<size_t>(i, 1), nodes.size() - 1);
        const Node& a = nodes[i - 1];
        const Node& b = nodes[i];
        const double u = b.T > a.T ? (t - a.T) / (b.T - a.T) : 0.0;
        Node r = a;
        r.T = t;
        for (int c = 0; c < 3; ++c)
        {
          r.X[c] = a.X[c] + u * (b.X[c] - a.X[c]);
          r.Color[c] = a.Color[c] + u * (b.Color[c] - a.Color[c]);
        }
        r.Width = a.Width < 0 ? -1.0 : a.Width + u * (b.Width - a.Width);
        r.Saturation = a.Saturation + u * (b.Saturation - a.Saturation);
        r.Opacity = a.Opacity + u * (b.Opacity - a.Opacity);
        r.Randomness = a.Randomness < 0 ? -1.0 : a.Randomness + u * (b.Randomness - a.Randomness);
        return r;
      };

      // ---- Samples: a fixed grid of PathParameter plus the path's own vertices.
      std::vector<double> ts;
      const double t0 = nodes.front().T, t1 = nodes.back().T;
      // At most MaxSamplesPerPath grid samples (a camera very close to a long path
      // would otherwise ask for billions); the count also bounds the loop where t is
      // too large for the step to advance it.
      const double spacing =
        (t1 - t0) / step <= MaxSamplesPerPath ? step : (t1 - t0) / MaxSamplesPerPath;
      if (spacing > 0 && std::isfinite(t0 / spacing))
      {
        size_t k = 0;
        for (double t = std::ceil(t0 / spacing) * spacing; t < t1 && k <= MaxSamplesPerPath;
             t += spacing, ++k)
        {
          ts.push_back(t);
        }
      }
      for (const Node& n : nodes)
      {
        if (!n.Boundary)
        {
          ts.push_back(n.T);
        }
      }
      ts.push_back(t0);
      ts.push_back(t1);
      std::sort(ts.begin(), ts.end());
      std::vector<double> unique;
      for (double t : ts)
      {
        if (unique.empty() || t > unique.back() + eps)
        {
          unique.push_back(t);
        }
      }
      ts.swap(unique);
      const size_t m = ts.size();
      std::vector<Node> samples(m);
      std::vector<double> px(m), py(m);
      std::vector<char> ok(m);
      for (size_t i = 0; i < m; ++i)
      {
        samples[i] = nodeAt(ts[i]);
        ok[i] = proj.ToImage(samples[i].X, px[i], py[i]) ? 1 : 0;
      }
      // 2D tangents and normals.
      std::vector<double> nx(m), ny(m), tx(m), ty(m);
      for (size_t i = 0; i < m; ++i)
      {
        size_t a = i > 0 ? i - 1 : (closed && m > 2 ? m - 2 : i);
        size_t b = i + 1 < m ? i + 1 : (closed && m > 2 ? 1 : i);
        double dx = px[b] - px[a], dy = py[b] - py[a];
        double l = std::hypot(dx, dy);
        if (!(l > 0))
        {
          dx = 1;
          dy = 0;
          l = 1;
        }
        tx[i] = dx / l;
        ty[i] = dy / l;
        nx[i] = -ty[i];
        ny[i] = tx[i];
      }

      const int strokes = style->GetNumberOfStrokes();
      const bool repeat = style->GetMapping() == vtkLineStyle::REPEAT;
      const bool cyclic = closed || repeat;
      double periods = 1.0; // style periods over the path
      if (repeat)
      {
        periods = L * ppw / style->GetPeriod();
        if (closed)
        {
          periods = std::max(1.0, std::round(periods));
        }
      }
      const double e0 = ro.Randomness;
      const std::vector<double>& cvS = style->GetS();
      const double dash = style->GetDash()[0], gap = style->GetDash()[1];
      const int lineEnd = style->GetLineEnd();
      const double taper = style->GetTaperLength();
      const double overshoot =
        lineEnd == vtkLineStyle::OVERSHOOT && !closed ? style->GetOvershoot() : 0.0;
      // The hand's variation (coherent: the same in every frame). Its noise runs along the
      // path's own parameter, so it sticks to the model like the style; on a closed path
      // it repeats a whole number of times.
      const double irregularity = style->GetIrregularity();
      const double pressure = style->GetPressure();
      const double endVariation = closed ? 0.0 : style->GetEndVariation();
      auto noiseAt = [&](uint64_t seed, double t, double wavelength)
      {
        const double knots = L * ppw / wavelength;
        if (closed)
        {
          const int64_t n =
            std::max<int64_t>(1, static_cast<int64_t>(std::llround(std::min(knots, 1e12))));
          return Noise(seed, t / L * static_cast<double>(n), n);
        }
        return Noise(seed, t * ppw / wavelength, 0);
      };
      const double period = style->GetPeriod();

      for (int k = 0; k < strokes; ++k)
      {
        const uint64_t seed = Seed(object, path, frame, k);
        // Every interpolation is linear in the control values, so the randomised style
        // is the style plus e0 times the style of unit random values: e0 may then vary
        // along the path (a Randomness array from an effect) at no extra cost.
        const std::vector<double>& cvV = style->GetV();
        std::vector<double> cvR(cvV.size());
        double jitter[4] = { 0, 0, 0, 0 };
        const bool random = e0 > 0 || randomP;
        if (random)
        {
          for (size_t c = 0; c < cvR.size(); ++c)
          {
            cvR[c] = Random(seed, c);
          }
          if (!closed)
          {
            for (int c = 0; c < 4; ++c)
            {
              jitter[c] = Random(seed, 1000 + c);
            }
          }
        }
        const double lateral = (k - 0.5 * (strokes - 1)) * style->GetStrokeSpacing();
        const uint64_t irregularSeed = HandSeed(object, path, k, 0);
        const uint64_t pressureSeed = HandSeed(object, path, k, 1);
        // Where this stroke starts and ends: the style's overshoot varied by up to
        // EndVariation either way, past the path's ends (extend) or short of them (trim,
        // at most a quarter of the path's image length at each end).
        double trim[2] = { 0.0, 0.0 }, extend[2] = { overshoot, overshoot };
        if (endVariation > 0)
        {
          const uint64_t endSeed = HandSeed(object, path, k, 2);
          for (int e = 0; e < 2; ++e)
          {
            const double run = overshoot + endVariation * Random(endSeed, static_cast<uint64_t>(e));
            trim[e] = std::min(std::max(0.0, -run), 0.25 * L * ppw);
            extend[e] = std::max(0.0, run);
          }
        }
        const double s0 = t0 + trim[0] / ppw, s1 = t1 - trim[1] / ppw;
        // Styled samples.
        std::vector<double> qx(m), qy(m), qw(m);
        for (size_t i = 0; i < m; ++i)
        {
          const double t = ts[i];
          const double u = (t - t0) / std::max(L, 1e-300);
          double s = (repeat ? u * periods : u) + k * style->GetStrokePhase();
          const double e = samples[i].Randomness >= 0 ? samples[i].Randomness : e0;
          double v = style->GetAmplitude() *
              vtkLineStyle::EvaluateValues(cvS, cvV, style->GetInterpolation(), s, cyclic) +
            lateral;
          if (random && e > 0)
          {
            // e0 is in output units: the amplitude does not scale it.
            v += e * vtkLineStyle::EvaluateValues(cvS, cvR, style->GetInterpolation(), s, cyclic);
          }
          if (irregularity > 0)
          {
            // Two octaves at wavelengths that share no period with the style's.
            v += irregularity *
              (0.7 * noiseAt(irregularSeed, t, 0.45 * period) +
                0.3 * noiseAt(irregularSeed + 1, t, 0.17 * period));
          }
          const double fu = closed ? 0.0 : u;
          const double je = random ? e : 0.0;
          qx[i] = px[i] + v * nx[i] + je * ((1 - fu) * jitter[0] + fu * jitter[2]);
          qy[i] = py[i] + v * ny[i] + je * ((1 - fu) * jitter[1] + fu * jitter[3]);
          double w = samples[i].Width >= 0 ? samples[i].Width : style->GetWidth();
          w *= ro.Width;
          if (style->GetCalligraphy() > 0)
          {
            const double a = std::atan2(-ty[i], tx[i]) - style->GetToolAngle() * M_PI / 180.0;
            w *= (1.0 - style->GetCalligraphy()) + style->GetCalligraphy() * std::fabs(std::sin(a));
          }
          if (lineEnd == vtkLineStyle::TAPERED && !closed && taper > 0)
          {
            const double fromEnd = std::max(0.0, std::min(t - s0, s1 - t)) * ppw;
            w *= std::min(1.0, fromEnd / taper);
          }
          if (pressure > 0)
          {
            w *= 1.0 + 0.45 * pressure * noiseAt(pressureSeed, t, 1.3 * period);
            if (!closed)
            {
              // Set down and lifted: lighter over the first and last 8 output units.
              const double fromEnd = std::max(0.0, std::min(t - s0, s1 - t)) * ppw;
              w *= 1.0 - 0.5 * pressure * std::max(0.0, 1.0 - fromEnd / 8.0);
            }
          }
          qw[i] = w;
        }
        // Cut the intervals out of the styled path.
        auto emit = [&](double a, double b, unsigned char visible)
        {
          if (!(b > a))
          {
            return;
          }
          Stroke st;
          st.Path = path;
          st.Index = k;
          st.Object = object;
          st.Visible = visible;
          st.LineEnd = lineEnd;
          auto push = [&](double x, double y, double w, const Node& n)
          {
            st.X.push_back(x);
            st.Y.push_back(y);
            st.W.push_back(F32(w));
            st.Sat.push_back(F32(n.Saturation * ro.Saturation));
            st.Op.push_back(F32(n.Opacity));
            st.R.push_back(F32(n.Color[0]));
            st.G.push_back(F32(n.Color[1]));
            st.B.push_back(F32(n.Color[2]));
          };
          auto at = [&](double t)
          {
            // The styled path at t: interpolated between the samples around it.
            size_t i = static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
            i = std::min(std::max<size_t>(i, 1), m - 1);
            const double u = ts[i] > ts[i - 1]
              ? std::min(1.0, std::max(0.0, (t - ts[i - 1]) / (ts[i] - ts[i - 1])))
              : 0.0;
            Node n = nodeAt(t);
            push(qx[i - 1] + u * (qx[i] - qx[i - 1]), qy[i - 1] + u * (qy[i] - qy[i - 1]),
              qw[i - 1] + u * (qw[i] - qw[i - 1]), n);
          };
          const bool startsAtEnd = a <= t0 + eps, endsAtEnd = b >= t1 - eps;
          at(a);
          for (size_t i = 0; i < m; ++i)
          {
            if (ts[i] > a + eps && ts[i] < b - eps)
            {
              if (!ok[i])
              {
                continue;
              }
              push(qx[i], qy[i], qw[i], samples[i]);
            }
          }
          at(b);
          if ((extend[0] > 0 || extend[1] > 0) && (startsAtEnd || endsAtEnd) && st.X.size() >= 2)
          {
            // At most a quarter of the stroke's own length at each end: a short visible
            // piece does not become a tick several times its length.
            double length = 0.0;
            for (size_t i = 1; i < st.X.size(); ++i)
            {
              length += std::hypot(st.X[i] - st.X[i - 1], st.Y[i] - st.Y[i - 1]);
            }
            const double runStart = std::min(extend[0], 0.25 * length);
            const double runEnd = std::min(extend[1], 0.25 * length);
            double run = runStart;
            if (startsAtEnd && ok[0] && run > 0)
            {
              const size_t last = st.X.size();
              push(qx[0] - tx[0] * run, qy[0] - ty[0] * run, qw[0], samples[0]);
              for (auto* v : { &st.X, &st.Y, &st.W, &st.Sat, &st.Op, &st.R, &st.G, &st.B })
              {
                std::rotate(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(last), v->end());
              }
            }
            run = runEnd;
            if (endsAtEnd && ok[m - 1] && run > 0)
            {
              push(qx[m - 1] + tx[m - 1] * run, qy[m - 1] + ty[m - 1] * run, qw[m - 1],
                samples[m - 1]);
            }
          }
          if (st.X.size() >= 2)
          {
            this->Results[pi].push_back(std::move(st));
          }
        };
        for (Interval iv : intervals)
        {
          if (!iv.Visible && ro.HiddenMode == vtkLineStyleFilter::HIDDEN_OMIT)
          {
            continue;
          }
          if (s0 > t0 || s1 < t1)
          {
            // This stroke stops short of the path's ends.
            iv.A = std::max(iv.A, s0);
            iv.B = std::min(iv.B, s1);
            if (!(iv.B > iv.A))
            {
              continue;
            }
          }
          if (dash > 0 && gap > 0)
          {
            // Dashes measured along the path, so they stay on the model; a dash or gap
            // is at least 0.25 output units (shorter ones would take without bound), and
            // counted, so that a period far below the parameter's resolution still ends.
            const double dd = std::max(dash, MinimumDash), gg = std::max(gap, MinimumDash);
            const double period = (dd + gg) / ppw, on = dd / ppw;
            const double first = std::floor((iv.A - t0) / period);
            for (double k = first; k < first + MaxDashesPerInterval; ++k)
            {
              const double d0 = t0 + k * period;
              if (!(d0 < iv.B))
              {
                break;
              }
              emit(std::max(iv.A, d0), std::min(iv.B, d0 + on), iv.Visible);
            }
          }
          else
          {
            emit(iv.A, iv.B, iv.Visible);
          }
        }
      }
    }
  }
};

// ---- Objects drawn without a style: each visibility piece projected as it is (split
// where it passes behind the eye).
void PlainStrokes(vtkPolyData* input, const Arrays& in, const vtkIllustration::Projection& proj,
  const std::map<int, ResolvedObject>& resolved, double lineWidth, const double lineColor[3],
  const std::map<int, double>& imageLength, double minimumLength, std::vector<Stroke>& out)
{
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType cell = input->GetNumberOfVerts();
  vtkCellArray* lines = input->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++cell)
  {
    if (n < 2)
    {
      continue;
    }
    const int object = in.ObjectOf(cell, ids);
    auto it = resolved.find(object);
    if (it == resolved.end() || it->second.Style || it->second.Width <= 0)
    {
      continue;
    }
    const ResolvedObject& ro = it->second;
    const unsigned char visible = in.IsVisible(cell, n, ids);
    if (!visible && ro.HiddenMode == vtkLineStyleFilter::HIDDEN_OMIT)
    {
      continue;
    }
    if (minimumLength > 0 && in.PathId)
    {
      const auto length = imageLength.find(static_cast<int>(in.PathId->GetComponent(ids[0], 0)));
      if (length != imageLength.end() && length->second < minimumLength)
      {
        continue;
      }
    }
    Stroke st;
    st.Path = in.PathId ? static_cast<int>(in.PathId->GetComponent(ids[0], 0)) : -1;
    st.Index = 0;
    st.Object = object;
    st.Visible = visible;
    st.LineEnd = vtkLineStyle::ROUND;
    auto flush = [&]()
    {
      if (st.X.size() >= 2)
      {
        out.push_back(st);
      }
      for (auto* v : { &st.X, &st.Y, &st.W, &st.Sat, &st.Op, &st.R, &st.G, &st.B })
      {
        v->clear();
      }
    };
    for (vtkIdType j = 0; j < n; ++j)
    {
      double x[3], px, py;
      input->GetPoint(ids[j], x);
      if (!proj.ToImage(x, px, py))
      {
        flush(); // behind the eye
        continue;
      }
      st.X.push_back(px);
      st.Y.push_back(py);
      st.W.push_back((in.Width ? in.Width->GetComponent(ids[j], 0) : lineWidth) * ro.Width);
      st.Sat.push_back(
        (in.Saturation ? in.Saturation->GetComponent(ids[j], 0) : 1.0) * ro.Saturation);
      st.Op.push_back(in.Opacity ? in.Opacity->GetComponent(ids[j], 0) : 1.0);
      for (int c = 0; c < 3; ++c)
      {
        (c == 0      ? st.R
            : c == 1 ? st.G
                     : st.B)
          .push_back(in.Color    ? in.Color->GetComponent(ids[j], c) * in.ColorScale
              : ro.Color[0] >= 0 ? ro.Color[c]
                                 : lineColor[c]);
      }
    }
    flush();
  }
}

// ---- The look of hidden strokes, by their object's hidden-line mode: a dash pattern from
// each stroke's mean width, or faint (opacity x 0.35, width x 0.75); and of strokes seen
// through a context object, their opacity and width scaled. Whether any is faint.
bool HiddenLooks(const std::map<int, ResolvedObject>& resolved, double widthFactor,
  double throughOpacity, double throughWidth, std::vector<Stroke>& strokes)
{
  bool faint = false;
  for (Stroke& st : strokes)
  {
    if (st.Visible == vtkIllustration::VISIBLE_THROUGH_CONTEXT)
    {
      for (double& a : st.Op)
      {
        a = std::min(1.0, std::max(0.0, a)) * throughOpacity;
      }
      for (double& w : st.W)
      {
        w *= throughWidth;
      }
      faint |= throughOpacity != 1.0;
      continue;
    }
    if (st.Visible)
    {
      continue;
    }
    const auto it = resolved.find(st.Object);
    const int mode = it == resolved.end() ? vtkLineStyleFilter::HIDDEN_OMIT : it->second.HiddenMode;
    const bool dashed =
      mode == vtkLineStyleFilter::HIDDEN_DASHED || mode == vtkLineStyleFilter::HIDDEN_DASHED_FAINT;
    const bool fade =
      mode == vtkLineStyleFilter::HIDDEN_FAINT || mode == vtkLineStyleFilter::HIDDEN_DASHED_FAINT;
    faint |= fade;
    for (double& w : st.W)
    {
      w *= widthFactor;
    }
    if (dashed)
    {
      double mean = 0;
      for (double w : st.W)
      {
        mean += std::isfinite(w) && w > 0 ? w : 0.0;
      }
      mean /= static_cast<double>(st.W.size());
      st.Dash[0] = std::max(3.0, 3.0 * mean);
      st.Dash[1] = std::max(2.0, 2.0 * mean);
    }
    if (fade)
    {
      for (double& a : st.Op)
      {
        a = std::min(1.0, std::max(0.0, a)) * 0.35;
      }
      for (double& w : st.W)
      {
        w *= 0.75;
      }
    }
  }
  return faint;
}

// ---- The output strokes.
void Assemble(const std::vector<const std::vector<Stroke>*>& lists, bool saturation, bool opacity,
  vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> pathP, strokeP, objP, pathC, strokeC, objC;
  vtkNew<vtkUnsignedCharArray> visP, visC, endC;
  vtkNew<vtkDoubleArray> widthO, satO, opO, colorO, dashC;
  pathP->SetName(vtkIllustration::PathIdArray);
  pathC->SetName(vtkIllustration::PathIdArray);
  strokeP->SetName(vtkIllustration::StrokeIndexArray);
  strokeC->SetName(vtkIllustration::StrokeIndexArray);
  objP->SetName(vtkIllustration::ObjectIdArray);
  objC->SetName(vtkIllustration::ObjectIdArray);
  visP->SetName(vtkIllustration::VisibleArray);
  visC->SetName(vtkIllustration::VisibleArray);
  endC->SetName(vtkIllustration::LineEndArray);
  widthO->SetName(vtkIllustration::WidthArray);
  satO->SetName(vtkIllustration::SaturationArray);
  opO->SetName(vtkIllustration::OpacityArray);
  colorO->SetName(vtkIllustration::ColorArray);
  colorO->SetNumberOfComponents(3);
  dashC->SetName(vtkIllustration::DashArray);
  dashC->SetNumberOfComponents(2);
  std::vector<vtkIdType> ids;
  for (const auto* list : lists)
  {
    for (const Stroke& st : *list)
    {
      ids.clear();
      for (size_t i = 0; i < st.X.size(); ++i)
      {
        ids.push_back(points->InsertNextPoint(st.X[i], st.Y[i], 0.0));
        pathP->InsertNextValue(st.Path);
        strokeP->InsertNextValue(st.Index);
        objP->InsertNextValue(st.Object);
        visP->InsertNextValue(st.Visible);
        widthO->InsertNextValue(st.W[i]);
        satO->InsertNextValue(st.Sat[i]);
        opO->InsertNextValue(st.Op[i]);
        colorO->InsertNextTuple3(st.R[i], st.G[i], st.B[i]);
      }
      cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      pathC->InsertNextValue(st.Path);
      strokeC->InsertNextValue(st.Index);
      objC->InsertNextValue(st.Object);
      visC->InsertNextValue(st.Visible);
      endC->InsertNextValue(static_cast<unsigned char>(st.LineEnd));
      dashC->InsertNextTuple2(st.Dash[0], st.Dash[1]);
    }
  }
  output->SetPoints(points);
  output->SetLines(cells);
  vtkPointData* opd = output->GetPointData();
  opd->AddArray(pathP);
  opd->AddArray(strokeP);
  opd->AddArray(objP);
  opd->AddArray(visP);
  opd->AddArray(widthO);
  if (saturation)
  {
    opd->AddArray(satO);
  }
  if (opacity)
  {
    opd->AddArray(opO);
  }
  opd->AddArray(colorO);
  vtkCellData* ocd = output->GetCellData();
  ocd->AddArray(pathC);
  ocd->AddArray(strokeC);
  ocd->AddArray(objC);
  ocd->AddArray(visC);
  ocd->AddArray(endC);
  ocd->AddArray(dashC);
}
}

//------------------------------------------------------------------------------
vtkLineStyleFilter::vtkLineStyleFilter() = default;

//------------------------------------------------------------------------------
vtkLineStyleFilter::~vtkLineStyleFilter()
{
  this->SetView(nullptr);
  this->SetObjectHierarchy(nullptr);
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::SetDefaultStyle(vtkLineStyle* style)
{
  if (style != this->DefaultStyle)
  {
    this->DefaultStyle = style;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::SetObjectStyle(const char* object, vtkLineStyle* style)
{
  if (object)
  {
    this->AssignObjectSetting(this->Objects[object].Style, vtkSmartPointer<vtkLineStyle>(style));
  }
}

void vtkLineStyleFilter::SetObjectWidth(const char* object, double factor)
{
  if (object)
  {
    this->AssignObjectSetting(this->Objects[object].Width, std::max(0.0, factor));
  }
}

void vtkLineStyleFilter::SetObjectHiddenLineMode(const char* object, int mode)
{
  if (object)
  {
    this->AssignObjectSetting(
      this->Objects[object].HiddenMode, mode < 0 ? -1 : std::min(mode, int(HIDDEN_DASHED_FAINT)));
  }
}

int vtkLineStyleFilter::GetObjectHiddenLineMode(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? -1 : it->second.HiddenMode;
}

void vtkLineStyleFilter::SetObjectSaturation(const char* object, double factor)
{
  if (object)
  {
    this->AssignObjectSetting(
      this->Objects[object].Saturation, std::min(1.0, std::max(0.0, factor)));
  }
}

void vtkLineStyleFilter::SetObjectRandomness(const char* object, double e0)
{
  if (object)
  {
    this->AssignObjectSetting(this->Objects[object].Randomness, std::max(0.0, e0));
  }
}

void vtkLineStyleFilter::SetObjectColor(const char* object, double r, double g, double b)
{
  if (!object)
  {
    return;
  }
  if (!std::isfinite(r) || !std::isfinite(g) || !std::isfinite(b))
  {
    vtkErrorMacro(<< "An object's colour must be finite numbers; it is kept.");
    return;
  }
  ObjectSettings& o = this->Objects[object];
  const double rgb[3] = { std::min(1.0, std::max(0.0, r)), std::min(1.0, std::max(0.0, g)),
    std::min(1.0, std::max(0.0, b)) };
  if (!std::equal(rgb, rgb + 3, o.Color))
  {
    std::copy(rgb, rgb + 3, o.Color);
    this->Modified();
  }
}

bool vtkLineStyleFilter::GetObjectColor(const char* object, double rgb[3]) const
{
  auto it = this->Objects.find(object ? object : "");
  if (it == this->Objects.end() || it->second.Color[0] < 0)
  {
    return false;
  }
  std::copy(it->second.Color, it->second.Color + 3, rgb);
  return true;
}

void vtkLineStyleFilter::SetObjectMorph(const char* object, vtkLineStyle* target, double weight)
{
  if (object)
  {
    ObjectSettings& o = this->Objects[object];
    this->AssignObjectSetting(o.MorphTarget, vtkSmartPointer<vtkLineStyle>(target));
    this->AssignObjectSetting(o.MorphWeight, std::min(1.0, std::max(0.0, weight)));
  }
}

void vtkLineStyleFilter::SetObjectMorphWeight(const char* object, double weight)
{
  if (object)
  {
    this->AssignObjectSetting(
      this->Objects[object].MorphWeight, std::min(1.0, std::max(0.0, weight)));
  }
}

const char* vtkLineStyleFilter::GetObjectSettingsName(int i) const
{
  if (i < 0 || i >= static_cast<int>(this->Objects.size()))
  {
    return nullptr;
  }
  auto it = this->Objects.begin();
  std::advance(it, i);
  return it->first.c_str();
}

vtkLineStyle* vtkLineStyleFilter::GetObjectStyle(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? nullptr : it->second.Style.Get();
}

double vtkLineStyleFilter::GetObjectWidth(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? -1.0 : it->second.Width;
}

double vtkLineStyleFilter::GetObjectSaturation(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? -1.0 : it->second.Saturation;
}

double vtkLineStyleFilter::GetObjectRandomness(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? -1.0 : it->second.Randomness;
}

vtkLineStyle* vtkLineStyleFilter::GetObjectMorphTarget(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? nullptr : it->second.MorphTarget.Get();
}

double vtkLineStyleFilter::GetObjectMorphWeight(const char* object) const
{
  auto it = this->Objects.find(object ? object : "");
  return it == this->Objects.end() ? -1.0 : it->second.MorphWeight;
}

void vtkLineStyleFilter::GetParameters(vtkIllustration::ParameterTable& table)
{
  table.push_back(vtkIllustrationChoiceParameter(
    vtkLineStyleFilter, "hidden", HiddenLineMode, "omit", "dashed", "faint", "dashed_faint"));
  table.push_back(
    vtkIllustrationNumberParameter(vtkLineStyleFilter, "hidden_width", HiddenWidthFactor)
      .AtLeast(0)
      .AtMost(10));
  table.push_back(vtkIllustrationNumberParameter(
    vtkLineStyleFilter, "through_context_opacity", ThroughContextOpacity)
                    .AtLeast(0)
                    .AtMost(1));
  table.push_back(vtkIllustrationNumberParameter(
    vtkLineStyleFilter, "through_context_width", ThroughContextWidthFactor)
                    .AtLeast(0)
                    .AtMost(10));
  table.push_back(vtkIllustrationNumberParameter(vtkLineStyleFilter, "line_width", LineWidth)
                    .AtLeast(0)
                    .AtMost(1000));
  table.push_back(vtkIllustrationVectorParameter(vtkLineStyleFilter, "line_color", 3, LineColor)
                    .AtLeast(0)
                    .AtMost(1));
  table.push_back(
    vtkIllustrationNumberParameter(vtkLineStyleFilter, "sample_spacing", SampleSpacing)
      .AtLeast(0.1)
      .AtMost(100)
      .Static());
  table.push_back(
    vtkIllustrationNumberParameter(vtkLineStyleFilter, "minimum_path_length", MinimumPathLength)
      .AtLeast(0)
      .AtMost(1e6));
}

void vtkLineStyleFilter::GetObjectParameters(vtkIllustration::ParameterTable& table)
{
  using vtkIllustration::Parameter;
  auto filter = [](vtkObject* o) { return static_cast<vtkLineStyleFilter*>(o); };
  auto setting = [filter](const char* key, double (vtkLineStyleFilter::*get)(const char*) const,
                   void (vtkLineStyleFilter::*set)(const char*, double))
  {
    return Parameter::Number(
      key,
      [filter, get](vtkObject* o, const std::string& node, double* v)
      { *v = (filter(o)->*get)(node.c_str()); },
      [filter, set](vtkObject* o, const std::string& node, const double* v)
      { (filter(o)->*set)(node.c_str(), *v); })
      .StoredWhen([filter, get](vtkObject* o, const std::string& node)
        { return (filter(o)->*get)(node.c_str()) >= 0; });
  };
  table.push_back(
    setting("width", &vtkLineStyleFilter::GetObjectWidth, &vtkLineStyleFilter::SetObjectWidth)
      .AtLeast(0));
  table.push_back(setting("saturation", &vtkLineStyleFilter::GetObjectSaturation,
    &vtkLineStyleFilter::SetObjectSaturation)
                    .AtLeast(0)
                    .AtMost(1));
  table.push_back(setting("randomness", &vtkLineStyleFilter::GetObjectRandomness,
    &vtkLineStyleFilter::SetObjectRandomness)
                    .AtLeast(0));
  Parameter weight = setting("morph_weight", &vtkLineStyleFilter::GetObjectMorphWeight,
    &vtkLineStyleFilter::SetObjectMorphWeight)
                       .AtLeast(0)
                       .AtMost(1);
  weight.IsSet = [filter](vtkObject* o, const std::string& node)
  { return filter(o)->GetObjectMorphTarget(node.c_str()) != nullptr; };
  table.push_back(weight);
  table.push_back(Parameter::Vector(
    "color", 3,
    [filter](vtkObject* o, const std::string& node, double* v)
    {
      if (!filter(o)->GetObjectColor(node.c_str(), v))
      {
        v[0] = v[1] = v[2] = 0.0;
      }
    },
    [filter](vtkObject* o, const std::string& node, const double* v)
    { filter(o)->SetObjectColor(node.c_str(), v[0], v[1], v[2]); })
                    .AtLeast(0)
                    .AtMost(1)
                    .StoredWhen(
                      [filter](vtkObject* o, const std::string& node)
                      {
                        double rgb[3];
                        return filter(o)->GetObjectColor(node.c_str(), rgb);
                      }));
  table.push_back(Parameter::Choice(
    "hidden", { "omit", "dashed", "faint", "dashed_faint" },
    [filter](vtkObject* o, const std::string& node, double* v)
    { *v = std::max(0, filter(o)->GetObjectHiddenLineMode(node.c_str())); },
    [filter](vtkObject* o, const std::string& node, const double* v)
    { filter(o)->SetObjectHiddenLineMode(node.c_str(), static_cast<int>(*v)); })
                    .StoredWhen([filter](vtkObject* o, const std::string& node)
                      { return filter(o)->GetObjectHiddenLineMode(node.c_str()) >= 0; }));
}

void vtkLineStyleFilter::RemoveAllObjectSettings()
{
  if (!this->Objects.empty())
  {
    this->Objects.clear();
    this->Modified();
  }
}

void vtkLineStyleFilter::RemoveAllObjectWidths()
{
  for (auto& kv : this->Objects)
  {
    this->AssignObjectSetting(kv.second.Width, -1.0);
  }
}

void vtkLineStyleFilter::RemoveAllObjectSaturations()
{
  for (auto& kv : this->Objects)
  {
    this->AssignObjectSetting(kv.second.Saturation, -1.0);
  }
}

void vtkLineStyleFilter::RemoveAllObjectHiddenLineModes()
{
  for (auto& kv : this->Objects)
  {
    this->AssignObjectSetting(kv.second.HiddenMode, -1);
  }
}

void vtkLineStyleFilter::RemoveAllObjectColors()
{
  for (auto& kv : this->Objects)
  {
    if (kv.second.Color[0] >= 0)
    {
      std::fill(kv.second.Color, kv.second.Color + 3, -1.0);
      this->Modified();
    }
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineStyleFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->View)
  {
    t = std::max(t, this->View->GetMTime());
  }
  if (this->DefaultStyle)
  {
    t = std::max(t, this->DefaultStyle->GetMTime());
  }
  if (this->ObjectHierarchy)
  {
    t = std::max(t, this->ObjectHierarchy->GetMTime());
  }
  for (auto& kv : this->Objects)
  {
    if (kv.second.Style)
    {
      t = std::max(t, kv.second.Style->GetMTime());
    }
    if (kv.second.MorphTarget)
    {
      t = std::max(t, kv.second.MorphTarget->GetMTime());
    }
  }
  return t;
}

//------------------------------------------------------------------------------
bool vtkLineStyleFilter::HasStyles() const
{
  if (this->DefaultStyle)
  {
    return true;
  }
  for (const auto& kv : this->Objects)
  {
    if (kv.second.Style || kv.second.MorphTarget)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::ResolveObject(int object, vtkStringArray* names, vtkLineStyle*& style,
  double& width, double& saturation, double& randomness, vtkLineStyle*& morphTarget,
  double& morphWeight, double color[3], int& hiddenMode) const
{
  style = morphTarget = nullptr;
  width = saturation = randomness = morphWeight = -1;
  hiddenMode = -1;
  color[0] = color[1] = color[2] = -1;
  std::string key = names && object >= 0 && object < names->GetNumberOfValues()
    ? std::string(names->GetValue(object))
    : std::to_string(object);
  if (!this->Objects.count(key) && this->Objects.count(std::to_string(object)))
  {
    key = std::to_string(object);
  }
  for (int depth = 0; depth < 1024 && !key.empty(); ++depth)
  {
    auto o = this->Objects.find(key);
    const char* parent =
      this->ObjectHierarchy ? this->ObjectHierarchy->GetParent(key.c_str()) : nullptr;
    key = parent ? parent : "";
    if (o == this->Objects.end())
    {
      continue;
    }
    const ObjectSettings& s = o->second;
    style = style ? style : s.Style.Get();
    width = width < 0 ? s.Width : width;
    saturation = saturation < 0 ? s.Saturation : saturation;
    randomness = randomness < 0 ? s.Randomness : randomness;
    hiddenMode = hiddenMode < 0 ? s.HiddenMode : hiddenMode;
    if (color[0] < 0 && s.Color[0] >= 0)
    {
      std::copy(s.Color, s.Color + 3, color);
    }
    if (!morphTarget && s.MorphTarget)
    {
      morphTarget = s.MorphTarget;
      morphWeight = s.MorphWeight;
    }
  }
  style = style ? style : this->DefaultStyle.Get(); // may be none: the lines as they are
  hiddenMode = hiddenMode < 0 ? this->HiddenLineMode : hiddenMode;
  width = width < 0 ? 1.0 : width;
  saturation = saturation < 0 ? 1.0 : saturation;
  if (randomness < 0)
  {
    randomness = style ? style->GetRandomness() : 0.0;
  }
}

//------------------------------------------------------------------------------
namespace
{
vtkLineStyle* MorphedStyle(const ResolvedObject& ro, const std::vector<Piece>& pieces,
  vtkDataArray* morphP, int object,
  std::map<std::pair<int, int>, vtkSmartPointer<vtkLineStyle>>& morphs, std::string& error)
{
  // One morphed style per object and weight (1/64 steps); a StyleMorph array gives the
  // weight of a path as its mean.
  double w = ro.MorphWeight;
  if (morphP)
  {
    double sum = 0;
    long count = 0;
    for (const auto& piece : pieces)
    {
      for (vtkIdType id : piece.Ids)
      {
        sum += morphP->GetComponent(id, 0);
        ++count;
      }
    }
    w = count ? sum / count : w;
  }
  const int level = static_cast<int>(std::lround(std::min(1.0, std::max(0.0, w)) * 64));
  auto& m = morphs[{ object, level }];
  if (!m)
  {
    m = vtk::TakeSmartPointer(vtkLineStyle::Morph(ro.Style, ro.MorphTarget, level / 64.0));
    if (!m)
    {
      error = "Cannot morph the style of object " + std::to_string(object) + ": " +
        vtkLineStyle::GetLastMorphError() + ".";
      return nullptr;
    }
  }
  return m;
}
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::WarnUnmatchedObjectSettings(vtkStringArray* names)
{
  if (!names || this->Objects.empty())
  {
    return; // (lines without object names: settings are by number)
  }
  // The keys ResolveObject looks an object up by: its name and its number.
  std::set<std::string> known;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    known.insert(names->GetValue(i));
    known.insert(std::to_string(i));
  }
  std::vector<std::string> unmatched;
  for (const auto& kv : this->Objects)
  {
    const std::string& name = kv.first;
    if (!known.count(name) &&
      !(this->ObjectHierarchy && this->ObjectHierarchy->HasNode(name.c_str())) &&
      this->UnmatchedWarned.insert(name).second)
    {
      unmatched.push_back(name);
    }
  }
  if (!unmatched.empty())
  {
    const bool several = unmatched.size() > 1;
    vtkWarningMacro(<< "Per-object settings for " << vtkIllustration::QuotedNames(unmatched)
                    << ": no object of the scene and no node of the object hierarchy has "
                    << (several ? "these names" : "that name") << ", so "
                    << (several ? "they apply" : "it applies") << " to nothing.");
  }
}

//------------------------------------------------------------------------------
int vtkLineStyleFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const std::string why = this->View ? this->View->Validate() : std::string("no view (SetView)");
  if (!why.empty())
  {
    vtkErrorMacro(<< "Cannot draw strokes: " << why << ".");
    return 0;
  }
  if (const std::string bad = vtkIllustration::CheckArraySizes(input); !bad.empty())
  {
    vtkErrorMacro(<< "Cannot draw strokes: " << bad << ".");
    return 0;
  }
  vtkIllustration::AbortCheck abort(this);
  const Arrays in(input);
  const bool havePaths = in.PathId && in.Parameter;
  if (!havePaths && input->GetNumberOfLines() > 0 && this->HasStyles())
  {
    vtkErrorMacro(<< "Styled lines need the point arrays PathId and PathParameter (run "
                     "vtkFeatureLineChainer first).");
    return 0;
  }

  // ---- Paths, their objects' settings (inherited), the morphed styles.
  Paths paths;
  if (havePaths)
  {
    paths.Collect(input, in);
  }
  this->WarnUnmatchedObjectSettings(in.Names);
  std::map<int, ResolvedObject> resolved;
  for (int object : in.Objects(input))
  {
    ResolvedObject& r = resolved[object];
    this->ResolveObject(object, in.Names, r.Style, r.Width, r.Saturation, r.Randomness,
      r.MorphTarget, r.MorphWeight, r.Color, r.HiddenMode);
  }
  std::map<std::pair<int, int>, vtkSmartPointer<vtkLineStyle>> morphs;
  std::map<int, vtkLineStyle*> pathStyle;
  std::vector<int> pathIds;
  bool anyPlain = false;
  for (const auto& kv : paths.Pieces)
  {
    const int path = kv.first;
    const ResolvedObject& ro = resolved.at(paths.Object.at(path));
    pathIds.push_back(path);
    anyPlain |= !ro.Style;
    pathStyle[path] = ro.Style;
    if (!ro.Style || !ro.MorphTarget)
    {
      continue;
    }
    std::string error;
    vtkLineStyle* morphed =
      MorphedStyle(ro, kv.second, in.Morph, paths.Object.at(path), morphs, error);
    if (!morphed)
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    pathStyle[path] = morphed;
  }
  this->UpdateProgress(0.2);

  // ---- Strokes: styled paths in parallel, then the objects drawn without a style.
  const vtkIllustration::Projection proj(this->View);
  const double ppw = this->View->GetPixelsPerWorldUnit();
  std::vector<std::vector<Stroke>> styled(pathIds.size());
  // Only a minimum path length needs them (a projection of every line point).
  const std::map<int, double> imageLength =
    this->MinimumPathLength > 0 ? ImageLengths(input, in, proj) : std::map<int, double>();
  this->NumberOfDroppedPaths = 0;
  for (const auto& kv : imageLength)
  {
    this->NumberOfDroppedPaths += kv.second < this->MinimumPathLength ? 1 : 0;
  }
  StylePaths style{ input, pathIds, paths, resolved, pathStyle, in, proj, ppw,
    this->SampleSpacing / ppw, this->Frame, imageLength, this->MinimumPathLength, styled, abort };
  vtkSMPTools::For(0, static_cast<vtkIdType>(pathIds.size()), style);
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  std::vector<Stroke> plain;
  if (anyPlain)
  {
    PlainStrokes(input, in, proj, resolved, this->LineWidth, this->LineColor, imageLength,
      this->MinimumPathLength, plain);
  }
  this->UpdateProgress(0.8);
  std::vector<const std::vector<Stroke>*> lists;
  bool anyStyled = false, anyHidden = false, plainSaturation = in.Saturation != nullptr;
  bool anyFaint = false;
  for (auto& list : styled)
  {
    anyFaint |= HiddenLooks(resolved, this->HiddenWidthFactor, this->ThroughContextOpacity,
      this->ThroughContextWidthFactor, list);
    anyStyled |= !list.empty();
    for (const Stroke& st : list)
    {
      anyHidden |= st.Visible != vtkIllustration::VISIBLE;
    }
    lists.push_back(&list);
  }
  anyFaint |= HiddenLooks(resolved, this->HiddenWidthFactor, this->ThroughContextOpacity,
    this->ThroughContextWidthFactor, plain);
  for (const Stroke& st : plain)
  {
    anyHidden |= st.Visible != vtkIllustration::VISIBLE;
    plainSaturation |= resolved.at(st.Object).Saturation != 1.0;
  }
  lists.push_back(&plain);

  // Styled strokes always carry Saturation; plain ones when it varies.
  const bool saturation = anyStyled || plainSaturation;
  const bool opacity = in.Opacity || (anyHidden && anyFaint);
  Assemble(lists, saturation, opacity, output);
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkIntArray> imageSpace;
  imageSpace->SetName(vtkIllustration::ImageSpaceArray);
  imageSpace->InsertNextValue(1);
  output->GetFieldData()->AddArray(imageSpace);
  // The page the strokes are for, for a writer without a view of its own.
  vtkNew<vtkDoubleArray> imageSize, dpi;
  imageSize->SetName(vtkIllustration::ImageSizeArray);
  imageSize->SetNumberOfComponents(2);
  imageSize->InsertNextTuple2(this->View->GetImageSize()[0], this->View->GetImageSize()[1]);
  dpi->SetName(vtkIllustration::DPIArray);
  dpi->InsertNextValue(this->View->GetDPI());
  output->GetFieldData()->AddArray(imageSize);
  output->GetFieldData()->AddArray(dpi);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineStyleFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkIllustration::CanHandlePieces(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::SetLineWidth(double width)
{
  vtkIllustration::SetFiniteClamped(this, "LineWidth", this->LineWidth, width, 0.0, 1000.0);
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::SetLineColor(double r, double g, double b)
{
  const double rgb[3] = { r, g, b };
  vtkIllustration::SetFinite(this, "LineColor", this->LineColor, rgb, 3);
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "View: " << this->View << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "DefaultStyle: " << this->DefaultStyle.Get() << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "LineColor: " << this->LineColor[0] << " " << this->LineColor[1] << " "
     << this->LineColor[2] << "\n";
  os << indent << "HiddenLineMode: " << this->HiddenLineMode << "\n";
  os << indent << "HiddenWidthFactor: " << this->HiddenWidthFactor << "\n";
  os << indent << "ThroughContextOpacity: " << this->ThroughContextOpacity << "\n";
  os << indent << "ThroughContextWidthFactor: " << this->ThroughContextWidthFactor << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "MinimumPathLength: " << this->MinimumPathLength << "\n";
  os << indent << "Objects with settings: " << this->Objects.size() << "\n";
}
