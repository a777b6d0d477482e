// SPDX-License-Identifier: BSD-3-Clause
// The line stages distributed over MPI processes (mpiexec -np 2 TestDistributedLines
// FOOT.ply) draw what one process draws. The scene: the foot bones and a ball in front
// of the ankle, two objects, each split between the processes by the x of its triangles'
// centres, so the seams cross both objects. Checks, on process 0, against the same
// stages run there alone: the feature edges, type by type (no false boundary along a
// seam, no crease or contour lost there); the visible and hidden line lengths (within
// 0.1 %: every process's occluders hide the lines); a plane sweep's widths (its segment
// spans the whole scene); object names; and that a bad piece on one process makes every
// process fail with a message instead of leaving the others waiting. With point and cell
// GlobalIds numbered as in the whole meshes, the distributed lines are those of one
// process exactly: the same points in the same order, paths, visibility and widths.
#include "IllustrationTestUtilities.h"

#include "vtkIllustrativeEffectFilter.h"
#include "vtkPlaneSweepEffect.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMPIController.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
// The triangles of `mesh` whose centre's x falls in piece `piece` of `pieces` (quantiles
// of the centres' x), with all of the mesh's points; with `keyed`, point and cell
// GlobalIds numbered as in `mesh`.
vtkSmartPointer<vtkPolyData> Piece(vtkPolyData* mesh, int piece, int pieces, bool keyed = false)
{
  std::vector<double> xs;
  std::vector<std::vector<vtkIdType>> cells;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    double x = 0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      x += mesh->GetPoint(ids[k])[0] / n;
    }
    xs.push_back(x);
    cells.emplace_back(ids, ids + n);
  }
  std::vector<double> sorted = xs;
  std::sort(sorted.begin(), sorted.end());
  auto cut = [&](int p)
  {
    return p <= 0   ? -std::numeric_limits<double>::infinity()
      : p >= pieces ? std::numeric_limits<double>::infinity()
                    : sorted[sorted.size() * static_cast<size_t>(p) / static_cast<size_t>(pieces)];
  };
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> cellIds;
  for (size_t c = 0; c < cells.size(); ++c)
  {
    if (xs[c] >= cut(piece) && xs[c] < cut(piece + 1))
    {
      polys->InsertNextCell(static_cast<vtkIdType>(cells[c].size()), cells[c].data());
      cellIds->InsertNextValue(static_cast<vtkIdType>(c));
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(mesh->GetPoints());
  out->SetPolys(polys);
  if (keyed)
  {
    vtkNew<vtkIdTypeArray> pointIds;
    pointIds->SetNumberOfValues(mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      pointIds->SetValue(i, i);
    }
    out->GetPointData()->SetGlobalIds(pointIds);
    out->GetCellData()->SetGlobalIds(cellIds);
  }
  return out;
}

// `mesh` as a triangle soup: every triangle with its own three points (duplicates of the
// mesh's points, so that a position's first occurrence may lie in another piece).
vtkSmartPointer<vtkPolyData> Soup(vtkPolyData* mesh)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    std::vector<vtkIdType> own;
    for (vtkIdType k = 0; k < n; ++k)
    {
      own.push_back(points->InsertNextPoint(mesh->GetPoint(ids[k])));
    }
    polys->InsertNextCell(n, own.data());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

// Whether two line outputs are the same: points, cells, and the point arrays named.
bool SameLines(vtkPolyData* a, vtkPolyData* b)
{
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints() &&
    a->GetNumberOfCells() == b->GetNumberOfCells() && a->GetNumberOfPoints() > 0;
  for (vtkIdType i = 0; same && i < a->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(i, y);
    same = x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
  }
  vtkNew<vtkIdList> ca, cb;
  for (vtkIdType c = 0; same && c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellPoints(c, ca);
    b->GetCellPoints(c, cb);
    same = ca->GetNumberOfIds() == cb->GetNumberOfIds() &&
      std::equal(ca->begin(), ca->end(), cb->begin());
  }
  for (const char* name : { "Visible", "PathId", "PathParameter", "EdgeType", "Width" })
  {
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    same = same && x && y && x->GetNumberOfTuples() == y->GetNumberOfTuples();
    for (vtkIdType i = 0; same && i < x->GetNumberOfTuples(); ++i)
    {
      same = x->GetComponent(i, 0) == y->GetComponent(i, 0);
    }
    if (!same)
    {
      std::cout << "the lines differ (points, cells or " << name << ")" << std::endl;
      return false;
    }
  }
  return same;
}

vtkSmartPointer<vtkMultiBlockDataSet> Scene(
  vtkPolyData* foot, vtkPolyData* ball, int piece, int pieces, bool keyed = false)
{
  auto scene = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  scene->SetNumberOfBlocks(2);
  scene->SetBlock(0, pieces > 1 ? Piece(foot, piece, pieces, keyed).GetPointer() : foot);
  scene->SetBlock(1, pieces > 1 ? Piece(ball, piece, pieces, keyed).GetPointer() : ball);
  scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "foot");
  scene->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "ball");
  return scene;
}

// The camera every run draws from.
vtkSmartPointer<vtkCamera> Camera()
{
  const double eye[3] = { 14, 9, 15 }, focal[3] = { 0, 0, 0 };
  return test::MakeCamera(eye, focal);
}

// The line stages and a plane sweep on Width, every stage on `controller`.
struct Run : test::Pipeline
{
  vtkNew<vtkPlaneSweepEffect> Sweep;
  vtkNew<vtkIllustrativeEffectFilter> Effects;

  Run(vtkDataObject* scene, vtkMultiProcessController* controller)
    : test::Pipeline(scene, Camera(), 900, 700)
  {
    this->Sweep->SetDirection(1, 0.2, 0);
    this->Effects->SetInputConnection(this->Visibility->GetOutputPort());
    this->Effects->SetSurfaceConnection(this->Surface->GetOutputPort());
    this->Effects->SetEffect(this->Sweep);
    this->Effects->SetAttributeRange("Width", 0.5, 3.0);
    this->Surface->SetController(controller);
    this->Extractor->SetController(controller);
    this->Chainer->SetController(controller);
    this->Visibility->SetController(controller);
    this->Effects->SetController(controller);
  }
  bool Update() { return this->Effects->GetExecutive()->Update() != 0; }
};

// (min, max, mean) of a point array.
std::vector<double> Stats(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetPointData()->GetArray(name);
  if (!a || a->GetNumberOfTuples() == 0)
  {
    return { 0, 0, 0 };
  }
  double sum = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    sum += a->GetComponent(i, 0);
  }
  return { a->GetRange()[0], a->GetRange()[1], sum / a->GetNumberOfTuples() };
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> mpi;
  mpi->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(mpi);
  const int rank = mpi->GetLocalProcessId(), ranks = mpi->GetNumberOfProcesses();
  if (argc < 2)
  {
    std::cerr << "usage: mpiexec -np N TestDistributedLines FOOT.ply" << std::endl;
    mpi->Finalize();
    return 1;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(-1.5, 1.5, 1.0);
  sphere->SetRadius(1.4);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->Update();
  vtkPolyData* foot = reader->GetOutput();
  vtkPolyData* ball = sphere->GetOutput();
  CHECK(foot->GetNumberOfPolys() > 1000);
  CHECK(ranks >= 2);

  // The whole scene in one process (no controller), on process 0.
  vtkSmartPointer<vtkPolyData> serialEdges, serialLines;
  if (rank == 0)
  {
    auto whole = Scene(foot, ball, 0, 1);
    Run serial(whole, nullptr);
    CHECK(serial.Update());
    serialEdges = vtkSmartPointer<vtkPolyData>::New();
    serialEdges->DeepCopy(serial.Extractor->GetOutput());
    serialLines = vtkSmartPointer<vtkPolyData>::New();
    serialLines->DeepCopy(serial.Effects->GetOutput());
  }

  // Each process with its piece of each object.
  auto piece = Scene(foot, ball, rank, ranks);
  Run distributed(piece, mpi);
  CHECK(distributed.Update());
  vtkPolyData* edges = distributed.Extractor->GetOutput();
  vtkPolyData* lines = distributed.Effects->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(
    distributed.Surface->GetOutput()->GetFieldData()->GetAbstractArray("ObjectNames"));
  CHECK(names && names->GetNumberOfValues() == 2 && names->GetValue(0) == "foot" &&
    names->GetValue(1) == "ball");
  if (rank == 0)
  {
    const auto a = test::CountCells(serialEdges, "EdgeType");
    const auto b = test::CountCells(edges, "EdgeType");
    for (const auto& kv : a)
    {
      std::cout << "edge type " << kv.first << ": " << kv.second << " (1 process), "
                << (b.count(kv.first) ? b.at(kv.first) : 0) << " (" << ranks << ")" << std::endl;
    }
    CHECK(a == b);
    CHECK(a.count(vtkFeatureLineExtractor::CONTOUR) && a.count(vtkFeatureLineExtractor::CREASE));
    for (int visible : { 1, 0 })
    {
      const double la = test::Length(serialLines, visible), lb = test::Length(lines, visible);
      std::cout << (visible ? "visible" : "hidden") << " length " << la << " (1 process), " << lb
                << " (" << ranks << ")" << std::endl;
      CHECK(la > 10);
      CHECK_NEAR(lb, la, 1e-3 * la);
    }
    const std::vector<double> wa = Stats(serialLines, "Width"), wb = Stats(lines, "Width");
    std::cout << "Width mean " << wa[2] << " (1 process), " << wb[2] << std::endl;
    CHECK_NEAR(wb[0], wa[0], 1e-3);
    CHECK_NEAR(wb[1], wa[1], 1e-3);
    CHECK_NEAR(wb[2], wa[2], 5e-3 * wa[2]);
  }
  else
  {
    CHECK(lines->GetNumberOfPoints() == 0); // process 0 holds the lines
  }

  // With global ids, process 0 orders the lines as one process does: the same lines.
  // Also with the ball as a triangle soup, whose global ids are the soup's point indices
  // (each position's duplicates have ids of their own, held by either process).
  auto soup = Soup(ball);
  for (vtkPolyData* second : { ball, soup.GetPointer() })
  {
    vtkSmartPointer<vtkPolyData> reference = serialLines;
    if (rank == 0 && second != ball)
    {
      auto whole = Scene(foot, second, 0, 1);
      Run serial(whole, nullptr);
      CHECK(serial.Update());
      reference = vtkSmartPointer<vtkPolyData>::New();
      reference->DeepCopy(serial.Effects->GetOutput());
    }
    auto keyedPiece = Scene(foot, second, rank, ranks, true);
    Run keyed(keyedPiece, mpi);
    CHECK(keyed.Update());
    if (rank == 0)
    {
      CHECK(SameLines(reference, keyed.Effects->GetOutput()));
      std::cout << "with global ids" << (second == ball ? "" : ", the ball a triangle soup") << ": "
                << keyed.Effects->GetOutput()->GetNumberOfPoints()
                << " line points, the same as one process's" << std::endl;
    }
  }

  // A non-finite coordinate in one process's piece: every process fails, none hangs.
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(Piece(foot, rank, ranks));
  if (rank == ranks - 1)
  {
    bad->GetPoints()->SetPoint(
      bad->GetPolys()->GetData()->GetValue(1), std::numeric_limits<double>::quiet_NaN(), 0, 0);
  }
  Run failing(bad, mpi);
  vtkNew<test::ErrorCatcher> errors;
  errors->Watch(failing.Surface);
  errors->Watch(failing.Extractor);
  errors->Watch(failing.Visibility);
  errors->Watch(failing.Effects);
  for (vtkAlgorithm* stage : std::initializer_list<vtkAlgorithm*>{
         failing.Surface, failing.Extractor, failing.Chainer, failing.Visibility, failing.Effects })
  {
    errors->Watch(stage->GetExecutive()); // "returned failure for request"
  }
  CHECK(!failing.Update());
  CHECK(errors->Saw(rank == ranks - 1 ? "non-finite coordinate" : "another process failed"));

  int failures = test::Failures(), total = 0;
  mpi->AllReduce(&failures, &total, 1, vtkCommunicator::SUM_OP);
  const int result = rank == 0 ? test::Result("TestDistributedLines") : (failures ? 1 : 0);
  vtkMultiProcessController::SetGlobalController(nullptr);
  mpi->Finalize();
  return total > 0 ? 1 : result;
}
