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

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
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

// The bytes of the files among the arguments (the meshes and documents to read).
static size_t InputBytes(const std::vector<std::string>& args)
{
  size_t input = 0;
  for (const std::string& a : args)
  {
    struct stat st;
    if (stat(a.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    {
      input += static_cast<size_t>(st.st_size);
    }
  }
  return input;
}

// Beyond what the grown heap covers (inputs of 64 MiB and more, whose drawings take
// gigabytes, and whose arrays of over 32 MiB glibc maps on their own), glibc itself is
// asked to mark all it allocates for huge pages: its tunable glibc.malloc.hugetlb, read
// only when a process starts, so the program starts itself again with it once (17.8 M
// triangles: 11.6 s -> 6.7 s). Returns only when it does not.
static void RestartWithHugePages(char* argv[], size_t input)
{
#ifdef __GLIBC__
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (input < (size_t(64) << 20) ||
    (tunables && std::string(tunables).find("glibc.malloc.hugetlb") != std::string::npos))
  {
    return;
  }
  const std::string value = std::string(tunables && *tunables ? tunables : "") +
    (tunables && *tunables ? ":" : "") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) == 0)
  {
    execv("/proc/self/exe", argv); // on failure, on as it is
  }
#else
  (void)argv;
  (void)input;
#endif
}

// The stages allocate arrays of tens of megabytes one after another, and on a virtual
// machine every page the first touch of one faults in costs microseconds: a third of a
// million-triangle drawing went to the kernel. Freed arrays stay in the heap (not
// returned to the system and faulted in again at the next allocation), and for large
// inputs the heap is grown once, ahead, by about what the drawing will take, and marked
// for transparent huge pages: 512 times fewer faults.
static void PrepareHeap(size_t input)
{
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const size_t page = size_t(2) << 20;
  if (input < (size_t(4) << 20))
  {
    mallopt(M_TOP_PAD, 16 << 20);
    return;
  }
  // About 16 bytes of arrays a byte of binary mesh, within [256 MiB, 1 GiB] of address
  // space (only what is touched becomes memory).
  const size_t ahead = std::min(std::max(16 * input, size_t(256) << 20), size_t(1) << 30);
  mallopt(M_TOP_PAD, static_cast<int>(ahead));
  char* before = static_cast<char*>(sbrk(0));
  // From the heap (below the mmap threshold): grows it. Used, so that the compiler keeps it.
  volatile char* grow = static_cast<volatile char*>(std::malloc(16 << 20));
  if (grow)
  {
    grow[0] = 0;
  }
  char* after = static_cast<char*>(sbrk(0));
  std::free(const_cast<char*>(grow));
  mallopt(M_TOP_PAD, 64 << 20);
  const uintptr_t lo = (reinterpret_cast<uintptr_t>(before) + page - 1) & ~(page - 1);
  const uintptr_t hi = reinterpret_cast<uintptr_t>(after) & ~(page - 1);
  if (before != reinterpret_cast<char*>(-1) && hi > lo)
  {
    madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE); // advice: failure is harmless
  }
#else
  (void)input;
#endif
}

int main(int argc, char* argv[])
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  const size_t input = InputBytes(args);
  RestartWithHugePages(argv, input);
  PrepareHeap(input);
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
