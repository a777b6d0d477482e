// SPDX-License-Identifier: BSD-3-Clause
// Streaming by pieces: asked for piece p of n, the line filters give the paths of that
// piece (whole paths, global PathIds), visibility still sees every occluder, and the
// pieces together are exactly the whole drawing.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereEffect.h"
#include "vtkSphereSource.h"

#include <set>

int TestPieces(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, -2);
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(20);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(0.2, 1.2, -0.5, 0.5, -0.5, 0.5);
  sphere->Update();
  box->Update();
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetBlock(0, box->GetOutput());
  scene->SetBlock(1, sphere->GetOutput());
  const double eye[3] = { 2, 3, 8 }, focal[3] = { 0, 0, -1 };
  auto cam = test::MakeCamera(eye, focal);
  test::Pipeline p(scene, cam);
  vtkNew<vtkSphereEffect> effect;
  effect->SetCenter(0.5, 0.5, 0.5);
  vtkNew<vtkIllustrativeEffectFilter> effects;
  effects->SetInputConnection(p.Visibility->GetOutputPort());
  effects->SetSurfaceConnection(p.Surface->GetOutputPort());
  effects->SetEffect(effect);
  vtkNew<vtkLineStyleFilter> strokes;
  strokes->SetInputConnection(effects->GetOutputPort());
  strokes->SetView(p.View);
  strokes->SetHiddenLineMode(vtkLineStyleFilter::HIDDEN_DASHED);
  strokes->SetDefaultStyle(vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle("sketchy")));

  strokes->Update();
  vtkNew<vtkPolyData> wholeLines, wholeStrokes;
  wholeLines->DeepCopy(effects->GetOutput());
  wholeStrokes->DeepCopy(strokes->GetOutput());
  const int numPaths = static_cast<int>(p.Chainer->GetOutput()->GetNumberOfLines());
  CHECK(numPaths > 6);

  const int n = 3;
  vtkIdType lines = 0, strokeCells = 0, strokePoints = 0;
  double visibleLength = 0, hiddenLength = 0;
  std::set<int> seen;
  for (int piece = 0; piece < n; ++piece)
  {
    strokes->UpdatePiece(piece, n, 0);
    vtkPolyData* l = effects->GetOutput();
    vtkPolyData* s = strokes->GetOutput();
    lines += l->GetNumberOfLines();
    strokeCells += s->GetNumberOfLines();
    strokePoints += s->GetNumberOfPoints();
    visibleLength += test::Length(l, 1);
    hiddenLength += test::Length(l, 0);
    vtkDataArray* ids = l->GetCellData()->GetArray("PathId");
    for (vtkIdType c = 0; ids && c < ids->GetNumberOfTuples(); ++c)
    {
      const int id = static_cast<int>(ids->GetComponent(c, 0));
      CHECK_EQ(id % n, piece);
      seen.insert(id);
    }
    // Hidden lines inside this piece are hidden by occluders of other pieces too.
    CHECK(l->GetPointData()->GetArray("Width") != nullptr);
  }
  CHECK_EQ(static_cast<int>(seen.size()), numPaths);
  CHECK_EQ(lines, wholeLines->GetNumberOfLines());
  CHECK_EQ(strokeCells, wholeStrokes->GetNumberOfLines());
  CHECK_EQ(strokePoints, wholeStrokes->GetNumberOfPoints());
  CHECK_NEAR(visibleLength, test::Length(wholeLines, 1), 1e-9);
  CHECK_NEAR(hiddenLength, test::Length(wholeLines, 0), 1e-9);
  return test::Result("TestPieces");
}
