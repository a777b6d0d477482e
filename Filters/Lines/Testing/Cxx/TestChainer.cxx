// SPDX-License-Identifier: BSD-3-Clause
// Chaining: closed loops, T-junctions, type changes, arc-length parameter.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Segments(const std::vector<std::array<double, 3>>& pts,
  const std::vector<std::array<int, 2>>& segs, const std::vector<int>& types)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (const auto& p : pts)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> type;
  type->SetName("EdgeType");
  for (size_t i = 0; i < segs.size(); ++i)
  {
    vtkIdType ids[2] = { segs[i][0], segs[i][1] };
    lines->InsertNextCell(2, ids);
    type->InsertNextValue(static_cast<unsigned char>(types[i]));
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetCellData()->AddArray(type);
  return pd;
}
}

int TestChainer(int, char*[])
{
  // A unit square given as shuffled, inconsistently oriented segments, with a
  // duplicate point (index 4 == index 0) that welding merges.
  {
    auto pd = Segments({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 0 } },
      { { 2, 1 }, { 3, 4 }, { 0, 1 }, { 2, 3 } }, { 6, 6, 6, 6 });
    vtkNew<vtkFeatureLineChainer> chainer;
    chainer->SetInputData(pd);
    chainer->Update();
    vtkPolyData* out = chainer->GetOutput();
    CHECK_EQ(out->GetNumberOfLines(), 1);
    CHECK_EQ(out->GetNumberOfPoints(), 5);
    CHECK_EQ(static_cast<int>(out->GetCellData()->GetArray("Closed")->GetComponent(0, 0)), 1);
    CHECK_NEAR(out->GetCellData()->GetArray("PathLength")->GetComponent(0, 0), 4.0, 1e-12);
    vtkDataArray* t = out->GetPointData()->GetArray("PathParameter");
    for (vtkIdType i = 0; i < 5; ++i)
    {
      CHECK_NEAR(t->GetComponent(i, 0), static_cast<double>(i), 1e-12);
    }
    double first[3], last[3];
    out->GetPoint(0, first);
    out->GetPoint(4, last);
    CHECK(first[0] == last[0] && first[1] == last[1] && first[2] == last[2]);
  }
  // A T-junction splits into three paths; a type change at a degree-2 point splits too,
  // unless MergeEdgeTypes is on.
  {
    auto pd = Segments({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 1, 1, 0 }, { 3, 0, 0 } },
      { { 0, 1 }, { 1, 2 }, { 1, 3 }, { 2, 4 } }, { 6, 6, 6, 4 });
    vtkNew<vtkFeatureLineChainer> chainer;
    chainer->SetInputData(pd);
    chainer->Update();
    CHECK_EQ(chainer->GetOutput()->GetNumberOfLines(), 4);
    chainer->MergeEdgeTypesOn();
    chainer->Update();
    // Now 1-2 and 2-4 join: 0-1, 1-3, 1-2-4.
    CHECK_EQ(chainer->GetOutput()->GetNumberOfLines(), 3);
    vtkDataArray* len = chainer->GetOutput()->GetCellData()->GetArray("PathLength");
    double total = 0, longest = 0;
    for (vtkIdType c = 0; c < len->GetNumberOfTuples(); ++c)
    {
      total += len->GetComponent(c, 0);
      longest = std::max(longest, len->GetComponent(c, 0));
    }
    CHECK_NEAR(total, 4.0, 1e-12);
    CHECK_NEAR(longest, 2.0, 1e-12);
  }
  // Determinism: the same input gives the same output, point for point.
  {
    auto pd = Segments({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0.5, 0 }, { 3, 0, 1 } },
      { { 2, 3 }, { 1, 2 }, { 0, 1 } }, { 4, 4, 4 });
    vtkNew<vtkFeatureLineChainer> a, b;
    a->SetInputData(pd);
    b->SetInputData(pd);
    a->Update();
    b->Update();
    CHECK_EQ(a->GetOutput()->GetNumberOfPoints(), b->GetOutput()->GetNumberOfPoints());
    CHECK_EQ(a->GetOutput()->GetNumberOfLines(), 1);
    for (vtkIdType i = 0; i < a->GetOutput()->GetNumberOfPoints(); ++i)
    {
      double x[3], y[3];
      a->GetOutput()->GetPoint(i, x);
      b->GetOutput()->GetPoint(i, y);
      CHECK(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]);
    }
  }
  // Empty input gives empty output.
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkFeatureLineChainer> chainer;
    chainer->SetInputData(empty);
    chainer->Update();
    CHECK_EQ(chainer->GetOutput()->GetNumberOfLines(), 0);
  }
  return test::Result("TestChainer");
}
