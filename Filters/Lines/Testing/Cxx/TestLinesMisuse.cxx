// SPDX-License-Identifier: BSD-3-Clause
// Misuse of the line stages gives errors, never a crash: scene surfaces whose arrays or
// ids were edited by hand, objects whose cells refer to missing points; the connected
// parts keep their data; the extractor follows the camera only when it draws contours;
// polygons past the ear-cutting budget (a soup of many large ones) are fanned, and counted.
#include "IllustrationTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkConnectedPartsFilter.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationTriangulate.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"

namespace
{
// Two unit cubes side by side in one mesh, with a Label cell array (the cube's index
// times 10 plus the face) and a point array (the point's x).
vtkSmartPointer<vtkPolyData> TwoCubes()
{
  vtkNew<vtkAppendPolyData> append;
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetCenter(3.0 * i, 0, 0);
    cube->Update();
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->DeepCopy(cube->GetOutput());
    pd->GetPointData()->Initialize();
    vtkNew<vtkDoubleArray> label;
    label->SetName("Label");
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    {
      label->InsertNextValue(10.0 * i + static_cast<double>(c));
    }
    pd->GetCellData()->AddArray(label);
    vtkNew<vtkFloatArray> x;
    x->SetName("X");
    for (vtkIdType p = 0; p < pd->GetNumberOfPoints(); ++p)
    {
      x->InsertNextValue(static_cast<float>(pd->GetPoint(p)[0]));
    }
    pd->GetPointData()->AddArray(x);
    append->AddInputData(pd);
  }
  append->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(append->GetOutput());
  return out;
}
}

namespace
{
// The scene surface of two named objects.
vtkSmartPointer<vtkPolyData> TwoObjects(
  vtkPolyData* first, const char* firstName, vtkPolyData* second, const char* secondName)
{
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetBlock(0, first);
  scene->SetBlock(1, second);
  scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), firstName);
  scene->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), secondName);
  vtkNew<vtkSceneSurfaceFilter> surface;
  surface->SetInputData(scene);
  surface->Update();
  return surface->GetOutput();
}
}

int TestLinesMisuse(int, char*[])
{
  vtkNew<test::ErrorCatcher> errors;

  // ---- Connected parts: two parts, their labels and point data kept.
  {
    vtkNew<vtkConnectedPartsFilter> parts;
    parts->SetInputData(TwoCubes());
    parts->Update();
    vtkMultiBlockDataSet* out = parts->GetOutput();
    CHECK_EQ(out->GetNumberOfBlocks(), 2u);
    for (unsigned int b = 0; b < out->GetNumberOfBlocks() && b < 2; ++b)
    {
      auto* part = vtkPolyData::SafeDownCast(out->GetBlock(b));
      CHECK(part != nullptr);
      if (!part)
      {
        continue;
      }
      CHECK_EQ(part->GetNumberOfPolys(), 6);
      CHECK_EQ(part->GetNumberOfPoints(), 24);
      vtkDataArray* label = part->GetCellData()->GetArray("Label");
      CHECK(label && label->GetNumberOfTuples() == 6);
      for (vtkIdType c = 0; label && c < 6; ++c)
      {
        CHECK_EQ(label->GetComponent(c, 0), 10.0 * b + c);
      }
      vtkDataArray* x = part->GetPointData()->GetArray("X");
      CHECK(x && x->GetNumberOfTuples() == 24);
      for (vtkIdType p = 0; x && p < 24; ++p)
      {
        CHECK_EQ(
          x->GetComponent(p, 0), static_cast<double>(static_cast<float>(part->GetPoint(p)[0])));
      }
      CHECK(std::string(out->GetMetaData(b)->Get(vtkCompositeDataSet::NAME())).find("part") !=
        std::string::npos);
    }
  }

  // ---- ... and a cell that refers to a missing point, or a short array, is an error.
  for (int kind = 0; kind < 2; ++kind)
  {
    auto mesh = TwoCubes();
    if (kind == 0)
    {
      const vtkIdType bad[3] = { 0, 1, 1000 };
      mesh->GetPolys()->InsertNextCell(3, bad);
      mesh->GetCellData()->GetArray("Label")->InsertNextTuple1(99);
    }
    else
    {
      mesh->GetCellData()->GetArray("Label")->SetNumberOfTuples(5);
    }
    vtkNew<vtkConnectedPartsFilter> parts;
    parts->SetInputData(mesh);
    errors->Watch(parts);
    errors->Watch(parts->GetExecutive());
    parts->Update();
    CHECK(errors->Saw(kind == 0 ? "does not exist" : "Label"));
    CHECK_EQ(parts->GetOutput()->GetNumberOfBlocks(), 0u);
    errors->Clear();
  }

  // ---- A scene surface edited by hand: a short Label array, ids out of range.
  for (int kind = 0; kind < 4; ++kind)
  {
    test::Extract ex;
    ex.SetInputData(TwoCubes());
    ex.SetLabelArrayName("Label");
    ex.Surface->Update();
    vtkNew<vtkPolyData> edited;
    edited->DeepCopy(ex.GetSurfaceOutput());
    const char* expect = "";
    switch (kind)
    {
      case 0:
        edited->GetCellData()->GetArray("Label")->SetNumberOfTuples(3);
        expect = "Label";
        break;
      case 1:
        edited->GetCellData()->GetArray("EdgeNeighbors")->SetComponent(0, 1, 1e6);
        expect = "do not exist";
        break;
      case 2:
        edited->GetCellData()->GetArray("ObjectId")->SetComponent(2, 0, -5);
        expect = "do not exist";
        break;
      default:
      {
        vtkDataArray* conn = edited->GetPolys()->GetConnectivityArray();
        conn->SetComponent(4, 0, edited->GetNumberOfPoints() + 7);
        expect = "do not exist";
      }
    }
    vtkNew<vtkFeatureLineExtractor> extractor;
    extractor->SetInputData(edited);
    extractor->SetView(ex.View);
    errors->Watch(extractor);
    errors->Watch(extractor->GetExecutive());
    extractor->Update();
    CHECK(errors->Saw(expect));
    CHECK_EQ(extractor->GetOutput()->GetNumberOfLines(), 0);
    if (!errors->Saw(expect))
    {
      std::cerr << "case " << kind << ": no error naming '" << expect << "'" << std::endl;
    }
    errors->Clear();
  }

  // ---- The extractor follows the camera only when it extracts contours.
  {
    test::Extract ex;
    ex.SetInputData(TwoCubes());
    ex->ExtractContoursOff();
    ex->ExtractSmoothContoursOff();
    ex->Update();
    const vtkMTimeType t = ex->GetMTime();
    ex.View->GetCamera()->Azimuth(30);
    ex.View->SetImageSize(300, 200);
    CHECK_EQ(ex->GetMTime(), t);
    ex->ExtractContoursOn();
    const vtkMTimeType withContours = ex->GetMTime();
    ex.View->SetImageSize(600, 200); // contours do not depend on the image size
    CHECK_EQ(ex->GetMTime(), withContours);
    ex.View->GetCamera()->Azimuth(30);
    CHECK(ex->GetMTime() > withContours);
  }
  // ---- Two objects that share a seam meet in a border; placed apart by different
  // transforms, each keeps its edge as a boundary.
  {
    vtkNew<vtkPlaneSource> left, right;
    left->SetOrigin(-1, 0, 0);
    left->SetPoint1(0, 0, 0);
    left->SetPoint2(-1, 1, 0);
    left->SetResolution(4, 4);
    right->SetOrigin(0, 0, 0);
    right->SetPoint1(1, 0, 0);
    right->SetPoint2(0, 1, 0);
    right->SetResolution(4, 4);
    left->Update();
    right->Update();
    vtkNew<vtkMultiBlockDataSet> scene;
    scene->SetBlock(0, left->GetOutput());
    scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "left");
    scene->SetBlock(1, right->GetOutput());
    scene->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "right");
    test::Extract ex;
    ex.SetInputData(scene);
    ex->ExtractContoursOff();
    vtkNew<vtkIllustrationObjectHierarchy> objects;
    ex->SetObjectHierarchy(objects);
    ex->Update();
    auto counts = test::CountCells(ex->GetOutput(), "EdgeType");
    CHECK_EQ(counts[vtkFeatureLineExtractor::BORDER], 4);
    CHECK_EQ(counts[vtkFeatureLineExtractor::BOUNDARY], 24);
    vtkNew<vtkTransform> lift;
    lift->Translate(0, 0, 1);
    objects->SetTransform("right", lift->GetMatrix());
    ex->Update();
    counts = test::CountCells(ex->GetOutput(), "EdgeType");
    CHECK_EQ(counts[vtkFeatureLineExtractor::BORDER], 0);
    CHECK_EQ(counts[vtkFeatureLineExtractor::BOUNDARY], 32);
    // Both moved by the same transform: together again.
    objects->SetTransform("left", lift->GetMatrix());
    ex->Update();
    counts = test::CountCells(ex->GetOutput(), "EdgeType");
    CHECK_EQ(counts[vtkFeatureLineExtractor::BORDER], 4);
    CHECK_EQ(counts[vtkFeatureLineExtractor::BOUNDARY], 24);
  }

  // ---- Occluders whose objects are interleaved: traced as one BVH (with a warning),
  // refused as soon as an object is to move, accepted again when it stops.
  {
    auto mesh = TwoCubes();
    vtkNew<vtkIntArray> ids;
    ids->SetName("ObjectId");
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      ids->InsertNextValue(static_cast<int>(c % 2));
    }
    mesh->GetCellData()->AddArray(ids);
    vtkNew<vtkStringArray> names;
    names->SetName("ObjectNames");
    names->InsertNextValue("a");
    names->InsertNextValue("b");
    mesh->GetFieldData()->AddArray(names);
    vtkNew<vtkEmbreeOccluderLocator> locator;
    vtkNew<vtkIllustrationObjectHierarchy> objects;
    locator->SetDataSet(mesh);
    locator->SetObjectHierarchy(objects);
    errors->Watch(locator);
    locator->Update();
    CHECK(errors->Saw("not contiguous"));
    CHECK(std::string(locator->GetLastError()).empty());
    CHECK_EQ(locator->GetNumberOfTriangles(), 24);
    const double p[3] = { 0.1, 0.2, 5 }, down[3] = { 0, 0, -1 };
    CHECK_EQ(locator->Occluders(p, down, 0, 100, nullptr, 0, true, 1e-6), 2);
    errors->Clear();
    vtkNew<vtkTransform> lift;
    lift->Translate(0, 0, 1);
    objects->SetTransform("a", lift->GetMatrix());
    locator->Update();
    CHECK(std::string(locator->GetLastError()).find("contiguous") != std::string::npos);
    CHECK_EQ(locator->Occluders(p, down, 0, 100, nullptr, 0, true, 1e-6), 0);
    objects->RemoveAllTransforms();
    locator->Update();
    CHECK(std::string(locator->GetLastError()).empty());
    CHECK_EQ(locator->Occluders(p, down, 0, 100, nullptr, 0, true, 1e-6), 2);
    errors->Clear();
  }

  // ---- An execution stopped half-way (AbortExecute from a progress observer) leaves
  // empty outputs, not half-made ones.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(200);
    sphere->SetPhiResolution(200);
    const double eye[3] = { 0, 0, 5 }, focal[3] = { 0, 0, 0 };
    sphere->Update();
    test::Pipeline p(sphere->GetOutput(), test::MakeCamera(eye, focal), 400, 400);
    vtkNew<vtkCallbackCommand> stop;
    stop->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
      { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
    for (vtkAlgorithm* a : std::vector<vtkAlgorithm*>{ p.Surface, p.Extractor, p.Visibility })
    {
      const unsigned long tag = a->AddObserver(vtkCommand::ProgressEvent, stop);
      a->Modified();
      a->Update();
      CHECK_EQ(vtkPolyData::SafeDownCast(a->GetOutputDataObject(0))->GetNumberOfCells(), 0);
      a->RemoveObserver(tag);
      a->SetAbortExecute(0);
      a->Modified();
    }
    p.Visibility->Update();
    CHECK(p.Visibility->GetOutput()->GetNumberOfLines() > 0); // and runs again when asked
  }
  // ---- A piece that does not exist is an error, not the whole drawing.
  {
    vtkNew<vtkCubeSource> cube;
    cube->Update();
    vtkNew<vtkCamera> camera;
    camera->SetPosition(3, 2, 4);
    test::Pipeline p(cube->GetOutput(), camera);
    errors->Watch(p.Chainer);
    errors->Watch(p.Chainer->GetExecutive());
    errors->Clear();
    p.Chainer->UpdatePiece(5, 2, 0);
    CHECK(errors->Saw("does not exist"));
    errors->Clear();
    p.Chainer->UpdatePiece(1, 2, 0);
    CHECK(!errors->Saw("does not exist"));
  }

  // ---- Single precision: an object collapsed below 1e-30 hides nothing (and does not
  // reach Embree's builders, which assert on it); a ray with a NaN or huge origin or a
  // NaN extent finds nothing instead of aborting; an object moved far away is traced in a
  // frame of its own, two objects 1e20 apart are an error.
  {
    vtkNew<vtkCubeSource> big, tiny;
    tiny->SetXLength(1e-40);
    tiny->SetYLength(1e-40);
    tiny->SetZLength(1e-40);
    tiny->SetCenter(0.5, 0, 0);
    big->Update();
    tiny->Update();
    auto surface = TwoObjects(big->GetOutput(), "big", tiny->GetOutput(), "tiny");
    vtkNew<vtkIllustrationObjectHierarchy> h;
    vtkNew<vtkEmbreeOccluderLocator> locator;
    locator->SetDataSet(surface);
    locator->SetObjectHierarchy(h);
    locator->BuildLocator();
    const double p[3] = { 0, 0, 5 }, down[3] = { 0, 0, -1 };
    CHECK_EQ(locator->Occluders(p, down, 0, HUGE_VAL, nullptr, 0, true, 0), 2); // the big cube
    const double nan[3] = { std::nan(""), 0, 5 }, huge[3] = { 1e30, 0, 5 };
    CHECK_EQ(locator->Occluders(nan, down, 0, HUGE_VAL, nullptr, 0, true, 0), 0);
    CHECK_EQ(locator->Occluders(huge, down, 0, HUGE_VAL, nullptr, 0, false, 0), 0);
    CHECK_EQ(locator->Occluders(p, down, 0, std::nan(""), nullptr, 0, false, 0), 0);
    // Moved far from the origin (where single precision steps by 65536), the cube is
    // traced in a frame of its own: still found.
    vtkNew<vtkTransform> far;
    far->Translate(1e12, 0, 0);
    h->SetTransform("big", far->GetMatrix());
    errors->Watch(locator);
    errors->Clear();
    locator->BuildLocator();
    CHECK(errors->Messages.empty());
    const double there[3] = { 1e12, 0, 5 };
    CHECK_EQ(locator->Occluders(there, down, 0, HUGE_VAL, nullptr, 0, true, 0), 2);
    CHECK_EQ(locator->Occluders(p, down, 0, HUGE_VAL, nullptr, 0, true, 0), 0);
  }
  {
    // Two cubes 1e20 apart: no single-precision frame holds both.
    vtkNew<vtkCubeSource> a, b;
    a->Update();
    b->Update();
    auto surface = TwoObjects(a->GetOutput(), "a", b->GetOutput(), "b");
    vtkNew<vtkIllustrationObjectHierarchy> h;
    vtkNew<vtkEmbreeOccluderLocator> locator;
    locator->SetDataSet(surface);
    locator->SetObjectHierarchy(h);
    vtkNew<vtkTransform> far;
    far->Translate(1e20, 0, 0);
    h->SetTransform("b", far->GetMatrix());
    errors->Watch(locator);
    errors->Clear();
    locator->BuildLocator();
    CHECK(errors->Saw("1e18"));
  }

  // ---- The ear-cutting budget: a 10-gon costs 100 of it. Three stars are ear-cut (not a
  // fan), the fourth is fanned and counted (it is not convex: its fan overlaps);
  // triangles, quads and polygons of over 2,048 corners (always fanned) cost nothing, and
  // a fan is counted only where it does not cover the polygon once.
  {
    vtkNew<vtkPoints> pts;
    for (int i = 0; i < 3000; ++i)
    {
      const double a = 2 * vtkMath::Pi() * i / 3000.0;
      const double r = i % 2 ? 0.5 : 1.0; // odd points inside: a star of 1,500 tips
      pts->InsertNextPoint(r * std::cos(a), r * std::sin(a), 0);
      pts->InsertNextPoint(std::cos(a), std::sin(a), 1); // a circle, convex
    }
    std::vector<vtkIdType> star, circle, starBig;
    for (int i = 0; i < 10; ++i)
    {
      star.push_back(2 * (300 * i + (i % 2))); // tips and notches alternate
    }
    for (int i = 0; i < 3000; ++i)
    {
      circle.push_back(2 * i + 1);
      starBig.push_back(2 * i);
    }
    std::vector<std::array<vtkIdType, 3>> fan, tris;
    for (vtkIdType i = 1; i + 1 < 10; ++i)
    {
      fan.push_back({ star[0], star[i], star[i + 1] });
    }
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> ids;
    vtkIllustration::EarCutBudget budget;
    budget.Left = 300;
    for (int k = 0; k < 4; ++k)
    {
      vtkIllustration::TriangulatePolygon(10, star.data(), pts, polygon, ids, tris, &budget);
      CHECK_EQ(tris.size(), size_t(8));
      CHECK((tris == fan) == (k == 3));
    }
    CHECK_EQ(budget.Fanned, vtkIdType(1));
    CHECK_EQ(budget.Left, 0.0);
    CHECK(!vtkIllustration::CoverOnce(10, star.data(), pts, fan.data(), fan.size()));
    vtkIllustration::TriangulatePolygon(3000, circle.data(), pts, polygon, ids, tris, &budget);
    CHECK_EQ(tris.size(), size_t(2998));
    CHECK_EQ(budget.Fanned, vtkIdType(1)); // a convex fan is right
    vtkIllustration::TriangulatePolygon(3000, starBig.data(), pts, polygon, ids, tris, &budget);
    CHECK_EQ(tris.size(), size_t(2998));
    CHECK_EQ(budget.Fanned, vtkIdType(2)); // this one overlaps
    CHECK(vtkIllustration::FannedPolygons(2).find("their fans overlap") != std::string::npos);

    // A polygon that crosses itself (and a pentagram, whose corners all turn one way)
    // cannot be cut: fanned, and counted.
    vtkNew<vtkPoints> crossing;
    for (const auto& c : std::vector<std::array<double, 2>>{ { 1, 3 }, { 1, 2 }, { 0, 2 }, { 4, 1 },
           { 3, 1 }, // (crosses itself)
           { 0, 1 }, { 0.588, -0.809 }, { -0.951, 0.309 }, { 0.951, 0.309 }, { -0.588, -0.809 } })
    {
      crossing->InsertNextPoint(c[0], c[1], 0);
    }
    const vtkIdType crossed[5] = { 0, 1, 2, 3, 4 }, pentagram[5] = { 5, 6, 7, 8, 9 };
    vtkIllustration::EarCutBudget crossBudget;
    for (const vtkIdType* p5 : { crossed, pentagram })
    {
      vtkIllustration::TriangulatePolygon(5, p5, crossing, polygon, ids, tris, &crossBudget);
      CHECK_EQ(tris.size(), size_t(3));
    }
    CHECK_EQ(crossBudget.Fanned, vtkIdType(2));

    // Quads: along the shorter diagonal when both keep the quad's facing; a concave quad
    // (a dart) along the diagonal from its reflex corner, the other would fold over.
    vtkNew<vtkPoints> q;
    q->InsertNextPoint(0, 0, 0);
    q->InsertNextPoint(5, 1, 0);
    q->InsertNextPoint(0, 2, 0);
    q->InsertNextPoint(1, 1, 0); // reflex: the shorter diagonal 1-3 would lie outside
    q->InsertNextPoint(3, 0, 0);
    q->InsertNextPoint(4, 3, 0);
    q->InsertNextPoint(0, 3, 0); // with 0 and 4: a convex quad, 0-5 the longer diagonal
    const vtkIdType dart[4] = { 0, 1, 2, 3 };
    vtkIllustration::TriangulatePolygon(4, dart, q, polygon, ids, tris);
    const std::vector<std::array<vtkIdType, 3>> inner = { { 1, 2, 3 }, { 0, 1, 3 } };
    CHECK(tris.size() == 2 && (tris[0] == inner[1] || tris[0] == inner[0]) &&
      (tris[1] == inner[0] || tris[1] == inner[1]) && tris[0] != tris[1]);
    const vtkIdType square[4] = { 0, 4, 5, 6 };
    vtkIllustration::TriangulatePolygon(4, square, q, polygon, ids, tris);
    const std::vector<std::array<vtkIdType, 3>> shorter = { { 0, 4, 6 }, { 4, 5, 6 } };
    CHECK(tris == shorter);

    // A planar 7-gon with three reflex corners (from a shared CAD mesh) that vtkPolygon's
    // ear cutting gives up on: its ears are clipped instead of fanned (the fan overlaps),
    // the triangles cover its area once, all facing its way; nothing is counted.
    const double corners[7][3] = { { 14.421860694885254, 3.2883620262145996, 1.1331510543823242 },
      { 14.806594848632812, 3.2928969860076904, 1.136206030845642 },
      { 14.80659294128418, 3.446134090423584, 0.6046620011329651 },
      { 14.750779151916504, 3.445375919342041, 0.6045119762420654 },
      { 14.748297691345215, 3.4427330493927, 0.6132190227508545 },
      { 14.609171867370605, 3.3610029220581055, 0.8902559876441956 },
      { 14.421940803527832, 3.2884390354156494, 1.1330809593200684 } };
    vtkNew<vtkPoints> seven;
    std::vector<vtkIdType> sevenIds;
    for (const auto& c : corners)
    {
      sevenIds.push_back(seven->InsertNextPoint(c));
    }
    polygon->Initialize(7, sevenIds.data(), seven);
    ids->Reset();
    const bool vtkCut = polygon->Triangulate(ids) && ids->GetNumberOfIds() >= 3;
    CHECK(!vtkCut); // (else this case no longer tests the clipping)
    vtkIllustration::EarCutBudget clipBudget;
    vtkIllustration::TriangulatePolygon(7, sevenIds.data(), seven, polygon, ids, tris, &clipBudget);
    CHECK_EQ(tris.size(), size_t(5));
    CHECK_EQ(clipBudget.Fanned, vtkIdType(0));
    double normal[3];
    vtkPolygon::ComputeNormal(seven, normal);
    double area = 0.0;
    bool facing = true;
    for (const auto& t : tris)
    {
      double a[3], b[3], c[3], u[3], v[3], w[3];
      seven->GetPoint(t[0], a);
      seven->GetPoint(t[1], b);
      seven->GetPoint(t[2], c);
      for (int k = 0; k < 3; ++k)
      {
        u[k] = b[k] - a[k];
        v[k] = c[k] - a[k];
      }
      vtkMath::Cross(u, v, w);
      facing &= vtkMath::Dot(w, normal) > 0;
      area += 0.5 * vtkMath::Norm(w);
    }
    CHECK(facing);
    CHECK_NEAR(area, vtkPolygon::ComputeArea(seven, 7, sevenIds.data(), normal), 1e-5);
  }

  return test::Result("TestLinesMisuse");
}
