// SPDX-License-Identifier: BSD-3-Clause
// A mesh and a scene document (effects, styles, objects, camera) in, an SVG drawing out:
// the library's classes alone, as `illustrate render MESH --effects SCENE` uses them.
//
//   DrawScene [--split-parts] mesh.ply scene.json drawing.svg
#include "vtkCamera.h"
#include "vtkConnectedPartsFilter.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationMeshReader.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationSceneReader.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkSceneSurfaceFilter.h"

#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const bool split = argc == 5 && std::string(argv[1]) == "--split-parts";
  if (argc != 4 && !split)
  {
    std::cerr << "usage: DrawScene [--split-parts] mesh.ply scene.json drawing.svg" << std::endl;
    return 2;
  }
  const char* mesh = argv[argc - 3];
  const char* scene = argv[argc - 2];
  const char* output = argv[argc - 1];

  // The meshes as named objects (one per connected part, with --split-parts).
  vtkNew<vtkIllustrationMeshReader> meshes;
  meshes->SetFileName(mesh);
  vtkNew<vtkConnectedPartsFilter> parts;
  parts->SetInputConnection(meshes->GetOutputPort());
  vtkAlgorithm* objects = split ? static_cast<vtkAlgorithm*>(parts) : meshes;
  objects->Update();
  if (*meshes->GetLastError())
  {
    std::cerr << mesh << ": " << meshes->GetLastError() << std::endl;
    return 1;
  }

  // The stages the scene document configures, and the document.
  vtkNew<vtkIllustrationView> view;
  vtkNew<vtkIllustrationObjectHierarchy> hierarchy;
  vtkNew<vtkIllustrativeEffectFilter> effects;
  vtkNew<vtkLineStyleFilter> strokes;
  vtkNew<vtkIllustrationSceneReader> reader;
  reader->SetFileName(scene);
  reader->SetEffectFilter(effects);
  reader->SetStyleFilter(strokes);
  reader->SetObjectHierarchy(hierarchy);
  reader->SetView(view);
  if (!reader->Read())
  {
    std::cerr << scene << ": " << reader->GetLastError() << std::endl;
    return 1;
  }
  if (!reader->GetHasCamera())
  {
    view->SetNamedView("iso", objects->GetOutputDataObject(0), false);
  }

  // Scene surface -> feature lines -> paths -> visibility -> effects -> strokes -> drawing.
  vtkNew<vtkSceneSurfaceFilter> surface;
  surface->SetInputConnection(objects->GetOutputPort());
  vtkNew<vtkFeatureLineExtractor> lines;
  lines->SetInputConnection(surface->GetOutputPort());
  lines->SetView(view);
  lines->SetObjectHierarchy(hierarchy);
  vtkNew<vtkFeatureLineChainer> paths;
  paths->SetInputConnection(lines->GetOutputPort());
  vtkNew<vtkLineVisibilityFilter> visibility;
  visibility->SetInputConnection(paths->GetOutputPort());
  visibility->SetOccluderConnection(surface->GetOutputPort());
  visibility->SetView(view);
  visibility->SetObjectHierarchy(hierarchy);
  effects->SetInputConnection(visibility->GetOutputPort());
  effects->SetSurfaceConnection(surface->GetOutputPort());
  effects->SetView(view);
  effects->SetObjectHierarchy(hierarchy);
  strokes->SetInputConnection(effects->GetOutputPort());
  strokes->SetView(view);
  strokes->SetObjectHierarchy(hierarchy);
  vtkNew<vtkLineDrawingWriter> writer;
  writer->SetInputConnection(strokes->GetOutputPort());
  writer->SetView(view);
  writer->SetFileName(output);
  writer->Write();
  if (writer->GetErrorCode())
  {
    std::cerr << writer->GetLastError() << std::endl;
    return 1;
  }
  std::cout << output << std::endl;
  return 0;
}
