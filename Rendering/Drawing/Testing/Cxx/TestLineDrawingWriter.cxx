// SPDX-License-Identifier: BSD-3-Clause
// The exporter: SVG layers and path counts, PDF/EPS headers, PNG/TIFF pixels and DPI,
// variable width as filled outlines, hidden-line modes, and bad output paths.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIllustrationProjection.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyleFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unistd.h>

namespace
{
std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int Count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
  {
    ++n;
  }
  return n;
}

// Number of entries in a folder (to check that no temporary file is left behind).
int Entries(const std::string& dir)
{
  int n = 0;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      n += std::string(e->d_name) != "." && std::string(e->d_name) != "..";
    }
    closedir(d);
  }
  return n;
}
}

int TestLineDrawingWriter(int, char*[])
{
  char tmpl[] = "/tmp/illustration-writer-XXXXXX";
  const std::string dir = mkdtemp(tmpl);

  // Scene: a cube in front of a sphere, seen from a corner.
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(-1.2, -0.8, -2.5);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  cube->Update();
  sphere->Update();
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetBlock(0, cube->GetOutput());
  scene->SetBlock(1, sphere->GetOutput());
  scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "cube");
  scene->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "ball & <sphere>");
  const double eye[3] = { 3.0, 2.5, 4.0 }, focal[3] = { -0.3, -0.2, -0.8 };
  auto camera = test::MakeCamera(eye, focal);
  const int W = 640, H = 480;
  test::Pipeline p(scene, camera, W, H);
  vtkPolyData* lines = p.Run();
  auto vis = test::CountCells(lines, "Visible");
  CHECK(vis[1] > 0 && vis[0] > 0);
  vtkDataArray* visC = lines->GetCellData()->GetArray("Visible");
  vtkDataArray* objC = lines->GetCellData()->GetArray("ObjectId");
  int visibleCube = 0, visibleSphere = 0, hiddenAll = 0;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    if (visC->GetComponent(c, 0))
    {
      (objC->GetComponent(c, 0) == 0 ? visibleCube : visibleSphere)++;
    }
    else
    {
      ++hiddenAll;
    }
  }

  // The strokes of the lines as they are (no style), hidden lines as asked.
  vtkNew<vtkLineStyleFilter> strokes;
  strokes->SetInputConnection(p.Visibility->GetOutputPort());
  strokes->SetView(p.View);
  vtkNew<vtkLineDrawingWriter> writer;
  writer->SetInputConnection(strokes->GetOutputPort());
  writer->SetView(p.View);

  // SVG: one layer per object, holding its visible (and hidden) sub-layer.
  {
    const std::string svg = dir + "/drawing.svg";
    writer->SetFileName(svg.c_str());
    writer->Write();
    CHECK_EQ(writer->GetErrorCode(), 0ul);
    const std::string text = Slurp(svg);
    CHECK(text.rfind("<?xml", 0) == 0);
    CHECK(text.find("viewBox=\"0 0 640 480\"") != std::string::npos);
    {
      // The physical size gives back the pixel size at the view's DPI.
      const size_t w = text.find(" width=\""), h = text.find(" height=\"");
      CHECK(w != std::string::npos && h != std::string::npos);
      const double inchesW = std::atof(text.c_str() + w + 8);
      const double inchesH = std::atof(text.c_str() + h + 9);
      CHECK_NEAR(inchesW * p.View->GetDPI(), 640.0, 1e-6);
      CHECK_NEAR(inchesH * p.View->GetDPI(), 480.0, 1e-6);
    }
    CHECK(text.find("</svg>") != std::string::npos);
    CHECK_EQ(Count(text, "inkscape:groupmode=\"layer\""), 4);
    CHECK(text.find("inkscape:label=\"cube visible\"") != std::string::npos);
    CHECK(text.find("inkscape:label=\"ball &amp; &lt;sphere&gt; visible\"") != std::string::npos);
    CHECK_EQ(Count(text, "<path"), visibleCube + visibleSphere);
    CHECK_EQ(static_cast<int>(writer->GetNumberOfVisibleStrokes()), visibleCube + visibleSphere);
    CHECK_EQ(Count(text, "stroke-dasharray"), 0);
    // Paths of the cube's layer: count them between its layer tags.
    const size_t a = text.find("id=\"object-0-visible\"");
    const size_t b = text.find("</g>", a);
    CHECK_EQ(Count(text.substr(a, b - a), "<path"), visibleCube);

    // Hidden lines dashed: extra sub-layers and one dashed path per hidden piece.
    strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_DASHED);
    writer->Write();
    const std::string dashed = Slurp(svg);
    CHECK_EQ(Count(dashed, "stroke-dasharray"), hiddenAll);
    CHECK_EQ(Count(dashed, "<path"), visibleCube + visibleSphere + hiddenAll);
    CHECK(dashed.find("inkscape:label=\"cube hidden\"") != std::string::npos);
    strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_FAINT);
    writer->Write();
    const std::string faint = Slurp(svg);
    CHECK_EQ(Count(faint, "stroke-opacity=\"0.35\""), hiddenAll);
    strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_OMIT);
  }

  // A Width array that varies along strokes: filled outlines instead of strokes.
  {
    vtkNew<vtkPolyData> widened;
    widened->ShallowCopy(lines);
    vtkNew<vtkFloatArray> width;
    width->SetName("Width");
    vtkDataArray* t = lines->GetPointData()->GetArray("PathParameter");
    for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
    {
      width->InsertNextValue(static_cast<float>(1.0 + 3.0 * std::fmod(t->GetComponent(i, 0), 1.0)));
    }
    widened->GetPointData()->AddArray(width);
    vtkNew<vtkLineStyleFilter> s2;
    s2->SetInputData(widened);
    s2->SetView(p.View);
    vtkNew<vtkLineDrawingWriter> w2;
    w2->SetInputConnection(s2->GetOutputPort());
    w2->SetView(p.View);
    const std::string svg = dir + "/widths.svg";
    w2->SetFileName(svg.c_str());
    w2->Write();
    const std::string text = Slurp(svg);
    CHECK(Count(text, "fill-rule=\"nonzero\"") > 0);
    CHECK(Count(text, " A") > 0); // round joints as arcs
  }

  // PDF and EPS.
  {
    const std::string pdf = dir + "/drawing.pdf";
    writer->SetFileName(pdf.c_str());
    writer->Write();
    CHECK_EQ(writer->GetErrorCode(), 0ul);
    const std::string text = Slurp(pdf);
    CHECK(text.rfind("%PDF-", 0) == 0);
    CHECK(text.find("%%EOF") != std::string::npos);
    CHECK(text.find("/MediaBox [ 0 0 480 360 ]") != std::string::npos); // 640x480 px at 96 dpi
    const std::string eps = dir + "/drawing.eps";
    writer->SetFileName(eps.c_str());
    writer->Write();
    const std::string e = Slurp(eps);
    CHECK(e.rfind("%!PS-Adobe-3.0 EPSF-3.0", 0) == 0);
    CHECK(e.find("%%BoundingBox:") != std::string::npos);
    // One width unit: the SVG's 1.5 px strokes at 96 DPI are 1/64 in, 1.125 pt on the
    // page, under no scaling matrix (every "cm" has a unit linear part).
    int widths = 0;
    for (size_t at = e.find(" w\n"); at != std::string::npos; at = e.find(" w\n", at + 1))
    {
      const size_t start = e.find_last_of(" \n", at - 1) + 1;
      CHECK_NEAR(std::atof(e.c_str() + start), 1.5 * 72.0 / 96.0, 1e-9);
      ++widths;
    }
    CHECK(widths > 0);
    for (size_t at = e.find(" cm\n"); at != std::string::npos; at = e.find(" cm\n", at + 1))
    {
      const size_t from = e.rfind('\n', at) + 1;
      std::istringstream line(e.substr(from, at - from));
      const std::vector<std::string> words{ std::istream_iterator<std::string>(line), {} };
      CHECK(words.size() >= 6);
      if (words.size() >= 6)
      {
        const size_t m = words.size() - 6;
        CHECK_EQ(std::fabs(std::atof(words[m].c_str())), 1.0);
        CHECK_EQ(std::fabs(std::atof(words[m + 3].c_str())), 1.0);
      }
    }
  }

  // PNG and TIFF: size, DPI, dark pixels on a visible cube edge, white in a face.
  for (const char* ext : { "png", "tif" })
  {
    const std::string path = dir + "/drawing." + ext;
    writer->SetFileName(path.c_str());
    p.View->SetDPI(300);
    writer->Write();
    p.View->SetDPI(96);
    CHECK_EQ(writer->GetErrorCode(), 0ul);
    auto in = OIIO::ImageInput::open(path);
    CHECK(in != nullptr);
    if (!in)
    {
      continue;
    }
    const OIIO::ImageSpec& spec = in->spec();
    CHECK_EQ(spec.width, W);
    CHECK_EQ(spec.height, H);
    CHECK_NEAR(spec.get_float_attribute("XResolution"), 300.0, 1e-3);
    std::vector<unsigned char> px(static_cast<size_t>(W) * H * spec.nchannels);
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data());
    in->close();
    vtkIllustration::Projection proj(camera, W, H);
    auto gray = [&](double x, double y)
    {
      int minimum = 255;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int ix = static_cast<int>(x) + dx, iy = static_cast<int>(y) + dy;
          minimum = std::min<int>(minimum, px[(static_cast<size_t>(iy) * W + ix) * spec.nchannels]);
        }
      }
      return minimum;
    };
    // The three cube edges at the corner nearest the eye, (0.5, 0.5, 0.5), are visible.
    const double corner[3] = { 0.5, 0.5, 0.5 };
    for (int axis = 0; axis < 3; ++axis)
    {
      double mid[3] = { 0.5, 0.5, 0.5 };
      mid[axis] = 0.0;
      double x = 0, y = 0;
      CHECK(proj.ToImage(mid, x, y));
      CHECK(gray(x, y) < 128);
    }
    // The centre of the top face is blank.
    const double top[3] = { 0.0, 0.5, 0.0 };
    double x = 0, y = 0;
    CHECK(proj.ToImage(top, x, y));
    CHECK(gray(x, y) > 240);
    (void)corner;
  }

  // Transparent PNG and TIFF: four channels, alpha 0 in a face, opaque dark strokes on
  // the near corner's edges, and straight (not premultiplied) colour in the strokes'
  // anti-aliased fringes: a partly transparent pixel of a black stroke is still black.
  writer->SetTransparentBackground(true);
  for (const char* ext : { "png", "tif" })
  {
    const std::string path = dir + "/transparent." + ext;
    writer->SetFileName(path.c_str());
    writer->Write();
    CHECK_EQ(writer->GetErrorCode(), 0ul);
    auto in = OIIO::ImageInput::open(path);
    CHECK(in != nullptr);
    if (!in)
    {
      continue;
    }
    const OIIO::ImageSpec& spec = in->spec();
    CHECK_EQ(spec.nchannels, 4);
    std::vector<unsigned char> px(static_cast<size_t>(W) * H * 4);
    in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data());
    in->close();
    if (spec.nchannels != 4)
    {
      continue;
    }
    vtkIllustration::Projection proj(camera, W, H);
    double x = 0, y = 0;
    const double top[3] = { 0.0, 0.5, 0.0 };
    CHECK(proj.ToImage(top, x, y));
    CHECK_EQ(int(px[(static_cast<size_t>(y) * W + static_cast<size_t>(x)) * 4 + 3]), 0);
    const double edge[3] = { 0.0, 0.5, 0.5 };
    CHECK(proj.ToImage(edge, x, y));
    int opaque = 0, fringe = 0, fringeBright = 0;
    for (int dy = -3; dy <= 3; ++dy)
    {
      for (int dx = -3; dx <= 3; ++dx)
      {
        const unsigned char* q =
          &px[(static_cast<size_t>(y + dy) * W + static_cast<size_t>(x + dx)) * 4];
        opaque += q[3] > 200;
        if (q[3] > 20 && q[3] < 200)
        {
          ++fringe;
          fringeBright += q[0] > 100;
        }
      }
    }
    CHECK(opaque > 0);
    CHECK(fringe > 0);
    CHECK_EQ(fringeBright, 0);
  }
  writer->SetTransparentBackground(false);

  // Bad output: unknown extension, missing folder. Nothing is left behind.
  {
    const int before = Entries(dir);
    writer->GlobalWarningDisplayOff();
    writer->SetFileName((dir + "/drawing.xyz").c_str());
    writer->Write();
    CHECK(writer->GetErrorCode() != 0ul);
    CHECK(std::string(writer->GetLastError()).find("unknown extension") != std::string::npos);
    writer->SetFileName((dir + "/no/such/folder/drawing.svg").c_str());
    writer->Write();
    CHECK(writer->GetErrorCode() != 0ul);
    writer->SetFileName((dir + "/no/such/folder/drawing.png").c_str());
    writer->Write();
    CHECK(writer->GetErrorCode() != 0ul);
    writer->SetFileName((dir + "/no/such/folder/drawing.pdf").c_str());
    writer->Write();
    CHECK(writer->GetErrorCode() != 0ul);
    writer->GlobalWarningDisplayOn();
    CHECK_EQ(Entries(dir), before);
  }

  // Strokes that reach far outside the image, carry non-finite points, absurd widths or
  // sub-pixel dashes: clipped to a frame of one image size, cut at the bad points, every
  // number finite and small, drawn quickly in every format.
  {
    vtkNew<vtkPolyData> wild;
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkDoubleArray> width;
    width->SetName("Width");
    vtkNew<vtkDoubleArray> dash;
    dash->SetName("Dash");
    dash->SetNumberOfComponents(2);
    const double nan = std::nan("");
    auto stroke = [&](std::vector<std::array<double, 3>> p, double w, double d)
    {
      std::vector<vtkIdType> ids;
      for (const auto& x : p)
      {
        ids.push_back(pts->InsertNextPoint(x.data()));
        width->InsertNextValue(w);
      }
      cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      dash->InsertNextTuple2(d, d);
    };
    stroke({ { 10, 10, 0 }, { 1e12, 10, 0 } }, 2, 0);                       // far to the right
    stroke({ { -1e15 - 3, 50, 0 }, { 100, 50, 0 }, { 200, 60, 0 } }, 2, 4); // dashed, far left
    stroke({ { 10, 100, 0 }, { 50, 100, 0 }, { nan, 0, 0 }, { 60, 110, 0 }, { 90, 110, 0 } }, 2, 0);
    stroke({ { 10, 200, 0 }, { 600, 200, 0 } }, 1e300, 0);  // absurdly wide
    stroke({ { 10, 300, 0 }, { 1e9, 300, 0 } }, 1.5, 1e-9); // sub-pixel dashes, very long
    wild->SetPoints(pts);
    wild->SetLines(cells);
    wild->GetPointData()->AddArray(width);
    wild->GetCellData()->AddArray(dash);
    vtkNew<vtkIntArray> imageSpace;
    imageSpace->SetName("ImageSpace");
    imageSpace->InsertNextValue(1);
    wild->GetFieldData()->AddArray(imageSpace);
    vtkNew<vtkLineDrawingWriter> w;
    w->SetInputData(wild);
    w->SetView(p.View);
    const std::string svg = dir + "/wild.svg";
    w->SetFileName(svg.c_str());
    w->Write();
    CHECK_EQ(w->GetErrorCode(), 0ul);
    const std::string text = Slurp(svg);
    CHECK(text.find("nan") == std::string::npos && text.find("inf") == std::string::npos);
    CHECK_EQ(Count(text, "<path"), 6); // the cut stroke is two

    // Every number is within the frame (a few image sizes), none truncated.
    double largest = 0;
    for (size_t i = 0; i < text.size();)
    {
      if (std::isdigit(static_cast<unsigned char>(text[i])))
      {
        size_t used = 0;
        largest = std::max(largest, std::fabs(std::stod(text.substr(i, 40), &used)));
        i += std::max<size_t>(used, 1);
      }
      else
      {
        ++i;
      }
    }
    CHECK(largest <= 4.0 * std::max(W, H) + 1);
    if (!(largest <= 4.0 * std::max(W, H) + 1))
    {
      std::cerr << "largest number " << largest << std::endl;
    }
    // The dashed stroke from the far left keeps its phase: it starts where it enters.
    CHECK_EQ(Count(text, "stroke-dashoffset"), 1);
    {
      // 1e15 + 3 - 640 units before the frame: 3 modulo the period of 8.
      const double phase = 3.0;
      char expect[64];
      std::snprintf(expect, sizeof(expect), "stroke-dashoffset=\"%g\"", phase);
      CHECK(text.find(expect) != std::string::npos);
    }
    CHECK(text.find("stroke-dasharray=\"0.5 0.5\"") != std::string::npos);
    for (const char* ext : { ".png", ".pdf" })
    {
      const std::string file = dir + "/wild" + ext;
      w->SetFileName(file.c_str());
      w->Write();
      CHECK_EQ(w->GetErrorCode(), 0ul);
      std::remove(file.c_str());
    }
    std::remove(svg.c_str());
  }

  // Clean up.
  for (const char* f :
    { "drawing.svg", "widths.svg", "drawing.pdf", "drawing.eps", "drawing.png", "drawing.tif" })
  {
    std::remove((dir + "/" + f).c_str());
  }
  rmdir(dir.c_str());
  // Labels asked for an object the drawing lacks: a warning names it, once; the others
  // are labelled.
  {
    vtkNew<test::ErrorCatcher> warnings;
    vtkNew<vtkLineDrawingWriter> labelled;
    labelled->SetInputConnection(strokes->GetOutputPort());
    labelled->SetView(p.View);
    labelled->LabelsOn();
    labelled->AddLabelObject("cube");
    labelled->AddLabelObject("cubee");
    labelled->SetObjectLabelText("spere", "Sphere");
    warnings->Watch(labelled);
    const std::string svg = dir + "/labelled.svg";
    labelled->SetFileName(svg.c_str());
    labelled->Write();
    CHECK_EQ(labelled->GetErrorCode(), 0ul);
    CHECK_EQ(warnings->Messages.size(), static_cast<size_t>(1));
    CHECK(warnings->Saw("'cubee'") && warnings->Saw("'spere'"));
    CHECK(!warnings->Saw("'cube'"));
    CHECK(Slurp(svg).find(">cube<") != std::string::npos);
    labelled->Modified();
    labelled->Write();
    CHECK_EQ(warnings->Messages.size(), static_cast<size_t>(1));
  }
  return test::Result("TestLineDrawingWriter");
}
