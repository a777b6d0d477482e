// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the JSON documents `illustrate` reads (the first byte picks which): a
// scene document into every stage it sets (effects, styles, objects, view, animation,
// then a few frames of the animation), a camera file, or a style file.
#include "FuzzCommon.h"

#include "vtkCamera.h"
#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationSceneReader.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  const std::string path = fuzz::WriteFile("document.json", data + 1, size - 1);
  vtkNew<vtkIllustrationSceneReader> reader;
  reader->SetFileName(path.c_str());
  switch (data[0] % 3)
  {
    case 0:
    {
      vtkNew<vtkIllustrativeEffectFilter> effects;
      vtkNew<vtkLineStyleFilter> styles;
      vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
      vtkNew<vtkIllustrationView> view;
      vtkNew<vtkIllustrationAnimation> animation;
      reader->SetEffectFilter(effects);
      reader->SetStyleFilter(styles);
      reader->SetObjectHierarchy(hierarchy);
      reader->SetView(view);
      reader->SetAnimation(animation);
      if (reader->Read())
      {
        animation->SetEffectFilter(effects);
        animation->SetStyleFilter(styles);
        animation->SetObjectHierarchy(hierarchy);
        animation->SetView(view);
        const int frames = animation->GetNumberOfFrames();
        for (int f : { 0, frames / 2, frames - 1 })
        {
          animation->SetFrame(f < 0 ? 0 : f);
        }
      }
      break;
    }
    case 1:
    {
      vtkNew<vtkCamera> camera;
      reader->ReadCamera(camera);
      break;
    }
    default:
    {
      vtkSmartPointer<vtkLineStyle> style = vtk::TakeSmartPointer(reader->ReadStyle());
      break;
    }
  }
  return 0;
}
