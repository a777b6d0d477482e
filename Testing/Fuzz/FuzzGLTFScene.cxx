// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: a glTF scene (.gltf when the input starts with '{' after optional
// spaces, .glb otherwise) through vtkIllustrationGLTFReader as `illustrate animate`
// uses it: hierarchy, animation, cameras, lights, geometry at a few times.
#include "FuzzCommon.h"

#include "vtkCamera.h"
#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationGLTFReader.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkLight.h"
#include "vtkNew.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  size_t k = 0;
  while (k < size && (data[k] == ' ' || data[k] == '\n' || data[k] == '\t' || data[k] == '\r'))
  {
    ++k;
  }
  const bool text = k < size && data[k] == '{';
  const std::string path = fuzz::WriteFile(text ? "scene.gltf" : "scene.glb", data, size);
  vtkNew<vtkIllustrationGLTFReader> reader;
  reader->SetFileName(path.c_str());
  if (!reader->Load())
  {
    return 0;
  }
  vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
  reader->FillObjectHierarchy(hierarchy);
  vtkNew<vtkIllustrationAnimation> animation;
  animation->SetObjectHierarchy(hierarchy);
  reader->FillAnimation(animation);
  const double end = animation->GetEffectiveEndTime();
  for (double t : { 0.0, 0.37 * end, end + 1.0 })
  {
    animation->SetTime(t);
    reader->Update();
  }
  vtkNew<vtkCamera> camera;
  vtkNew<vtkLight> light;
  for (int i = 0; i < reader->GetNumberOfCameras(); ++i)
  {
    reader->GetCamera(i, camera);
  }
  for (int i = 0; i < reader->GetNumberOfLights(); ++i)
  {
    reader->GetLight(i, light);
  }
  return 0;
}
