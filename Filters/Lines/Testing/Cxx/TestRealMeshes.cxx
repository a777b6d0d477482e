// SPDX-License-Identifier: BSD-3-Clause
// Every line type on real meshes from ../shared/data and small constructed ones:
// boundaries (bunny, teapot), creases (fandisk), contours, borders between labelled
// parts, non-manifold edges, smooth contours (sphere), multi-object scenes (the brain
// atlas GLB), and an STL triangle soup that gives the same lines as its welded PLY.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGLTFReader.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPoints.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <unistd.h>

namespace
{
vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path)
{
  vtkNew<vtkPLYReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(r->GetOutput());
  return pd;
}

vtkSmartPointer<vtkCamera> FrontCamera(vtkDataObject* data)
{
  double b[6];
  if (auto* pd = vtkPolyData::SafeDownCast(data))
  {
    pd->GetBounds(b);
  }
  else
  {
    vtkCompositeDataSet::SafeDownCast(data)->GetBounds(b);
  }
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  const double eye[3] = { c[0] + 0.9 * r, c[1] + 1.2 * r, c[2] + 3.5 * r };
  return test::MakeCamera(eye, c);
}

// Length of the extracted edges per type.
std::map<int, double> LengthPerType(vtkPolyData* edges)
{
  std::map<int, double> len;
  vtkDataArray* type = edges->GetCellData()->GetArray("EdgeType");
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType c = 0;
  for (edges->GetLines()->InitTraversal(); edges->GetLines()->GetNextCell(n, ids); ++c)
  {
    double a[3], b[3];
    edges->GetPoint(ids[0], a);
    edges->GetPoint(ids[1], b);
    len[static_cast<int>(type->GetComponent(c, 0))] +=
      std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
  }
  return len;
}

void Constructed()
{
  // Three triangles on one edge: one non-manifold edge.
  {
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(0.5, 1, 0);
    pts->InsertNextPoint(0.5, -1, 0.2);
    pts->InsertNextPoint(0.5, 0, 1);
    vtkNew<vtkCellArray> polys;
    vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 1, 0, 3 }, t2[3] = { 0, 1, 4 };
    polys->InsertNextCell(3, t0);
    polys->InsertNextCell(3, t1);
    polys->InsertNextCell(3, t2);
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    test::Extract ex;
    ex.SetInputData(pd);
    ex->ExtractContoursOff();
    ex->Update();
    auto types = test::CountCells(ex->GetOutput(), "EdgeType");
    CHECK_EQ(types[vtkFeatureLineExtractor::NON_MANIFOLD], 1);
    CHECK_EQ(types[vtkFeatureLineExtractor::BOUNDARY], 6);
  }
  // Two coplanar quads with different part labels: one border edge between them.
  {
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> pts;
    for (int i = 0; i < 3; ++i)
    {
      pts->InsertNextPoint(i, 0, 0);
      pts->InsertNextPoint(i, 1, 0);
    }
    vtkNew<vtkCellArray> polys;
    vtkIdType q0[4] = { 0, 2, 3, 1 }, q1[4] = { 2, 4, 5, 3 };
    polys->InsertNextCell(4, q0);
    polys->InsertNextCell(4, q1);
    vtkNew<vtkIntArray> part;
    part->SetName("PartId");
    part->InsertNextValue(7);
    part->InsertNextValue(9);
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    pd->GetCellData()->AddArray(part);
    test::Extract ex;
    ex.SetInputData(pd);
    ex->ExtractContoursOff();
    ex->ExtractBoundariesOff();
    ex->Update();
    CHECK_EQ(ex->GetOutput()->GetNumberOfLines(), 0); // no label array named yet
    ex.SetLabelArrayName("PartId");
    ex->Update();
    CHECK_EQ(ex->GetOutput()->GetNumberOfLines(), 1);
    CHECK_EQ(test::CountCells(ex->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::BORDER], 1);
  }
  // Smooth contours of a sphere lie on its silhouette circle: n.v = 0 at every point.
  {
    vtkNew<vtkSphereSource> s;
    s->SetRadius(1.0);
    s->SetThetaResolution(64);
    s->SetPhiResolution(64);
    s->Update();
    const double eye[3] = { 2.0, 3.0, 5.0 }, focal[3] = { 0, 0, 0 };
    auto cam = test::MakeCamera(eye, focal);
    test::Extract ex;
    ex.SetInputData(s->GetOutput());
    ex.SetCamera(cam);
    ex->ExtractContoursOff();
    ex->ExtractSmoothContoursOn();
    ex->Update();
    vtkPolyData* out = ex->GetOutput();
    CHECK(out->GetNumberOfLines() > 100);
    CHECK_EQ(test::CountCells(out, "EdgeType")[vtkFeatureLineExtractor::SMOOTH_CONTOUR],
      static_cast<int>(out->GetNumberOfLines()));
    double worst = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      const double n = vtkMath::Norm(p);
      const double v[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] };
      worst = std::max(worst, std::fabs(vtkMath::Dot(p, v) / (n * vtkMath::Norm(v))));
    }
    CHECK(worst < 0.01);
    // The smooth contour is one closed loop after chaining.
    vtkNew<vtkFeatureLineChainer> ch;
    ch->SetInputConnection(ex->GetOutputPort());
    ch->Update();
    CHECK_EQ(ch->GetOutput()->GetNumberOfLines(), 1);
    CHECK_EQ(
      static_cast<int>(ch->GetOutput()->GetCellData()->GetArray("Closed")->GetComponent(0, 0)), 1);
  }
  // Bad input: a NaN coordinate is an error, not a crash.
  {
    vtkNew<vtkSphereSource> s;
    s->Update();
    vtkNew<vtkPolyData> pd;
    pd->DeepCopy(s->GetOutput());
    pd->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
    test::Extract ex;
    ex.SetInputData(pd);
    ex->ExtractContoursOff();
    vtkObject::GlobalWarningDisplayOff();
    ex->Update();
    CHECK_EQ(ex->GetOutput()->GetNumberOfLines(), 0);
    // A camera whose position equals its focal point is refused.
    const double eye[3] = { 1, 1, 1 };
    auto cam = test::MakeCamera(eye, eye);
    test::Extract ex2;
    ex2.SetInputData(s->GetOutput());
    ex2.SetCamera(cam);
    ex2->Update();
    CHECK_EQ(ex2->GetOutput()->GetNumberOfLines(), 0);
    vtkObject::GlobalWarningDisplayOn();
  }
}
}

int TestRealMeshes(int, char*[])
{
  Constructed();
  const std::string data = test::DataDir();
  if (!test::Exists(data + "/meshes/stanford_bunny.ply"))
  {
    std::cerr << "shared data not found at " << data << "; real-mesh checks skipped" << std::endl;
    return test::Failures() ? EXIT_FAILURE : 125;
  }

  // Bunny: 223 open edges in its base, contours all round, some of them hidden.
  {
    auto bunny = ReadPLY(data + "/meshes/stanford_bunny.ply");
    auto cam = FrontCamera(bunny);
    test::Pipeline p(bunny, cam);
    vtkPolyData* out = p.Run();
    auto types = test::CountCells(p.Extractor->GetOutput(), "EdgeType");
    CHECK_EQ(types[vtkFeatureLineExtractor::BOUNDARY], 223);
    CHECK(types[vtkFeatureLineExtractor::CONTOUR] > 500);
    CHECK(test::Length(out, 1) > 0);
    CHECK(test::Length(out, 0) > 0);
    CHECK_EQ(p.Surface->GetOutput()->GetNumberOfPolys(), 69451);
  }
  // A camera move re-executes the extractor, not the scene stage, and gives what a fresh
  // pipeline gives for the new camera; a changed mesh re-executes the scene stage.
  {
    auto bunny = ReadPLY(data + "/meshes/stanford_bunny.ply");
    auto cam = FrontCamera(bunny);
    test::Extract moved;
    moved.SetInputData(bunny);
    moved.SetCamera(cam);
    moved->Update();
    const vtkMTimeType sceneTime = moved.GetSurfaceOutput()->GetMTime();
    cam->Azimuth(25);
    moved->Update();
    CHECK_EQ(moved.GetSurfaceOutput()->GetMTime(), sceneTime);
    test::Extract fresh;
    fresh.SetInputData(bunny);
    fresh.SetCamera(cam);
    fresh->Update();
    auto same = [](vtkPolyData* a, vtkPolyData* b)
    {
      if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
        a->GetNumberOfCells() != b->GetNumberOfCells())
      {
        return false;
      }
      for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
      {
        double x[3], y[3];
        a->GetPoint(i, x);
        b->GetPoint(i, y);
        if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
        {
          return false;
        }
      }
      return true;
    };
    CHECK(same(moved->GetOutput(), fresh->GetOutput()));
    vtkNew<vtkPolyData> changed;
    changed->DeepCopy(bunny);
    moved.SetInputData(changed);
    moved->Update();
    double x[3];
    changed->GetPoint(0, x);
    x[1] += 0.01;
    changed->GetPoints()->SetPoint(0, x);
    changed->Modified();
    moved->Update();
    double y[3];
    moved.GetSurfaceOutput()->GetPoint(0, y);
    CHECK_NEAR(y[1], x[1], 1e-6);
  }
  // Teapot: 1036 open edges in the file, but its patches meet at bit-identical points:
  // welding closes those seams. The remaining boundary edges equal an independent count
  // of edges used by one face after merging equal positions.
  {
    auto teapot = ReadPLY(data + "/meshes/utah_teapot.ply");
    test::Extract ex;
    ex.SetInputData(teapot);
    ex->ExtractContoursOff();
    ex->Update();
    const int boundary =
      test::CountCells(ex->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::BOUNDARY];
    std::map<std::array<double, 3>, int> weld;
    std::vector<int> id(teapot->GetNumberOfPoints());
    for (vtkIdType i = 0; i < teapot->GetNumberOfPoints(); ++i)
    {
      std::array<double, 3> x;
      teapot->GetPoint(i, x.data());
      id[i] = weld.emplace(x, static_cast<int>(weld.size())).first->second;
    }
    std::map<std::pair<int, int>, int> uses;
    vtkIdType n;
    const vtkIdType* ids;
    for (teapot->GetPolys()->InitTraversal(); teapot->GetPolys()->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 0; k < n; ++k)
      {
        int a = id[ids[k]], b = id[ids[(k + 1) % n]];
        if (a != b)
        {
          ++uses[{ std::min(a, b), std::max(a, b) }];
        }
      }
    }
    int open = 0;
    for (const auto& kv : uses)
    {
      open += kv.second == 1;
    }
    CHECK_EQ(boundary, open);
    CHECK(boundary > 0 && boundary < 1036);
  }
  // Fandisk: a closed CAD part: creases, no boundaries; fewer creases at a larger angle.
  {
    auto fandisk = ReadPLY(data + "/meshes/fandisk.ply");
    test::Extract ex;
    ex.SetInputData(fandisk);
    ex->ExtractContoursOff();
    ex->Update();
    auto types = test::CountCells(ex->GetOutput(), "EdgeType");
    CHECK_EQ(types[vtkFeatureLineExtractor::BOUNDARY], 0);
    CHECK_EQ(types[vtkFeatureLineExtractor::NON_MANIFOLD], 0);
    const int creases60 = types[vtkFeatureLineExtractor::CREASE];
    CHECK(creases60 > 200);
    ex->SetCreaseAngle(85);
    ex->Update();
    CHECK(
      test::CountCells(ex->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::CREASE] < creases60);
  }
  // Fandisk with 30 % of its triangles wound the other way: the same smooth contours as the
  // consistently wound mesh (faces are oriented per part before the vertex normals), and
  // the same mesh contours and creases.
  {
    auto fandisk = ReadPLY(data + "/meshes/fandisk.ply");
    vtkNew<vtkPolyData> mixed;
    mixed->DeepCopy(fandisk);
    vtkNew<vtkCellArray> polys;
    vtkIdType n;
    const vtkIdType* ids;
    vtkIdType c = 0, reversed = 0;
    for (fandisk->GetPolys()->InitTraversal(); fandisk->GetPolys()->GetNextCell(n, ids); ++c)
    {
      std::vector<vtkIdType> v(ids, ids + n);
      if ((c * 7919) % 10 < 3)
      {
        std::reverse(v.begin(), v.end());
        ++reversed;
      }
      polys->InsertNextCell(n, v.data());
    }
    mixed->SetPolys(polys);
    CHECK(reversed > fandisk->GetNumberOfPolys() / 4);
    std::map<int, int> types[2];
    for (int which = 0; which < 2; ++which)
    {
      test::Extract ex;
      ex.SetInputData(which ? mixed.Get() : fandisk.Get());
      const double eye[3] = { 3, 2, 4 }, focal[3] = { 0, 0, 0 };
      ex.SetCamera(test::MakeCamera(eye, focal));
      ex->ExtractSmoothContoursOn();
      ex->Update();
      types[which] = test::CountCells(ex->GetOutput(), "EdgeType");
    }
    CHECK(types[0][vtkFeatureLineExtractor::SMOOTH_CONTOUR] > 100);
    CHECK_EQ(types[1][vtkFeatureLineExtractor::SMOOTH_CONTOUR],
      types[0][vtkFeatureLineExtractor::SMOOTH_CONTOUR]);
    CHECK_EQ(
      types[1][vtkFeatureLineExtractor::CONTOUR], types[0][vtkFeatureLineExtractor::CONTOUR]);
    CHECK_EQ(types[1][vtkFeatureLineExtractor::CREASE], types[0][vtkFeatureLineExtractor::CREASE]);
  }
  // Fandisk cut in two by a label (which half of the box each face's centroid lies in):
  // the border edges
  // are exactly the edges between faces of different labels, counted independently.
  {
    auto fandisk = ReadPLY(data + "/meshes/fandisk.ply");
    vtkNew<vtkIntArray> label;
    label->SetName("Half");
    std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edgeLabels;
    double fb[6];
    fandisk->GetBounds(fb);
    const double midX = 0.5 * (fb[0] + fb[1]);
    vtkIdType n;
    const vtkIdType* ids;
    for (fandisk->GetPolys()->InitTraversal(); fandisk->GetPolys()->GetNextCell(n, ids);)
    {
      double cx = 0;
      for (vtkIdType k = 0; k < n; ++k)
      {
        cx += fandisk->GetPoint(ids[k])[0] / n;
      }
      const int l = cx < midX ? 0 : 1;
      label->InsertNextValue(l);
      for (vtkIdType k = 0; k < n; ++k)
      {
        edgeLabels[std::minmax(ids[k], ids[(k + 1) % n])].push_back(l);
      }
    }
    fandisk->GetCellData()->AddArray(label);
    int expected = 0;
    for (const auto& kv : edgeLabels)
    {
      expected += kv.second.size() == 2 && kv.second[0] != kv.second[1];
    }
    test::Extract ex;
    ex.SetInputData(fandisk);
    ex->ExtractContoursOff();
    ex->ExtractCreasesOff();
    ex.SetLabelArrayName("Half");
    ex->Update();
    CHECK(expected > 10);
    CHECK_EQ(
      test::CountCells(ex->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::BORDER], expected);
  }
  // Bunny: smooth contours are closed loops or end at the open base, on the silhouette.
  {
    auto bunny = ReadPLY(data + "/meshes/stanford_bunny.ply");
    auto cam = FrontCamera(bunny);
    test::Extract ex;
    ex.SetInputData(bunny);
    ex.SetCamera(cam);
    ex->ExtractSmoothContoursOn();
    ex->Update();
    auto types = test::CountCells(ex->GetOutput(), "EdgeType");
    CHECK(types[vtkFeatureLineExtractor::SMOOTH_CONTOUR] > 500);
    vtkNew<vtkFeatureLineChainer> ch;
    ch->SetInputConnection(ex->GetOutputPort());
    ch->Update();
    CHECK(test::CountCells(ch->GetOutput(), "Closed")[1] > 5);
  }
  // Suzanne: quads and triangles, 968 triangles after triangulation, 42 open edges, and
  // one edge of four faces (a repeated triangle in the file): non-manifold.
  {
    auto suzanne = ReadPLY(data + "/meshes/suzanne_quads.ply");
    test::Extract ex;
    ex.SetInputData(suzanne);
    ex->ExtractContoursOff();
    ex->Update();
    CHECK_EQ(ex.GetSurfaceOutput()->GetNumberOfPolys(), 968);
    CHECK_EQ(test::CountCells(ex->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::BOUNDARY], 42);
    CHECK_EQ(
      test::CountCells(ex->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::NON_MANIFOLD], 1);
  }
  // Foot bones: 26 closed bones, contours and hidden lines where bones overlap.
  {
    auto foot = ReadPLY(data + "/anatomy/foot_bones_26.ply");
    auto cam = FrontCamera(foot);
    test::Pipeline p(foot, cam);
    vtkPolyData* out = p.Run();
    auto types = test::CountCells(p.Extractor->GetOutput(), "EdgeType");
    CHECK_EQ(types[vtkFeatureLineExtractor::BOUNDARY], 0);
    CHECK(types[vtkFeatureLineExtractor::CONTOUR] > 100);
    CHECK(test::Length(out, 0) > 0.1 * test::Length(out, 1));
  }
  // Brain atlas GLB: many objects; every line knows its object; objects hide each other.
  {
    vtkNew<vtkGLTFReader> reader;
    reader->SetFileName((data + "/anatomy/spl_brain_deep_structures_and_orbits.glb").c_str());
    reader->Update();
    vtkDataObject* scene = reader->GetOutputDataObject(0);
    CHECK(scene != nullptr);
    auto cam = FrontCamera(scene);
    test::Pipeline p(scene, cam);
    vtkPolyData* out = p.Run();
    auto* names =
      vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("ObjectNames"));
    CHECK(names != nullptr);
    const int numObjects = names ? static_cast<int>(names->GetNumberOfValues()) : 0;
    CHECK(numObjects > 10);
    auto perObject = test::CountCells(out, "ObjectId");
    CHECK(static_cast<int>(perObject.size()) > 10);
    for (const auto& kv : perObject)
    {
      CHECK(kv.first >= 0 && kv.first < numObjects);
    }
    CHECK(test::Length(out, 0) > 0);
    CHECK(test::Length(out, 1) > 0);
  }
  // STL triangle soup: welding restores the mesh, the lines equal those of its welded PLY.
  {
    vtkNew<vtkSTLReader> stl;
    stl->SetFileName((data + "/meshes/mcad_spur_gears_soup.stl").c_str());
    stl->MergingOff();
    stl->Update();
    CHECK_EQ(stl->GetOutput()->GetNumberOfPoints(), 28860);
    const double eye[3] = { 60, 80, 150 }, focal[3] = { 0, 0, 0 };
    auto cam = test::MakeCamera(eye, focal);
    test::Extract soup;
    soup.SetInputConnection(stl->GetOutputPort());
    soup.SetCamera(cam);
    soup->Update();
    CHECK_EQ(soup.GetSurfaceOutput()->GetNumberOfPoints(), 4758);
    CHECK_EQ(test::CountCells(soup->GetOutput(), "EdgeType")[vtkFeatureLineExtractor::BOUNDARY], 0);

    const std::string ply = "TestRealMeshes_gears_" + std::to_string(getpid()) + ".ply";
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(soup.GetSurfaceOutput());
    w->SetFileName(ply.c_str());
    w->SetFileTypeToBinary();
    w->Write();
    auto welded = ReadPLY(ply);
    std::remove(ply.c_str());
    test::Extract fromPly;
    fromPly.SetInputData(welded);
    fromPly.SetCamera(cam);
    fromPly->Update();
    CHECK_EQ(fromPly->GetOutput()->GetNumberOfLines(), soup->GetOutput()->GetNumberOfLines());
    auto a = test::CountCells(soup->GetOutput(), "EdgeType");
    auto b = test::CountCells(fromPly->GetOutput(), "EdgeType");
    CHECK(a == b);
    auto la = LengthPerType(soup->GetOutput());
    auto lb = LengthPerType(fromPly->GetOutput());
    for (const auto& kv : la)
    {
      CHECK_NEAR(kv.second, lb[kv.first], 1e-6 * std::max(1.0, kv.second));
    }
  }
  return test::Result("TestRealMeshes");
}
