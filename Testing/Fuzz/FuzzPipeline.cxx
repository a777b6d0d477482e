// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the whole drawing pipeline on a small fuzzed mesh. The input is read as
// a header (camera azimuth and elevation, style, hidden-line mode, crease angle) and
// then triangles: each 9 floats (the corners, taken as they are: NaN, infinity and
// huge values included) in up to two objects; drawn to SVG and PNG.
#include "FuzzCommon.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationView.h"
#include "vtkInformation.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSceneSurfaceFilter.h"
#include "vtkSmartPointer.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 8 + 36)
  {
    return 0;
  }
  const double azimuth = data[0] * (360.0 / 256), elevation = (data[1] - 128) * (89.0 / 128);
  const int styleIndex = data[2] % 5, hidden = data[3] % 3;
  const double crease = data[4] * (180.0 / 256);
  const size_t triangles = std::min<size_t>((size - 8) / 36, 2000);
  vtkNew<vtkMultiBlockDataSet> scene;
  for (int object = 0; object < 2; ++object)
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    for (size_t t = static_cast<size_t>(object); t < triangles; t += 2)
    {
      vtkIdType ids[3];
      for (int c = 0; c < 3; ++c)
      {
        float x[3];
        std::memcpy(x, data + 8 + 36 * t + 12 * c, 12);
        ids[c] = points->InsertNextPoint(x[0], x[1], x[2]);
      }
      polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(points);
    pd->SetPolys(polys);
    scene->SetBlock(static_cast<unsigned int>(object), pd);
    scene->GetMetaData(static_cast<unsigned int>(object))
      ->Set(vtkCompositeDataSet::NAME(), object ? "b" : "a");
  }
  vtkNew<vtkSceneSurfaceFilter> surface;
  surface->SetInputData(scene);
  surface->Update();
  vtkNew<vtkIllustrationView> view;
  view->SetImageSize(64 + data[5], 64 + data[6]);
  if (!view->SetNamedView("iso", surface->GetOutput(), (data[7] & 1) != 0))
  {
    return 0;
  }
  view->GetCamera()->Azimuth(azimuth);
  view->GetCamera()->Elevation(elevation);
  view->GetCamera()->OrthogonalizeViewUp();
  vtkNew<vtkFeatureLineExtractor> extractor;
  extractor->SetInputConnection(surface->GetOutputPort());
  extractor->SetView(view);
  extractor->SetCreaseAngle(crease);
  extractor->SetExtractSmoothContours((data[7] & 2) != 0);
  vtkNew<vtkFeatureLineChainer> chainer;
  chainer->SetInputConnection(extractor->GetOutputPort());
  vtkNew<vtkLineVisibilityFilter> visibility;
  visibility->SetInputConnection(chainer->GetOutputPort());
  visibility->SetOccluderConnection(surface->GetOutputPort());
  visibility->SetView(view);
  vtkNew<vtkLineStyleFilter> strokes;
  strokes->SetInputConnection(visibility->GetOutputPort());
  strokes->SetView(view);
  strokes->SetHiddenLineMode(hidden);
  static const char* styles[] = { "clean", "sketchy", "calligraphic", "dashed", nullptr };
  if (styles[styleIndex])
  {
    vtkSmartPointer<vtkLineStyle> style =
      vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle(styles[styleIndex]));
    strokes->SetDefaultStyle(style);
  }
  vtkNew<vtkLineDrawingWriter> writer;
  writer->SetInputConnection(strokes->GetOutputPort());
  writer->SetView(view);
  for (const char* name : { "drawing.svg", "drawing.png" })
  {
    writer->SetFileName((fuzz::Folder() + "/" + name).c_str());
    writer->Write();
  }
  return 0;
}
