// SPDX-License-Identifier: BSD-3-Clause
// illustrate: mesh files in, an illustrative line drawing out.
//
//   illustrate render MESH... -o drawing.svg [options]
//
// Runs vtkFeatureLineExtractor -> vtkFeatureLineChainer -> vtkLineVisibilityFilter ->
// vtkLineDrawingWriter on the given meshes. See `illustrate --help`.
#include "IllustrateEffects.h"
#include "IllustrateScene.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkFieldData.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationFiles.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationView.h"
#include "vtkSceneSurfaceFilter.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkIntArray.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataWriter.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
const char* const Version = "0.1.0";

// Swallows VTK's own console output; the program reports errors itself.
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New() { return new QuietOutputWindow; }
  void DisplayText(const char*) override {}
};

void Usage(std::ostream& os)
{
  os << "usage: illustrate render MESH... -o OUTPUT [options]\n"
        "\n"
        "Draws the visible feature lines (contours, creases, boundaries, borders) of the\n"
        "meshes as seen by a camera. Meshes: .ply .stl .obj .vtp .gltf .glb.\n"
        "Output by extension: .svg .pdf .eps (vector), .png .tif .tiff (raster).\n"
        "\n"
        "options:\n"
        "  -o, --output FILE        the drawing to write (required)\n"
        "  --view NAME              front|back|left|right|top|bottom|iso (default iso; +Y up)\n"
        "  --camera CAM.json        camera: {\"position\":[x,y,z],\"focal_point\":[x,y,z],\n"
        "                           \"view_up\":[x,y,z],\"view_angle\":30,\"parallel\":false,\n"
        "                           \"parallel_scale\":1}\n"
        "  --parallel               parallel projection for a named view\n"
        "  --split-parts            one object per connected part (e.g. each bone)\n"
        "  --size WxH               image size in pixels (default 1024x1024)\n"
        "  --dpi N                  resolution (default 96): physical size is size/dpi\n"
        "  --crease DEG             crease angle between face normals (default 60)\n"
        "  --smooth-contours        also draw smooth contours (interpolated n.v = 0)\n"
        "  --no-contours, --no-creases, --no-boundaries, --no-borders\n"
        "                           leave that kind of line out\n"
        "  --label-array NAME       cell array of part labels; borders between parts\n"
        "  --hidden MODE            omit|dashed|faint (default omit)\n"
        "  --effects FILE.json      spatial effects driving Width, Saturation, Opacity, Color;\n"
        "                           its \"styles\" and \"objects\" set styles per object\n"
        "  --style NAME|FILE.json   line style: clean, sketchy, calligraphic, dashed, or a file\n"
        "  --frame N                frame number (seeds a style's randomness; default 0)\n"
        "  --strokes FILE.vtp       also write the styled strokes (image coordinates)\n"
        "  --line-width W           stroke width in px (pt for PDF/EPS; default 1.5)\n"
        "  --lines FILE.vtp         also write the 3D lines with their arrays\n"
        "  --stats FILE.json        also write counts, lengths and time per stage\n"
        "  --threads N              number of threads (default: all cores)\n"
        "  --quiet                  no progress on stderr\n"
        "  -h, --help               this text;  --version  the version\n";
}

int Fail(const std::string& where, const std::string& what)
{
  std::cerr << "illustrate: error: " << (where.empty() ? "" : where + ": ") << what << std::endl;
  return 1;
}

int UsageError(const std::string& what)
{
  std::cerr << "illustrate: error: " << what << "\n(see 'illustrate --help')" << std::endl;
  return 2;
}


// Prints "illustrate: STAGE  NN%" on stderr while a filter runs.
class ProgressPrinter : public vtkCommand
{
public:
  static ProgressPrinter* New() { return new ProgressPrinter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    const int pct = static_cast<int>(100.0 * *static_cast<double*>(data));
    if (pct != this->Last)
    {
      this->Last = pct;
      std::fprintf(stderr, "\rillustrate: %-10s %3d%%", this->Stage.c_str(), pct);
      std::fflush(stderr);
    }
  }
  std::string Stage;
  int Last = -1;
};

bool ParseDouble(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !s.empty() && std::isfinite(v);
}

bool ParseInt(const std::string& s, long& v)
{
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  return end && *end == '\0' && !s.empty();
}

double LineLength(vtkPolyData* lines, bool visible)
{
  vtkDataArray* vis = lines->GetCellData()->GetArray(vtkIllustration::VisibleArray);
  double total = 0.0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType cell = lines->GetNumberOfVerts();
  vtkCellArray* ca = lines->GetLines();
  for (ca->InitTraversal(); ca->GetNextCell(n, ids); ++cell)
  {
    if (vis && (vis->GetComponent(cell, 0) != 0.0) != visible)
    {
      continue;
    }
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double a[3], b[3];
      lines->GetPoint(ids[i], a);
      lines->GetPoint(ids[i + 1], b);
      total += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
  }
  return total;
}
}

int main(int argc, char* argv[])
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty())
  {
    Usage(std::cerr);
    return 2;
  }
  if (args[0] == "-h" || args[0] == "--help" || args[0] == "help")
  {
    Usage(std::cout);
    return 0;
  }
  if (args[0] == "--version")
  {
    std::cout << "illustrate " << Version << std::endl;
    return 0;
  }
  if (args[0] != "render")
  {
    return UsageError("unknown command '" + args[0] + "' (the command is 'render')");
  }

  std::vector<std::string> meshes;
  std::string output, view = "iso", cameraFile, hidden = "omit", linesFile, statsFile, labelArray,
    effectsFile, styleName, strokesFile;
  long frame = 0;
  int width = 1024, height = 1024;
  double dpi = 96, crease = 60, lineWidth = 1.5;
  long threads = 0;
  bool quiet = false, parallel = false, smooth = false, splitParts = false, contours = true, creases = true,
       boundaries = true, borders = true;
  // Options that take a string: where it goes, and what it is.
  const std::map<std::string, std::pair<std::string*, const char*>> stringOptions = {
    { "-o", { &output, "a file name" } }, { "--output", { &output, "a file name" } },
    { "--view", { &view, "a view name" } }, { "--camera", { &cameraFile, "a file name" } },
    { "--effects", { &effectsFile, "a file name" } },
    { "--style", { &styleName, "a style name or file" } },
    { "--strokes", { &strokesFile, "a file name" } }, { "--lines", { &linesFile, "a file name" } },
    { "--stats", { &statsFile, "a file name" } }, { "--label-array", { &labelArray, "a name" } }
  };
  for (size_t i = 1; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size())
      {
        return false;
      }
      out = args[++i];
      return true;
    };
    std::string v;
    const auto option = stringOptions.find(a);
    if (option != stringOptions.end())
    {
      if (!value(*option->second.first))
      {
        return UsageError(a + " needs " + option->second.second);
      }
      continue;
    }
    if (a == "-h" || a == "--help")
    {
      Usage(std::cout);
      return 0;
    }
    else if (a == "--size")
    {
      if (!value(v))
      {
        return UsageError("--size needs WxH");
      }
      const size_t x = v.find('x');
      long w = 0, h = 0;
      if (x == std::string::npos || !ParseInt(v.substr(0, x), w) || !ParseInt(v.substr(x + 1), h) ||
        w < 1 || h < 1 || w > 32768 || h > 32768)
      {
        return UsageError("--size must be WxH with 1 <= W, H <= 32768, got '" + v + "'");
      }
      width = static_cast<int>(w);
      height = static_cast<int>(h);
    }
    else if (a == "--dpi")
    {
      if (!value(v) || !ParseDouble(v, dpi) || dpi < 1 || dpi > 10000)
      {
        return UsageError("--dpi must be a number from 1 to 10000");
      }
    }
    else if (a == "--crease")
    {
      if (!value(v) || !ParseDouble(v, crease) || crease < 0 || crease > 180)
      {
        return UsageError("--crease must be an angle from 0 to 180 degrees");
      }
    }
    else if (a == "--line-width")
    {
      if (!value(v) || !ParseDouble(v, lineWidth) || lineWidth < 0 || lineWidth > 1000)
      {
        return UsageError("--line-width must be a number from 0 to 1000");
      }
    }
    else if (a == "--hidden")
    {
      if (!value(hidden) || (hidden != "omit" && hidden != "dashed" && hidden != "faint"))
      {
        return UsageError("--hidden must be omit, dashed or faint");
      }
    }
    else if (a == "--frame")
    {
      if (!value(v) || !ParseInt(v, frame) || frame < 0 || frame > 100000000)
      {
        return UsageError("--frame must be a whole number from 0");
      }
    }
    else if (a == "--threads")
    {
      if (!value(v) || !ParseInt(v, threads) || threads < 1 || threads > 1024)
      {
        return UsageError("--threads must be a whole number from 1 to 1024");
      }
    }
    else if (a == "--quiet" || a == "-q")
    {
      quiet = true;
    }
    else if (a == "--parallel")
    {
      parallel = true;
    }
    else if (a == "--split-parts")
    {
      splitParts = true;
    }
    else if (a == "--smooth-contours")
    {
      smooth = true;
    }
    else if (a == "--no-contours")
    {
      contours = false;
    }
    else if (a == "--no-creases")
    {
      creases = false;
    }
    else if (a == "--no-boundaries")
    {
      boundaries = false;
    }
    else if (a == "--no-borders")
    {
      borders = false;
    }
    else if (!a.empty() && a[0] == '-')
    {
      return UsageError("unknown option '" + a + "'");
    }
    else
    {
      meshes.push_back(a);
    }
  }
  if (meshes.empty())
  {
    return UsageError("no mesh file given");
  }
  if (output.empty())
  {
    return UsageError("no output file given (-o FILE)");
  }
  if (vtkLineDrawingWriter::GetFormatFromFileName(output.c_str()) == vtkLineDrawingWriter::UNKNOWN_FORMAT)
  {
    return Fail(output, "unknown output extension (use .svg, .pdf, .eps, .png, .tif or .tiff)");
  }
  for (const std::string* f : { &linesFile, &strokesFile })
  {
    if (!f->empty() && (f->size() < 4 || f->substr(f->size() - 4) != ".vtp"))
    {
      return Fail(*f, "the --lines and --strokes files must end in .vtp");
    }
  }
  vtkSmartPointer<vtkLineStyle> defaultStyle;
  if (!styleName.empty())
  {
    std::string error;
    defaultStyle = vtk::TakeSmartPointer(illustrate::MakeStyle(styleName, error));
    if (!defaultStyle)
    {
      return UsageError(error);
    }
  }

  vtkNew<QuietOutputWindow> quietWindow;
  vtkOutputWindow::SetInstance(quietWindow);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (threads > 0)
  {
    vtkSMPTools::Initialize(static_cast<int>(threads));
  }
  const bool showProgress = !quiet && isatty(STDERR_FILENO);
  vtkNew<ProgressPrinter> progress;
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto t0 = Clock::now();

  // ---- Read.
  vtkNew<vtkMultiBlockDataSet> scene;
  long triangles = 0;
  for (const std::string& m : meshes)
  {
    if (showProgress)
    {
      std::fprintf(stderr, "\rillustrate: %-10s %s", "read", m.c_str());
    }
    std::string error;
    if (!illustrate::ReadMesh(m, scene, triangles, error))
    {
      if (showProgress)
      {
        std::fprintf(stderr, "\n");
      }
      return Fail(m, error);
    }
  }
  if (splitParts)
  {
    illustrate::SplitParts(scene);
  }
  double bounds[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (unsigned int b = 0; b < scene->GetNumberOfBlocks(); ++b)
  {
    double bb[6];
    vtkPolyData::SafeDownCast(scene->GetBlock(b))->GetPoints()->GetBounds(bb);
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], bb[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], bb[2 * k + 1]);
    }
  }
  const auto tRead = Clock::now();

  // ---- The view: camera, size, resolution.
  vtkNew<vtkIllustrationView> theView;
  theView->SetImageSize(width, height);
  theView->SetDPI(dpi);
  vtkCamera* camera = theView->GetCamera();
  {
    std::string error;
    if (!cameraFile.empty())
    {
      if (!illustrate::ReadCameraJson(cameraFile, camera, error))
      {
        return Fail(cameraFile, error);
      }
      const std::string why = vtkIllustrationView::ValidateCamera(camera);
      if (!why.empty())
      {
        return Fail(cameraFile, "degenerate camera: " + why);
      }
      theView->ResetClippingRange(bounds);
    }
    else if (!theView->SetNamedView(view.c_str(), scene, parallel))
    {
      return UsageError("unknown view '" + view + "' (use " + vtkIllustrationView::GetNamedViews() + ")");
    }
  }

  // ---- Pipeline.
  auto run = [&](vtkAlgorithm* algorithm, const char* stage, std::string& error) {
    vtkNew<illustrate::MessageCatcher> catcher;
    const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, catcher);
    unsigned long ptag = 0;
    if (showProgress)
    {
      progress->Stage = stage;
      progress->Last = -1;
      ptag = algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
    }
    algorithm->Update();
    algorithm->RemoveObserver(tag);
    if (ptag)
    {
      algorithm->RemoveObserver(ptag);
    }
    error = catcher->Message;
    return error.empty();
  };
  std::string error;

  vtkNew<vtkSceneSurfaceFilter> surface;
  surface->SetInputData(scene);
  if (!labelArray.empty())
  {
    surface->SetLabelArrayName(labelArray.c_str());
  }
  if (!run(surface, "scene", error))
  {
    return Fail(meshes.size() == 1 ? meshes[0] : "", error);
  }
  vtkNew<vtkFeatureLineExtractor> extractor;
  extractor->SetInputConnection(surface->GetOutputPort());
  extractor->SetView(theView);
  extractor->SetCreaseAngle(crease);
  extractor->SetExtractContours(contours);
  extractor->SetExtractSmoothContours(smooth);
  extractor->SetExtractCreases(creases);
  extractor->SetExtractBoundaries(boundaries);
  extractor->SetExtractBorders(borders);
  if (!run(extractor, "extract", error))
  {
    return Fail(meshes.size() == 1 ? meshes[0] : "", error);
  }
  const auto tExtract = Clock::now();

  vtkNew<vtkFeatureLineChainer> chainer;
  chainer->SetInputConnection(extractor->GetOutputPort(0));
  if (!run(chainer, "chain", error))
  {
    return Fail("", error);
  }
  const auto tChain = Clock::now();

  vtkNew<vtkLineVisibilityFilter> visibility;
  visibility->SetInputConnection(chainer->GetOutputPort());
  visibility->SetOccluderConnection(surface->GetOutputPort());
  visibility->SetView(theView);
  if (!run(visibility, "visibility", error))
  {
    return Fail("", error);
  }
  const auto tVisibility = Clock::now();

  // ---- Scene file: object hierarchy, styles, per-object settings, effects.
  vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
  vtkNew<vtkLineStyleFilter> strokes;
  strokes->SetObjectHierarchy(hierarchy);
  vtkNew<vtkIllustrativeEffectFilter> effects;
  effects->SetObjectHierarchy(hierarchy);
  effects->SetView(theView);
  bool styled = static_cast<bool>(defaultStyle), hasEffects = false;
  if (!effectsFile.empty())
  {
    bool hasStyles = false;
    if (!illustrate::ReadSceneFile(effectsFile, camera, effects, strokes, hierarchy, hasEffects, hasStyles, error))
    {
      return Fail(effectsFile, error);
    }
    styled |= hasStyles;
  }

  // ---- Effects (optional): attribute arrays on the visible and hidden lines.
  vtkAlgorithm* last = visibility;
  if (hasEffects)
  {
    effects->SetInputConnection(visibility->GetOutputPort());
    effects->SetSurfaceConnection(surface->GetOutputPort());
    if (!run(effects, "effects", error))
    {
      const std::string prefix = "Effect hierarchy: ";
      return Fail(effectsFile, error.find(prefix) != std::string::npos
          ? error.substr(error.find(prefix) + prefix.size())
          : error);
    }
    last = effects;
  }
  const auto tEffects = Clock::now();

  // ---- Strokes in image space: the style kept on each whole path, hidden lines drawn
  // as asked. Objects are drawn in the "clean" style when a style or a scene file's
  // styles were asked for, as their lines are otherwise.
  if (defaultStyle)
  {
    strokes->SetDefaultStyle(defaultStyle);
  }
  else if (styled && !strokes->GetDefaultStyle())
  {
    strokes->SetDefaultStyle(vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("clean")));
  }
  strokes->SetInputConnection(last->GetOutputPort());
  strokes->SetView(theView);
  strokes->SetFrame(static_cast<int>(frame));
  strokes->SetLineWidth(lineWidth);
  strokes->SetHiddenLineMode(hidden == "dashed"
      ? vtkLineStyleFilter::HIDDEN_DASHED
      : (hidden == "faint" ? vtkLineStyleFilter::HIDDEN_FAINT : vtkLineStyleFilter::HIDDEN_OMIT));
  if (!run(strokes, "style", error))
  {
    return Fail("", error);
  }

  const auto tStyleEnd = Clock::now();

  vtkNew<vtkLineDrawingWriter> writer;
  writer->SetInputConnection(strokes->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->SetView(theView);
  if (showProgress)
  {
    std::fprintf(stderr, "\rillustrate: %-10s %s", "write", output.c_str());
  }
  {
    vtkNew<illustrate::MessageCatcher> catcher;
    writer->AddObserver(vtkCommand::ErrorEvent, catcher);
    writer->Write();
    if (writer->GetErrorCode() != 0 || *writer->GetLastError())
    {
      if (showProgress)
      {
        std::fprintf(stderr, "\n");
      }
      std::string msg = writer->GetLastError();
      const std::string prefix = output + ": ";
      if (msg.compare(0, prefix.size(), prefix) == 0)
      {
        msg = msg.substr(prefix.size());
      }
      return Fail(output, msg.empty() ? catcher->Message : msg);
    }
  }
  vtkPolyData* lines = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));

  // The 3D lines (world coordinates, with the camera) and the strokes (image space).
  auto writeVtp = [&](vtkPolyData* data, const std::string& file) {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(data);
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(data->GetFieldData());
    auto addVec = [&](const char* name, const double* v, int n) {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->SetNumberOfComponents(n);
      a->InsertNextTuple(v);
      fd->AddArray(a);
    };
    addVec("CameraPosition", camera->GetPosition(), 3);
    addVec("CameraFocalPoint", camera->GetFocalPoint(), 3);
    addVec("CameraViewUp", camera->GetViewUp(), 3);
    const double angle = camera->GetViewAngle(), scale = camera->GetParallelScale(),
                 par = camera->GetParallelProjection();
    addVec("CameraViewAngle", &angle, 1);
    addVec("CameraParallelProjection", &par, 1);
    addVec("CameraParallelScale", &scale, 1);
    if (!fd->GetArray("ImageSize"))
    {
      const double size[2] = { static_cast<double>(width), static_cast<double>(height) };
      addVec("ImageSize", size, 2);
    }
    copy->SetFieldData(fd);
    const std::string temp = vtkIllustration::TemporaryFileName(file);
    vtkNew<vtkXMLPolyDataWriter> lw;
    lw->SetInputData(copy);
    lw->SetFileName(temp.c_str());
    lw->SetDataModeToAppended();
    lw->EncodeAppendedDataOff();
    if (!lw->Write() || std::rename(temp.c_str(), file.c_str()) != 0)
    {
      std::remove(temp.c_str());
      return false;
    }
    return true;
  };
  if (!linesFile.empty() && !writeVtp(lines, linesFile))
  {
    return Fail(linesFile, "cannot write the file");
  }
  if (!strokesFile.empty() && !writeVtp(strokes->GetOutput(), strokesFile))
  {
    return Fail(strokesFile, "cannot write the file");
  }
  const auto tWrite = Clock::now();
  if (showProgress)
  {
    std::fprintf(stderr, "\rillustrate: done %-40s\n", "");
  }

  if (!statsFile.empty())
  {
    vtkDataArray* vis = lines->GetCellData()->GetArray(vtkIllustration::VisibleArray);
    long visiblePieces = 0, hiddenPieces = 0;
    for (vtkIdType c = 0; vis && c < vis->GetNumberOfTuples(); ++c)
    {
      (vis->GetComponent(c, 0) != 0.0 ? visiblePieces : hiddenPieces)++;
    }
    nlohmann::ordered_json s;
    s["version"] = Version;
    s["meshes"] = meshes;
    s["objects"] = scene->GetNumberOfBlocks();
    s["triangles"] = triangles;
    s["surface_triangles"] = surface->GetOutput()->GetNumberOfPolys();
    s["image_size"] = { width, height };
    s["feature_edges"] = extractor->GetOutput()->GetNumberOfLines();
    s["paths"] = chainer->GetOutput()->GetNumberOfLines();
    s["pieces"] = lines->GetNumberOfLines();
    s["visible_pieces"] = visiblePieces;
    s["hidden_pieces"] = hiddenPieces;
    s["visible_length"] = LineLength(lines, true);
    s["hidden_length"] = LineLength(lines, false);
    s["rays"] = visibility->GetNumberOfRays();
    s["threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
    s["time"] = { { "read", seconds(t0, tRead) }, { "extract", seconds(tRead, tExtract) },
      { "chain", seconds(tExtract, tChain) }, { "visibility", seconds(tChain, tVisibility) },
      { "bvh_build", visibility->GetBuildTime() }, { "effects", seconds(tVisibility, tEffects) },
      { "style", seconds(tEffects, tStyleEnd) }, { "write", seconds(tStyleEnd, tWrite) },
      { "total", seconds(t0, Clock::now()) } };
    const std::string temp = vtkIllustration::TemporaryFileName(statsFile);
    {
      std::ofstream os(temp);
      os << s.dump(2) << "\n";
      if (!os.good())
      {
        std::remove(temp.c_str());
        return Fail(statsFile, "cannot write the file");
      }
    }
    if (std::rename(temp.c_str(), statsFile.c_str()) != 0)
    {
      std::remove(temp.c_str());
      return Fail(statsFile, "cannot write the file");
    }
  }
  std::cout << output << std::endl;
  return 0;
}
