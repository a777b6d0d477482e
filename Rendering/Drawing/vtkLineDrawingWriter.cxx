// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineDrawingWriter.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationFiles.h"
#include "vtkIllustrationProjection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo.h>

#include <dlfcn.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

vtkStandardNewMacro(vtkLineDrawingWriter);
vtkCxxSetObjectMacro(vtkLineDrawingWriter, Camera, vtkCamera);

namespace
{
struct P2
{
  double X, Y;
};
struct RGBA
{
  double R, G, B, A;
  bool operator==(const RGBA& o) const { return R == o.R && G == o.G && B == o.B && A == o.A; }
  bool operator!=(const RGBA& o) const { return !(*this == o); }
};

// A constant-colour piece of a stroke; when Widths vary it is drawn as an outline.
struct Piece
{
  std::vector<P2> Points;
  std::vector<double> Widths;
  RGBA Color;
  bool Varying;
  bool Butt = false; // flat ends instead of round ones
};

struct Layer
{
  int Object;
  bool Visible;
  std::vector<Piece> Pieces;
  vtkIdType Strokes = 0;
};

double Quantize(double v)
{
  return std::round(std::min(1.0, std::max(0.0, v)) * 255.0) / 255.0;
}

// The outline of a variable-width polyline: one quad per segment joining the two
// end discs tangentially, plus a disc at every point. All are wound the same way so
// that a non-zero fill gives their union.
struct Outline
{
  std::vector<std::array<P2, 4>> Quads;
  std::vector<std::pair<P2, double>> Discs;
};

Outline MakeOutline(const Piece& piece, double scale)
{
  Outline o;
  const size_t n = piece.Points.size();
  for (size_t i = 0; i < n; ++i)
  {
    const double r = 0.5 * piece.Widths[i] * scale;
    if (r > 0 && !(piece.Butt && (i == 0 || i + 1 == n)))
    {
      o.Discs.push_back({ piece.Points[i], r });
    }
  }
  for (size_t i = 0; i + 1 < n; ++i)
  {
    const P2 a = piece.Points[i], b = piece.Points[i + 1];
    const double ra = 0.5 * piece.Widths[i] * scale, rb = 0.5 * piece.Widths[i + 1] * scale;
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
    std::array<P2, 4> q = { P2{ a.X + ra * nx1, a.Y + ra * ny1 }, P2{ b.X + rb * nx1, b.Y + rb * ny1 },
      P2{ b.X + rb * nx2, b.Y + rb * ny2 }, P2{ a.X + ra * nx2, a.Y + ra * ny2 } };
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

// Drawing back ends.
class Canvas
{
public:
  virtual ~Canvas() = default;
  virtual void BeginGroup(const std::string& id, const std::string& label) = 0;
  virtual void EndGroup() = 0;
  virtual void StrokePolyline(
    const std::vector<P2>& pts, double width, const RGBA& c, bool dashed, bool butt) = 0;
  virtual void FillOutline(const Outline& o, const RGBA& c) = 0;
};

std::string Hex(const RGBA& c)
{
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", static_cast<int>(std::lround(c.R * 255)),
    static_cast<int>(std::lround(c.G * 255)), static_cast<int>(std::lround(c.B * 255)));
  return buf;
}

std::string Num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  std::string s(buf);
  while (!s.empty() && s.back() == '0')
  {
    s.pop_back();
  }
  if (!s.empty() && s.back() == '.')
  {
    s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string XmlEscape(const std::string& in)
{
  std::string out;
  for (char ch : in)
  {
    switch (ch)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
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

class SvgCanvas : public Canvas
{
public:
  explicit SvgCanvas(std::ostream& os)
    : OS(os)
  {
  }
  void BeginGroup(const std::string& id, const std::string& label) override
  {
    this->OS << "<g inkscape:groupmode=\"layer\" id=\"" << XmlEscape(id) << "\" inkscape:label=\""
             << XmlEscape(label) << "\">\n";
  }
  void EndGroup() override { this->OS << "</g>\n"; }
  void StrokePolyline(
    const std::vector<P2>& pts, double width, const RGBA& c, bool dashed, bool butt) override
  {
    this->OS << "<path d=\"";
    for (size_t i = 0; i < pts.size(); ++i)
    {
      this->OS << (i == 0 ? "M" : " L") << Num(pts[i].X) << ' ' << Num(pts[i].Y);
    }
    this->OS << "\" fill=\"none\" stroke=\"" << Hex(c) << "\" stroke-width=\"" << Num(width)
             << "\" stroke-linecap=\"" << (butt ? "butt" : "round") << "\" stroke-linejoin=\"round\"";
    if (c.A < 1.0)
    {
      this->OS << " stroke-opacity=\"" << Num(c.A) << "\"";
    }
    if (dashed)
    {
      this->OS << " stroke-dasharray=\"" << Num(std::max(3.0, 3.0 * width)) << ' '
               << Num(std::max(2.0, 2.0 * width)) << "\"";
    }
    this->OS << "/>\n";
  }
  void FillOutline(const Outline& o, const RGBA& c) override
  {
    this->OS << "<path d=\"";
    for (const auto& q : o.Quads)
    {
      this->OS << 'M' << Num(q[0].X) << ' ' << Num(q[0].Y);
      for (int k = 1; k < 4; ++k)
      {
        this->OS << " L" << Num(q[k].X) << ' ' << Num(q[k].Y);
      }
      this->OS << "Z ";
    }
    for (const auto& d : o.Discs)
    {
      const double x = d.first.X, y = d.first.Y, r = d.second;
      this->OS << 'M' << Num(x + r) << ' ' << Num(y) << " A" << Num(r) << ' ' << Num(r) << " 0 1 1 "
               << Num(x - r) << ' ' << Num(y) << " A" << Num(r) << ' ' << Num(r) << " 0 1 1 "
               << Num(x + r) << ' ' << Num(y) << "Z ";
    }
    this->OS << "\" fill=\"" << Hex(c) << "\" fill-rule=\"nonzero\" stroke=\"none\"";
    if (c.A < 1.0)
    {
      this->OS << " fill-opacity=\"" << Num(c.A) << "\"";
    }
    this->OS << "/>\n";
  }

private:
  std::ostream& OS;
};

class CairoCanvas : public Canvas
{
public:
  explicit CairoCanvas(cairo_t* cr)
    : CR(cr)
  {
  }
  void BeginGroup(const std::string&, const std::string&) override {}
  void EndGroup() override {}
  void StrokePolyline(
    const std::vector<P2>& pts, double width, const RGBA& c, bool dashed, bool butt) override
  {
    cairo_new_path(this->CR);
    cairo_move_to(this->CR, pts[0].X, pts[0].Y);
    for (size_t i = 1; i < pts.size(); ++i)
    {
      cairo_line_to(this->CR, pts[i].X, pts[i].Y);
    }
    cairo_set_source_rgba(this->CR, c.R, c.G, c.B, c.A);
    cairo_set_line_width(this->CR, width);
    cairo_set_line_cap(this->CR, butt ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(this->CR, CAIRO_LINE_JOIN_ROUND);
    if (dashed)
    {
      const double dash[2] = { std::max(3.0, 3.0 * width), std::max(2.0, 2.0 * width) };
      cairo_set_dash(this->CR, dash, 2, 0.0);
    }
    else
    {
      cairo_set_dash(this->CR, nullptr, 0, 0.0);
    }
    cairo_stroke(this->CR);
  }
  void FillOutline(const Outline& o, const RGBA& c) override
  {
    cairo_new_path(this->CR);
    for (const auto& q : o.Quads)
    {
      cairo_move_to(this->CR, q[0].X, q[0].Y);
      for (int k = 1; k < 4; ++k)
      {
        cairo_line_to(this->CR, q[k].X, q[k].Y);
      }
      cairo_close_path(this->CR);
    }
    for (const auto& d : o.Discs)
    {
      cairo_new_sub_path(this->CR);
      cairo_arc(this->CR, d.first.X, d.first.Y, d.second, 0.0, 2.0 * M_PI);
      cairo_close_path(this->CR);
    }
    cairo_set_fill_rule(this->CR, CAIRO_FILL_RULE_WINDING);
    cairo_set_source_rgba(this->CR, c.R, c.G, c.B, c.A);
    cairo_fill(this->CR);
  }

private:
  cairo_t* CR;
};

// The raster plug-in (vtkIllustrationRasterIO.cxx), loaded once, from the folder of
// this library first, then from the loader's search path.
using WriteRasterFunction = int (*)(const char*, int, int, int, const unsigned char*, float, char*, int);
WriteRasterFunction LoadRasterWriter(std::string& error)
{
  static std::once_flag once;
  static WriteRasterFunction function = nullptr;
  static std::string loadError;
  std::call_once(once, [] {
    const char* name = "libvtkIllustrationRasterIO.so";
    void* handle = nullptr;
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&LoadRasterWriter), &info) && info.dli_fname)
    {
      std::string self = info.dli_fname;
      const size_t slash = self.find_last_of('/');
      if (slash != std::string::npos)
      {
        handle = dlopen((self.substr(0, slash + 1) + name).c_str(), RTLD_NOW | RTLD_LOCAL);
      }
    }
    if (!handle)
    {
      handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    }
    if (!handle)
    {
      const char* why = dlerror();
      loadError = std::string("cannot load the raster writer (") + (why ? why : name) + ")";
      return;
    }
    function = reinterpret_cast<WriteRasterFunction>(dlsym(handle, "vtkIllustrationWriteRaster"));
    if (!function)
    {
      loadError = "the raster writer plug-in has no vtkIllustrationWriteRaster";
    }
  });
  error = loadError;
  return function;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s;
}

}

//------------------------------------------------------------------------------
vtkLineDrawingWriter::vtkLineDrawingWriter() = default;

//------------------------------------------------------------------------------
vtkLineDrawingWriter::~vtkLineDrawingWriter()
{
  this->SetFileName(nullptr);
  this->SetCamera(nullptr);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkLineDrawingWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineDrawingWriter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkLineDrawingWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineDrawingWriter::GetFormatFromFileName(const char* fileName)
{
  if (!fileName)
  {
    return UNKNOWN_FORMAT;
  }
  const std::string name = Lower(fileName);
  const size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || name.find('/', dot) != std::string::npos)
  {
    return UNKNOWN_FORMAT;
  }
  const std::string ext = name.substr(dot + 1);
  if (ext == "svg")
  {
    return SVG;
  }
  if (ext == "pdf")
  {
    return PDF;
  }
  if (ext == "eps")
  {
    return EPS;
  }
  if (ext == "png")
  {
    return PNG;
  }
  if (ext == "tif" || ext == "tiff")
  {
    return TIFF;
  }
  return UNKNOWN_FORMAT;
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::Fail(const std::string& reason, unsigned long code)
{
  this->LastError = reason;
  this->SetErrorCode(code);
  vtkErrorMacro(<< reason);
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::WriteData()
{
  this->LastError.clear();
  this->NumberOfVisibleStrokes = this->NumberOfHiddenStrokes = 0;
  vtkPolyData* input = this->GetInput();
  const std::string fileName = this->FileName ? this->FileName : "";
  if (fileName.empty())
  {
    this->Fail("No file name was given.", vtkErrorCode::NoFileNameError);
    return;
  }
  const int format = GetFormatFromFileName(fileName.c_str());
  if (format == UNKNOWN_FORMAT)
  {
    this->Fail(fileName + ": unknown extension (use .svg, .pdf, .eps, .png, .tif or .tiff).",
      vtkErrorCode::UnrecognizedFileTypeError);
    return;
  }
  // Strokes of vtkLineStyleFilter are already in image coordinates.
  vtkDataArray* imageSpaceFlag = input->GetFieldData()->GetArray(vtkIllustration::ImageSpaceArray);
  const bool imageSpace = imageSpaceFlag && imageSpaceFlag->GetNumberOfTuples() > 0 &&
    imageSpaceFlag->GetComponent(0, 0) != 0;
  const std::string why = imageSpace ? std::string() : vtkIllustration::Projection::Validate(this->Camera);
  if (!why.empty())
  {
    this->Fail(fileName + ": " + why + ".", vtkErrorCode::UserError);
    return;
  }
  const int W = this->ImageSize[0], H = this->ImageSize[1];
  if (W < 1 || H < 1 || W > 32768 || H > 32768)
  {
    this->Fail(fileName + ": image size must be between 1 and 32768 pixels.", vtkErrorCode::UserError);
    return;
  }

  // ---- Build the layers of strokes.
  vtkIllustration::Projection proj;
  if (!imageSpace)
  {
    proj.Set(this->Camera, W, H);
  }
  vtkDataArray* lineEndC = input->GetCellData()->GetArray(vtkIllustration::LineEndArray);
  vtkPointData* pd = input->GetPointData();
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* visibleP = pd->GetArray(vtkIllustration::VisibleArray);
  vtkDataArray* visibleC = cd->GetArray(vtkIllustration::VisibleArray);
  vtkDataArray* objectP = pd->GetArray(vtkIllustration::ObjectIdArray);
  vtkDataArray* objectC = cd->GetArray(vtkIllustration::ObjectIdArray);
  vtkDataArray* widthP = pd->GetArray(vtkIllustration::WidthArray);
  double colorScale = 1.0;
  vtkDataArray* colorP = vtkIllustration::GetColorArray(pd, colorScale);
  vtkDataArray* saturationP = pd->GetArray(vtkIllustration::SaturationArray);
  vtkDataArray* opacityP = pd->GetArray(vtkIllustration::OpacityArray);
  auto* names = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray));

  const bool hiddenShown = this->HiddenLineMode != HIDDEN_OMIT;
  const bool faint = this->HiddenLineMode == HIDDEN_FAINT;
  std::map<std::pair<int, int>, Layer> layers; // (object, visible)
  if (input->GetLines() && input->GetPoints())
  {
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
      int visible = 1;
      if (visibleC)
      {
        visible = visibleC->GetComponent(cellId, 0) != 0.0;
      }
      else if (visibleP)
      {
        visible = visibleP->GetComponent(ids[n / 2], 0) != 0.0;
      }
      if (!visible && !hiddenShown)
      {
        continue;
      }
      int object = 0;
      if (objectC)
      {
        object = static_cast<int>(objectC->GetComponent(cellId, 0));
      }
      else if (objectP)
      {
        object = static_cast<int>(objectP->GetComponent(ids[0], 0));
      }
      const bool butt = lineEndC && static_cast<int>(lineEndC->GetComponent(cellId, 0)) == 0;
      Layer& layer = layers[{ object, visible }];
      layer.Object = object;
      layer.Visible = visible != 0;
      ++layer.Strokes;

      // Project, dropping points behind the eye (they split the stroke).
      auto emit = [&]() {
        if (pts.size() < 2)
        {
          pts.clear();
          widths.clear();
          colors.clear();
          return;
        }
        // Split into pieces of constant colour (per segment: mean of its ends).
        size_t startIdx = 0;
        auto segColor = [&](size_t i) {
          const RGBA& a = colors[i];
          const RGBA& b = colors[i + 1];
          return RGBA{ Quantize(0.5 * (a.R + b.R)), Quantize(0.5 * (a.G + b.G)),
            Quantize(0.5 * (a.B + b.B)), Quantize(0.5 * (a.A + b.A)) };
        };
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
            if (current.A > 0.0 && *mm.second > 0.0)
            {
              layer.Pieces.push_back(std::move(piece));
            }
            startIdx = i;
            current = c;
          }
        }
        pts.clear();
        widths.clear();
        colors.clear();
      };
      for (vtkIdType j = 0; j < n; ++j)
      {
        double x[3];
        input->GetPoint(ids[j], x);
        P2 p;
        if (imageSpace)
        {
          p.X = x[0];
          p.Y = x[1];
        }
        else if (!proj.ToImage(x, p.X, p.Y))
        {
          emit();
          continue;
        }
        double w = widthP ? widthP->GetComponent(ids[j], 0) : this->LineWidth;
        RGBA c{ this->LineColor[0], this->LineColor[1], this->LineColor[2], 1.0 };
        if (colorP)
        {
          c.R = colorP->GetComponent(ids[j], 0) * colorScale;
          c.G = colorP->GetComponent(ids[j], 1) * colorScale;
          c.B = colorP->GetComponent(ids[j], 2) * colorScale;
        }
        if (saturationP)
        {
          const double s = std::min(1.0, std::max(0.0, saturationP->GetComponent(ids[j], 0)));
          c.R = 1.0 - s * (1.0 - c.R);
          c.G = 1.0 - s * (1.0 - c.G);
          c.B = 1.0 - s * (1.0 - c.B);
        }
        if (opacityP)
        {
          c.A = std::min(1.0, std::max(0.0, opacityP->GetComponent(ids[j], 0)));
        }
        if (!visible && faint)
        {
          c.A *= 0.35;
          w *= 0.75;
        }
        if (!std::isfinite(w) || w < 0)
        {
          w = 0;
        }
        pts.push_back(p);
        widths.push_back(w);
        colors.push_back(c);
      }
      emit();
    }
  }

  // ---- Draw.
  const double widthScale = (format == PDF || format == EPS) ? this->DPI / 72.0 : 1.0;
  auto objectName = [&](int object) -> std::string {
    if (names && object >= 0 && object < names->GetNumberOfValues())
    {
      return names->GetValue(object);
    }
    return "object " + std::to_string(object);
  };
  auto drawAll = [&](Canvas& canvas) {
    int currentObject = -1;
    bool open = false;
    // Layers are ordered (object, visible): hidden before visible within an object.
    for (auto& kv : layers)
    {
      Layer& layer = kv.second;
      if (layer.Object != currentObject)
      {
        if (open)
        {
          canvas.EndGroup();
        }
        canvas.BeginGroup("object-" + std::to_string(layer.Object) + "-" + IdSafe(objectName(layer.Object)),
          objectName(layer.Object));
        open = true;
        currentObject = layer.Object;
      }
      const std::string cls = layer.Visible ? "visible" : "hidden";
      canvas.BeginGroup("object-" + std::to_string(layer.Object) + "-" + cls,
        objectName(layer.Object) + " " + cls);
      const bool dashed = !layer.Visible && this->HiddenLineMode == HIDDEN_DASHED;
      for (const Piece& piece : layer.Pieces)
      {
        if (piece.Varying && !dashed)
        {
          canvas.FillOutline(MakeOutline(piece, widthScale), piece.Color);
        }
        else
        {
          double mean = 0;
          for (double w : piece.Widths)
          {
            mean += w;
          }
          mean /= piece.Widths.size();
          canvas.StrokePolyline(piece.Points, mean * widthScale, piece.Color, dashed, piece.Butt);
        }
      }
      canvas.EndGroup();
      (layer.Visible ? this->NumberOfVisibleStrokes : this->NumberOfHiddenStrokes) += layer.Strokes;
    }
    if (open)
    {
      canvas.EndGroup();
    }
  };

  const std::string temp = vtkIllustration::TemporaryFileName(fileName);
  const RGBA bg{ this->BackgroundColor[0], this->BackgroundColor[1], this->BackgroundColor[2], 1.0 };
  bool ok = true;
  std::string failure;
  if (format == SVG)
  {
    std::ofstream os(temp, std::ios::out | std::ios::trunc);
    if (!os)
    {
      this->Fail(fileName + ": cannot write (" + std::strerror(errno) + ").",
        vtkErrorCode::CannotOpenFileError);
      return;
    }
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" "
          "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\""
       << Num(W / this->DPI) << "in\" height=\"" << Num(H / this->DPI) << "in\" viewBox=\"0 0 " << W
       << ' ' << H << "\">\n";
    if (!this->TransparentBackground)
    {
      os << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H
         << "\" fill=\"" << Hex(bg) << "\"/>\n";
    }
    SvgCanvas canvas(os);
    drawAll(canvas);
    os << "</svg>\n";
    os.close();
    ok = !os.fail();
    if (!ok)
    {
      failure = "write failed";
    }
  }
  else
  {
    cairo_surface_t* surface = nullptr;
    const double ptW = W * 72.0 / this->DPI, ptH = H * 72.0 / this->DPI;
    if (format == PDF)
    {
      surface = cairo_pdf_surface_create(temp.c_str(), ptW, ptH);
    }
    else if (format == EPS)
    {
      surface = cairo_ps_surface_create(temp.c_str(), ptW, ptH);
      if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS)
      {
        cairo_ps_surface_set_eps(surface, 1);
      }
    }
    else
    {
      surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
    }
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    {
      failure = cairo_status_to_string(cairo_surface_status(surface));
      cairo_surface_destroy(surface);
      std::remove(temp.c_str());
      this->Fail(fileName + ": cannot write (" + failure + ").", vtkErrorCode::CannotOpenFileError);
      return;
    }
    cairo_t* cr = cairo_create(surface);
    if (format == PDF || format == EPS)
    {
      cairo_scale(cr, 72.0 / this->DPI, 72.0 / this->DPI);
    }
    if (!this->TransparentBackground || format == PDF || format == EPS)
    {
      if (!this->TransparentBackground)
      {
        cairo_set_source_rgb(cr, bg.R, bg.G, bg.B);
        cairo_paint(cr);
      }
    }
    CairoCanvas canvas(cr);
    drawAll(canvas);
    cairo_destroy(cr);
    if (format == PDF || format == EPS)
    {
      cairo_surface_finish(surface);
      if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
      {
        ok = false;
        failure = cairo_status_to_string(cairo_surface_status(surface));
      }
    }
    else
    {
      cairo_surface_flush(surface);
      const unsigned char* data = cairo_image_surface_get_data(surface);
      const int stride = cairo_image_surface_get_stride(surface);
      const int channels = this->TransparentBackground ? 4 : 3;
      std::vector<unsigned char> pixels(static_cast<size_t>(W) * H * channels);
      for (int y = 0; y < H; ++y)
      {
        const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
        for (int x = 0; x < W; ++x)
        {
          const uint32_t v = row[x];
          const unsigned a = (v >> 24) & 0xff;
          unsigned r = (v >> 16) & 0xff, g = (v >> 8) & 0xff, b = v & 0xff;
          if (channels == 4 && a > 0 && a < 255)
          {
            r = std::min(255u, (r * 255 + a / 2) / a);
            g = std::min(255u, (g * 255 + a / 2) / a);
            b = std::min(255u, (b * 255 + a / 2) / a);
          }
          unsigned char* out = &pixels[(static_cast<size_t>(y) * W + x) * channels];
          out[0] = static_cast<unsigned char>(r);
          out[1] = static_cast<unsigned char>(g);
          out[2] = static_cast<unsigned char>(b);
          if (channels == 4)
          {
            out[3] = static_cast<unsigned char>(a);
          }
        }
      }
      std::string loadError;
      WriteRasterFunction writeRaster = LoadRasterWriter(loadError);
      if (!writeRaster)
      {
        ok = false;
        failure = loadError;
      }
      else
      {
        char reason[512] = "";
        ok = writeRaster(temp.c_str(), W, H, channels, pixels.data(), static_cast<float>(this->DPI),
               reason, sizeof(reason)) != 0;
        if (!ok)
        {
          failure = reason;
        }
      }
    }
    cairo_surface_destroy(surface);
  }

  if (!ok || std::rename(temp.c_str(), fileName.c_str()) != 0)
  {
    if (ok)
    {
      failure = std::strerror(errno);
    }
    std::remove(temp.c_str());
    this->Fail(fileName + ": cannot write (" + failure + ").", vtkErrorCode::CannotOpenFileError);
    return;
  }
}

//------------------------------------------------------------------------------
void vtkLineDrawingWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "DPI: " << this->DPI << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "LineColor: " << this->LineColor[0] << " " << this->LineColor[1] << " "
     << this->LineColor[2] << "\n";
  os << indent << "BackgroundColor: " << this->BackgroundColor[0] << " " << this->BackgroundColor[1]
     << " " << this->BackgroundColor[2] << "\n";
  os << indent << "TransparentBackground: " << this->TransparentBackground << "\n";
  os << indent << "HiddenLineMode: " << this->HiddenLineMode << "\n";
}
