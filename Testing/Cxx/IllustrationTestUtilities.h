// SPDX-License-Identifier: BSD-3-Clause
// Small helpers shared by the C++ tests: checks that report and count failures,
// the shared data folder, simple scenes and cameras.
#ifndef IllustrationTestUtilities_h
#define IllustrationTestUtilities_h

#include "vtkAbstractArray.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkVariant.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

#define CHECK(cond)                                                                                \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << std::endl;           \
      ++test::Failures();                                                                          \
    }                                                                                              \
  } while (0)

#define CHECK_EQ(a, b)                                                                             \
  do                                                                                               \
  {                                                                                                \
    const auto va = (a);                                                                           \
    const auto vb = (b);                                                                           \
    if (!(va == vb))                                                                               \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK_EQ failed: " #a " == " #b " (" << va    \
                << " vs " << vb << ")" << std::endl;                                               \
      ++test::Failures();                                                                          \
    }                                                                                              \
  } while (0)

#define CHECK_NEAR(a, b, tol)                                                                      \
  do                                                                                               \
  {                                                                                                \
    const double va = (a);                                                                         \
    const double vb = (b);                                                                         \
    if (!(std::fabs(va - vb) <= (tol)))                                                            \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK_NEAR failed: " #a " ~ " #b " (" << va   \
                << " vs " << vb << ", tol " << (tol) << ")" << std::endl;                          \
      ++test::Failures();                                                                          \
    }                                                                                              \
  } while (0)

inline int Result(const char* name)
{
  if (Failures())
  {
    std::cerr << name << ": " << Failures() << " check(s) failed" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << name << ": all checks passed" << std::endl;
  return EXIT_SUCCESS;
}

/// Runs of pipeline stages, in order: 1 for each of `stages`, 0 for the others.
inline std::vector<int> Only(std::initializer_list<int> stages, size_t count)
{
  std::vector<int> runs(count, 0);
  for (int s : stages)
  {
    runs[static_cast<size_t>(s)] = 1;
  }
  return runs;
}

/// Check that two lists of stage runs are equal; print both where they are not.
#define CHECK_RUNS(a, b)                                                                           \
  do                                                                                               \
  {                                                                                                \
    const std::vector<int> va = (a), vb = (b);                                                     \
    if (va != vb)                                                                                  \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": runs differ (got/expected):";                 \
      for (size_t i = 0; i < va.size() && i < vb.size(); ++i)                                      \
      {                                                                                            \
        std::cerr << " " << va[i] << "/" << vb[i];                                                 \
      }                                                                                            \
      std::cerr << std::endl;                                                                      \
      ++test::Failures();                                                                          \
    }                                                                                              \
  } while (0)

/// Records the errors and warnings of the objects it watches (and keeps them off the
/// console): a test of bad input checks the message a user would read.
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Messages.emplace_back(data ? static_cast<const char*>(data) : "");
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  /// Whether a message containing `text` was seen.
  bool Saw(const std::string& text) const
  {
    for (const std::string& m : this->Messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  void Clear() { this->Messages.clear(); }
  std::vector<std::string> Messages;
};

/// The shared test data folder (../shared/data beside the source tree).
inline std::string DataDir()
{
  const char* env = std::getenv("ILLUSTRATION_DATA_DIR");
  return env ? env : ILLUSTRATION_DATA_DIR;
}

inline bool Exists(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

/// Counts cells per value of an integer cell array.
inline std::map<int, int> CountCells(vtkPolyData* pd, const char* array)
{
  std::map<int, int> counts;
  vtkDataArray* a = pd->GetCellData()->GetArray(array);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    ++counts[static_cast<int>(a->GetComponent(i, 0))];
  }
  return counts;
}

/// A camera at `eye` looking at `focal` with +Y up (perspective, 30 degrees).
inline vtkSmartPointer<vtkCamera> MakeCamera(
  const double eye[3], const double focal[3], const double up[3] = nullptr)
{
  auto cam = vtkSmartPointer<vtkCamera>::New();
  cam->SetPosition(eye[0], eye[1], eye[2]);
  cam->SetFocalPoint(focal[0], focal[1], focal[2]);
  if (up)
  {
    cam->SetViewUp(up[0], up[1], up[2]);
  }
  else
  {
    cam->SetViewUp(0, 1, 0);
  }
  cam->SetViewAngle(30);
  cam->OrthogonalizeViewUp();
  return cam;
}

/// One triangle (point ids `tri`) of `points` as a polydata whose cells use 32-bit
/// storage, as a scene surface's (a locator traces such cells in place).
inline vtkSmartPointer<vtkPolyData> OneTriangle(vtkPoints* points, const vtkIdType tri[3])
{
  vtkNew<vtkCellArray> tris;
  tris->Use32BitStorage();
  tris->InsertNextCell(3, tri);
  auto sheet = vtkSmartPointer<vtkPolyData>::New();
  sheet->SetPoints(points);
  sheet->SetPolys(tris);
  return sheet;
}

/// Whether two arrays hold the same values (type, components and every value).
inline bool SameArray(vtkAbstractArray* a, vtkAbstractArray* b)
{
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    a->GetDataType() != b->GetDataType())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    if (!(a->GetVariantValue(i) == b->GetVariantValue(i)))
    {
      return false;
    }
  }
  return true;
}

/// Whether two polydata are the same, value for value: points, every kind of cell
/// (vertices, lines, polygons, strips) and every point and cell array (a differing array
/// is named on the error stream).
inline bool SamePolyData(vtkPolyData* a, vtkPolyData* b)
{
  bool same = a->GetNumberOfPoints() == b->GetNumberOfPoints() &&
    (a->GetNumberOfPoints() == 0 ||
      SameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData()));
  for (int kind = 0; kind < 4; ++kind)
  {
    vtkCellArray* ca = kind == 0 ? a->GetVerts()
      : kind == 1                ? a->GetLines()
      : kind == 2                ? a->GetPolys()
                                 : a->GetStrips();
    vtkCellArray* cb = kind == 0 ? b->GetVerts()
      : kind == 1                ? b->GetLines()
      : kind == 2                ? b->GetPolys()
                                 : b->GetStrips();
    same &= ca->GetNumberOfCells() == cb->GetNumberOfCells() &&
      SameArray(ca->GetConnectivityArray(), cb->GetConnectivityArray()) &&
      SameArray(ca->GetOffsetsArray(), cb->GetOffsetsArray());
  }
  for (vtkFieldData* fa :
    { static_cast<vtkFieldData*>(a->GetPointData()), static_cast<vtkFieldData*>(a->GetCellData()) })
  {
    vtkFieldData* fb = fa == a->GetPointData() ? static_cast<vtkFieldData*>(b->GetPointData())
                                               : static_cast<vtkFieldData*>(b->GetCellData());
    same &= fa->GetNumberOfArrays() == fb->GetNumberOfArrays();
    for (int i = 0; i < fa->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* x = fa->GetAbstractArray(i);
      if (!SameArray(x, fb->GetAbstractArray(x->GetName())))
      {
        std::cerr << "array " << (x->GetName() ? x->GetName() : "(unnamed)") << " differs"
                  << std::endl;
        same = false;
      }
    }
  }
  return same;
}

/// Whether two polydata of lines are the same (SamePolyData).
inline bool SameLines(vtkPolyData* a, vtkPolyData* b)
{
  return SamePolyData(a, b);
}

#if __has_include("vtkFeatureLineExtractor.h") // tests of modules that see Illustration::Lines
} // namespace test
#include "vtkEmbreeOccluderLocator.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationView.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkSceneSurfaceFilter.h"
namespace test
{
/// A feature-line extractor on its scene surface, with a view: scene stage and
/// extractor as one.
struct Extract
{
  vtkNew<vtkIllustrationView> View;
  vtkNew<vtkSceneSurfaceFilter> Surface;
  vtkNew<vtkFeatureLineExtractor> Extractor;
  Extract()
  {
    this->Extractor->SetInputConnection(this->Surface->GetOutputPort());
    this->Extractor->SetView(this->View);
  }
  vtkFeatureLineExtractor* operator->() { return this->Extractor; }
  void SetInputData(vtkDataObject* data) { this->Surface->SetInputData(data); }
  void SetInputConnection(vtkAlgorithmOutput* port) { this->Surface->SetInputConnection(port); }
  void SetCamera(vtkCamera* camera) { this->View->SetCamera(camera); }
  void SetLabelArrayName(const char* name) { this->Surface->SetLabelArrayName(name); }
  vtkPolyData* GetSurfaceOutput() { return this->Surface->GetOutput(); }
};

/// Whether `locator` finds an occluder on the ray from `p` along +z (1) or none (0).
inline int OccludedAlongZ(vtkEmbreeOccluderLocator* locator, const double p[3])
{
  const double up[3] = { 0, 0, 1 };
  return locator->Occluders(p, up, 0.0, HUGE_VAL, nullptr, 0, false, 0.0, -1, nullptr);
}

#if __has_include("vtkPlaneSource.h") && __has_include("vtkSphereSource.h")
} // namespace test
#include "vtkCompositeDataSet.h"
#include "vtkCubeSource.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPlaneSource.h"
#include "vtkSphereSource.h"
namespace test
{
/// Four named objects: a box ("box"), a ball ("ball", `theta` x `phi` facets) and two
/// plates ("left", "right") that meet along an open edge of 8 segments (a seam).
inline vtkSmartPointer<vtkMultiBlockDataSet> BoxBallPlates(int theta, int phi)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.3, 0.2, -1.5);
  sphere->SetRadius(0.8);
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  vtkNew<vtkPlaneSource> left, right;
  left->SetOrigin(-1, -1, -3);
  left->SetPoint1(0, -1, -3);
  left->SetPoint2(-1, 1, -3);
  left->SetResolution(4, 8);
  right->SetOrigin(0, -1, -3);
  right->SetPoint1(1, -1, -3);
  right->SetPoint2(0, 1, -3);
  right->SetResolution(3, 8);
  vtkPolyDataAlgorithm* sources[4] = { cube, sphere, left, right };
  const char* names[4] = { "box", "ball", "left", "right" };
  auto scene = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (unsigned int i = 0; i < 4; ++i)
  {
    sources[i]->Update();
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->DeepCopy(sources[i]->GetOutput());
    scene->SetBlock(i, pd);
    scene->GetMetaData(i)->Set(vtkCompositeDataSet::NAME(), names[i]);
  }
  return scene;
}
#endif

/// The line stages run on one input: scene surface -> extract -> chain -> visibility,
/// all with one view (camera, image size).
struct Pipeline
{
  vtkNew<vtkIllustrationView> View;
  vtkNew<vtkSceneSurfaceFilter> Surface;
  vtkNew<vtkFeatureLineExtractor> Extractor;
  vtkNew<vtkFeatureLineChainer> Chainer;
  vtkNew<vtkLineVisibilityFilter> Visibility;

  Pipeline(vtkDataObject* input, vtkCamera* camera, int w = 1024, int h = 1024)
  {
    this->View->SetCamera(camera);
    this->View->SetImageSize(w, h);
    this->Surface->SetInputData(input);
    this->Extractor->SetInputConnection(this->Surface->GetOutputPort());
    this->Extractor->SetView(this->View);
    this->Chainer->SetInputConnection(this->Extractor->GetOutputPort());
    this->Visibility->SetInputConnection(this->Chainer->GetOutputPort());
    this->Visibility->SetOccluderConnection(this->Surface->GetOutputPort());
    this->Visibility->SetView(this->View);
  }
  vtkPolyData* Run()
  {
    this->Visibility->Update();
    return this->Visibility->GetOutput();
  }
};
#endif

/// Total length of the cells with Visible == visible and, if type >= 0, that EdgeType.
inline double Length(vtkPolyData* pd, int visible, int type = -1)
{
  vtkDataArray* vis = pd->GetCellData()->GetArray("Visible");
  vtkDataArray* et = pd->GetCellData()->GetArray("EdgeType");
  double total = 0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType c = 0;
  vtkCellArray* lines = pd->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(n, ids); ++c)
  {
    if (vis && static_cast<int>(vis->GetComponent(c, 0)) != visible)
    {
      continue;
    }
    if (type >= 0 && et && static_cast<int>(et->GetComponent(c, 0)) != type)
    {
      continue;
    }
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double a[3], b[3];
      pd->GetPoint(ids[i], a);
      pd->GetPoint(ids[i + 1], b);
      total += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  return total;
}
}

#endif
