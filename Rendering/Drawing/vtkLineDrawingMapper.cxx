// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineDrawingMapper.h"

#include "vtkLineDrawingLayers.h"

#include "vtkIllustrationView.h"
#include "vtkLineDrawingWriter.h"

#include "vtkActor2D.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCoordinate.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"
#include "vtkTexturedActor2D.h"
#include "vtkUnsignedCharArray.h"
#include "vtkViewport.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkLineDrawingMapper);
vtkCxxSetObjectMacro(vtkLineDrawingMapper, View, vtkIllustrationView);
vtkCxxSetObjectMacro(vtkLineDrawingMapper, LabelSettings, vtkLineDrawingWriter);

namespace
{
using vtkLineDrawing::P2;
using vtkLineDrawing::RGBA;

// A back end that turns strokes into triangles that do not overlap within a stroke
// (Ribbon), each dash on its own; y flipped to the renderer's (up). Texts are kept, for
// Cairo to rasterize.
class TriangleCanvas : public vtkLineDrawing::Canvas
{
public:
  TriangleCanvas(int height, vtkPoints* points, vtkCellArray* triangles, vtkUnsignedCharArray* rgba)
    : Height(height)
    , Points(points)
    , Triangles(triangles)
    , Colors(rgba)
  {
  }
  void BeginGroup(const std::string&, const std::string&) override {}
  void EndGroup() override {}
  void Text(const P2& at, const std::string& text, const std::string& font, double size,
    const RGBA& c) override
  {
    this->Texts.push_back({ at, text, font, size, c });
  }
  std::vector<vtkLineDrawing::TextItem> Texts;

  void StrokePolyline(const std::vector<P2>& pts, double width, const RGBA& c, const double dash[2],
    double dashOffset, bool butt) override
  {
    if (pts.empty() || !(width > 0))
    {
      return;
    }
    if (!(dash[0] > 0))
    {
      this->Solid(pts, width, c, butt);
      return;
    }
    // The dashes along the polyline, the pattern starting dashOffset into its period.
    const double period = dash[0] + std::max(dash[1], 0.0);
    double phase = std::fmod(std::max(dashOffset, 0.0), period);
    bool on = phase < dash[0];
    double left = on ? dash[0] - phase : period - phase;
    std::vector<P2> piece;
    if (on)
    {
      piece.push_back(pts[0]);
    }
    for (size_t i = 1; i < pts.size(); ++i)
    {
      P2 a = pts[i - 1];
      const P2 b = pts[i];
      double length = std::hypot(b.X - a.X, b.Y - a.Y);
      while (length > left)
      {
        const double t = left / length;
        const P2 cut{ a.X + t * (b.X - a.X), a.Y + t * (b.Y - a.Y) };
        if (on)
        {
          piece.push_back(cut);
          this->Solid(piece, width, c, butt);
          piece.clear();
        }
        else
        {
          piece.assign(1, cut);
        }
        length -= left;
        a = cut;
        on = !on;
        left = on ? dash[0] : period - dash[0];
      }
      left -= length;
      if (on)
      {
        piece.push_back(b);
      }
    }
    if (on && piece.size() > 1)
    {
      this->Solid(piece, width, c, butt);
    }
  }

  void FillOutline(const vtkLineDrawing::Outline& o, const RGBA& c) override
  {
    for (const auto& q : o.Quads)
    {
      this->Quad(q[0], q[1], q[2], q[3], c);
    }
    for (const auto& d : o.Discs)
    {
      this->Disc(d.first, d.second, c);
    }
  }

  void FillVaryingPiece(const vtkLineDrawing::Piece& piece) override
  {
    std::vector<double> radii(piece.Widths.size());
    std::transform(piece.Widths.begin(), piece.Widths.end(), radii.begin(),
      [](double w) { return 0.5 * std::max(0.0, w); });
    if (!this->Ribbon(piece.Points, radii, piece.Color, piece.Butt))
    {
      this->FillOutline(vtkLineDrawing::MakeOutline(piece), piece.Color);
    }
  }

private:
  // A line thinner than a pixel is drawn a pixel wide, as transparent as it is thin
  // (the ink a pixel row gets is the same): rasterised without multisampling, a triangle
  // narrower than a pixel covers some pixel centres and misses others, and the line
  // breaks into dashes.
  void Solid(const std::vector<P2>& pts, double width, const RGBA& c, bool butt)
  {
    RGBA color = c;
    if (width < 1.0)
    {
      color.A *= width;
      width = 1.0;
    }
    this->Ribbon(pts, std::vector<double>(pts.size(), 0.5 * width), color, butt);
  }

  // A stroke as triangles that do not overlap, so that a translucent stroke is blended
  // once, as the writer's back ends blend it: each segment is cut along its centre line
  // into two halves, each reaching to the segment's tangent on its side (the line
  // touching the discs of its two ends: an offset line for a constant width). At a joint
  // the outer side's gap is filled by a fan on the joint's disc and the inner side's two
  // halves meet where their tangents cross; a round end is a fan over the end disc's
  // back half. What still overlaps (and a translucent stroke blends twice there, where
  // Cairo fills the union once): where the tangents cross outside their segments (a
  // segment shorter than the width in a sharp turn, a curve bending tighter than half
  // its width) the two halves keep their own corners; a stroke that runs over itself (a
  // turn back on itself, a spiral's touching loops) overlaps itself. False, with nothing
  // drawn, when a disc holds the next one (no tangents): the caller draws the outline
  // instead, which overlaps itself.
  bool Ribbon(
    const std::vector<P2>& in, const std::vector<double>& inRadii, const RGBA& c, bool butt)
  {
    std::vector<P2> p;
    std::vector<double> r;
    for (size_t i = 0; i < in.size(); ++i)
    {
      if (!p.empty() && std::hypot(in[i].X - p.back().X, in[i].Y - p.back().Y) < 1e-9)
      {
        r.back() = std::max(r.back(), inRadii[i]);
        continue;
      }
      p.push_back(in[i]);
      r.push_back(inRadii[i]);
    }
    const size_t n = p.size();
    if (n == 0)
    {
      return true;
    }
    if (n == 1)
    {
      if (!butt)
      {
        this->Disc(p[0], r[0], c);
      }
      return true;
    }
    // Each segment's direction and its two tangents' normals (sides 0 and 1).
    struct Segment
    {
      P2 U, N[2];
      P2 Start[2], End[2]; // the halves' outer corners
      double StartAt[2];   // where Start lies on the tangent (0: its own touching point)
    };
    std::vector<Segment> seg(n - 1);
    for (size_t i = 0; i + 1 < n; ++i)
    {
      const double dx = p[i + 1].X - p[i].X, dy = p[i + 1].Y - p[i].Y, d = std::hypot(dx, dy);
      if (!(d > std::fabs(r[i] - r[i + 1])))
      {
        return false;
      }
      Segment& s = seg[i];
      s.U = { dx / d, dy / d };
      const double cs = (r[i] - r[i + 1]) / d, sn = std::sqrt(std::max(0.0, 1.0 - cs * cs));
      s.N[0] = { cs * s.U.X - sn * s.U.Y, cs * s.U.Y + sn * s.U.X };
      s.N[1] = { cs * s.U.X + sn * s.U.Y, cs * s.U.Y - sn * s.U.X };
      for (int k = 0; k < 2; ++k)
      {
        s.Start[k] = { p[i].X + r[i] * s.N[k].X, p[i].Y + r[i] * s.N[k].Y };
        s.End[k] = { p[i + 1].X + r[i + 1] * s.N[k].X, p[i + 1].Y + r[i + 1] * s.N[k].Y };
        s.StartAt[k] = 0.0;
      }
    }
    // Joints, each side on its own: where the two halves leave a gap between them (the
    // side away from a turn, both sides where the width peaks) a fan on the joint's disc
    // fills it; where they overlap (the side towards a turn, both sides where the width
    // dips) they end at a shared corner, where their tangents cross.
    struct Joint
    {
      size_t At;
      int Side;
      P2 Via; // the fan's middle direction
    };
    std::vector<Joint> joints;
    std::vector<std::array<bool, 2>> shared(n - 1, { { false, false } }); // Start is the last End
    for (size_t j = 1; j + 1 < n; ++j)
    {
      Segment& a = seg[j - 1];
      Segment& b = seg[j];
      // A turn back on itself: one fan round it; the other side's halves overlap.
      const bool hairpin = a.U.X * b.U.X + a.U.Y * b.U.Y < -0.999;
      for (int k = 0; k < 2; ++k)
      {
        const P2 e{ a.End[k].X - p[j].X, a.End[k].Y - p[j].Y };
        const P2 f{ b.Start[k].X - p[j].X, b.Start[k].Y - p[j].Y };
        if (std::hypot(e.X - f.X, e.Y - f.Y) <= 1e-9 * std::max(1.0, r[j]))
        {
          continue; // the halves meet edge to edge
        }
        if (hairpin)
        {
          if (k == 0)
          {
            joints.push_back({ j, k, a.U });
          }
          continue;
        }
        // Where the tangents cross: a.Start + t1 (a.End - a.Start) = b.Start + t2 (...).
        // Before a's corner and after b's, the halves overlap; beyond both, a gap is
        // left between them.
        const P2 e1{ a.End[k].X - a.Start[k].X, a.End[k].Y - a.Start[k].Y };
        const P2 e2{ b.End[k].X - b.Start[k].X, b.End[k].Y - b.Start[k].Y };
        const double l1 = std::hypot(e1.X, e1.Y), l2 = std::hypot(e2.X, e2.Y);
        const double denom = e1.X * e2.Y - e1.Y * e2.X;
        if (!(std::fabs(denom) > 1e-12 * l1 * l2))
        {
          continue;
        }
        const double wx = b.Start[k].X - a.Start[k].X, wy = b.Start[k].Y - a.Start[k].Y;
        const double t1 = (wx * e2.Y - wy * e2.X) / denom, t2 = (wx * e1.Y - wy * e1.X) / denom;
        if (t1 >= 1.0 && t2 <= 0.0)
        {
          joints.push_back({ j, k, { e.X + f.X, e.Y + f.Y } });
          continue;
        }
        // Halves that would overlap by a sliver (under 1/20 pixel, and under 1/50 of the
        // shorter segment, so that slivers do not add up along a finely sampled curve)
        // keep their corners: a half of constant width then needs no centre point.
        const double shift = std::max((1.0 - t1) * l1, t2 * l2);
        const bool sliver = shift <= 0.05 && shift <= 0.02 * std::min(l1, l2);
        if (t1 >= a.StartAt[k] && t1 <= 1.0 && t2 >= 0.0 && t2 <= 1.0 && !sliver)
        {
          const P2 x{ a.Start[k].X + t1 * e1.X, a.Start[k].Y + t1 * e1.Y };
          a.End[k] = x;
          b.Start[k] = x;
          b.StartAt[k] = t2;
          shared[j][k] = true;
        }
      }
    }
    // Each point once (a shared corner too), then each segment's two halves as one
    // polygon (its start's centre, side 0's start and end, its end's centre, side 1's end
    // and start) fanned from its first point, the centres left out where they lie on the
    // line between the corners (a constant width and the tangents' own corners), then the
    // joints' fans and the ends.
    std::vector<vtkIdType> centre(n, -1);
    auto centreId = [&](size_t i)
    { return centre[i] >= 0 ? centre[i] : (centre[i] = this->Point(p[i], c)); };
    std::vector<std::array<vtkIdType, 4>> corner(n - 1); // Start[0], Start[1], End[0], End[1]
    for (size_t i = 0; i + 1 < n; ++i)
    {
      for (int k = 0; k < 2; ++k)
      {
        corner[i][k] = shared[i][k] ? corner[i - 1][2 + k] : this->Point(seg[i].Start[k], c);
        corner[i][2 + k] = this->Point(seg[i].End[k], c);
      }
      const bool constant = r[i] == r[i + 1];
      const bool plainStart = constant && !shared[i][0] && !shared[i][1];
      const bool plainEnd = constant && (i + 2 == n || (!shared[i + 1][0] && !shared[i + 1][1]));
      vtkIdType polygon[6];
      int m = 0;
      if (!plainStart)
      {
        polygon[m++] = centreId(i);
      }
      polygon[m++] = corner[i][0];
      polygon[m++] = corner[i][2];
      if (!plainEnd)
      {
        polygon[m++] = centreId(i + 1);
      }
      polygon[m++] = corner[i][3];
      polygon[m++] = corner[i][1];
      for (int k = 1; k + 1 < m; ++k)
      {
        this->Triangle(polygon[0], polygon[k], polygon[k + 1]);
      }
    }
    for (const Joint& j : joints)
    {
      this->Fan(p[j.At], centreId(j.At), r[j.At], seg[j.At - 1].End[j.Side],
        corner[j.At - 1][2 + j.Side], seg[j.At].Start[j.Side], corner[j.At][j.Side], j.Via, c);
    }
    if (!butt)
    {
      const Segment& first = seg.front();
      const Segment& last = seg.back();
      this->Fan(p[0], centreId(0), r[0], first.Start[0], corner[0][0], first.Start[1], corner[0][1],
        { -first.U.X, -first.U.Y }, c);
      this->Fan(p[n - 1], centreId(n - 1), r[n - 1], last.End[0], corner[n - 2][2], last.End[1],
        corner[n - 2][3], last.U, c);
    }
    return true;
  }

  // The sector of the disc (center, radius) from `from` to `to` (points on its circle)
  // the way that passes direction `via`, as a fan whose chords stay within a quarter of a
  // pixel of the circle.
  void Fan(const P2& center, vtkIdType centerId, double radius, const P2& from, vtkIdType fromId,
    const P2& to, vtkIdType toId, const P2& via, const RGBA& c)
  {
    if (!(radius > 0))
    {
      return;
    }
    const double a0 = std::atan2(from.Y - center.Y, from.X - center.X);
    const double a1 = std::atan2(to.Y - center.Y, to.X - center.X);
    auto wrap = [](double a) { return std::remainder(a, 2.0 * M_PI); }; // to [-pi, pi]
    double sweep = wrap(a1 - a0);
    if (!(std::fabs(sweep) > 1e-9))
    {
      return; // one point (a fan of a whole turn is never asked for)
    }
    const double toVia = wrap(std::atan2(via.Y, via.X) - a0);
    if (sweep >= 0 ? (toVia < 0 || toVia > sweep) : (toVia > 0 || toVia < sweep))
    {
      sweep += sweep >= 0 ? -2.0 * M_PI : 2.0 * M_PI; // the other way round
    }
    const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - 0.25 / radius));
    const int steps =
      std::max(1, std::min(64, static_cast<int>(std::ceil(std::fabs(sweep) / step))));
    vtkIdType previous = fromId;
    for (int k = 1; k <= steps; ++k)
    {
      const double a = a0 + sweep * k / steps;
      const vtkIdType next = k == steps
        ? toId
        : this->Point({ center.X + radius * std::cos(a), center.Y + radius * std::sin(a) }, c);
      this->Triangle(centerId, previous, next);
      previous = next;
    }
  }

  void Triangle(vtkIdType a, vtkIdType b, vtkIdType d)
  {
    const vtkIdType t[3] = { a, b, d };
    this->Triangles->InsertNextCell(3, t);
  }

  vtkIdType Point(const P2& p, const RGBA& c)
  {
    const vtkIdType id = this->Points->InsertNextPoint(p.X, this->Height - p.Y, 0.0);
    const unsigned char v[4] = { Byte(c.R), Byte(c.G), Byte(c.B), Byte(c.A) };
    this->Colors->InsertNextTypedTuple(v);
    return id;
  }
  static unsigned char Byte(double v)
  {
    return static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, v))));
  }
  void Quad(const P2& a, const P2& b, const P2& c, const P2& d, const RGBA& color)
  {
    const vtkIdType ids[4] = { this->Point(a, color), this->Point(b, color), this->Point(c, color),
      this->Point(d, color) };
    const vtkIdType t1[3] = { ids[0], ids[1], ids[2] }, t2[3] = { ids[0], ids[2], ids[3] };
    this->Triangles->InsertNextCell(3, t1);
    this->Triangles->InsertNextCell(3, t2);
  }
  // A disc as a fan whose chords stay within a tenth of a pixel of the circle.
  void Disc(const P2& center, double radius, const RGBA& color)
  {
    if (!(radius > 0))
    {
      return;
    }
    const double step = 2.0 * std::acos(std::max(-1.0, 1.0 - 0.1 / radius));
    const int n = std::max(6, std::min(64, static_cast<int>(std::ceil(2.0 * M_PI / step))));
    const vtkIdType mid = this->Point(center, color);
    vtkIdType first = -1, previous = -1;
    for (int k = 0; k < n; ++k)
    {
      const double a = 2.0 * M_PI * k / n;
      const vtkIdType id =
        this->Point({ center.X + radius * std::cos(a), center.Y + radius * std::sin(a) }, color);
      if (previous >= 0)
      {
        const vtkIdType t[3] = { mid, previous, id };
        this->Triangles->InsertNextCell(3, t);
      }
      else
      {
        first = id;
      }
      previous = id;
    }
    const vtkIdType t[3] = { mid, previous, first };
    this->Triangles->InsertNextCell(3, t);
  }

  int Height;
  vtkPoints* Points;
  vtkCellArray* Triangles;
  vtkUnsignedCharArray* Colors;
};

// Equal within a millionth of `scale`: what a render window's own round trips change
// (vtkWindowToImageFilter turns the view angle into a tangent and back) is no move.
bool Same(const double* a, const double* b, int n, double scale)
{
  for (int i = 0; i < n; ++i)
  {
    if (!(std::fabs(a[i] - b[i]) <= 1e-6 * scale))
    {
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkLineDrawingMapper::vtkLineDrawingMapper() = default;

//------------------------------------------------------------------------------
vtkLineDrawingMapper::~vtkLineDrawingMapper()
{
  this->SetView(nullptr);
  this->SetLabelSettings(nullptr);
}

//------------------------------------------------------------------------------
int vtkLineDrawingMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineDrawingMapper::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  t = this->View ? std::max(t, this->View->GetMTime()) : t;
  return this->LabelSettings ? std::max(t, this->LabelSettings->GetMTime()) : t;
}

//------------------------------------------------------------------------------
void vtkLineDrawingMapper::SetInputData(vtkPolyData* strokes)
{
  this->SetInputDataInternal(0, strokes);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkLineDrawingMapper::GetTriangles()
{
  return this->Triangles;
}

//------------------------------------------------------------------------------
vtkImageData* vtkLineDrawingMapper::GetTextImage()
{
  return this->TextImage;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkLineDrawingMapper::GetTextQuads()
{
  return this->TextQuads;
}

//------------------------------------------------------------------------------
bool vtkLineDrawingMapper::FollowRenderer(vtkViewport* viewport)
{
  auto* renderer = vtkRenderer::SafeDownCast(viewport);
  if (!this->View || !renderer)
  {
    return false;
  }
  bool changed = false;
  const int* size = renderer->GetSize();
  const int* image = this->View->GetImageSize();
  if (size[0] > 0 && size[1] > 0 && (size[0] != image[0] || size[1] != image[1]))
  {
    this->View->SetImageSize(size[0], size[1]);
    changed = true;
  }
  vtkCamera* from = renderer->GetActiveCamera();
  vtkCamera* to = this->View->GetCamera();
  const double distance = from ? std::max(from->GetDistance(), 1e-300) : 1.0;
  const double angle[2] = { from ? from->GetViewAngle() : 0, to ? to->GetViewAngle() : 0 };
  const double scale[2] = { from ? from->GetParallelScale() : 0, to ? to->GetParallelScale() : 0 };
  if (from && to &&
    !(Same(from->GetPosition(), to->GetPosition(), 3, distance) &&
      Same(from->GetFocalPoint(), to->GetFocalPoint(), 3, distance) &&
      Same(from->GetViewUp(), to->GetViewUp(), 3, 1.0) && Same(angle, angle + 1, 1, angle[0]) &&
      from->GetParallelProjection() == to->GetParallelProjection() &&
      Same(scale, scale + 1, 1, std::fabs(scale[0]))))
  {
    to->DeepCopy(from);
    to->Modified(); // DeepCopy does not say so
    changed = true;
  }
  return changed;
}

//------------------------------------------------------------------------------
void vtkLineDrawingMapper::Build(
  vtkPolyData* strokes, int width, int height, const double background[3])
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(4);
  this->NumberOfVisibleStrokes = this->NumberOfHiddenStrokes = 0;
  this->NumberOfLabels = 0;
  TriangleCanvas canvas(height, points, triangles, colors);
  if (strokes && strokes->GetNumberOfLines() > 0)
  {
    const std::vector<std::string> names = vtkLineDrawing::ObjectNames(strokes);
    vtkLineDrawing::Layers layers = vtkLineDrawing::BuildLayers(strokes, width, height);
    vtkLineDrawing::DrawLayers(
      canvas, layers, names, this->NumberOfVisibleStrokes, this->NumberOfHiddenStrokes);
    if (this->LabelSettings)
    {
      vtkLineDrawing::LabelOptions options;
      const int size[2] = { width, height };
      const std::vector<vtkLineDrawing::Label> labels = this->LabelSettings->PlaceLabels(
        strokes, names, size, this->LabelAnchors, options, background);
      vtkLineDrawing::DrawLabels(canvas, labels, options);
      this->NumberOfLabels = static_cast<int>(labels.size());
    }
  }
  this->Triangles->Initialize();
  this->Triangles->SetPoints(points);
  this->Triangles->SetPolys(triangles);
  this->Triangles->GetPointData()->SetScalars(colors);

  // The texts: one tile each in an image, a quad each at its place in the window.
  std::vector<std::array<int, 4>> tiles;
  std::vector<std::array<int, 2>> places;
  int imageSize[2] = { 0, 0 };
  std::vector<unsigned char> pixels;
  std::string error;
  if (!vtkLineDrawing::RasterizeTexts(
        canvas.Texts, width, height, tiles, places, imageSize, pixels, error))
  {
    vtkErrorMacro(<< "Labels not drawn: " << error);
    tiles.clear();
    imageSize[0] = imageSize[1] = 0;
  }
  this->TextImage->Initialize();
  this->TextQuads->Initialize();
  if (imageSize[0] > 0 && imageSize[1] > 0)
  {
    this->TextImage->SetDimensions(imageSize[0], imageSize[1], 1);
    this->TextImage->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    auto* out = static_cast<unsigned char*>(this->TextImage->GetScalarPointer()); // rows bottom up
    const size_t row = static_cast<size_t>(imageSize[0]) * 4;
    for (int y = 0; y < imageSize[1]; ++y)
    {
      std::copy(pixels.begin() + y * row, pixels.begin() + (y + 1) * row,
        out + (imageSize[1] - 1 - y) * row);
    }
    vtkNew<vtkPoints> corners;
    corners->SetDataTypeToFloat();
    vtkNew<vtkFloatArray> tcoords;
    tcoords->SetName("TCoords");
    tcoords->SetNumberOfComponents(2);
    vtkNew<vtkUnsignedCharArray> white;
    white->SetName("Colors");
    white->SetNumberOfComponents(4);
    vtkNew<vtkCellArray> quads;
    const double w = imageSize[0], h = imageSize[1];
    for (size_t i = 0; i < tiles.size(); ++i)
    {
      const auto& tile = tiles[i];
      const int left = places[i][0], top = places[i][1]; // in the image, from its top left
      if (tile[2] == 0)
      {
        continue;
      }
      const double x0 = tile[0], x1 = tile[0] + tile[2];
      const double y0 = height - tile[1] - tile[3], y1 = height - tile[1]; // y up
      const double s0 = left / w, s1 = (left + tile[2]) / w;
      const double t0 = 1.0 - (top + tile[3]) / h, t1 = 1.0 - top / h;
      const double xy[4][2] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
      const double st[4][2] = { { s0, t0 }, { s1, t0 }, { s1, t1 }, { s0, t1 } };
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k)
      {
        ids[k] = corners->InsertNextPoint(xy[k][0], xy[k][1], 0.0);
        tcoords->InsertNextTuple(st[k]);
        const unsigned char opaque[4] = { 255, 255, 255, 255 };
        white->InsertNextTypedTuple(opaque);
      }
      const vtkIdType a[3] = { ids[0], ids[1], ids[2] }, b[3] = { ids[0], ids[2], ids[3] };
      quads->InsertNextCell(3, a);
      quads->InsertNextCell(3, b);
    }
    this->TextQuads->SetPoints(corners);
    this->TextQuads->SetPolys(quads);
    this->TextQuads->GetPointData()->SetTCoords(tcoords);
    this->TextQuads->GetPointData()->SetScalars(white);
  }
  ++this->NumberOfBuilds;
}

//------------------------------------------------------------------------------
void vtkLineDrawingMapper::RenderOverlay(vtkViewport* viewport, vtkActor2D* actor)
{
  if (!viewport || this->GetNumberOfInputConnections(0) < 1)
  {
    return;
  }
  this->FollowRenderer(viewport);
  vtkAlgorithm* producer = this->GetInputAlgorithm();
  producer->Update(this->GetInputConnection(0, 0)->GetIndex(), nullptr);
  auto* strokes = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  const int* size = viewport->GetSize();
  const int width = this->View ? this->View->GetImageSize()[0] : size[0];
  const int height = this->View ? this->View->GetImageSize()[1] : size[1];
  const vtkMTimeType from = strokes ? strokes->GetMTime() : 0;
  const vtkMTimeType labels = this->LabelSettings ? this->LabelSettings->GetMTime() : 0;
  double background[3] = { 1.0, 1.0, 1.0 };
  if (this->LabelSettings) // the labels' default colour follows it
  {
    viewport->GetBackground(background);
  }
  if (from != this->BuiltFrom || labels != this->BuiltLabels || width != this->BuiltSize[0] ||
    height != this->BuiltSize[1] || !std::equal(background, background + 3, this->BuiltBackground))
  {
    this->Build(strokes, width, height, background);
    this->BuiltFrom = from;
    this->BuiltLabels = labels;
    this->BuiltSize[0] = width;
    this->BuiltSize[1] = height;
    std::copy(background, background + 3, this->BuiltBackground);
  }
  if (!this->Delegate)
  {
    // The OpenGL mapper, from the rendering back end's object factory (loaded by now).
    this->Delegate = vtk::TakeSmartPointer(vtkPolyDataMapper2D::New());
    if (!this->Delegate)
    {
      vtkErrorMacro(<< "No 2D polygon mapper: the application has no rendering back end "
                       "(link or import VTK's RenderingOpenGL2).");
      return;
    }
    this->Delegate->SetInputData(this->Triangles);
    this->Delegate->SetScalarModeToUsePointData();
    this->Delegate->SetColorModeToDirectScalars();
    this->Delegate->ScalarVisibilityOn();
  }
  this->Delegate->RenderOverlay(viewport, actor);
  if (this->TextQuads->GetNumberOfPolys() > 0)
  {
    if (!this->TextActor)
    {
      auto texture = vtk::TakeSmartPointer(vtkTexture::New());
      texture->SetInputData(this->TextImage);
      texture->InterpolateOff(); // tiles lie on whole pixels: one texel per pixel
      texture->SetColorModeToDirectScalars();
      auto quads = vtk::TakeSmartPointer(vtkPolyDataMapper2D::New());
      quads->SetInputData(this->TextQuads);
      quads->SetScalarModeToUsePointData();
      quads->SetColorModeToDirectScalars();
      quads->ScalarVisibilityOn();
      this->TextActor = vtk::TakeSmartPointer(vtkTexturedActor2D::New());
      this->TextActor->SetMapper(quads);
      this->TextActor->SetTexture(texture);
    }
    // Where the user's actor puts the strokes, as translucent as it makes them.
    vtkCoordinate* at = actor->GetPositionCoordinate();
    this->TextActor->GetPositionCoordinate()->SetCoordinateSystem(at->GetCoordinateSystem());
    this->TextActor->GetPositionCoordinate()->SetReferenceCoordinate(at->GetReferenceCoordinate());
    this->TextActor->GetPositionCoordinate()->SetViewport(at->GetViewport());
    this->TextActor->GetPositionCoordinate()->SetValue(at->GetValue());
    this->TextActor->GetProperty()->SetOpacity(actor->GetProperty()->GetOpacity());
    this->TextActor->RenderOverlay(viewport);
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Delegate)
  {
    this->Delegate->ReleaseGraphicsResources(window);
  }
  if (this->TextActor)
  {
    this->TextActor->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "View: " << this->View << "\n";
  os << indent << "NumberOfVisibleStrokes: " << this->NumberOfVisibleStrokes << "\n";
  os << indent << "NumberOfHiddenStrokes: " << this->NumberOfHiddenStrokes << "\n";
  os << indent << "NumberOfBuilds: " << this->NumberOfBuilds << "\n";
  os << indent << "LabelSettings: " << this->LabelSettings << "\n";
  os << indent << "NumberOfLabels: " << this->NumberOfLabels << "\n";
}
