// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: vtkIllustrationMeshReader as `illustrate` uses it, on one file of any of
// its formats (the first byte picks the extension: ply, stl, obj, vtp, gltf, glb), then
// the scene stage on what it read.
#include "FuzzCommon.h"

#include "vtkIllustrationMeshReader.h"
#include "vtkNew.h"
#include "vtkSceneSurfaceFilter.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  static const char* extensions[] = { "ply", "stl", "obj", "vtp", "gltf", "glb" };
  const std::string path =
    fuzz::WriteFile(std::string("mesh.") + extensions[data[0] % 6], data + 1, size - 1);
  vtkNew<vtkIllustrationMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (*reader->GetLastError() == '\0')
  {
    vtkNew<vtkSceneSurfaceFilter> surface;
    surface->SetInputConnection(reader->GetOutputPort());
    surface->Update();
  }
  return 0;
}
