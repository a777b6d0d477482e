// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the line-drawing stages (not a test): meshes from ~10k to ~1M triangles,
// made by refining shared meshes with vtkLoopSubdivisionFilter. Prints one JSON object
// with the time of each stage and triangles per second, in seconds: read (vtkPLYReader),
// extract (the scene stage, also given alone as scene_stage, and the extractor), chain,
// visibility (whole BVHs; bvh_build of it), write_svg, total (of those); then
// visibility_culled (a second visibility filter with CullOccluders, as `illustrate
// render` draws; bvh_build_culled of it), scene_to_visibility_culled (extract, chain and
// visibility_culled: a drawing's stages in process) and retrace_after_camera_move. The
// camera is the benchmark's own: perspective, 30 degrees, from (1.6, 1.6, 2.6) times the
// box's half diagonal off its centre. DIR (default: the configured ILLUSTRATION_DATA_DIR)
// holds the shared meshes/.
//
//   BenchmarkPipeline [--data DIR] [--max-triangles N] [--threads N]
//   BenchmarkPipeline [--levels N] --write-large OUT.ply   (the bunny Loop-subdivided N
//     times, default 2: 1,111,216 triangles; 3: 4.4 M; 4: 17.8 M; binary PLY, for timing
//     `illustrate`: Testing/Benchmarks/bench_scale.sh)
// VTK 9.1's vtkLoopSubdivisionFilter refuses Suzanne (a boundary vertex it cannot
// subdivide), so the ~1M case is the twice-subdivided bunny.
#include "vtkCamera.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationView.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSceneSurfaceFilter.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include "vtkCellArray.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The polygons of a PLY file; exits with a message when there are none (no such file, or
// not the shared data folder).
vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkPLYReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(r->GetOutput());
  if (pd->GetNumberOfPolys() == 0)
  {
    std::cerr << "BenchmarkPipeline: no triangles read from " << path
              << " (give the shared data folder, which holds meshes/, with --data DIR)"
              << std::endl;
    std::exit(1);
  }
  return pd;
}

// Triangulate, drop repeated triangles (Suzanne has one, which Loop subdivision
// refuses as non-manifold), then Loop-subdivide.
vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* in, int levels)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(in);
  tri->Update();
  vtkNew<vtkPolyData> unique;
  unique->SetPoints(tri->GetOutput()->GetPoints());
  vtkNew<vtkCellArray> polys;
  std::set<std::array<vtkIdType, 3>> seen;
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUses;
  std::vector<std::array<vtkIdType, 3>> kept;
  vtkIdType n;
  const vtkIdType* ids;
  for (tri->GetOutput()->GetPolys()->InitTraversal();
       tri->GetOutput()->GetPolys()->GetNextCell(n, ids);)
  {
    std::array<vtkIdType, 3> key = { ids[0], ids[1], ids[2] };
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
    {
      kept.push_back({ ids[0], ids[1], ids[2] });
      for (int k = 0; k < 3; ++k)
      {
        ++edgeUses[std::minmax(ids[k], ids[(k + 1) % 3])];
      }
    }
  }
  // Loop subdivision needs a manifold: leave out triangles on edges of 3+ faces.
  for (const auto& t : kept)
  {
    bool manifold = true;
    for (int k = 0; k < 3; ++k)
    {
      manifold &= edgeUses[std::minmax(t[k], t[(k + 1) % 3])] <= 2;
    }
    if (manifold)
    {
      polys->InsertNextCell(3, t.data());
    }
  }
  unique->SetPolys(polys);
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputData(unique);
  loop->SetNumberOfSubdivisions(levels);
  loop->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(levels > 0 ? loop->GetOutput() : unique.GetPointer());
  return pd;
}

vtkSmartPointer<vtkCamera> Frame(vtkPolyData* pd)
{
  double b[6];
  pd->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  auto cam = vtkSmartPointer<vtkCamera>::New();
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0] + 1.6 * r, c[1] + 1.6 * r, c[2] + 2.6 * r);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  return cam;
}
}

int main(int argc, char* argv[])
{
  std::string data = ILLUSTRATION_DATA_DIR;
  long maxTriangles = 1200000;
  int levels = 2; // of --write-large: 1,111,216 triangles; 3: 4.4 M; 4: 17.8 M
  std::string writeLarge;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
    {
      data = argv[++i];
    }
    else if (a == "--max-triangles" && i + 1 < argc)
    {
      maxTriangles = std::atol(argv[++i]);
    }
    else if (a == "--threads" && i + 1 < argc)
    {
      vtkSMPTools::Initialize(std::atoi(argv[++i]));
    }
    else if (a == "--levels" && i + 1 < argc)
    {
      levels = std::atoi(argv[++i]);
      if (levels < 1 || levels > 5)
      {
        std::cerr << "--levels takes 1 to 5" << std::endl;
        return 2;
      }
    }
    else if (a == "--write-large" && i + 1 < argc)
    {
      writeLarge = argv[++i];
    }
    else
    {
      std::cerr << "usage: BenchmarkPipeline [--data DIR] [--max-triangles N] [--threads N] | "
                   "[--levels N] --write-large OUT.ply"
                << std::endl;
      return 2;
    }
  }
  if (!writeLarge.empty())
  {
    if (writeLarge.size() < 4 || writeLarge.compare(writeLarge.size() - 4, 4, ".ply") != 0)
    {
      std::cerr << "BenchmarkPipeline: --write-large needs a name ending in .ply (vtkPLYWriter "
                   "adds it otherwise)"
                << std::endl;
      return 2;
    }
    auto s = Subdivide(Read(data + "/meshes/stanford_bunny.ply"), levels);
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(s);
    w->SetFileName(writeLarge.c_str());
    w->SetFileTypeToBinary();
    // vtkPLYWriter reports a file it cannot open only in its log: the file must be there
    // afterwards.
    std::remove(writeLarge.c_str());
    if (w->Write() != 1 || w->GetErrorCode() != 0 || !std::ifstream(writeLarge).good())
    {
      std::cerr << "BenchmarkPipeline: cannot write " << writeLarge << std::endl;
      return 1;
    }
    std::cout << "{\"written\": \"" << writeLarge << "\", \"triangles\": " << s->GetNumberOfPolys()
              << "}" << std::endl;
    return 0;
  }

  struct Case
  {
    const char* File;
    int Levels;
  };
  const std::vector<Case> cases = { { "meshes/fandisk.ply", 0 }, { "meshes/spot.ply", 1 },
    { "meshes/fandisk.ply", 2 }, { "meshes/stanford_bunny.ply", 0 }, { "meshes/spot.ply", 3 },
    { "meshes/stanford_bunny.ply", 2 } };
  std::cout << "{\"threads\": " << vtkSMPTools::GetEstimatedNumberOfThreads() << ", \"cases\": [";
  bool first = true;
  for (const Case& c : cases)
  {
    const std::string path = data + "/" + c.File;
    auto input = Subdivide(Read(path), c.Levels);
    const long tris = input->GetNumberOfPolys();
    if (tris > maxTriangles)
    {
      continue;
    }
    // Round-trip through a binary PLY so "read" is timed on a real file.
    const std::string ply = "/tmp/illustration-bench-" + std::to_string(getpid()) + ".ply";
    {
      vtkNew<vtkPLYWriter> w;
      w->SetInputData(input);
      w->SetFileName(ply.c_str());
      w->SetFileTypeToBinary();
      w->Write();
    }
    auto camera = Frame(input);
    auto t = Clock::now();
    auto mesh = Read(ply);
    const double tRead = Since(t);
    std::remove(ply.c_str());

    vtkNew<vtkIllustrationView> view;
    view->SetCamera(camera);
    vtkNew<vtkSceneSurfaceFilter> scene;
    scene->SetInputData(mesh);
    vtkNew<vtkFeatureLineExtractor> ex;
    ex->SetInputConnection(scene->GetOutputPort());
    ex->SetView(view);
    t = Clock::now();
    scene->Update();
    const double tScene = Since(t);
    t = Clock::now();
    ex->Update();
    const double tExtract = tScene + Since(t);
    vtkNew<vtkFeatureLineChainer> ch;
    ch->SetInputConnection(ex->GetOutputPort());
    t = Clock::now();
    ch->Update();
    const double tChain = Since(t);
    vtkNew<vtkLineVisibilityFilter> vis;
    vis->SetInputConnection(ch->GetOutputPort());
    vis->SetOccluderConnection(scene->GetOutputPort());
    vis->SetView(view);
    t = Clock::now();
    vis->Update();
    const double tVis = Since(t);
    vtkNew<vtkLineStyleFilter> strokes;
    strokes->SetInputConnection(vis->GetOutputPort());
    strokes->SetView(view);
    vtkNew<vtkLineDrawingWriter> w;
    w->SetInputConnection(strokes->GetOutputPort());
    w->SetView(view);
    const std::string svg = "/tmp/illustration-bench-" + std::to_string(getpid()) + ".svg";
    w->SetFileName(svg.c_str());
    t = Clock::now();
    w->Write();
    const double tWrite = Since(t);
    std::remove(svg.c_str());
    const double tBuild = vis->GetBuildSeconds();
    // The same visibility with culled occluders (CullOccluders: one drawing), on a filter
    // of its own: the same pieces.
    vtkNew<vtkLineVisibilityFilter> culled;
    culled->SetInputConnection(ch->GetOutputPort());
    culled->SetOccluderConnection(scene->GetOutputPort());
    culled->SetView(view);
    culled->CullOccludersOn();
    t = Clock::now();
    culled->Update();
    const double tCulled = Since(t);
    if (culled->GetOutput()->GetNumberOfLines() != vis->GetOutput()->GetNumberOfLines() ||
      culled->GetOutput()->GetNumberOfPoints() != vis->GetOutput()->GetNumberOfPoints())
    {
      std::cerr << "culled occluders gave other pieces for " << c.File << std::endl;
      return 1;
    }
    // After a camera move: extraction (the scene stage is not re-executed), chaining and
    // visibility (the BVH is kept).
    camera->Azimuth(10);
    t = Clock::now();
    vis->Update();
    const double tRetrace = Since(t);

    const double total = tRead + tExtract + tChain + tVis + tWrite;
    char buf[1024];
    std::snprintf(buf, sizeof(buf),
      "%s\n  {\"mesh\": \"%s\", \"subdivisions\": %d, \"triangles\": %ld, \"edges\": %lld, "
      "\"paths\": %lld, \"rays\": %lld, \"read\": %.4f, \"extract\": %.4f, \"chain\": %.4f, "
      "\"visibility\": %.4f, \"bvh_build\": %.4f, \"write_svg\": %.4f, \"total\": %.4f, "
      "\"scene_stage\": %.4f, \"visibility_culled\": %.4f, \"bvh_build_culled\": %.4f, "
      "\"traced_triangles_culled\": %lld, \"scene_to_visibility_culled\": %.4f, "
      "\"retrace_after_camera_move\": %.4f, \"triangles_per_second\": %.0f}",
      first ? "" : ",", c.File, c.Levels, tris,
      static_cast<long long>(ex->GetOutput()->GetNumberOfLines()),
      static_cast<long long>(ch->GetOutput()->GetNumberOfLines()),
      static_cast<long long>(vis->GetNumberOfRays()), tRead, tExtract, tChain, tVis, tBuild, tWrite,
      total, tScene, tCulled, culled->GetBuildSeconds(),
      static_cast<long long>(culled->GetLocator()->GetNumberOfTracedTriangles()),
      tExtract + tChain + tCulled, tRetrace, tris / total);
    std::cout << buf << std::flush;
    first = false;
  }
  std::cout << "\n]}" << std::endl;
  return 0;
}
