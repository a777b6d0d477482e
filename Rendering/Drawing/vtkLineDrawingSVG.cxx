// SPDX-License-Identifier: BSD-3-Clause
// The SVG back end of vtkLineDrawingWriter: Inkscape layers, one per object with a
// "hidden" and a "visible" sub-layer; variable widths as filled outlines.
#include "vtkLineDrawingLayers.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace vtkLineDrawing
{
namespace
{
// A colour component as 0-255 (clamped; not a number gives 0).
int Byte(double v)
{
  return v >= 0.0 ? static_cast<int>(std::lround(std::min(v, 1.0) * 255.0)) : 0;
}

std::string Hex(const RGBA& c)
{
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", Byte(c.R), Byte(c.G), Byte(c.B));
  return buf;
}

// A number with at most two decimals and no trailing zeros. The layers hold finite
// values within a few image sizes; anything else is pinned, never written as nan, inf
// or a truncated string.
// A physical size in inches, to 10 significant digits: 1600 px at 96 dpi is
// 16.66666667 in, which a reader turns back into 1600 px (two decimals gave 1601).
std::string Physical(double inches)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", std::isfinite(inches) ? inches : 0.0);
  return buf;
}

std::string Num(double v)
{
  if (!std::isfinite(v))
  {
    v = 0.0;
  }
  v = std::min(std::max(v, -1e9), 1e9);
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

std::string XmlEscape(const std::string& text)
{
  // Names come from files: only valid UTF-8 without control characters is well-formed XML.
  const std::string in = PrintableUtf8(text);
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
  void StrokePolyline(const std::vector<P2>& pts, double width, const RGBA& c, const double dash[2],
    double dashOffset, bool butt) override
  {
    this->OS << "<path d=\"";
    for (size_t i = 0; i < pts.size(); ++i)
    {
      this->OS << (i == 0 ? "M" : " L") << Num(pts[i].X) << ' ' << Num(pts[i].Y);
    }
    this->OS << "\" fill=\"none\" stroke=\"" << Hex(c) << "\" stroke-width=\"" << Num(width)
             << "\" stroke-linecap=\"" << (butt ? "butt" : "round")
             << "\" stroke-linejoin=\"round\"";
    if (c.A < 1.0)
    {
      this->OS << " stroke-opacity=\"" << Num(c.A) << "\"";
    }
    if (dash[0] > 0)
    {
      this->OS << " stroke-dasharray=\"" << Num(dash[0]) << ' ' << Num(dash[1]) << "\"";
      if (dashOffset > 0)
      {
        this->OS << " stroke-dashoffset=\"" << Num(dashOffset) << "\"";
      }
    }
    this->OS << "/>\n";
  }
  void Text(const P2& at, const std::string& text, const std::string& font, double size,
    const RGBA& c) override
  {
    // Editable text, one element per label.
    this->OS << "<text x=\"" << Num(at.X) << "\" y=\"" << Num(at.Y) << "\" font-family=\""
             << XmlEscape(font) << "\" font-size=\"" << Num(size) << "\" fill=\"" << Hex(c) << "\">"
             << XmlEscape(text) << "</text>\n";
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
}

//------------------------------------------------------------------------------
bool WriteSVG(const std::string& path, Layers& layers, const std::vector<std::string>& names,
  const std::vector<Label>& labels, const LabelOptions& labelOptions, int width, int height,
  double dpi, const double background[3], bool transparent, vtkIdType& visibleStrokes,
  vtkIdType& hiddenStrokes, std::string& error)
{
  std::ofstream os(path, std::ios::out | std::ios::trunc);
  if (!os)
  {
    error = std::strerror(errno);
    return false;
  }
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" "
        "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\""
     << Physical(width / dpi) << "in\" height=\"" << Physical(height / dpi) << "in\" viewBox=\"0 0 "
     << width << ' ' << height << "\">\n";
  if (!transparent)
  {
    const RGBA bg{ background[0], background[1], background[2], 1.0 };
    os << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height
       << "\" fill=\"" << Hex(bg) << "\"/>\n";
  }
  SvgCanvas canvas(os);
  DrawLayers(canvas, layers, names, visibleStrokes, hiddenStrokes);
  DrawLabels(canvas, labels, labelOptions);
  os << "</svg>\n";
  os.close();
  if (os.fail())
  {
    error = "write failed";
    return false;
  }
  return true;
}
}
