// SPDX-License-Identifier: BSD-3-Clause
// The label layer of vtkLineDrawingWriter: one text label per chosen object in a column
// beside the drawing, with a leader line to an anchor on a visible stroke of the object.
//
// Anchor: the visible stroke point of the object nearest its anchor in the previous frame
// (when its strokes pass that close), else nearest the mean of its visible stroke points. Side: the
// one nearer the anchor (or the one asked for). Column: just outside the drawing's strokes, kept
// inside the page. Rows: in the order of the anchors' heights, each label as near its anchor's
// height as the rows above allow, at least 1.35 font sizes apart (no two labels overlap), pushed
// back up from the page's foot; then leaders that cross swap rows until none does (swapping two
// crossing leaders from one column shortens them, so this ends). Text widths are measured with
// Cairo.
#include "vtkLineDrawingLayers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace vtkLineDrawing
{
namespace
{
double TextWidth(const std::string& text, const std::string& font, double size)
{
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  cairo_t* cr = cairo_create(s);
  cairo_select_font_face(cr, font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double w =
    cairo_status(cr) == CAIRO_STATUS_SUCCESS ? e.x_advance : 0.6 * size * text.size();
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return w;
}

bool Cross(const P2& a, const P2& b, const P2& c, const P2& d)
{
  auto orient = [](const P2& p, const P2& q, const P2& r)
  {
    const double v = (q.X - p.X) * (r.Y - p.Y) - (q.Y - p.Y) * (r.X - p.X);
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}
}

//------------------------------------------------------------------------------
std::string PrintableUtf8(const std::string& text)
{
  std::string out;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;)
  {
    const unsigned char c = s[i];
    const size_t len = c < 0x80 ? 1
      : (c >> 5) == 0x6         ? 2
      : (c >> 4) == 0xE         ? 3
      : (c >> 3) == 0x1E        ? 4
                                : 0;
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k)
    {
      ok = (s[i + k] & 0xC0) == 0x80;
    }
    if (ok && len == 2)
    {
      ok = c >= 0xC2; // no overlong forms
    }
    if (ok && len == 3)
    {
      const unsigned cp = ((c & 0x0Fu) << 12) | ((s[i + 1] & 0x3Fu) << 6) | (s[i + 2] & 0x3Fu);
      ok = cp >= 0x800 && (cp < 0xD800 || cp > 0xDFFF);
    }
    if (ok && len == 4)
    {
      const unsigned cp = ((c & 0x07u) << 18) | ((s[i + 1] & 0x3Fu) << 12) |
        ((s[i + 2] & 0x3Fu) << 6) | (s[i + 3] & 0x3Fu);
      ok = cp >= 0x10000 && cp <= 0x10FFFF;
    }
    if (!ok || (len == 1 && (c < 0x20 || c == 0x7F)))
    {
      out += '?';
      ++i;
      continue;
    }
    out.append(text, i, len);
    i += len;
  }
  return out;
}

//------------------------------------------------------------------------------
std::string LabelText(const std::string& objectName)
{
  // "11_left_caudate_nucleus" or "foot/part 3": the last path element, without a leading
  // number, underscores as spaces.
  std::string s = objectName.substr(objectName.find_last_of('/') + 1);
  size_t i = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])))
  {
    ++i;
  }
  if (i > 0 && i < s.size() && (s[i] == '_' || s[i] == ' '))
  {
    s = s.substr(i + 1);
  }
  std::replace(s.begin(), s.end(), '_', ' ');
  return s.empty() ? objectName : s;
}

//------------------------------------------------------------------------------
std::vector<Label> PlaceLabels(vtkPolyData* strokes, const std::vector<std::string>& names,
  const LabelOptions& options, int width, int height, const std::map<int, P2>& previous)
{
  std::vector<Label> labels;
  vtkDataArray* vis = strokes->GetCellData()->GetArray(vtkIllustration::VisibleArray);
  vtkDataArray* obj = strokes->GetCellData()->GetArray(vtkIllustration::ObjectIdArray);
  vtkCellArray* lines = strokes->GetLines();
  if (!obj || !lines || strokes->GetNumberOfPoints() == 0)
  {
    return labels;
  }
  // ---- The visible points of each object, and the drawing's extent.
  std::map<int, std::vector<P2>> visible;
  double x0 = HUGE_VAL, x1 = -HUGE_VAL;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType cell = strokes->GetNumberOfVerts();
  for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++cell)
  {
    const int object = static_cast<int>(obj->GetComponent(cell, 0));
    const bool shown = !vis || vis->GetComponent(cell, 0) != 0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3];
      strokes->GetPoint(ids[k], p);
      if (!(std::isfinite(p[0]) && std::isfinite(p[1])) || p[0] < 0 || p[1] < 0 || p[0] > width ||
        p[1] > height)
      {
        continue;
      }
      x0 = std::min(x0, p[0]);
      x1 = std::max(x1, p[0]);
      if (shown)
      {
        visible[object].push_back({ p[0], p[1] });
      }
    }
  }
  if (visible.empty())
  {
    return labels;
  }
  const double size = options.FontSize;
  const double centre = 0.5 * (x0 + x1);
  for (const auto& kv : visible)
  {
    const int object = kv.first;
    const std::string name =
      object >= 0 && object < static_cast<int>(names.size()) ? names[object] : std::string();
    if (!options.Objects.empty() && !options.Objects.count(name))
    {
      continue;
    }
    auto nearest = [&](double x, double y, double& distance)
    {
      P2 found = kv.second.front();
      double best = HUGE_VAL;
      for (const P2& p : kv.second)
      {
        const double d = (p.X - x) * (p.X - x) + (p.Y - y) * (p.Y - y);
        if (d < best)
        {
          best = d;
          found = p;
        }
      }
      distance = std::sqrt(best);
      return found;
    };
    double distance = HUGE_VAL;
    P2 anchor{ 0, 0 };
    const auto last = previous.find(object);
    if (last != previous.end())
    {
      anchor = nearest(last->second.X, last->second.Y, distance);
    }
    if (!(distance <= 2 * size))
    {
      double mx = 0, my = 0;
      for (const P2& p : kv.second)
      {
        mx += p.X;
        my += p.Y;
      }
      anchor = nearest(mx / kv.second.size(), my / kv.second.size(), distance);
    }
    Label l;
    l.Object = object;
    const auto text = options.Texts.find(name);
    l.Text = PrintableUtf8(text != options.Texts.end()
        ? text->second
        : LabelText(name.empty() ? "object " + std::to_string(object) : name));
    l.Anchor = anchor;
    l.Left = options.Side == LabelOptions::LEFT ||
      (options.Side == LabelOptions::AUTO && anchor.X < centre);
    l.Width = TextWidth(l.Text, options.Font, size);
    l.Size = size;
    labels.push_back(l);
  }
  // ---- Columns and rows, each side on its own.
  const double gap = 1.5 * size, pad = 0.5 * size;
  for (int side = 0; side < 2; ++side)
  {
    std::vector<Label*> column;
    for (Label& l : labels)
    {
      if (l.Left == (side == 0))
      {
        column.push_back(&l);
      }
    }
    if (column.empty())
    {
      continue;
    }
    std::sort(column.begin(), column.end(),
      [](const Label* a, const Label* b) {
        return a->Anchor.Y < b->Anchor.Y || (a->Anchor.Y == b->Anchor.Y && a->Object < b->Object);
      });
    // A column taller than the page gets a smaller font (at least 4 output units), so
    // that its rows still do not overlap.
    double fit = 1.0;
    if (column.size() * 1.35 * size > height - 2 * pad)
    {
      fit = std::max(4.0 / size, (height - 2 * pad) / (column.size() * 1.35 * size));
      for (Label* l : column)
      {
        l->Size = size * fit;
        l->Width = TextWidth(l->Text, options.Font, l->Size);
      }
    }
    const double row = 1.35 * size * fit;
    double widest = 0;
    for (Label* l : column)
    {
      widest = std::max(widest, l->Width);
    }
    // The text's end nearest the drawing.
    const double edge =
      side == 0 ? std::max(pad + widest, x0 - gap) : std::min(width - pad - widest, x1 + gap);
    std::vector<double> rows(column.size());
    double previous = -HUGE_VAL;
    for (size_t i = 0; i < column.size(); ++i)
    {
      rows[i] = std::max({ column[i]->Anchor.Y, previous + row, pad + size });
      previous = rows[i];
    }
    double next = height - pad;
    for (size_t i = column.size(); i-- > 0;)
    {
      rows[i] = std::min(rows[i], next);
      next = rows[i] - row;
    }
    // Pushed back up, the top rows may have left the page: down again from its top.
    previous = pad + size * fit - row;
    for (size_t i = 0; i < column.size(); ++i)
    {
      rows[i] = std::max(rows[i], previous + row);
      previous = rows[i];
    }
    auto attach = [&](size_t i) {
      return P2{ side == 0 ? edge + 0.3 * size : edge - 0.3 * size, rows[i] - 0.35 * size * fit };
    };
    // Uncross: swap the rows of crossing leaders (each swap shortens them), always the
    // first crossing pair (i, j) in order, at most n * n times. After a swap the pairs
    // before (i, j) that hold neither i nor j still do not cross, so the next first pair
    // is one of those before it that hold i or j, or else the first from (i, j) on: the
    // same swaps as scanning every pair again each time, at a fraction of the cost (a
    // window places its labels at every camera move).
    const size_t n = column.size();
    auto crosses = [&](size_t a, size_t b)
    { return Cross(attach(a), column[a]->Anchor, attach(b), column[b]->Anchor); };
    auto scanFrom = [&](size_t& i, size_t& j)
    {
      for (; i < n; ++i, j = i + 1)
      {
        for (; j < n; ++j)
        {
          if (crosses(i, j))
          {
            return true;
          }
        }
      }
      return false;
    };
    size_t i = 0, j = 1;
    bool found = n > 1 && scanFrom(i, j);
    for (size_t swaps = 0; found && swaps < n * n; ++swaps)
    {
      std::swap(column[i], column[j]);
      size_t ni = n, nj = n;
      for (size_t a = 0; a < i && ni == n; ++a)
      {
        if (crosses(a, i))
        {
          ni = a;
          nj = i;
        }
        else if (crosses(a, j))
        {
          ni = a;
          nj = j;
        }
      }
      for (size_t b = i + 1; b < j && ni == n; ++b)
      {
        if (crosses(i, b))
        {
          ni = i;
          nj = b;
        }
      }
      if (ni < n)
      {
        i = ni;
        j = nj;
      }
      else
      {
        found = scanFrom(i, j);
      }
    }
    for (size_t i = 0; i < column.size(); ++i)
    {
      Label& l = *column[i];
      l.Position = { side == 0 ? edge - l.Width : edge, rows[i] };
      l.Attach = attach(i);
    }
  }
  return labels;
}

//------------------------------------------------------------------------------
void DrawLabels(Canvas& canvas, const std::vector<Label>& labels, const LabelOptions& options)
{
  if (labels.empty())
  {
    return;
  }
  canvas.BeginGroup("labels", "labels");
  const RGBA ink{ options.Color[0], options.Color[1], options.Color[2], 1.0 };
  const double none[2] = { 0.0, 0.0 };
  for (const Label& l : labels)
  {
    canvas.StrokePolyline({ l.Attach, l.Anchor }, 0.6, ink, none, 0.0, false);
    Outline dot;
    dot.Discs.push_back({ l.Anchor, 1.4 });
    canvas.FillOutline(dot, ink);
    canvas.Text(l.Position, l.Text, options.Font, l.Size, ink);
  }
  canvas.EndGroup();
}
}
