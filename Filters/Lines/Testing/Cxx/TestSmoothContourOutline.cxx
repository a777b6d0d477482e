// SPDX-License-Identifier: BSD-3-Clause
// Smooth contours follow the smooth surface, and so does their visibility: on real meshes
// (bunny, cow, spot, femur) seen from the front, the outer outline drawn from smooth
// contours alone is continuous (no gap over 2 px along the object's image outline) and
// its visible length is within 3 % of the outline drawn from the mesh's own contours.
// The outline is the boundary of the mesh's image (its projected triangles, rasterised).
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkIllustrationProjection.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
const int Size = 512;

struct Raster
{
  std::vector<char> Pixels = std::vector<char>(static_cast<size_t>(Size) * Size, 0);
  char& At(int x, int y) { return this->Pixels[static_cast<size_t>(y) * Size + x]; }
  char Get(int x, int y) const
  {
    return x < 0 || y < 0 || x >= Size || y >= Size
      ? 0
      : this->Pixels[static_cast<size_t>(y) * Size + x];
  }
};

// The mesh's image: pixels whose centre lies in a projected triangle.
Raster Mask(vtkPolyData* surface, const vtkIllustration::Projection& proj)
{
  Raster r;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    double x[3], y[3];
    bool ok = n == 3;
    for (int k = 0; ok && k < 3; ++k)
    {
      double p[3];
      surface->GetPoint(ids[k], p);
      ok = proj.ToImage(p, x[k], y[k]);
    }
    if (!ok)
    {
      continue;
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(*std::min_element(x, x + 3))));
    const int x1 = std::min(Size - 1, static_cast<int>(std::ceil(*std::max_element(x, x + 3))));
    const int y0 = std::max(0, static_cast<int>(std::floor(*std::min_element(y, y + 3))));
    const int y1 = std::min(Size - 1, static_cast<int>(std::ceil(*std::max_element(y, y + 3))));
    for (int py = y0; py <= y1; ++py)
    {
      for (int px = x0; px <= x1; ++px)
      {
        const double cx = px + 0.5, cy = py + 0.5;
        double s[3];
        for (int k = 0; k < 3; ++k)
        {
          const int j = (k + 1) % 3;
          s[k] = (x[j] - x[k]) * (cy - y[k]) - (y[j] - y[k]) * (cx - x[k]);
        }
        if ((s[0] >= 0 && s[1] >= 0 && s[2] >= 0) || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0))
        {
          r.At(px, py) = 1;
        }
      }
    }
  }
  return r;
}

// The mean image length of the mesh's edges: on a coarse mesh the smooth contour runs up
// to about this far inside the faceted outline.
double MeanEdgePixels(vtkPolyData* surface, const vtkIllustration::Projection& proj)
{
  double sum = 0;
  vtkIdType count = 0, n;
  const vtkIdType* ids;
  for (surface->GetPolys()->InitTraversal(); surface->GetPolys()->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3], q[3], a[2], b[2];
      surface->GetPoint(ids[k], p);
      surface->GetPoint(ids[(k + 1) % n], q);
      if (proj.ToImage(p, a[0], a[1]) && proj.ToImage(q, b[0], b[1]))
      {
        sum += std::hypot(b[0] - a[0], b[1] - a[1]);
        ++count;
      }
    }
  }
  return count ? sum / count : 0.0;
}

double SegmentDistance(double px, double py, const double a[2], const double b[2])
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((px - a[0]) * dx + (py - a[1]) * dy) / l2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(px - a[0] - t * dx, py - a[1] - t * dy);
}

struct Outline
{
  int Pixels = 0;     // of the outline
  int Covered = 0;    // outline pixels that a visible line passes near: its visible length
  int LongestGap = 0; // outline pixels in the largest uncovered 8-connected run
};

// The visible lines' image against the mesh image's outline: an outline pixel is covered
// when a visible segment passes within `reach` px of its centre. Counting covered outline
// pixels measures the visible outline alike for the zig-zag of mesh contours and the
// smooth curve of smooth contours (which lies up to a few pixels inside the faceted
// outline on a coarse mesh).
Outline Measure(
  vtkPolyData* lines, const vtkIllustration::Projection& proj, const Raster& mask, double reach)
{
  Raster outline, covered;
  Outline o;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      if (mask.Get(x, y) &&
        (!mask.Get(x - 1, y) || !mask.Get(x + 1, y) || !mask.Get(x, y - 1) || !mask.Get(x, y + 1)))
      {
        outline.At(x, y) = 1;
        ++o.Pixels;
      }
    }
  }
  vtkDataArray* visible = lines->GetCellData()->GetArray("Visible");
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType c = 0;
  for (lines->GetLines()->InitTraversal(); lines->GetLines()->GetNextCell(n, ids); ++c)
  {
    if (!visible || visible->GetComponent(c, 0) == 0)
    {
      continue;
    }
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double p[3], q[3], a[2], b[2];
      lines->GetPoint(ids[i], p);
      lines->GetPoint(ids[i + 1], q);
      if (!proj.ToImage(p, a[0], a[1]) || !proj.ToImage(q, b[0], b[1]))
      {
        continue;
      }
      // Pixel (x, y) has its centre at (x + 0.5, y + 0.5).
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a[0], b[0]) - reach)));
      const int x1 = std::min(Size - 1, static_cast<int>(std::ceil(std::max(a[0], b[0]) + reach)));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a[1], b[1]) - reach)));
      const int y1 = std::min(Size - 1, static_cast<int>(std::ceil(std::max(a[1], b[1]) + reach)));
      for (int y = y0; y <= y1; ++y)
      {
        for (int x = x0; x <= x1; ++x)
        {
          if (outline.Get(x, y) && !covered.Get(x, y) &&
            SegmentDistance(x + 0.5, y + 0.5, a, b) <= reach)
          {
            covered.At(x, y) = 1;
            ++o.Covered;
          }
        }
      }
    }
  }
  // The largest 8-connected run of uncovered outline pixels.
  Raster seen;
  std::vector<std::pair<int, int>> stack;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size; ++x)
    {
      if (!outline.Get(x, y) || covered.Get(x, y) || seen.Get(x, y))
      {
        continue;
      }
      int count = 0;
      seen.At(x, y) = 1;
      stack.assign(1, { x, y });
      while (!stack.empty())
      {
        const auto [u, v] = stack.back();
        stack.pop_back();
        ++count;
        for (int dv = -1; dv <= 1; ++dv)
        {
          for (int du = -1; du <= 1; ++du)
          {
            const int a = u + du, b = v + dv;
            if (outline.Get(a, b) && !covered.Get(a, b) && !seen.Get(a, b))
            {
              seen.At(a, b) = 1;
              stack.push_back({ a, b });
            }
          }
        }
      }
      o.LongestGap = std::max(o.LongestGap, count);
    }
  }
  return o;
}

// The outlines of `path` from mesh contours and from smooth contours (traced with
// `clearance`, see vtkLineVisibilityFilter::SmoothContourClearance).
void Outlines(const std::string& path, double clearance, Outline result[2])
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  for (int smooth = 0; smooth < 2; ++smooth)
  {
    auto camera = vtkSmartPointer<vtkCamera>::New();
    test::Pipeline p(reader->GetOutput(), camera, Size, Size);
    CHECK(p.View->SetNamedView("front", reader->GetOutput(), false));
    p.Extractor->ExtractCreasesOff();
    p.Extractor->ExtractBoundariesOff();
    p.Extractor->ExtractBordersOff();
    p.Extractor->SetExtractContours(smooth == 0);
    p.Extractor->SetExtractSmoothContours(smooth == 1);
    p.Visibility->SetSmoothContourClearance(clearance);
    vtkPolyData* lines = p.Run();
    const vtkIllustration::Projection proj(p.View);
    const Raster mask = Mask(p.Surface->GetOutput(), proj);
    // Near the outline: within 3 px, or two mean edges on a coarse mesh, where the smooth
    // contour runs that far inside the faceted outline.
    const double reach = std::max(3.0, 2.0 * MeanEdgePixels(p.Surface->GetOutput(), proj));
    result[smooth] = Measure(lines, proj, mask, reach);
  }
}

void Check(const std::string& path)
{
  Outline result[2];
  Outlines(path, 1.5, result);
  const Outline& mesh = result[0];
  const Outline& smooth = result[1];
  std::cout << path.substr(path.find_last_of('/') + 1) << ": outline " << mesh.Pixels
            << " px; visible along it, mesh contours " << mesh.Covered << " px (largest gap "
            << mesh.LongestGap << "), smooth contours " << smooth.Covered << " px (largest gap "
            << smooth.LongestGap << ")" << std::endl;
  CHECK(mesh.Pixels > 500);
  CHECK(smooth.LongestGap <= 2);
  CHECK(std::abs(smooth.Covered - mesh.Covered) <= 0.03 * mesh.Covered);
}
}

int TestSmoothContourOutline(int, char*[])
{
  const std::string data = test::DataDir();
  if (!test::Exists(data + "/meshes/stanford_bunny.ply"))
  {
    std::cerr << "shared data not found; skipped" << std::endl;
    return test::Result("TestSmoothContourOutline");
  }
  for (const char* mesh : { "/meshes/stanford_bunny.ply", "/meshes/cow.ply", "/meshes/spot.ply",
         "/anatomy/femur_proximal.ply" })
  {
    Check(data + mesh);
  }
  // Traced like other lines (no clearance), the faceted surface around the smooth
  // contour breaks the outline into pieces.
  Outline faceted[2];
  Outlines(data + "/meshes/spot.ply", 0.0, faceted);
  CHECK(faceted[1].LongestGap > 20);
  return test::Result("TestSmoothContourOutline");
}
