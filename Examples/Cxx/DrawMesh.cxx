// SPDX-License-Identifier: BSD-3-Clause
// The smallest complete pipeline: a PLY mesh in, an SVG line drawing out.
//
//   DrawMesh mesh.ply drawing.svg
#include "vtkCamera.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationView.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSceneSurfaceFilter.h"

#include <cmath>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: DrawMesh mesh.ply drawing.svg" << std::endl;
    return 2;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();

  // The view: a camera looking at the mesh from the front-right, above; 1024 x 768 pixels.
  double b[6];
  reader->GetOutput()->GetBounds(b);
  const double c[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  const double r = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                     (b[5] - b[4]) * (b[5] - b[4])) /
    2;
  vtkNew<vtkIllustrationView> view;
  view->SetImageSize(1024, 768);
  vtkCamera* camera = view->GetCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + 1.5 * r, c[1] + 1.5 * r, c[2] + 3.0 * r);
  camera->SetViewUp(0, 1, 0);

  // Scene surface -> feature lines -> paths -> visibility -> strokes -> drawing.
  vtkNew<vtkSceneSurfaceFilter> surface; // welded, triangulated, with topology: camera-free
  surface->SetInputConnection(reader->GetOutputPort());

  vtkNew<vtkFeatureLineExtractor> lines;
  lines->SetInputConnection(surface->GetOutputPort());
  lines->SetView(view);
  lines->SetCreaseAngle(60);

  vtkNew<vtkFeatureLineChainer> paths;
  paths->SetInputConnection(lines->GetOutputPort());

  vtkNew<vtkLineVisibilityFilter> visibility;
  visibility->SetInputConnection(paths->GetOutputPort());
  visibility->SetOccluderConnection(surface->GetOutputPort());
  visibility->SetView(view);
  visibility->CullOccludersOn(); // one drawing: BVHs of only the faces that can hide a line

  vtkNew<vtkLineStyleFilter> strokes;
  strokes->SetInputConnection(visibility->GetOutputPort());
  strokes->SetView(view);
  strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_DASHED);

  vtkNew<vtkLineDrawingWriter> writer;
  writer->SetInputConnection(strokes->GetOutputPort());
  writer->SetView(view);
  writer->SetFileName(argv[2]);
  writer->Write();
  if (writer->GetErrorCode())
  {
    std::cerr << writer->GetLastError() << std::endl;
    return 1;
  }
  std::cout << argv[2] << ": " << writer->GetNumberOfVisibleStrokes() << " visible and "
            << writer->GetNumberOfHiddenStrokes() << " hidden strokes" << std::endl;
  return 0;
}
