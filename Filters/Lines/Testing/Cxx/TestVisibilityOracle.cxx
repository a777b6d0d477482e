// SPDX-License-Identifier: BSD-3-Clause
// Visibility against an independent oracle: on real meshes, every point of the output
// (and three more inside every segment) that lies more than 1.5 pixels away from a
// visibility change must agree with a brute-force double-precision ray test against
// every triangle of the scene, with no triangle ignored (the triangles containing the
// point meet the ray at t = 0, below the oracle's tiny minimum distance).
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkIllustrationProjection.h"
#include "vtkMath.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"

#include <array>
#include <cstdlib>
#include <vector>

namespace
{
// Does the segment from p towards the eye (length `dist`, direction `d`) cross the
// triangle (a, b, c) at a parameter t in (tmin, dist)? Möller-Trumbore in double.
double LastT = 0;
bool Crosses(const double p[3], const double d[3], double tmin, double dist, const double* a,
  const double* b, const double* c)
{
  double e1[3], e2[3], h[3], s[3], q[3];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
    s[k] = p[k] - a[k];
  }
  vtkMath::Cross(d, e2, h);
  const double det = vtkMath::Dot(e1, h);
  if (std::fabs(det) < 1e-300)
  {
    return false;
  }
  const double f = 1.0 / det;
  const double u = f * vtkMath::Dot(s, h);
  if (u < 0.0 || u > 1.0)
  {
    return false;
  }
  vtkMath::Cross(s, e1, q);
  const double v = f * vtkMath::Dot(d, q);
  if (v < 0.0 || u + v > 1.0)
  {
    return false;
  }
  const double t = f * vtkMath::Dot(e2, q);
  LastT = t;
  return t > tmin && t < dist;
}

int Check(const std::string& file, const double eyeOffset[3], double minimumPiece = 0.0)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  double b[6];
  mesh->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  const double eye[3] = { c[0] + eyeOffset[0] * r, c[1] + eyeOffset[1] * r,
    c[2] + eyeOffset[2] * r };
  auto cam = test::MakeCamera(eye, c);
  const int size = 800;
  test::Pipeline p(mesh, cam, size, size);
  // Keep every piece: slivers under half a pixel are otherwise merged into their
  // neighbours on purpose, which the oracle would count as disagreement.
  p.Visibility->SetMinimumPieceLength(minimumPiece);
  vtkPolyData* out = p.Run();
  vtkPolyData* surface = p.Surface->GetOutput();
  const vtkIllustration::Projection proj(cam, size, size);

  // Triangles of the scene, in double.
  std::vector<std::array<double, 9>> tris;
  {
    vtkIdType n;
    const vtkIdType* ids;
    for (surface->GetPolys()->InitTraversal(); surface->GetPolys()->GetNextCell(n, ids);)
    {
      std::array<double, 9> t;
      for (int k = 0; k < 3; ++k)
      {
        surface->GetPoint(ids[k], &t[3 * k]);
      }
      tris.push_back(t);
    }
  }
  // Image positions of the visibility changes (ends of pieces inside a path).
  std::vector<std::array<double, 2>> changes;
  vtkDataArray* vis = out->GetCellData()->GetArray("Visible");
  vtkIdType n;
  const vtkIdType* ids;
  for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids);)
  {
    for (vtkIdType end : { ids[0], ids[n - 1] })
    {
      double x[3], px, py;
      out->GetPoint(end, x);
      if (proj.ToImage(x, px, py))
      {
        changes.push_back({ px, py });
      }
    }
  }
  const double diag = 2 * r;
  int checked = 0, disagree = 0;
  vtkIdType cell = 0;
  for (out->GetLines()->InitTraversal(); out->GetLines()->GetNextCell(n, ids); ++cell)
  {
    const bool visible = vis->GetComponent(cell, 0) != 0;
    // Points along every segment: its start and three points inside it.
    std::vector<std::array<double, 3>> probes;
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double a[3], e[3];
      out->GetPoint(ids[i], a);
      out->GetPoint(ids[i + 1], e);
      for (double u : { 0.0, 0.25, 0.5, 0.75 })
      {
        probes.push_back(
          { a[0] + u * (e[0] - a[0]), a[1] + u * (e[1] - a[1]), a[2] + u * (e[2] - a[2]) });
      }
    }
    for (auto& probe : probes)
    {
      double* x = probe.data();
      double px, py;
      if (!proj.ToImage(x, px, py))
      {
        continue;
      }
      bool nearChange = false;
      for (const auto& ch : changes)
      {
        nearChange |= std::hypot(ch[0] - px, ch[1] - py) < 1.5;
      }
      if (nearChange)
      {
        continue;
      }
      double d[3], dist;
      proj.TowardsViewer(x, d, dist);
      // Triangles that contain the point (its own faces) are not occluders.
      bool hidden = false;
      size_t hit = 0;
      for (size_t ti = 0; ti < tris.size() && !hidden; ++ti)
      {
        const auto& t = tris[ti];
        if (Crosses(x, d, 1e-6 * diag, dist, &t[0], &t[3], &t[6]))
        {
          hidden = true;
          hit = ti;
        }
      }
      ++checked;
      if (hidden == visible)
      {
        ++disagree;
        if (std::getenv("ORACLE_VERBOSE"))
        {
          std::cerr << "  disagree at (" << x[0] << ", " << x[1] << ", " << x[2] << ") px (" << px
                    << ", " << py << ") ours " << (visible ? "visible" : "hidden") << ", triangle "
                    << hit << " t/diag " << LastT / diag << " type "
                    << out->GetCellData()->GetArray("EdgeType")->GetComponent(cell, 0) << std::endl;
        }
      }
    }
  }
  std::cout << file << ": " << checked << " points checked, " << disagree << " disagree"
            << std::endl;
  CHECK(checked > 200);
  // With every piece kept the two agree everywhere on this machine; allow one point in a
  // thousand for processors whose vector units round Embree's float traversal otherwise.
  CHECK(disagree <= checked / 1000);
  return disagree;
}
}

int TestVisibilityOracle(int, char*[])
{
  const std::string data = test::DataDir();
  if (!test::Exists(data + "/anatomy/foot_bones_26.ply"))
  {
    std::cerr << "shared data not found; skipped" << std::endl;
    return 125;
  }
  const double iso[3] = { 1.6, 1.9, 2.4 }, side[3] = { -3.0, 0.8, 0.6 };
  Check(data + "/anatomy/foot_bones_26.ply", iso);
  Check(data + "/meshes/qt_trefoil_knot.ply", side);
  Check(data + "/meshes/cad_couplingdown.ply", iso);
  Check(data + "/meshes/fandisk.ply", side);
  Check(data + "/meshes/suzanne_quads.ply", iso);
  return test::Result("TestVisibilityOracle");
}
