// SPDX-License-Identifier: BSD-3-Clause
// Coherence across frames (paper 001, section 5): the paths anchored on the model
// (creases, boundaries, borders) keep their PathId, points and PathParameter exactly
// under a camera orbit and, up to rounding, under a rigid motion of their object; the
// contours' parameterization is measured on a slow orbit (the share of contour length
// whose PathParameter jumps by more than one pixel between consecutive frames) and
// held below a bound.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationProjection.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

struct Path
{
  int Type = 0;
  std::vector<Vec> Points;
  std::vector<double> Parameters;
};

// The chainer's paths of the anchored types, by PathId.
std::map<int, Path> AnchoredPaths(vtkPolyData* chained)
{
  std::map<int, Path> out;
  vtkDataArray* ids = chained->GetCellData()->GetArray("PathId");
  vtkDataArray* types = chained->GetCellData()->GetArray("EdgeType");
  vtkDataArray* s = chained->GetPointData()->GetArray("PathParameter");
  vtkIdType n;
  const vtkIdType* pts;
  vtkIdType c = 0;
  for (chained->GetLines()->InitTraversal(); chained->GetLines()->GetNextCell(n, pts); ++c)
  {
    const int type = static_cast<int>(types->GetComponent(c, 0));
    if (type == vtkFeatureLineExtractor::CONTOUR || type == vtkFeatureLineExtractor::SMOOTH_CONTOUR)
    {
      continue;
    }
    Path& p = out[static_cast<int>(ids->GetComponent(c, 0))];
    p.Type = type;
    for (vtkIdType i = 0; i < n; ++i)
    {
      Vec x;
      chained->GetPoint(pts[i], x.data());
      p.Points.push_back(x);
      p.Parameters.push_back(s->GetComponent(pts[i], 0));
    }
  }
  return out;
}

vtkSmartPointer<vtkCamera> Orbit(
  const double center[3], double radius, double azimuth, double elevation)
{
  const double a = vtkMath::RadiansFromDegrees(azimuth), e = vtkMath::RadiansFromDegrees(elevation);
  const double eye[3] = { center[0] + radius * std::cos(e) * std::sin(a),
    center[1] + radius * std::sin(e), center[2] + radius * std::cos(e) * std::cos(a) };
  return test::MakeCamera(eye, center);
}

vtkSmartPointer<vtkPolyData> Foot(const std::string& dir)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName((dir + "/Examples/Data/foot_bones_26.ply").c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  return pd;
}

// ---- Anchored paths: identical in every view of an orbit.
void AnchoredUnderOrbit(vtkPolyData* mesh)
{
  double b[6], c[3];
  mesh->GetBounds(b);
  for (int k = 0; k < 3; ++k)
  {
    c[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
  }
  const double radius =
    3 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]));
  test::Pipeline p(mesh, Orbit(c, radius, 0, 20));
  p.Chainer->Update();
  const std::map<int, Path> first = AnchoredPaths(p.Chainer->GetOutput());
  CHECK(first.size() > 50);
  int identical = 0, views = 0;
  for (double az = 15; az < 360; az += 15)
  {
    p.View->SetCamera(Orbit(c, radius, az, 20 + 40 * std::sin(vtkMath::RadiansFromDegrees(az))));
    p.Chainer->Update();
    const std::map<int, Path> now = AnchoredPaths(p.Chainer->GetOutput());
    bool same = now.size() == first.size();
    for (auto it = now.begin(), jt = first.begin(); same && it != now.end(); ++it, ++jt)
    {
      same = it->first == jt->first && it->second.Type == jt->second.Type &&
        it->second.Points == jt->second.Points && it->second.Parameters == jt->second.Parameters;
    }
    identical += same;
    ++views;
  }
  CHECK_EQ(identical, views);
}

// ---- Anchored paths under a rigid motion: the same ids, the moved points, the same
// parameters (up to rounding).
void AnchoredUnderMotion(vtkPolyData* mesh)
{
  vtkNew<vtkMultiBlockDataSet> scene;
  scene->SetBlock(0, mesh);
  scene->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "foot");
  double b[6], c[3];
  mesh->GetBounds(b);
  for (int k = 0; k < 3; ++k)
  {
    c[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
  }
  const double size = b[1] - b[0] + b[3] - b[2] + b[5] - b[4];
  test::Pipeline p(scene, Orbit(c, 3 * size, 30, 20));
  vtkNew<vtkIllustrationObjectHierarchy> h;
  p.Extractor->SetObjectHierarchy(h);
  p.Chainer->Update();
  const std::map<int, Path> before = AnchoredPaths(p.Chainer->GetOutput());
  vtkNew<vtkTransform> t;
  t->Translate(0.1 * size, -0.05 * size, 0.02 * size);
  t->RotateWXYZ(35, 0.3, 1, 0.2);
  h->SetTransform("foot", t->GetMatrix());
  p.Chainer->Update();
  const std::map<int, Path> after = AnchoredPaths(p.Chainer->GetOutput());
  CHECK_EQ(after.size(), before.size());
  double worstPoint = 0, worstParameter = 0;
  bool sameIds = after.size() == before.size();
  for (auto it = after.begin(), jt = before.begin(); sameIds && it != after.end(); ++it, ++jt)
  {
    sameIds = it->first == jt->first && it->second.Points.size() == jt->second.Points.size();
    for (size_t i = 0; sameIds && i < it->second.Points.size(); ++i)
    {
      double moved[3];
      t->TransformPoint(jt->second.Points[i].data(), moved);
      worstPoint = std::max(
        worstPoint, std::sqrt(vtkMath::Distance2BetweenPoints(moved, it->second.Points[i].data())));
      worstParameter =
        std::max(worstParameter, std::fabs(it->second.Parameters[i] - jt->second.Parameters[i]));
    }
  }
  CHECK(sameIds);
  CHECK(worstPoint <= 1e-9 * size);
  CHECK(worstParameter <= 1e-9 * size);
}

// ---- Contours on a slow orbit: the share of contour length (in pixels) whose
// PathParameter, at the nearest contour point of the previous frame (within 1.5
// pixels), differs by more than one pixel.
double ContourJumpShare(vtkPolyData* mesh, double step, int frames, int size, bool smooth,
  double& grossShare, bool follow = false)
{
  double b[6], c[3];
  mesh->GetBounds(b);
  for (int k = 0; k < 3; ++k)
  {
    c[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
  }
  const double radius = 2.5 * (b[1] - b[0] + b[3] - b[2] + b[5] - b[4]) / 3;
  test::Pipeline p(mesh, Orbit(c, radius, 0, 15), size, size);
  p.Extractor->SetExtractSmoothContours(smooth);
  p.Extractor->SetExtractContours(!smooth);
  p.Chainer->SetFollowPreviousContours(follow);
  const int type =
    smooth ? vtkFeatureLineExtractor::SMOOTH_CONTOUR : vtkFeatureLineExtractor::CONTOUR;
  struct Sample
  {
    double X, Y, S, Weight, PixelsPerUnit;
  };
  auto samples = [&](std::vector<Sample>& out)
  {
    out.clear();
    p.Chainer->Update();
    vtkPolyData* pd = p.Chainer->GetOutput();
    vtkIllustration::Projection proj(p.View);
    vtkDataArray* types = pd->GetCellData()->GetArray("EdgeType");
    vtkDataArray* s = pd->GetPointData()->GetArray("PathParameter");
    vtkIdType n;
    const vtkIdType* pts;
    vtkIdType cell = 0;
    for (pd->GetLines()->InitTraversal(); pd->GetLines()->GetNextCell(n, pts); ++cell)
    {
      if (types->GetComponent(cell, 0) != type)
      {
        continue;
      }
      for (vtkIdType i = 0; i + 1 < n; ++i)
      {
        double a[3], e[3], ax, ay, ex, ey;
        pd->GetPoint(pts[i], a);
        pd->GetPoint(pts[i + 1], e);
        proj.ToImage(a, ax, ay);
        proj.ToImage(e, ex, ey);
        const double pixels = std::hypot(ex - ax, ey - ay);
        const double world = std::sqrt(vtkMath::Distance2BetweenPoints(a, e));
        if (!(world > 0))
        {
          continue;
        }
        // Samples every half pixel along the segment, the parameter interpolated.
        const int k = std::max(1, static_cast<int>(std::ceil(2 * pixels)));
        const double sa = s->GetComponent(pts[i], 0), se = s->GetComponent(pts[i + 1], 0);
        for (int j = 0; j < k; ++j)
        {
          const double u = (j + 0.5) / k;
          out.push_back({ ax + u * (ex - ax), ay + u * (ey - ay), sa + u * (se - sa), pixels / k,
            pixels / world });
        }
      }
    }
  };
  std::vector<Sample> previous, current;
  samples(previous);
  double matched = 0, jumped = 0;
  double gross = 0;
  for (int f = 1; f < frames; ++f)
  {
    p.View->SetCamera(Orbit(c, radius, f * step, 15));
    samples(current);
    std::unordered_map<long long, std::vector<size_t>> grid;
    auto key = [](double x, double y)
    {
      return static_cast<long long>(std::floor(x / 2)) * 1000003LL +
        static_cast<long long>(std::floor(y / 2));
    };
    for (size_t i = 0; i < previous.size(); ++i)
    {
      grid[key(previous[i].X, previous[i].Y)].push_back(i);
    }
    for (const Sample& q : current)
    {
      double best = 1.5 * 1.5;
      const Sample* found = nullptr;
      for (int dx = -1; dx <= 1; ++dx)
      {
        for (int dy = -1; dy <= 1; ++dy)
        {
          auto it = grid.find(key(q.X + 2 * dx, q.Y + 2 * dy));
          if (it == grid.end())
          {
            continue;
          }
          for (size_t i : it->second)
          {
            const double d2 = (previous[i].X - q.X) * (previous[i].X - q.X) +
              (previous[i].Y - q.Y) * (previous[i].Y - q.Y);
            if (d2 < best)
            {
              best = d2;
              found = &previous[i];
            }
          }
        }
      }
      if (found)
      {
        matched += q.Weight;
        const double jump = std::fabs(q.S - found->S) * q.PixelsPerUnit;
        if (jump > 1.0)
        {
          jumped += q.Weight;
        }
        if (jump > 10.0)
        {
          gross += q.Weight;
        }
      }
    }
    std::swap(previous, current);
  }
  grossShare = matched > 0 ? gross / matched : 1.0;
  return matched > 0 ? jumped / matched : 1.0;
}
}

int TestFrameCoherence(int, char*[])
{
  vtkSmartPointer<vtkPolyData> foot = Foot(ILLUSTRATION_SOURCE_DIR);
  CHECK(foot->GetNumberOfPolys() > 1000);
  AnchoredUnderOrbit(foot);
  AnchoredUnderMotion(foot);

  // Contours: a sphere (one loop that slides over the surface) and the foot.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  sphere->Update();
  // Measured on this machine (user guide, "Coherence"): mesh contours 30.0% (sphere) and
  // 41.0% (foot bones) of their length move their parameter by more than 1 pixel per
  // half degree, 19.4% and 19.1% by more than 10 pixels (where a contour changes its
  // first edge); smooth contours of the sphere 52.6% (52.4%), their loops starting
  // wherever their first face is. The bounds hold those figures with a small margin.
  double sphereGross = 0, footGross = 0, gross = 0;
  const double sphereShare =
    ContourJumpShare(sphere->GetOutput(), 0.5, 20, 800, false, sphereGross);
  const double footShare = ContourJumpShare(foot, 0.5, 20, 800, false, footGross);
  const double sphereSmooth = ContourJumpShare(sphere->GetOutput(), 0.5, 20, 800, true, gross);
  std::cout << "contour length whose parameter jumps by more than 1 (10) px per 0.5 degree of "
            << "orbit: sphere " << 100 * sphereShare << "% (" << 100 * sphereGross
            << "%), foot bones " << 100 * footShare << "% (" << 100 * footGross
            << "%); smooth contours of the sphere " << 100 * sphereSmooth << "% (" << 100 * gross
            << "%)" << std::endl;
  CHECK(sphereShare <= 0.33);
  CHECK(footShare <= 0.44);
  CHECK(sphereGross <= 0.22);
  CHECK(footGross <= 0.22);
  CHECK(sphereSmooth <= 0.56);
  // The same with contours that follow the previous frame's parameterisation.
  double sphereGrossF = 0, footGrossF = 0, grossF = 0;
  const double sphereShareF =
    ContourJumpShare(sphere->GetOutput(), 0.5, 20, 800, false, sphereGrossF, true);
  const double footShareF = ContourJumpShare(foot, 0.5, 20, 800, false, footGrossF, true);
  const double sphereSmoothF =
    ContourJumpShare(sphere->GetOutput(), 0.5, 20, 800, true, grossF, true);
  std::cout << "following the previous frame: sphere " << 100 * sphereShareF << "% ("
            << 100 * sphereGrossF << "%), foot bones " << 100 * footShareF << "% ("
            << 100 * footGrossF << "%); smooth contours of the sphere " << 100 * sphereSmoothF
            << "% (" << 100 * grossF << "%)" << std::endl;
  // Measured: 25.3% (12.0%), 41.0% (19.4%), 0.003% (0.003%): the loops of smooth
  // contours keep their parameter; open mesh contours can only keep their direction.
  CHECK(sphereShareF <= 0.28);
  CHECK(sphereGrossF <= 0.14);
  CHECK(footShareF <= 0.44);
  CHECK(footGrossF <= 0.22);
  CHECK(sphereSmoothF <= 0.01);
  CHECK(grossF <= 0.01);
  return test::Result("TestFrameCoherence");
}
