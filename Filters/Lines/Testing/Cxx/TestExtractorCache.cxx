// SPDX-License-Identifier: BSD-3-Clause
// vtkFeatureLineExtractor keeps the view-independent classification of the edges between
// executions: after every change (camera, settings, hierarchy, input), a long-lived
// extractor gives exactly what a fresh one gives.
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"

#include <functional>
#include <string>
#include <tuple>

namespace
{
// A box, a ball, two plates that meet along an open edge (a seam) and a fin of three
// triangles on one edge (non-manifold), with part labels.
vtkSmartPointer<vtkMultiBlockDataSet> Scene()
{
  auto scene = test::BoxBallPlates(24, 12);
  const double corners[5][3] = { { 1.5, -0.5, 0 }, { 1.5, 0.5, 0 }, { 2.2, 0, 0.3 },
    { 2.0, 0, -0.6 }, { 1.1, 0.1, -0.5 } };
  vtkNew<vtkPoints> pts;
  for (const auto& p : corners)
  {
    pts->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> tris;
  for (vtkIdType apex : { 2, 3, 4 })
  {
    const vtkIdType t[3] = { 0, 1, apex };
    tris->InsertNextCell(3, t);
  }
  vtkNew<vtkPolyData> fin;
  fin->SetPoints(pts);
  fin->SetPolys(tris);
  scene->SetBlock(4, fin);
  scene->GetMetaData(4u)->Set(vtkCompositeDataSet::NAME(), "fin");
  for (unsigned int i = 0; i < 5; ++i)
  {
    auto* pd = vtkPolyData::SafeDownCast(scene->GetBlock(i));
    vtkNew<vtkDoubleArray> part; // the ball's halves are two parts: a border between them
    part->SetName("part");
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    {
      part->InsertNextValue(i == 1 ? static_cast<double>(c % 2) : 0.0);
    }
    pd->GetCellData()->AddArray(part);
  }
  return scene;
}

struct Extraction
{
  test::Extract E;
  vtkNew<vtkIllustrationObjectHierarchy> Hierarchy;
  Extraction(vtkDataObject* scene, vtkCamera* camera)
  {
    this->E.SetInputData(scene);
    this->E.SetCamera(camera);
    this->E.SetLabelArrayName("part");
    this->E->SetObjectHierarchy(this->Hierarchy);
  }
  vtkPolyData* Run()
  {
    this->E->Update();
    return this->E->GetOutput();
  }
};
}

int TestExtractorCache(int, char*[])
{
  const double eye[3] = { 2, 3, 8 }, focal[3] = { 0, 0, -1 };
  auto camera = test::MakeCamera(eye, focal);
  auto scene = Scene();
  Extraction kept(scene, camera);
  kept.Run();

  // Each change, then the kept extractor against a fresh one with the same settings.
  // The number says whether the edges are classified again (1) or kept (0).
  const std::vector<std::tuple<std::string, int, std::function<void(Extraction&)>>> changes = {
    { "a camera move", 0, [&](Extraction&) { camera->Azimuth(25); } },
    { "another crease angle", 1, [](Extraction& x) { x.E->SetCreaseAngle(20); } },
    { "no borders", 1, [](Extraction& x) { x.E->ExtractBordersOff(); } },
    { "no creases", 1, [](Extraction& x) { x.E->ExtractCreasesOff(); } },
    { "no boundaries", 1, [](Extraction& x) { x.E->ExtractBoundariesOff(); } },
    { "everything again", 1,
      [](Extraction& x)
      {
        x.E->ExtractBordersOn();
        x.E->ExtractCreasesOn();
        x.E->ExtractBoundariesOn();
      } },
    { "no non-manifold edges", 1, [](Extraction& x) { x.E->ExtractNonManifoldOff(); } },
    { "non-manifold edges again", 1, [](Extraction& x) { x.E->ExtractNonManifoldOn(); } },
    { "no contours", 0, [](Extraction& x) { x.E->ExtractContoursOff(); } },
    { "contours again, a camera move", 0,
      [&](Extraction& x)
      {
        x.E->ExtractContoursOn();
        camera->Elevation(15);
        camera->OrthogonalizeViewUp();
      } },
    { "the ball hidden", 1, [](Extraction& x) { x.Hierarchy->SetVisibility("ball", false); } },
    { "the ball shown, a plate moved off its seam", 1,
      [](Extraction& x)
      {
        x.Hierarchy->SetVisibility("ball", true);
        const double m[16] = { 1, 0, 0, 0.2, 0, 1, 0, 0, 0, 0, 1, 0.1, 0, 0, 0, 1 };
        x.Hierarchy->SetTransform("right", m);
      } },
    { "another label array", 1, [](Extraction& x) { x.E.SetLabelArrayName(nullptr); } },
    { "the input changed", 1,
      [&](Extraction&)
      {
        auto* box = vtkPolyData::SafeDownCast(scene->GetBlock(0));
        double p[3];
        box->GetPoint(0, p);
        box->GetPoints()->SetPoint(0, p[0] - 0.3, p[1], p[2]);
        box->GetPoints()->Modified();
        box->Modified();
        scene->Modified();
      } },
  };
  for (const auto& change : changes)
  {
    const vtkIdType before = kept.E->GetNumberOfEdgeClassifications();
    std::get<2>(change)(kept);
    vtkPolyData* got = kept.Run();
    CHECK_EQ(kept.E->GetNumberOfEdgeClassifications() - before, std::get<1>(change));
    Extraction fresh(scene, camera);
    fresh.E.SetLabelArrayName(kept.E.Surface->GetLabelArrayName());
    fresh.Hierarchy->DeepCopy(kept.Hierarchy);
    fresh.E->SetCreaseAngle(kept.E->GetCreaseAngle());
    fresh.E->SetExtractBorders(kept.E->GetExtractBorders());
    fresh.E->SetExtractCreases(kept.E->GetExtractCreases());
    fresh.E->SetExtractBoundaries(kept.E->GetExtractBoundaries());
    fresh.E->SetExtractContours(kept.E->GetExtractContours());
    fresh.E->SetExtractNonManifold(kept.E->GetExtractNonManifold());
    vtkPolyData* expected = fresh.Run();
    const bool same = expected->GetNumberOfLines() > 0 && test::SameLines(got, expected);
    if (!same)
    {
      std::cerr << "after " << std::get<0>(change) << ": " << got->GetNumberOfLines() << " lines, "
                << expected->GetNumberOfLines() << " expected" << std::endl;
    }
    CHECK(same);
  }
  return test::Result("TestExtractorCache");
}
