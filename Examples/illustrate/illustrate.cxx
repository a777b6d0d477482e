// SPDX-License-Identifier: BSD-3-Clause
// illustrate: mesh files in, an illustrative line drawing out.
//
//   illustrate render MESH... -o drawing.svg [options]
//
// The command line only: its options are parsed from one table (IllustrateOptions.cxx)
// and the drawing is made by the library's classes (IllustrateRender.cxx). See
// `illustrate --help` and Docs/UserGuide.md.
#include "IllustrateOptions.h"
#include "IllustrateRender.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"

#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>
#include <vector>

namespace
{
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
        "       illustrate animate MESH... SCENE.json -o FRAMES_%04d.svg|ANIM.gif|.mp4|.webm\n"
        "       illustrate animate SCENE.glb [SCENE.json] -o ... [--animation NAME]\n"
        "\n"
        "Draws the visible feature lines (contours, creases, boundaries, borders) of the\n"
        "meshes as seen by a camera. Meshes: .ply .stl .obj .vtp .gltf .glb. A single\n"
        "glTF scene keeps its node tree (objects and groups), its camera and its\n"
        "animations (rigid motion, skins, morph targets).\n"
        "Output by extension: .svg .pdf .eps (vector), .png .tif .tiff (raster); animate\n"
        "also writes an animated .gif or a video (.mp4, .webm).\n"
        "\n";
  illustrate::PrintOptions(os);
}
}

int main(int argc, char* argv[])
{
#ifdef __GLIBC__
  // The stages allocate and free arrays of tens of megabytes one after another: kept in
  // the heap (not returned to the system at each free and faulted in again at the next
  // allocation), a million-triangle drawing spends a third less time in the kernel.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
  const std::vector<std::string> args(argv + 1, argv + argc);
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
    std::cout << "illustrate 0.1.0" << std::endl;
    return 0;
  }
  if (args[0] != "render" && args[0] != "animate")
  {
    return illustrate::UsageError(
      "unknown command '" + args[0].substr(0, 200) + "' (the commands are 'render' and 'animate')");
  }
  illustrate::Options options;
  options.Animate = args[0] == "animate";
  std::string error;
  const int parsed = illustrate::ParseOptions(
    std::vector<std::string>(args.begin() + 1, args.end()), options, error);
  if (parsed == 1)
  {
    Usage(std::cout);
    return 0;
  }
  if (parsed == 2)
  {
    return illustrate::UsageError(error);
  }
  vtkNew<QuietOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return options.Animate ? illustrate::Animate(options) : illustrate::Render(options);
}
