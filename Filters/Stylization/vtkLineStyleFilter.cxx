// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineStyleFilter.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationProjection.h"
#include "vtkLineStyle.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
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
#include <map>
#include <vector>

vtkStandardNewMacro(vtkLineStyleFilter);
vtkCxxSetObjectMacro(vtkLineStyleFilter, Camera, vtkCamera);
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

// A point of a reconstructed path with the attributes the strokes need.
struct Node
{
  double T;        // PathParameter
  double X[3];     // world position
  bool Boundary;   // a cut made by visibility (not a vertex of the path)
  double Width;    // < 0: none
  double Saturation;
  double Opacity;
  double Randomness; // < 0: none (use the object's)
  double Color[3];
};

struct Interval
{
  double A, B;
  bool Visible;
};

struct Stroke
{
  int Path, Index, Object, LineEnd;
  bool Visible;
  std::vector<double> X, Y, W, Sat, Op, R, G, B;
};

struct ResolvedObject
{
  vtkLineStyle* Style;
  double Width, Saturation, Randomness;
  vtkLineStyle* MorphTarget;
  double MorphWeight;
};
}

//------------------------------------------------------------------------------
vtkLineStyleFilter::vtkLineStyleFilter()
{
  this->DefaultStyle = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("clean"));
}

//------------------------------------------------------------------------------
vtkLineStyleFilter::~vtkLineStyleFilter()
{
  this->SetCamera(nullptr);
  this->SetObjectHierarchy(nullptr);
}

//------------------------------------------------------------------------------
void vtkLineStyleFilter::SetDefaultStyle(vtkLineStyle* style)
{
  if (style && style != this->DefaultStyle)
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
    this->Objects[object].Style = style;
    this->Modified();
  }
}

void vtkLineStyleFilter::SetObjectWidth(const char* object, double factor)
{
  if (object)
  {
    this->Objects[object].Width = std::max(0.0, factor);
    this->Modified();
  }
}

void vtkLineStyleFilter::SetObjectSaturation(const char* object, double factor)
{
  if (object)
  {
    this->Objects[object].Saturation = std::min(1.0, std::max(0.0, factor));
    this->Modified();
  }
}

void vtkLineStyleFilter::SetObjectRandomness(const char* object, double e0)
{
  if (object)
  {
    this->Objects[object].Randomness = std::max(0.0, e0);
    this->Modified();
  }
}

void vtkLineStyleFilter::SetObjectMorph(const char* object, vtkLineStyle* target, double weight)
{
  if (object)
  {
    this->Objects[object].MorphTarget = target;
    this->Objects[object].MorphWeight = std::min(1.0, std::max(0.0, weight));
    this->Modified();
  }
}

void vtkLineStyleFilter::RemoveAllObjectSettings()
{
  if (!this->Objects.empty())
  {
    this->Objects.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineStyleFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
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
double vtkLineStyleFilter::PixelsPerWorldUnit(vtkCamera* camera, int imageHeight)
{
  if (!camera || imageHeight < 1)
  {
    return 1.0;
  }
  if (camera->GetParallelProjection())
  {
    return imageHeight / (2.0 * std::max(1e-300, camera->GetParallelScale()));
  }
  const double d = std::max(1e-300, camera->GetDistance());
  return imageHeight / (2.0 * d * std::tan(0.5 * camera->GetViewAngle() * M_PI / 180.0));
}

//------------------------------------------------------------------------------
int vtkLineStyleFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const std::string why = vtkIllustration::Projection::Validate(this->Camera);
  if (!why.empty())
  {
    vtkErrorMacro(<< "Cannot draw strokes: " << why << ".");
    return 0;
  }
  const int W = this->ImageSize[0], H = this->ImageSize[1];
  if (W < 1 || H < 1)
  {
    vtkErrorMacro(<< "ImageSize must be at least 1 x 1.");
    return 0;
  }
  vtkPointData* pd = input->GetPointData();
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* pathIdP = pd->GetArray(vtkIllustration::PathIdArray);
  vtkDataArray* paramP = pd->GetArray(vtkIllustration::PathParameterArray);
  if (input->GetNumberOfLines() > 0 && (!pathIdP || !paramP))
  {
    vtkErrorMacro(<< "The lines need the point arrays PathId and PathParameter (run "
                     "vtkFeatureLineChainer first).");
    return 0;
  }
  vtkDataArray* visibleC = cd->GetArray(vtkIllustration::VisibleArray);
  vtkDataArray* visibleP = pd->GetArray(vtkIllustration::VisibleArray);
  vtkDataArray* objectP = pd->GetArray(vtkIllustration::ObjectIdArray);
  vtkDataArray* lengthC = cd->GetArray(vtkIllustration::PathLengthArray);
  vtkDataArray* closedC = cd->GetArray(vtkIllustration::ClosedArray);
  vtkDataArray* widthP = pd->GetArray(vtkIllustration::WidthArray);
  vtkDataArray* satP = pd->GetArray(vtkIllustration::SaturationArray);
  vtkDataArray* opP = pd->GetArray(vtkIllustration::OpacityArray);
  double colorScale = 1.0;
  vtkDataArray* colorP = vtkIllustration::GetColorArray(pd, colorScale);
  // An effect may drive the randomness point by point (output units).
  vtkDataArray* randomP = pd->GetArray(vtkIllustration::RandomnessArray);
  auto* names = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray));

  // ---- Per-object settings, resolved through the hierarchy.
  std::map<int, ResolvedObject> resolved;
  auto resolve = [&](int object) -> const ResolvedObject& {
    auto it = resolved.find(object);
    if (it != resolved.end())
    {
      return it->second;
    }
    ResolvedObject r{ nullptr, -1, -1, -1, nullptr, -1 };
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
      const char* parent = this->ObjectHierarchy ? this->ObjectHierarchy->GetParent(key.c_str()) : nullptr;
      if (o == this->Objects.end())
      {
        key = parent ? parent : "";
        continue;
      }
      const ObjectSettings& s = o->second;
      if (!r.Style && s.Style)
      {
        r.Style = s.Style;
      }
      if (r.Width < 0 && s.Width >= 0)
      {
        r.Width = s.Width;
      }
      if (r.Saturation < 0 && s.Saturation >= 0)
      {
        r.Saturation = s.Saturation;
      }
      if (r.Randomness < 0 && s.Randomness >= 0)
      {
        r.Randomness = s.Randomness;
      }
      if (!r.MorphTarget && s.MorphTarget)
      {
        r.MorphTarget = s.MorphTarget;
        r.MorphWeight = s.MorphWeight;
      }
      key = parent ? parent : "";
    }
    if (!r.Style)
    {
      r.Style = this->DefaultStyle;
    }
    if (r.Width < 0)
    {
      r.Width = 1.0;
    }
    if (r.Saturation < 0)
    {
      r.Saturation = 1.0;
    }
    if (r.Randomness < 0)
    {
      r.Randomness = r.Style->GetRandomness();
    }
    return resolved.emplace(object, r).first->second;
  };

  // ---- Group the pieces by path.
  struct Piece
  {
    vtkIdType Cell;
    std::vector<vtkIdType> Ids;
    bool Visible;
  };
  std::map<int, std::vector<Piece>> paths;
  std::map<int, double> pathLength;
  std::map<int, bool> pathClosed;
  std::map<int, int> pathObject;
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
      const int path = static_cast<int>(pathIdP->GetComponent(ids[0], 0));
      bool visible = true;
      if (visibleC)
      {
        visible = visibleC->GetComponent(cell, 0) != 0;
      }
      else if (visibleP)
      {
        visible = visibleP->GetComponent(ids[n / 2], 0) != 0;
      }
      paths[path].push_back({ cell, std::vector<vtkIdType>(ids, ids + n), visible });
      double len = 0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        len = std::max(len, paramP->GetComponent(ids[k], 0));
      }
      double& L = pathLength[path];
      L = std::max(L, lengthC ? lengthC->GetComponent(cell, 0) : len);
      L = std::max(L, len);
      pathClosed[path] = closedC ? closedC->GetComponent(cell, 0) != 0 : false;
      pathObject[path] = objectP ? static_cast<int>(objectP->GetComponent(ids[0], 0)) : 0;
    }
  }
  for (const auto& kv : pathObject)
  {
    resolve(kv.second);
  }

  // ---- Style morphing: one morphed style per object and weight (1/64 steps).
  vtkDataArray* morphP = pd->GetArray(vtkIllustration::StyleMorphArray);
  std::map<std::pair<int, int>, vtkSmartPointer<vtkLineStyle>> morphs;
  std::map<int, vtkLineStyle*> pathStyle;
  for (const auto& kv : paths)
  {
    const int path = kv.first;
    const ResolvedObject& ro = resolved.at(pathObject.at(path));
    if (!ro.MorphTarget)
    {
      pathStyle[path] = ro.Style;
      continue;
    }
    double w = ro.MorphWeight;
    if (morphP)
    {
      double sum = 0;
      long count = 0;
      for (const auto& piece : kv.second)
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
    auto& m = morphs[{ pathObject.at(path), level }];
    if (!m)
    {
      m = vtk::TakeSmartPointer(vtkLineStyle::Morph(ro.Style, ro.MorphTarget, level / 64.0));
      if (!m)
      {
        vtkErrorMacro(<< "Cannot morph the style of object " << pathObject.at(path) << ": "
                      << vtkLineStyle::GetLastMorphError() << ".");
        return 0;
      }
    }
    pathStyle[path] = m;
  }

  const vtkIllustration::Projection proj(this->Camera, W, H);
  const double ppw = PixelsPerWorldUnit(this->Camera, H);
  const double step = this->SampleSpacing / ppw;
  const bool includeHidden = this->IncludeHidden;
  const int frame = this->Frame;

  std::vector<int> pathIds;
  for (const auto& kv : paths)
  {
    pathIds.push_back(kv.first);
  }
  std::vector<std::vector<Stroke>> results(pathIds.size());

  vtkSMPTools::For(0, static_cast<vtkIdType>(pathIds.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType pi = begin; pi < end; ++pi)
    {
      const int path = pathIds[pi];
      std::vector<Piece> pieces = paths.at(path);
      const double L = pathLength.at(path);
      const bool closed = pathClosed.at(path);
      const int object = pathObject.at(path);
      const ResolvedObject& ro = resolved.at(object);
      vtkLineStyle* style = pathStyle.at(path);
      if (!(L > 0) || ro.Width <= 0)
      {
        continue; // a point-like path, or an object drawn with width 0
      }
      std::sort(pieces.begin(), pieces.end(), [&](const Piece& a, const Piece& b) {
        const double ta = paramP->GetComponent(a.Ids.front(), 0), tb = paramP->GetComponent(b.Ids.front(), 0);
        return ta < tb || (ta == tb && a.Cell < b.Cell);
      });

      // ---- Reconstruct the whole path.
      std::vector<Node> nodes;
      std::vector<Interval> intervals;
      const double eps = 1e-12 * std::max(1.0, L);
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
            node.Color[c] = colorP ? colorP->GetComponent(id, c) * colorScale : style->GetColor()[c];
          }
          if (!nodes.empty() && node.T <= nodes.back().T + eps)
          {
            nodes.back().Boundary = nodes.back().Boundary && node.Boundary;
            continue;
          }
          nodes.push_back(node);
        }
        intervals.push_back({ paramP->GetComponent(piece.Ids.front(), 0), paramP->GetComponent(piece.Ids.back(), 0),
          piece.Visible });
      }
      if (nodes.size() < 2)
      {
        continue;
      }
      auto nodeAt = [&](double t) {
        // Interpolated node at parameter t (clamped to the path).
        t = std::min(nodes.back().T, std::max(nodes.front().T, t));
        size_t i = static_cast<size_t>(
                     std::upper_bound(nodes.begin(), nodes.end(), t, [](double v, const Node& n) { return v < n.T; }) -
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
      for (double t = std::ceil(t0 / step) * step; t < t1; t += step)
      {
        ts.push_back(t);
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
      const double overshoot = lineEnd == vtkLineStyle::OVERSHOOT && !closed ? style->GetOvershoot() : 0.0;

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
            const double fromEnd = std::min(t - t0, t1 - t) * ppw;
            w *= std::min(1.0, fromEnd / taper);
          }
          qw[i] = w;
        }
        // Cut the intervals out of the styled path.
        auto emit = [&](double a, double b, bool visible) {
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
          auto push = [&](double x, double y, double w, const Node& n) {
            st.X.push_back(x);
            st.Y.push_back(y);
            st.W.push_back(w);
            st.Sat.push_back(n.Saturation * ro.Saturation);
            st.Op.push_back(n.Opacity);
            st.R.push_back(n.Color[0]);
            st.G.push_back(n.Color[1]);
            st.B.push_back(n.Color[2]);
          };
          auto at = [&](double t) {
            // The styled path at t: interpolated between the samples around it.
            size_t i = static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
            i = std::min(std::max<size_t>(i, 1), m - 1);
            const double u = ts[i] > ts[i - 1] ? std::min(1.0, std::max(0.0, (t - ts[i - 1]) / (ts[i] - ts[i - 1]))) : 0.0;
            Node n = nodeAt(t);
            push(qx[i - 1] + u * (qx[i] - qx[i - 1]), qy[i - 1] + u * (qy[i] - qy[i - 1]),
              qw[i - 1] + u * (qw[i] - qw[i - 1]), n);
          };
          const bool startsAtEnd = a <= t0 + eps, endsAtEnd = b >= t1 - eps;
          if (overshoot > 0 && startsAtEnd && ok[0])
          {
            push(qx[0] - tx[0] * overshoot, qy[0] - ty[0] * overshoot, qw[0], samples[0]);
          }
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
          if (overshoot > 0 && endsAtEnd && ok[m - 1])
          {
            push(qx[m - 1] + tx[m - 1] * overshoot, qy[m - 1] + ty[m - 1] * overshoot, qw[m - 1], samples[m - 1]);
          }
          if (st.X.size() >= 2)
          {
            results[pi].push_back(std::move(st));
          }
        };
        for (const Interval& iv : intervals)
        {
          if (!iv.Visible && !includeHidden)
          {
            continue;
          }
          if (dash > 0 && gap > 0)
          {
            // Dashes measured along the path, so they stay on the model.
            const double period = (dash + gap) / ppw, on = dash / ppw;
            for (double d0 = std::floor((iv.A - t0) / period) * period + t0; d0 < iv.B; d0 += period)
            {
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
  });

  // ---- Assemble.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> pathP, strokeP, objP, pathC, strokeC, objC;
  vtkNew<vtkUnsignedCharArray> visP, visC, endC;
  endC->SetName(vtkIllustration::LineEndArray);
  vtkNew<vtkFloatArray> widthO, satO, opO, colorO;
  pathP->SetName(vtkIllustration::PathIdArray);
  pathC->SetName(vtkIllustration::PathIdArray);
  strokeP->SetName(vtkIllustration::StrokeIndexArray);
  strokeC->SetName(vtkIllustration::StrokeIndexArray);
  objP->SetName(vtkIllustration::ObjectIdArray);
  objC->SetName(vtkIllustration::ObjectIdArray);
  visP->SetName(vtkIllustration::VisibleArray);
  visC->SetName(vtkIllustration::VisibleArray);
  widthO->SetName(vtkIllustration::WidthArray);
  satO->SetName(vtkIllustration::SaturationArray);
  opO->SetName(vtkIllustration::OpacityArray);
  colorO->SetName(vtkIllustration::ColorArray);
  colorO->SetNumberOfComponents(3);
  std::vector<vtkIdType> ids;
  for (const auto& list : results)
  {
    for (const Stroke& st : list)
    {
      ids.clear();
      for (size_t i = 0; i < st.X.size(); ++i)
      {
        ids.push_back(points->InsertNextPoint(st.X[i], st.Y[i], 0.0));
        pathP->InsertNextValue(st.Path);
        strokeP->InsertNextValue(st.Index);
        objP->InsertNextValue(st.Object);
        visP->InsertNextValue(st.Visible ? 1 : 0);
        widthO->InsertNextValue(static_cast<float>(st.W[i]));
        satO->InsertNextValue(static_cast<float>(st.Sat[i]));
        opO->InsertNextValue(static_cast<float>(st.Op[i]));
        colorO->InsertNextTuple3(st.R[i], st.G[i], st.B[i]);
      }
      cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      pathC->InsertNextValue(st.Path);
      strokeC->InsertNextValue(st.Index);
      objC->InsertNextValue(st.Object);
      visC->InsertNextValue(st.Visible ? 1 : 0);
      endC->InsertNextValue(static_cast<unsigned char>(st.LineEnd));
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
  opd->AddArray(satO);
  if (opP)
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
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkIntArray> imageSpace;
  imageSpace->SetName(vtkIllustration::ImageSpaceArray);
  imageSpace->InsertNextValue(1);
  output->GetFieldData()->AddArray(imageSpace);
  vtkNew<vtkIntArray> size;
  size->SetName("ImageSize");
  size->SetNumberOfComponents(2);
  size->InsertNextTuple2(W, H);
  output->GetFieldData()->AddArray(size);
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
void vtkLineStyleFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "IncludeHidden: " << this->IncludeHidden << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "Objects with settings: " << this->Objects.size() << "\n";
}
