// SPDX-License-Identifier: BSD-3-Clause
// INTERSECTION lines: two spheres meet in one closed circle of the analytic radius;
// the pairs of crossing triangles are exactly those a brute-force oracle finds, on
// small made meshes and on real ones (gears, the teapot's parts); a camera move does not
// compute them again, a moved object does; they are visible where nothing hides them.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkConnectedPartsFilter.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(double x, double r, int res)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(x, 0, 0);
  s->SetRadius(r);
  s->SetThetaResolution(res);
  s->SetPhiResolution(res);
  s->Update();
  return s->GetOutput();
}

vtkSmartPointer<vtkMultiBlockDataSet> Scene(const std::vector<vtkSmartPointer<vtkPolyData>>& parts)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (size_t i = 0; i < parts.size(); ++i)
  {
    mb->SetBlock(static_cast<unsigned int>(i), parts[i]);
    mb->GetMetaData(static_cast<unsigned int>(i))
      ->Set(vtkCompositeDataSet::NAME(), ("part " + std::to_string(i)).c_str());
  }
  return mb;
}

void Configure(test::Pipeline& p, bool within)
{
  p.Extractor->ExtractContoursOff();
  p.Extractor->ExtractCreasesOff();
  p.Extractor->ExtractBoundariesOff();
  p.Extractor->ExtractBordersOff();
  p.Extractor->ExtractNonManifoldOff();
  p.Extractor->ExtractIntersectionsOn();
  p.Extractor->SetIntersectionsWithinObjects(within);
}

// Sign of the volume of (a, b, c, d): which side of the plane abc the point d is on; 0
// within rounding of the plane (contacts of 1e-17 are touching, not crossing: the filter
// leaves out segments shorter than 1e-9 of the triangles' size).
int Orient(const double* a, const double* b, const double* c, const double* d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
  const double scale = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) *
    std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) *
    std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  return det > 1e-12 * scale ? 1 : (det < -1e-12 * scale ? -1 : 0);
}

// Does the segment pq pass through the inside of triangle abc (strictly)?
bool SegmentThrough(
  const double* p, const double* q, const double* a, const double* b, const double* c)
{
  const int sp = Orient(a, b, c, p), sq = Orient(a, b, c, q);
  if (sp == 0 || sq == 0 || sp == sq)
  {
    return false;
  }
  const int s1 = Orient(p, q, a, b), s2 = Orient(p, q, b, c), s3 = Orient(p, q, c, a);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

// The oracle: every pair of triangles (of different objects, or of one object sharing no
// corner when `within`) one of whose edges passes through the other. All pairs.
std::set<std::pair<vtkIdType, vtkIdType>> BruteForce(vtkPolyData* surface, bool within)
{
  std::set<std::pair<vtkIdType, vtkIdType>> pairs;
  vtkDataArray* obj = surface->GetCellData()->GetArray("ObjectId");
  const vtkIdType n = surface->GetNumberOfPolys();
  std::vector<std::array<vtkIdType, 3>> t(static_cast<size_t>(n));
  std::vector<std::array<double, 9>> x(static_cast<size_t>(n));
  vtkIdType np;
  const vtkIdType* ids;
  vtkIdType f = 0;
  for (surface->GetPolys()->InitTraversal(); surface->GetPolys()->GetNextCell(np, ids); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      t[f][k] = ids[k];
      surface->GetPoint(ids[k], &x[f][3 * k]);
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (vtkIdType j = i + 1; j < n; ++j)
    {
      // Triangles whose boxes are apart cannot cross (a quick rejection, every pair seen).
      bool apart = false;
      for (int c = 0; c < 3 && !apart; ++c)
      {
        const double loI = std::min({ x[i][c], x[i][3 + c], x[i][6 + c] });
        const double hiI = std::max({ x[i][c], x[i][3 + c], x[i][6 + c] });
        const double loJ = std::min({ x[j][c], x[j][3 + c], x[j][6 + c] });
        const double hiJ = std::max({ x[j][c], x[j][3 + c], x[j][6 + c] });
        apart = hiI < loJ || hiJ < loI;
      }
      if (apart)
      {
        continue;
      }
      const bool same = obj->GetComponent(i, 0) == obj->GetComponent(j, 0);
      if (same)
      {
        bool shared = !within;
        for (int a = 0; a < 3 && !shared; ++a)
        {
          for (int b = 0; b < 3; ++b)
          {
            shared |= t[i][a] == t[j][b];
          }
        }
        if (shared)
        {
          continue;
        }
      }
      bool hit = false;
      for (int k = 0; k < 3 && !hit; ++k)
      {
        const double* p = &x[i][3 * k];
        const double* q = &x[i][3 * ((k + 1) % 3)];
        hit = SegmentThrough(p, q, &x[j][0], &x[j][3], &x[j][6]);
        const double* r = &x[j][3 * k];
        const double* s = &x[j][3 * ((k + 1) % 3)];
        hit = hit || SegmentThrough(r, s, &x[i][0], &x[i][3], &x[i][6]);
      }
      if (hit)
      {
        pairs.emplace(i, j);
      }
    }
  }
  return pairs;
}

std::set<std::pair<vtkIdType, vtkIdType>> Found(vtkPolyData* lines)
{
  std::set<std::pair<vtkIdType, vtkIdType>> pairs;
  auto* faces = vtkIdTypeArray::SafeDownCast(lines->GetCellData()->GetArray("FaceIds"));
  vtkDataArray* type = lines->GetCellData()->GetArray("EdgeType");
  for (vtkIdType c = 0; faces && c < lines->GetNumberOfCells(); ++c)
  {
    if (type->GetComponent(c, 0) == vtkFeatureLineExtractor::INTERSECTION)
    {
      const vtkIdType a = faces->GetComponent(c, 0), b = faces->GetComponent(c, 1);
      pairs.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return pairs;
}

// Oracle and filter agree on a scene, within objects too when `within`, and between
// objects only (the oracle's pairs of different objects) in any case; the pairs the
// filter finds: {between, within}.
// The candidate pairs the search looked at stay near linear in the triangles: at most
// 200 per triangle (a search that compares the members of a crowded cell all with all
// looks at several times more on the crowded scenes below).
std::pair<size_t, size_t> Agree(vtkDataObject* scene, bool within, const char* what)
{
  const double eye[3] = { 0, 0, 10 }, focal[3] = { 0, 0, 0 };
  test::Pipeline p(scene, test::MakeCamera(eye, focal));
  Configure(p, within);
  p.Extractor->Update();
  const long long pairs = p.Extractor->GetNumberOfIntersectionPairs();
  const vtkIdType triangles = p.Surface->GetOutput()->GetNumberOfPolys();
  if (pairs > 200LL * triangles)
  {
    std::cerr << what << ": " << pairs << " candidate pairs looked at for " << triangles
              << " triangles" << std::endl;
    ++test::Failures();
  }
  auto found = Found(p.Extractor->GetOutput());
  const auto oracle = BruteForce(p.Surface->GetOutput(), within);
  auto compare = [&](const std::set<std::pair<vtkIdType, vtkIdType>>& expected, const char* how)
  {
    if (found != expected)
    {
      std::cerr << what << " (" << how << "): " << found.size() << " pairs found, the oracle "
                << expected.size() << std::endl;
    }
    CHECK(found == expected);
  };
  compare(oracle, within ? "within objects too" : "between objects");
  const size_t all = found.size();
  if (!within)
  {
    return { all, 0 };
  }
  vtkDataArray* obj = p.Surface->GetOutput()->GetCellData()->GetArray("ObjectId");
  std::set<std::pair<vtkIdType, vtkIdType>> between;
  for (const auto& pr : oracle)
  {
    if (obj->GetComponent(pr.first, 0) != obj->GetComponent(pr.second, 0))
    {
      between.insert(pr);
    }
  }
  p.Extractor->SetIntersectionsWithinObjects(false);
  p.Extractor->Update();
  found = Found(p.Extractor->GetOutput());
  compare(between, "between objects");
  return { found.size(), all };
}
}

int TestSurfaceIntersections(int, char*[])
{
  // ---- Two spheres of radius 1, centres 1.2 apart: one closed circle at x = 0.6 of
  // radius 0.8; unequal spheres (radius 1 and 0.7, 1.1 apart) too.
  for (const auto& c : { std::array<double, 4>{ 1.0, 1.2, 1.0, 64 }, { 1.0, 1.1, 0.7, 47 } })
  {
    const double r1 = c[0], d = c[1], r2 = c[2];
    auto scene = Scene({ Sphere(0, r1, 64), Sphere(d, r2, static_cast<int>(c[3])) });
    const double eye[3] = { 0.3, 0.2, 10 }, focal[3] = { 0.5, 0, 0 };
    test::Pipeline p(scene, test::MakeCamera(eye, focal));
    Configure(p, false);
    p.Chainer->Update();
    vtkPolyData* paths = p.Chainer->GetOutput();
    CHECK_EQ(paths->GetNumberOfCells(), 1);
    CHECK_EQ(paths->GetCellData()->GetArray("Closed")->GetComponent(0, 0), 1.0);
    const double x0 = (d * d + r1 * r1 - r2 * r2) / (2 * d), radius = std::sqrt(r1 * r1 - x0 * x0);
    double worstX = 0, worstR = 0;
    for (vtkIdType i = 0; i < paths->GetNumberOfPoints(); ++i)
    {
      double x[3];
      paths->GetPoint(i, x);
      worstX = std::max(worstX, std::fabs(x[0] - x0));
      worstR = std::max(worstR, std::fabs(std::hypot(x[1], x[2]) - radius));
    }
    CHECK(worstR <= 0.005 * radius);
    CHECK(worstX <= 0.005 * radius);
    // Seen from +z, the half nearer the eye is visible, the far half hidden by the spheres.
    vtkPolyData* out = p.Run();
    const double visible = test::Length(out, 1, vtkFeatureLineExtractor::INTERSECTION);
    const double hidden = test::Length(out, 0, vtkFeatureLineExtractor::INTERSECTION);
    CHECK(std::fabs(visible - hidden) < 0.1 * (visible + hidden));
    CHECK(std::fabs(visible + hidden - 2 * M_PI * radius) < 0.01 * 2 * M_PI * radius);
    // Not computed again for another camera; computed again (and moved) when an object
    // moves.
    const vtkIdType updates = p.Extractor->GetNumberOfIntersectionUpdates();
    CHECK_EQ(updates, 1);
    p.View->GetCamera()->Azimuth(20);
    p.Run();
    CHECK_EQ(p.Extractor->GetNumberOfIntersectionUpdates(), updates);
    vtkNew<vtkIllustrationObjectHierarchy> h;
    p.Extractor->SetObjectHierarchy(h);
    p.Visibility->SetObjectHierarchy(h);
    const double shift[16] = { 1, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    CHECK_EQ(h->SetTransform("part 1", shift), 1);
    p.Chainer->Update();
    CHECK_EQ(p.Extractor->GetNumberOfIntersectionUpdates(), updates + 1);
    const double x1 = ((d + 0.1) * (d + 0.1) + r1 * r1 - r2 * r2) / (2 * (d + 0.1));
    double far = 0;
    for (vtkIdType i = 0; i < p.Chainer->GetOutput()->GetNumberOfPoints(); ++i)
    {
      far = std::max(far, std::fabs(p.Chainer->GetOutput()->GetPoint(i)[0] - x1));
    }
    CHECK(far <= 0.005 * radius);
    CHECK_EQ(p.Chainer->GetOutput()->GetNumberOfCells(), 1);
    // Apart, they meet nowhere.
    const double away[16] = { 1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    h->SetTransform("part 1", away);
    p.Chainer->Update();
    CHECK_EQ(p.Chainer->GetOutput()->GetNumberOfCells(), 0);
  }

  // ---- Against the brute-force oracle: a coarse sphere through a turned cube, a small
  // sphere inside a large one (no crossing), and a chain of three overlapping spheres.
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetXLength(1.3);
    cube->SetYLength(0.9);
    cube->SetZLength(1.1);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkTransform> turn;
    turn->Translate(0.37, -0.21, 0.13);
    turn->RotateWXYZ(33, 0.3, 0.8, 0.5);
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetTransform(turn);
    moved->SetInputConnection(tri->GetOutputPort());
    moved->Update();
    auto box = vtkSmartPointer<vtkPolyData>::New();
    box->DeepCopy(moved->GetOutput());
    CHECK(Agree(Scene({ Sphere(0, 0.8, 13), box }), false, "sphere and cube").first > 20);
    CHECK_EQ(
      Agree(Scene({ Sphere(0, 1.0, 17), Sphere(0.1, 0.3, 9) }), true, "nested").second, size_t(0));
    // Triangles of three sizes: a fine sphere, a coarse turned box through it, and a floor
    // of two vast triangles through both (the three levels of the pair search).
    vtkNew<vtkPlaneSource> floor;
    floor->SetOrigin(-40, -40, 0.05);
    floor->SetPoint1(40, -40, 0.05);
    floor->SetPoint2(-40, 40, 0.05);
    vtkNew<vtkTriangleFilter> floorTris;
    floorTris->SetInputConnection(floor->GetOutputPort());
    floorTris->Update();
    auto ground = vtkSmartPointer<vtkPolyData>::New();
    ground->DeepCopy(floorTris->GetOutput());
    CHECK(Agree(Scene({ Sphere(0, 0.8, 61), box, ground }), true, "three sizes").first > 100);
    CHECK(Agree(Scene({ Sphere(0, 0.6, 11), Sphere(0.8, 0.5, 14), Sphere(1.5, 0.45, 9) }), false,
            "three")
            .first > 30);
    // Crowded cells: two finely meshed small spheres through each other and through a
    // coarse floor of many more triangles, all within a cell or two of the floor's grid
    // (a detailed part among coarse ones); and a coarse box through a fine sphere, whose
    // large triangles' grid holds the whole sphere in a few cells.
    vtkNew<vtkPlaneSource> tiles;
    tiles->SetOrigin(-1.5, -1.5, 0.013);
    tiles->SetPoint1(1.5, -1.5, 0.013);
    tiles->SetPoint2(-1.5, 1.5, 0.013);
    tiles->SetResolution(50, 50);
    vtkNew<vtkTriangleFilter> tileTris;
    tileTris->SetInputConnection(tiles->GetOutputPort());
    tileTris->Update();
    auto tiled = vtkSmartPointer<vtkPolyData>::New();
    tiled->DeepCopy(tileTris->GetOutput());
    CHECK(Agree(Scene({ tiled, Sphere(0.011, 0.04, 32), Sphere(0.042, 0.035, 31) }), true,
            "crowded cell")
            .first > 100);
    CHECK(Agree(Scene({ Sphere(0, 0.8, 61), box }), false, "coarse box, fine sphere").first > 100);
  }

  // ---- A CAD shaft through a plate whose top face holds a ring of the shaft's vertices
  // exactly: the crossing ends at those vertices, named by them, and closes into one loop.
  {
    const int n = 24;
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> tris;
    const double z[3] = { -0.5, 0.0, 1.0 };
    for (double h : z)
    {
      for (int i = 0; i < n; ++i)
      {
        pts->InsertNextPoint(0.4 * std::cos(2 * M_PI * i / n), 0.4 * std::sin(2 * M_PI * i / n), h);
      }
    }
    for (int ring = 0; ring < 2; ++ring)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = ring * n + i, b = ring * n + (i + 1) % n, c = a + n, e = b + n;
        const vtkIdType t1[3] = { a, b, e }, t2[3] = { a, e, c };
        tris->InsertNextCell(3, t1);
        tris->InsertNextCell(3, t2);
      }
    }
    auto shaft = vtkSmartPointer<vtkPolyData>::New();
    shaft->SetPoints(pts);
    shaft->SetPolys(tris);
    vtkNew<vtkCubeSource> plate;
    plate->SetBounds(-2, 2, -2, 2, -1, 0);
    vtkNew<vtkTriangleFilter> plateTris;
    plateTris->SetInputConnection(plate->GetOutputPort());
    plateTris->Update();
    auto slab = vtkSmartPointer<vtkPolyData>::New();
    slab->DeepCopy(plateTris->GetOutput());
    const double eye[3] = { 1, 2, 5 }, focal[3] = { 0, 0, 0 };
    test::Pipeline p(Scene({ shaft, slab }), test::MakeCamera(eye, focal));
    Configure(p, false);
    p.Chainer->Update();
    vtkPolyData* paths = p.Chainer->GetOutput();
    CHECK_EQ(paths->GetNumberOfCells(), 1);
    CHECK(paths->GetNumberOfCells() == 1 &&
      paths->GetCellData()->GetArray("Closed")->GetComponent(0, 0) == 1.0);
    double worst = 0;
    for (vtkIdType i = 0; i < paths->GetNumberOfPoints(); ++i)
    {
      const double* x = paths->GetPoint(i);
      worst = std::max({ worst, std::fabs(x[2]), std::fabs(std::hypot(x[0], x[1]) - 0.4) });
    }
    CHECK(worst < 1e-12);
  }

  // ---- Real meshes, one object per connected part: gears on a shaft, meshing gears, the
  // teapot's spout and handle through its body (within one object too).
  const std::string data = test::DataDir();
  if (!test::Exists(data + "/meshes/qt_gears_scene.ply"))
  {
    std::cerr << "shared data not found at " << data << "; real-mesh checks skipped" << std::endl;
    return test::Failures() ? EXIT_FAILURE : 125;
  }
  for (const char* name : { "qt_gears_scene", "mcad_double_helix_gears", "utah_teapot" })
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName((data + "/meshes/" + name + ".ply").c_str());
    vtkNew<vtkConnectedPartsFilter> parts;
    parts->SetInputConnection(reader->GetOutputPort());
    parts->Update();
    const auto counts = Agree(parts->GetOutputDataObject(0), true, name);
    CHECK(counts.second >= counts.first);
    if (std::string(name) != "mcad_double_helix_gears")
    {
      CHECK(counts.second > 0);
    }
  }
  return test::Result("TestSurfaceIntersections");
}
