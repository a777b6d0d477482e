// SPDX-License-Identifier: BSD-3-Clause
// A unit cube seen from a corner: exactly 6 silhouette edges (all visible), 3 visible
// and 3 hidden creases, in perspective and in parallel projection.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkIdList.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace
{
void CheckCorner(bool parallel, vtkPolyData* cube)
{
  const double eye[3] = { 3.0, 2.5, 2.0 }, focal[3] = { 0, 0, 0 };
  auto camera = test::MakeCamera(eye, focal);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.2);
  test::Pipeline p(cube, camera);
  vtkPolyData* out = p.Run();

  // Extraction: the 12 cube edges, 6 of them contours; the quad diagonals are not lines.
  vtkPolyData* edges = p.Extractor->GetOutput();
  CHECK_EQ(edges->GetNumberOfLines(), 12);
  auto types = test::CountCells(edges, "EdgeType");
  CHECK_EQ(types[vtkFeatureLineExtractor::CONTOUR], 6);
  CHECK_EQ(types[vtkFeatureLineExtractor::CREASE], 6);
  CHECK_EQ(types[vtkFeatureLineExtractor::BOUNDARY], 0);
  // Every contour edge is a crease too (EdgeFlags keeps both).
  vtkDataArray* flags = edges->GetCellData()->GetArray("EdgeFlags");
  int both = 0;
  for (vtkIdType i = 0; i < flags->GetNumberOfTuples(); ++i)
  {
    const int f = static_cast<int>(flags->GetComponent(i, 0));
    both +=
      (f & (1 << vtkFeatureLineExtractor::CONTOUR)) && (f & (1 << vtkFeatureLineExtractor::CREASE));
  }
  CHECK_EQ(both, 6);
  // Surface: 8 welded points, 12 triangles.
  CHECK_EQ(p.Surface->GetOutput()->GetNumberOfPoints(), 8);
  CHECK_EQ(p.Surface->GetOutput()->GetNumberOfPolys(), 12);

  // Chaining: one closed hexagon of contours, six single-edge crease paths.
  vtkPolyData* paths = p.Chainer->GetOutput();
  CHECK_EQ(paths->GetNumberOfLines(), 7);
  auto closed = test::CountCells(paths, "Closed");
  CHECK_EQ(closed[1], 1);
  vtkDataArray* len = paths->GetCellData()->GetArray("PathLength");
  vtkDataArray* ptype = paths->GetCellData()->GetArray("EdgeType");
  for (vtkIdType c = 0; c < paths->GetNumberOfLines(); ++c)
  {
    CHECK_NEAR(len->GetComponent(c, 0),
      ptype->GetComponent(c, 0) == vtkFeatureLineExtractor::CONTOUR ? 6.0 : 1.0, 1e-9);
  }

  // Visibility: the hexagon and the three creases at the near corner are visible.
  CHECK_NEAR(test::Length(out, 1, vtkFeatureLineExtractor::CONTOUR), 6.0, 1e-6);
  CHECK_NEAR(test::Length(out, 0, vtkFeatureLineExtractor::CONTOUR), 0.0, 1e-6);
  CHECK_NEAR(test::Length(out, 1, vtkFeatureLineExtractor::CREASE), 3.0, 1e-6);
  CHECK_NEAR(test::Length(out, 0, vtkFeatureLineExtractor::CREASE), 3.0, 1e-6);
  // Each crease is one piece, entirely visible or entirely hidden; the visible ones
  // touch the corner nearest to the eye.
  vtkDataArray* vis = out->GetCellData()->GetArray("Visible");
  vtkDataArray* et = out->GetCellData()->GetArray("EdgeType");
  int visibleCreases = 0, hiddenCreases = 0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType c = 0;
  for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++c)
  {
    if (et->GetComponent(c, 0) != vtkFeatureLineExtractor::CREASE)
    {
      continue;
    }
    const bool visible = vis->GetComponent(c, 0) != 0;
    (visible ? visibleCreases : hiddenCreases)++;
    bool touchesNear = false;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      out->GetPoint(ids[i], x);
      touchesNear |= x[0] == 0.5 && x[1] == 0.5 && x[2] == 0.5;
    }
    CHECK(touchesNear == visible);
  }
  CHECK_EQ(visibleCreases, 3);
  CHECK_EQ(hiddenCreases, 3);
}
}

int TestCubeFeatureLines(int, char*[])
{
  vtkNew<vtkCubeSource> source; // 24 points: welding must merge them to 8
  source->Update();
  vtkPolyData* cube = source->GetOutput();
  CHECK_EQ(cube->GetNumberOfPoints(), 24);
  CheckCorner(false, cube);
  CheckCorner(true, cube);

  // A face wound the other way changes nothing.
  vtkNew<vtkPolyData> flipped;
  flipped->DeepCopy(cube);
  vtkNew<vtkCellArray> polys;
  vtkIdType n;
  const vtkIdType* ids;
  int k = 0;
  for (cube->GetPolys()->InitTraversal(); cube->GetPolys()->GetNextCell(n, ids); ++k)
  {
    if (k == 2)
    {
      vtkIdType rev[4] = { ids[3], ids[2], ids[1], ids[0] };
      polys->InsertNextCell(4, rev);
    }
    else
    {
      polys->InsertNextCell(n, ids);
    }
  }
  flipped->SetPolys(polys);
  CheckCorner(false, flipped);
  return test::Result("TestCubeFeatureLines");
}
