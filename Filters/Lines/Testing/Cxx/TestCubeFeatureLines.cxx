// SPDX-License-Identifier: BSD-3-Clause
// A unit cube seen from a corner: 12 creases, 6 of them on the silhouette (creases
// that are contours too: CREASE, with the contour in EdgeFlags, so they keep their
// paths in every view), 9 visible and 3 hidden, in perspective and in parallel
// projection.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkIdList.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace
{
void CheckCorner(bool parallel, vtkPolyData* cube, vtkIdType triangles = 12)
{
  const double eye[3] = { 3.0, 2.5, 2.0 }, focal[3] = { 0, 0, 0 };
  auto camera = test::MakeCamera(eye, focal);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(1.2);
  test::Pipeline p(cube, camera);
  vtkPolyData* out = p.Run();

  // Extraction: the 12 cube edges, all creases, 6 of them contours too; the quad
  // diagonals are not lines.
  vtkPolyData* edges = p.Extractor->GetOutput();
  CHECK_EQ(edges->GetNumberOfLines(), 12);
  auto types = test::CountCells(edges, "EdgeType");
  CHECK_EQ(types[vtkFeatureLineExtractor::CONTOUR], 0);
  CHECK_EQ(types[vtkFeatureLineExtractor::CREASE], 12);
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
  CHECK_EQ(p.Surface->GetOutput()->GetNumberOfPolys(), triangles);

  // Chaining: three creases meet at every corner, so every edge is a path of its own.
  vtkPolyData* paths = p.Chainer->GetOutput();
  CHECK_EQ(paths->GetNumberOfLines(), 12);
  auto closed = test::CountCells(paths, "Closed");
  CHECK_EQ(closed[1], 0);
  vtkDataArray* len = paths->GetCellData()->GetArray("PathLength");
  for (vtkIdType c = 0; c < paths->GetNumberOfLines(); ++c)
  {
    CHECK_NEAR(len->GetComponent(c, 0), 1.0, 1e-9);
  }

  // Visibility: the silhouette hexagon and the three creases at the near corner are
  // visible, the three at the far corner hidden.
  CHECK_NEAR(test::Length(out, 1, vtkFeatureLineExtractor::CREASE), 9.0, 1e-6);
  CHECK_NEAR(test::Length(out, 0, vtkFeatureLineExtractor::CREASE), 3.0, 1e-6);
  // Each crease is one piece, entirely visible or entirely hidden; the hidden ones
  // touch the corner farthest from the eye, three of the visible ones the nearest.
  vtkDataArray* vis = out->GetCellData()->GetArray("Visible");
  vtkDataArray* et = out->GetCellData()->GetArray("EdgeType");
  int visibleCreases = 0, hiddenCreases = 0, nearVisible = 0;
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
    bool touchesNear = false, touchesFar = false;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      out->GetPoint(ids[i], x);
      touchesNear |= x[0] == 0.5 && x[1] == 0.5 && x[2] == 0.5;
      touchesFar |= x[0] == -0.5 && x[1] == -0.5 && x[2] == -0.5;
    }
    CHECK(touchesFar == !visible);
    nearVisible += touchesNear && visible;
  }
  CHECK_EQ(nearVisible, 3);
  CHECK_EQ(visibleCreases, 9);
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

  // Every face listed twice (a shell saved twice over, as STL soups often are): the
  // second copies, some wound the other way, add no line (their edges were non-manifold,
  // the quads' diagonals drawn). (Each copy keeps its quad's diagonal: the same
  // triangles.)
  vtkNew<vtkPolyData> twice;
  twice->DeepCopy(cube);
  vtkNew<vtkCellArray> both;
  for (int copy = 0; copy < 2; ++copy)
  {
    k = 0;
    for (cube->GetPolys()->InitTraversal(); cube->GetPolys()->GetNextCell(n, ids); ++k)
    {
      const vtkIdType reversed[4] = { ids[0], ids[3], ids[2], ids[1] };
      both->InsertNextCell(n, copy == 1 && k % 2 == 1 ? reversed : ids);
    }
  }
  twice->SetPolys(both);
  CheckCorner(false, twice, 24);
  CheckCorner(true, twice, 24);
  return test::Result("TestCubeFeatureLines");
}
