// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineDrawingLayers.h"

#include "vtkIllustrationArrayNames.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace vtkLineDrawing
{
namespace
{
// Width and colour of strokes that carry none.
const double DefaultWidth = 1.5;

double Quantize(double v)
{
  return std::round(std::min(1.0, std::max(0.0, v)) * 255.0) / 255.0;
}

std::string IdSafe(const std::string& in)
{
  std::string out;
  for (char ch : in)
  {
    out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  }
  return out;
}

// The arrays a stroke reads.
struct StrokeArrays
{
  vtkDataArray *VisibleP, *VisibleC, *ObjectP, *ObjectC, *Width, *Color, *Saturation, *Opacity;
  vtkDataArray *LineEnd, *Dash;
  double ColorScale = 1.0;

  explicit StrokeArrays(vtkPolyData* input)
  {
    vtkPointData* pd = input->GetPointData();
    vtkCellData* cd = input->GetCellData();
    this->VisibleP = pd->GetArray(vtkIllustration::VisibleArray);
    this->VisibleC = cd->GetArray(vtkIllustration::VisibleArray);
    this->ObjectP = pd->GetArray(vtkIllustration::ObjectIdArray);
    this->ObjectC = cd->GetArray(vtkIllustration::ObjectIdArray);
    this->Width = pd->GetArray(vtkIllustration::WidthArray);
    this->Color = vtkIllustration::GetColorArray(pd, this->ColorScale);
    this->Saturation = pd->GetArray(vtkIllustration::SaturationArray);
    this->Opacity = pd->GetArray(vtkIllustration::OpacityArray);
    this->LineEnd = cd->GetArray(vtkIllustration::LineEndArray);
    this->Dash = cd->GetArray(vtkIllustration::DashArray);
    if (this->Dash && this->Dash->GetNumberOfComponents() != 2)
    {
      this->Dash = nullptr;
    }
  }

  // The colour of a point: Color (black without), Saturation blending it towards white
  // (1 keeps it, 0 gives white, as in paper 000), Opacity.
  RGBA ColorAt(vtkIdType id) const
  {
    RGBA c{ 0.0, 0.0, 0.0, 1.0 };
    if (this->Color)
    {
      c.R = this->Color->GetComponent(id, 0) * this->ColorScale;
      c.G = this->Color->GetComponent(id, 1) * this->ColorScale;
      c.B = this->Color->GetComponent(id, 2) * this->ColorScale;
    }
    if (this->Saturation)
    {
      const double s = std::min(1.0, std::max(0.0, this->Saturation->GetComponent(id, 0)));
      c.R = 1.0 - s * (1.0 - c.R);
      c.G = 1.0 - s * (1.0 - c.G);
      c.B = 1.0 - s * (1.0 - c.B);
    }
    if (this->Opacity)
    {
      c.A = std::min(1.0, std::max(0.0, this->Opacity->GetComponent(id, 0)));
    }
    return c;
  }
};

// Split one stroke into pieces of constant colour (per segment: the mean of its ends).
void AddPieces(const std::vector<P2>& pts, const std::vector<double>& widths,
  const std::vector<RGBA>& colors, bool butt, const double dash[2], double dashOffset, Layer& layer)
{
  auto segColor = [&](size_t i)
  {
    const RGBA& a = colors[i];
    const RGBA& b = colors[i + 1];
    return RGBA{ Quantize(0.5 * (a.R + b.R)), Quantize(0.5 * (a.G + b.G)),
      Quantize(0.5 * (a.B + b.B)), Quantize(0.5 * (a.A + b.A)) };
  };
  size_t startIdx = 0;
  RGBA current = segColor(0);
  for (size_t i = 1; i <= pts.size() - 1; ++i)
  {
    const bool last = i == pts.size() - 1;
    const RGBA c = last ? current : segColor(i);
    if (last || c != current)
    {
      Piece piece;
      piece.Points.assign(pts.begin() + startIdx, pts.begin() + i + 1);
      piece.Widths.assign(widths.begin() + startIdx, widths.begin() + i + 1);
      piece.Color = current;
      const auto mm = std::minmax_element(piece.Widths.begin(), piece.Widths.end());
      piece.Varying = *mm.second - *mm.first > 1e-3 * std::max(*mm.second, 1e-6);
      piece.Butt = butt;
      piece.Dash[0] = dash[0];
      piece.Dash[1] = dash[1];
      // The phase within one period (the arc length before a clipped part can be huge).
      piece.DashOffset =
        startIdx == 0 && dash[0] > 0 ? std::fmod(dashOffset, dash[0] + dash[1]) : 0.0;
      if (current.A > 0.0 && *mm.second > 0.0)
      {
        layer.Pieces.push_back(std::move(piece));
      }
      startIdx = i;
      current = c;
    }
  }
}

// A stroke cut to what can show: runs of finite points, each clipped to `frame`
// (xmin, xmax, ymin, ymax); every part keeps the arc length before it (its dash phase).
struct StrokeClipper
{
  double Frame[4];
  std::vector<P2> Pts;
  std::vector<double> Widths;
  std::vector<RGBA> Colors;
  double Travelled = 0.0; // arc length from the stroke's start to the current part's

  bool Inside(const P2& p) const
  {
    return p.X >= this->Frame[0] && p.X <= this->Frame[1] && p.Y >= this->Frame[2] &&
      p.Y <= this->Frame[3];
  }

  // Liang-Barsky: the parameters [t0, t1] of segment a-b inside the frame; false if none.
  bool Clip(const P2& a, const P2& b, double& t0, double& t1) const
  {
    t0 = 0.0;
    t1 = 1.0;
    const double d[2] = { b.X - a.X, b.Y - a.Y };
    const double o[2] = { a.X, a.Y };
    for (int k = 0; k < 2; ++k)
    {
      for (int side = 0; side < 2; ++side)
      {
        // Inside where t * p <= q: x - min >= 0 (p = -dx) and max - x >= 0 (p = dx).
        const double q = side ? this->Frame[2 * k + 1] - o[k] : o[k] - this->Frame[2 * k];
        const double p = side ? d[k] : -d[k];
        if (p == 0.0)
        {
          if (q < 0)
          {
            return false;
          }
          continue;
        }
        const double r = q / p;
        if (p > 0)
        {
          t1 = std::min(t1, r);
        }
        else
        {
          t0 = std::max(t0, r);
        }
      }
    }
    return t0 <= t1;
  }

  // Feed the stroke's points; parts go to `emit(points, widths, colors, dashOffset)`.
  template <typename Emit>
  void Run(const std::vector<P2>& pts, const std::vector<double>& widths,
    const std::vector<RGBA>& colors, Emit&& emit)
  {
    const size_t n = pts.size();
    bool all = true;
    for (size_t i = 0; i < n && all; ++i)
    {
      all = std::isfinite(pts[i].X) && std::isfinite(pts[i].Y) && this->Inside(pts[i]);
    }
    if (all)
    {
      emit(pts, widths, colors, 0.0); // the usual case: untouched
      return;
    }
    this->Travelled = 0.0;
    double partStart = 0.0;
    auto flush = [&]()
    {
      if (this->Pts.size() >= 2)
      {
        emit(this->Pts, this->Widths, this->Colors, partStart);
      }
      this->Pts.clear();
      this->Widths.clear();
      this->Colors.clear();
    };
    auto lerp = [](const RGBA& a, const RGBA& b, double t)
    {
      return RGBA{ a.R + t * (b.R - a.R), a.G + t * (b.G - a.G), a.B + t * (b.B - a.B),
        a.A + t * (b.A - a.A) };
    };
    for (size_t i = 0; i + 1 < n; ++i)
    {
      const P2 a = pts[i], b = pts[i + 1];
      if (!std::isfinite(a.X) || !std::isfinite(a.Y) || !std::isfinite(b.X) || !std::isfinite(b.Y))
      {
        flush(); // a cut: the stroke goes on after the bad point, its phase restarts
        this->Travelled = 0.0;
        continue;
      }
      const double len = std::hypot(b.X - a.X, b.Y - a.Y);
      double t0, t1;
      if (!this->Clip(a, b, t0, t1))
      {
        flush();
        this->Travelled += len;
        continue;
      }
      auto at = [&](double t) { return P2{ a.X + t * (b.X - a.X), a.Y + t * (b.Y - a.Y) }; };
      if (this->Pts.empty() || t0 > 0.0)
      {
        flush();
        partStart = this->Travelled + t0 * len;
        this->Pts.push_back(t0 > 0.0 ? at(t0) : a);
        this->Widths.push_back(widths[i] + t0 * (widths[i + 1] - widths[i]));
        this->Colors.push_back(t0 > 0.0 ? lerp(colors[i], colors[i + 1], t0) : colors[i]);
      }
      this->Pts.push_back(t1 < 1.0 ? at(t1) : b);
      this->Widths.push_back(widths[i] + t1 * (widths[i + 1] - widths[i]));
      this->Colors.push_back(t1 < 1.0 ? lerp(colors[i], colors[i + 1], t1) : colors[i + 1]);
      if (t1 < 1.0)
      {
        flush();
      }
      this->Travelled += len;
    }
    flush();
  }
};
}

//------------------------------------------------------------------------------
std::vector<std::string> ObjectNames(vtkPolyData* strokes)
{
  std::vector<std::string> names;
  if (auto* n = vtkStringArray::SafeDownCast(
        strokes->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray)))
  {
    for (vtkIdType i = 0; i < n->GetNumberOfValues(); ++i)
    {
      names.push_back(n->GetValue(i));
    }
  }
  return names;
}

//------------------------------------------------------------------------------
Layers BuildLayers(vtkPolyData* input, int width, int height)
{
  Layers layers;
  if (!input->GetLines() || !input->GetPoints())
  {
    return layers;
  }
  const StrokeArrays in(input);
  const double w = std::max(1, width), h = std::max(1, height);
  StrokeClipper clipper{ { -w, 2 * w, -h, 2 * h }, {}, {}, {}, 0.0 };
  const double maxWidth = 4.0 * std::max(w, h);
  auto iter = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  vtkIdType cellId = input->GetNumberOfVerts();
  std::vector<P2> pts;
  std::vector<double> widths;
  std::vector<RGBA> colors;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellId)
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    if (n < 2)
    {
      continue;
    }
    const double v = in.VisibleC ? in.VisibleC->GetComponent(cellId, 0)
      : in.VisibleP              ? in.VisibleP->GetComponent(ids[n / 2], 0)
                                 : 1.0;
    const int visibility = vtkIllustration::VisibilityClassOf(v);
    const int order = visibility == vtkIllustration::HIDDEN    ? 0
      : visibility == vtkIllustration::VISIBLE_THROUGH_CONTEXT ? 1
                                                               : 2;
    int object = 0;
    if (in.ObjectC)
    {
      object = static_cast<int>(in.ObjectC->GetComponent(cellId, 0));
    }
    else if (in.ObjectP)
    {
      object = static_cast<int>(in.ObjectP->GetComponent(ids[0], 0));
    }
    const bool butt = in.LineEnd && static_cast<int>(in.LineEnd->GetComponent(cellId, 0)) == 0;
    double dash[2] = { 0.0, 0.0 };
    if (in.Dash)
    {
      dash[0] = in.Dash->GetComponent(cellId, 0);
      dash[1] = in.Dash->GetComponent(cellId, 1);
      if (!(dash[0] > 0 && dash[1] > 0 && std::isfinite(dash[0]) && std::isfinite(dash[1])))
      {
        dash[0] = dash[1] = 0.0;
      }
      else
      {
        for (double& d : dash)
        {
          d = std::min(std::max(d, 0.5), maxWidth); // no dashing in sub-pixel steps
        }
      }
    }
    Layer& layer = layers[{ object, order }];
    layer.Object = object;
    layer.Class = visibility;
    ++layer.Strokes;
    pts.clear();
    widths.clear();
    colors.clear();
    for (vtkIdType j = 0; j < n; ++j)
    {
      double x[3];
      input->GetPoint(ids[j], x);
      double wj = in.Width ? in.Width->GetComponent(ids[j], 0) : DefaultWidth;
      if (!std::isfinite(wj) || wj < 0)
      {
        wj = 0;
      }
      pts.push_back({ x[0], x[1] });
      widths.push_back(std::min(wj, maxWidth));
      colors.push_back(in.ColorAt(ids[j]));
    }
    clipper.Run(pts, widths, colors,
      [&](const std::vector<P2>& p, const std::vector<double>& wd, const std::vector<RGBA>& c,
        double offset) { AddPieces(p, wd, c, butt, dash, offset, layer); });
  }
  return layers;
}

//------------------------------------------------------------------------------
Outline MakeOutline(const Piece& piece)
{
  Outline o;
  const size_t n = piece.Points.size();
  for (size_t i = 0; i < n; ++i)
  {
    const double r = 0.5 * piece.Widths[i];
    if (r > 0 && !(piece.Butt && (i == 0 || i + 1 == n)))
    {
      o.Discs.push_back({ piece.Points[i], r });
    }
  }
  for (size_t i = 0; i + 1 < n; ++i)
  {
    const P2 a = piece.Points[i], b = piece.Points[i + 1];
    const double ra = 0.5 * piece.Widths[i], rb = 0.5 * piece.Widths[i + 1];
    const double dx = b.X - a.X, dy = b.Y - a.Y, d = std::hypot(dx, dy);
    if (d <= std::fabs(ra - rb) || d == 0.0)
    {
      continue; // one disc contains the other
    }
    // Tangent points of the two circles (external tangents).
    const double ux = dx / d, uy = dy / d;
    const double c = (ra - rb) / d, s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double nx1 = c * ux - s * uy, ny1 = c * uy + s * ux;
    const double nx2 = c * ux + s * uy, ny2 = c * uy - s * ux;
    std::array<P2, 4> q = { P2{ a.X + ra * nx1, a.Y + ra * ny1 },
      P2{ b.X + rb * nx1, b.Y + rb * ny1 }, P2{ b.X + rb * nx2, b.Y + rb * ny2 },
      P2{ a.X + ra * nx2, a.Y + ra * ny2 } };
    double area = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      const P2& p = q[k];
      const P2& r = q[(k + 1) % 4];
      area += p.X * r.Y - r.X * p.Y;
    }
    if (area < 0)
    {
      std::reverse(q.begin(), q.end());
    }
    o.Quads.push_back(q);
  }
  return o;
}

//------------------------------------------------------------------------------
void DrawLayers(Canvas& canvas, Layers& layers, const std::vector<std::string>& names,
  vtkIdType& visibleStrokes, vtkIdType& hiddenStrokes)
{
  auto objectName = [&](int object) -> std::string
  {
    if (object >= 0 && object < static_cast<int>(names.size()))
    {
      return names[object];
    }
    return "object " + std::to_string(object);
  };
  visibleStrokes = hiddenStrokes = 0;
  int currentObject = -1;
  bool open = false;
  for (auto& kv : layers)
  {
    Layer& layer = kv.second;
    if (layer.Object != currentObject || !open)
    {
      if (open)
      {
        canvas.EndGroup();
      }
      canvas.BeginGroup(
        "object-" + std::to_string(layer.Object) + "-" + IdSafe(objectName(layer.Object)),
        objectName(layer.Object));
      open = true;
      currentObject = layer.Object;
    }
    const std::string cls = layer.Class == vtkIllustration::HIDDEN ? "hidden"
      : layer.Class == vtkIllustration::VISIBLE_THROUGH_CONTEXT    ? "through-context"
                                                                   : "visible";
    canvas.BeginGroup("object-" + std::to_string(layer.Object) + "-" + cls,
      objectName(layer.Object) +
        (layer.Class == vtkIllustration::VISIBLE_THROUGH_CONTEXT ? " through context" : " " + cls));
    for (const Piece& piece : layer.Pieces)
    {
      const bool dashed = piece.Dash[0] > 0;
      if (piece.Varying && !dashed)
      {
        canvas.FillVaryingPiece(piece);
        continue;
      }
      double mean = 0;
      for (double w : piece.Widths)
      {
        mean += w;
      }
      mean /= piece.Widths.size();
      canvas.StrokePolyline(
        piece.Points, mean, piece.Color, piece.Dash, piece.DashOffset, piece.Butt);
    }
    canvas.EndGroup();
    (layer.Class != vtkIllustration::HIDDEN ? visibleStrokes : hiddenStrokes) += layer.Strokes;
  }
  if (open)
  {
    canvas.EndGroup();
  }
}
}
