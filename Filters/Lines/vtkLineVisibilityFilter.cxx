// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineVisibilityFilter.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjects.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationProjection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkLineVisibilityFilter);
vtkCxxSetObjectMacro(vtkLineVisibilityFilter, Camera, vtkCamera);

namespace
{
using vtkIllustration::Projection;

// Intersect context extended with the triangles a ray must ignore and, when counting
// surfaces, the distinct hit distances seen so far.
struct RayContext
{
  RTCIntersectContext Context;
  unsigned int Ignore[4];
  int NumIgnore = 0;
  bool Count = false;
  int NumHits = 0;
  float Hits[64];
  float MergeDistance = 0.f;
  // The ray in double precision and the triangles, to confirm Embree's float hits.
  const float* Vertices = nullptr;
  const unsigned int* Indices = nullptr;
  double Org[3], Dir[3];
  double TNear = 0, TFar = 0;
};

// Does the double-precision ray of `rc` cross triangle `prim` in (TNear, TFar)? Embree
// works in float: where a line runs along a silhouette the ray grazes the neighbouring
// faces, and float rounding can report hits that are not there.
bool ExactHit(const RayContext* rc, unsigned int prim, double& t)
{
  const unsigned int* tri = rc->Indices + 3 * static_cast<size_t>(prim);
  double a[3], e1[3], e2[3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = rc->Vertices[3 * static_cast<size_t>(tri[0]) + k];
    e1[k] = rc->Vertices[3 * static_cast<size_t>(tri[1]) + k] - a[k];
    e2[k] = rc->Vertices[3 * static_cast<size_t>(tri[2]) + k] - a[k];
  }
  const double* d = rc->Dir;
  const double h[3] = { d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0] };
  const double det = e1[0] * h[0] + e1[1] * h[1] + e1[2] * h[2];
  if (det == 0.0)
  {
    return false;
  }
  const double inv = 1.0 / det;
  const double s[3] = { rc->Org[0] - a[0], rc->Org[1] - a[1], rc->Org[2] - a[2] };
  const double u = inv * (s[0] * h[0] + s[1] * h[1] + s[2] * h[2]);
  const double q[3] = { s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0] };
  const double v = inv * (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]);
  const double eps = 1e-9; // keeps rays through shared edges and vertices
  if (u < -eps || v < -eps || u + v > 1.0 + eps)
  {
    return false;
  }
  t = inv * (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]);
  return t > rc->TNear && t < rc->TFar;
}

void RayFilter(const RTCFilterFunctionNArguments* args)
{
  RayContext* rc = reinterpret_cast<RayContext*>(args->context);
  for (unsigned int i = 0; i < args->N; ++i)
  {
    if (args->valid[i] != -1)
    {
      continue;
    }
    const unsigned int prim = RTCHitN_primID(args->hit, args->N, i);
    bool ignored = false;
    for (int k = 0; k < rc->NumIgnore; ++k)
    {
      ignored |= rc->Ignore[k] == prim;
    }
    if (ignored)
    {
      args->valid[i] = 0;
      continue;
    }
    double exact = 0.0;
    if (rc->Vertices && !ExactHit(rc, prim, exact))
    {
      args->valid[i] = 0;
      continue;
    }
    if (rc->Count)
    {
      // Keep traversing: record the hit and reject it. A ray through a shared edge
      // reports both triangles at the same distance: count them once.
      const float t = rc->Vertices ? static_cast<float>(exact) : RTCRayN_tfar(args->ray, args->N, i);
      bool seen = false;
      for (int k = 0; k < rc->NumHits && !seen; ++k)
      {
        seen = std::fabs(rc->Hits[k] - t) <= rc->MergeDistance;
      }
      if (!seen && rc->NumHits < 64)
      {
        rc->Hits[rc->NumHits++] = t;
      }
      args->valid[i] = 0;
    }
  }
}

// A hash of the occluders' coordinates and triangles.
uint64_t HashBytes(uint64_t h, const void* data, size_t bytes)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= bytes; i += 8)
  {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  for (; i < bytes; ++i)
  {
    h = (h ^ p[i]) * 0x100000001b3ull;
  }
  return h;
}

uint64_t Fingerprint(const std::vector<vtkSmartPointer<vtkPolyData>>& leaves)
{
  uint64_t h = 1469598103934665603ull;
  for (const auto& leaf : leaves)
  {
    vtkDataArray* pts = leaf->GetPoints()->GetData();
    const uint64_t sizes[3] = { static_cast<uint64_t>(pts->GetNumberOfValues()),
      static_cast<uint64_t>(pts->GetDataType()), static_cast<uint64_t>(leaf->GetNumberOfPolys()) };
    h = HashBytes(h, sizes, sizeof(sizes));
    h = HashBytes(h, pts->GetVoidPointer(0), static_cast<size_t>(pts->GetNumberOfValues()) * pts->GetDataTypeSize());
    vtkDataArray* conn = leaf->GetPolys()->GetConnectivityArray();
    h = HashBytes(h, conn->GetVoidPointer(0), static_cast<size_t>(conn->GetNumberOfValues()) * conn->GetDataTypeSize());
  }
  return h;
}

struct OutPoint
{
  vtkIdType Segment; // input segment start (point index within the cell)
  double U;          // parameter along that segment
  int Value;         // surfaces in front (-1 behind the eye)
  bool StartsRun;    // first point of a new piece
};

// Pieces shorter than minLength pixels take the value of a neighbouring piece (the one
// on the far side of a path end, the one both neighbours share, or the longer one),
// and neighbours of equal value are joined. This removes the slivers left where a line
// ends exactly on an occluding contour.
template <typename ScreenFn>
void AbsorbShortPieces(std::vector<OutPoint>& out, double minLength, ScreenFn&& screen)
{
  std::vector<std::vector<OutPoint>> runs;
  for (const OutPoint& op : out)
  {
    if (op.StartsRun || runs.empty())
    {
      runs.emplace_back();
    }
    runs.back().push_back(op);
  }
  if (runs.size() < 2)
  {
    return;
  }
  auto length = [&](const std::vector<OutPoint>& run) {
    double total = 0.0, px = 0, py = 0;
    bool have = false;
    for (const OutPoint& op : run)
    {
      double x, y;
      if (!screen(op, x, y))
      {
        return HUGE_VAL; // behind the eye: never absorbed
      }
      if (have)
      {
        total += std::hypot(x - px, y - py);
      }
      px = x;
      py = y;
      have = true;
    }
    return total;
  };
  std::vector<double> lengths;
  for (const auto& run : runs)
  {
    lengths.push_back(length(run));
  }
  while (runs.size() > 1)
  {
    size_t shortest = 0;
    for (size_t r = 1; r < runs.size(); ++r)
    {
      if (lengths[r] < lengths[shortest])
      {
        shortest = r;
      }
    }
    if (!(lengths[shortest] < minLength))
    {
      break;
    }
    size_t nb;
    if (shortest == 0)
    {
      nb = 1;
    }
    else if (shortest + 1 == runs.size())
    {
      nb = shortest - 1;
    }
    else if (runs[shortest - 1][0].Value == runs[shortest + 1][0].Value)
    {
      nb = shortest - 1;
    }
    else
    {
      nb = lengths[shortest - 1] >= lengths[shortest + 1] ? shortest - 1 : shortest + 1;
    }
    const int value = runs[nb][0].Value;
    for (OutPoint& op : runs[shortest])
    {
      op.Value = value;
    }
    // Join every pair of neighbours that now share a value.
    for (size_t r = 0; r + 1 < runs.size();)
    {
      if (runs[r][0].Value == runs[r + 1][0].Value)
      {
        runs[r].insert(runs[r].end(), runs[r + 1].begin() + 1, runs[r + 1].end());
        lengths[r] += lengths[r + 1];
        runs.erase(runs.begin() + r + 1);
        lengths.erase(lengths.begin() + r + 1);
      }
      else
      {
        ++r;
      }
    }
  }
  out.clear();
  for (auto& run : runs)
  {
    for (size_t k = 0; k < run.size(); ++k)
    {
      run[k].StartsRun = k == 0;
      out.push_back(run[k]);
    }
  }
}
}

struct vtkLineVisibilityFilter::Internals
{
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  vtkMTimeType BuiltFor = 0;
  vtkDataObject* BuiltData = nullptr;
  int BuiltQuality = -1;
  uint64_t Fingerprint = 0;
  double Diagonal = 1.0;
  vtkIdType NumTriangles = 0;
  const float* Vertices = nullptr; // owned by the Embree geometry (alive with Scene)
  const unsigned int* Indices = nullptr;

  ~Internals() { this->Release(); }
  void Release()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
      this->Scene = nullptr;
    }
    this->Vertices = nullptr;
    this->Indices = nullptr;
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
      this->Device = nullptr;
    }
  }
};

//------------------------------------------------------------------------------
vtkLineVisibilityFilter::vtkLineVisibilityFilter()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkLineVisibilityFilter::~vtkLineVisibilityFilter()
{
  this->SetCamera(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLineVisibilityFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  vtkIllustration::AcceptScene(info);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataObject* occluders = vtkDataObject::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfRays = 0;
  this->BuildTime = 0.0;
  this->TraceTime = 0.0;

  std::string why = Projection::Validate(this->Camera);
  if (!why.empty())
  {
    vtkErrorMacro(<< "Cannot compute visibility: " << why << ".");
    return 0;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1)
  {
    vtkErrorMacro(<< "ImageSize must be at least 1 x 1, got " << this->ImageSize[0] << " x "
                  << this->ImageSize[1] << ".");
    return 0;
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  if (!input->GetPoints() || input->GetNumberOfLines() == 0)
  {
    return 1;
  }

  // ---- (Re)build the Embree scene when the occluders changed: same object and time,
  // or else the same content (an upstream filter that re-executes for a new camera
  // produces equal surfaces; the BVH is kept for them).
  Internals& impl = *this->Impl;
  std::vector<vtkSmartPointer<vtkPolyData>> leaves;
  auto addLeaf = [&](vtkPolyData* pd) {
    if (!pd || pd->GetNumberOfPolys() + pd->GetNumberOfStrips() == 0)
    {
      return;
    }
    bool triangles = pd->GetNumberOfStrips() == 0 && pd->GetPolys()->IsHomogeneous() == 3;
    if (triangles)
    {
      leaves.emplace_back(pd);
      return;
    }
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(pd);
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    leaves.emplace_back(tri->GetOutput());
  };
  const vtkMTimeType occluderTime = occluders ? occluders->GetMTime() : 0;
  const bool sameObject = impl.Scene && impl.BuiltData == occluders && impl.BuiltFor == occluderTime &&
    impl.BuiltQuality == this->BuildQuality;
  uint64_t fingerprint = 0;
  if (!sameObject)
  {
    if (auto* pd = vtkPolyData::SafeDownCast(occluders))
    {
      addLeaf(pd);
    }
    else if (auto* cds = vtkCompositeDataSet::SafeDownCast(occluders))
    {
      auto it = vtk::TakeSmartPointer(cds->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        addLeaf(vtkPolyData::SafeDownCast(it->GetCurrentDataObject()));
      }
    }
    fingerprint = Fingerprint(leaves);
  }
  if (!sameObject &&
    (!impl.Scene || impl.Fingerprint != fingerprint || impl.BuiltQuality != this->BuildQuality))
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    impl.Release();
    const std::string config =
      "threads=" + std::to_string(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
    impl.Device = rtcNewDevice(config.c_str());
    if (!impl.Device)
    {
      vtkErrorMacro(<< "Cannot create an Embree device (error " << rtcGetDeviceError(nullptr)
                    << ").");
      return 0;
    }
    impl.Scene = rtcNewScene(impl.Device);
    rtcSetSceneFlags(impl.Scene,
      static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
    const RTCBuildQuality quality = this->BuildQuality == HIGH_QUALITY
      ? RTC_BUILD_QUALITY_HIGH
      : (this->BuildQuality == MEDIUM_QUALITY ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_LOW);
    rtcSetSceneBuildQuality(impl.Scene, quality);

    vtkIdType numVerts = 0, numTris = 0;
    for (auto& leaf : leaves)
    {
      numVerts += leaf->GetNumberOfPoints();
      numTris += leaf->GetNumberOfPolys();
    }
    impl.NumTriangles = numTris;
    double bounds[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
    if (numTris > 0)
    {
      RTCGeometry geom = rtcNewGeometry(impl.Device, RTC_GEOMETRY_TYPE_TRIANGLE);
      // One spare float at the end: Embree reads vertex buffers 16 bytes at a time.
      float* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
        RTC_FORMAT_FLOAT3, 3 * sizeof(float), static_cast<size_t>(numVerts) + 1));
      unsigned int* idx = static_cast<unsigned int*>(rtcSetNewGeometryBuffer(geom,
        RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned int), static_cast<size_t>(numTris)));
      vtkIdType vOffset = 0, tOffset = 0;
      for (auto& leaf : leaves)
      {
        vtkPoints* pts = leaf->GetPoints();
        const vtkIdType np = leaf->GetNumberOfPoints();
        vtkSMPTools::For(0, np, [&](vtkIdType b, vtkIdType e) {
          double x[3];
          for (vtkIdType i = b; i < e; ++i)
          {
            pts->GetPoint(i, x);
            v[3 * (vOffset + i) + 0] = static_cast<float>(x[0]);
            v[3 * (vOffset + i) + 1] = static_cast<float>(x[1]);
            v[3 * (vOffset + i) + 2] = static_cast<float>(x[2]);
          }
        });
        double lb[6];
        leaf->GetBounds(lb);
        for (int k = 0; k < 3; ++k)
        {
          bounds[2 * k] = std::min(bounds[2 * k], lb[2 * k]);
          bounds[2 * k + 1] = std::max(bounds[2 * k + 1], lb[2 * k + 1]);
        }
        auto iter = vtk::TakeSmartPointer(leaf->GetPolys()->NewIterator());
        vtkIdType t = 0;
        for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++t)
        {
          vtkIdType n;
          const vtkIdType* ids;
          iter->GetCurrentCell(n, ids);
          for (int k = 0; k < 3; ++k)
          {
            idx[3 * (tOffset + t) + k] = static_cast<unsigned int>(vOffset + ids[k]);
          }
        }
        vOffset += np;
        tOffset += leaf->GetNumberOfPolys();
      }
      v[3 * numVerts] = 0.f;
      impl.Vertices = v;
      impl.Indices = idx;
      rtcSetGeometryBuildQuality(geom, quality);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(impl.Scene, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(impl.Scene);
    if (rtcGetDeviceError(impl.Device) != RTC_ERROR_NONE)
    {
      vtkErrorMacro(<< "Embree failed to build the occluder scene.");
      impl.Release();
      return 0;
    }
    impl.Diagonal = numTris > 0
      ? std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
          (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
          (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]))
      : 1.0;
    impl.Fingerprint = fingerprint;
    impl.BuiltQuality = this->BuildQuality;
    timer->StopTimer();
    this->BuildTime = timer->GetElapsedTime();
  }
  impl.BuiltData = occluders;
  impl.BuiltFor = occluderTime;
  this->UpdateProgress(0.2);

  // ---- Trace.
  vtkNew<vtkTimerLog> traceTimer;
  traceTimer->StartTimer();
  const Projection proj(this->Camera, this->ImageSize[0], this->ImageSize[1]);
  const bool countQI = this->ComputeQuantitativeInvisibility;
  const float tnear = static_cast<float>(std::max(this->RelativeOffset * impl.Diagonal, 0.0));
  const float merge = static_cast<float>(std::max(1e-7 * impl.Diagonal, 0.0));
  vtkPoints* inPoints = input->GetPoints();
  vtkIdTypeArray* faceIds = this->UseFaceIds
    ? vtkIdTypeArray::SafeDownCast(input->GetPointData()->GetArray(vtkIllustration::SegmentFaceIdsArray))
    : nullptr;
  if (faceIds && faceIds->GetNumberOfComponents() != 2)
  {
    faceIds = nullptr;
  }
  RTCScene scene = impl.Scene;
  const bool haveOccluders = impl.NumTriangles > 0;
  const vtkIdType numTriangles = impl.NumTriangles;

  // Number of surfaces in front of p (binary mode: 0 or 1); -1 behind the eye.
  auto evaluate = [&](const double p[3], const vtkIdType* ignore, int numIgnore) -> int {
    double dir[3], dist;
    proj.TowardsViewer(p, dir, dist);
    if (!proj.IsParallel())
    {
      // Behind the eye, or at it: not drawable.
      const double* d = proj.GetDirection();
      const double* e = proj.GetEye();
      if ((p[0] - e[0]) * d[0] + (p[1] - e[1]) * d[1] + (p[2] - e[2]) * d[2] <= 0.0)
      {
        return -1;
      }
    }
    if (!haveOccluders)
    {
      return 0;
    }
    RayContext rc;
    rtcInitIntersectContext(&rc.Context);
    rc.Context.filter = RayFilter;
    rc.NumIgnore = 0;
    for (int k = 0; k < numIgnore; ++k)
    {
      if (ignore[k] >= 0 && ignore[k] < numTriangles)
      {
        rc.Ignore[rc.NumIgnore++] = static_cast<unsigned int>(ignore[k]);
      }
    }
    rc.Count = countQI;
    rc.MergeDistance = merge;
    rc.Vertices = impl.Vertices;
    rc.Indices = impl.Indices;
    for (int k = 0; k < 3; ++k)
    {
      rc.Org[k] = p[k];
      rc.Dir[k] = dir[k];
    }
    rc.TNear = tnear;
    rc.TFar = std::isfinite(dist) ? dist : HUGE_VAL;
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(p[0]);
    rh.ray.org_y = static_cast<float>(p[1]);
    rh.ray.org_z = static_cast<float>(p[2]);
    rh.ray.dir_x = static_cast<float>(dir[0]);
    rh.ray.dir_y = static_cast<float>(dir[1]);
    rh.ray.dir_z = static_cast<float>(dir[2]);
    rh.ray.tnear = tnear;
    rh.ray.tfar = std::isfinite(dist) ? static_cast<float>(dist) : std::numeric_limits<float>::infinity();
    rh.ray.time = 0.f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    if (countQI)
    {
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &rc.Context, &rh);
      return rc.NumHits;
    }
    rtcOccluded1(scene, &rc.Context, &rh.ray);
    return rh.ray.tfar < 0.f ? 1 : 0;
  };

  const vtkIdType numCells = input->GetNumberOfCells();
  std::vector<std::vector<OutPoint>> results(static_cast<size_t>(numCells));
  std::vector<std::vector<vtkIdType>> cellPointIds(static_cast<size_t>(numCells));
  {
    auto iter = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
    vtkIdType c = input->GetNumberOfVerts();
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      iter->GetCurrentCell(n, ids);
      cellPointIds[c].assign(ids, ids + n);
    }
  }
  std::atomic<vtkIdType> rays(0);
  const double spacing = this->SampleSpacing;
  const double tol = this->Tolerance;
  const double minPiece = this->MinimumPieceLength;
  const std::thread::id mainThread = std::this_thread::get_id();
  std::atomic<bool> aborted(false);

  vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType localRays = 0;
    std::vector<double> px, py;
    std::vector<char> onScreen;
    std::vector<int> vertexValue;
    for (vtkIdType c = begin; c < end && !aborted; ++c)
    {
      if (std::this_thread::get_id() == mainThread)
      {
        if (this->GetAbortExecute())
        {
          aborted = true;
          break;
        }
      }
      const std::vector<vtkIdType>& ids = cellPointIds[c];
      const size_t n = ids.size();
      if (n < 2)
      {
        continue;
      }
      std::vector<OutPoint>& out = results[c];
      px.resize(n);
      py.resize(n);
      onScreen.resize(n);
      vertexValue.resize(n);
      auto faces = [&](size_t i, vtkIdType* f) {
        if (faceIds && i < n - 1)
        {
          faceIds->GetTypedTuple(ids[i], f);
        }
        else
        {
          f[0] = f[1] = -1;
        }
      };
      for (size_t i = 0; i < n; ++i)
      {
        double p[3];
        inPoints->GetPoint(ids[i], p);
        onScreen[i] = proj.ToImage(p, px[i], py[i]) ? 1 : 0;
        vtkIdType ign[4];
        faces(i, ign);
        if (i > 0)
        {
          faces(i - 1, ign + 2);
        }
        else
        {
          ign[2] = ign[3] = -1;
        }
        vertexValue[i] = evaluate(p, ign, 4);
        ++localRays;
      }
      out.push_back({ 0, 0.0, vertexValue[0], true });
      for (size_t i = 0; i + 1 < n; ++i)
      {
        double a[3], b[3];
        inPoints->GetPoint(ids[i], a);
        inPoints->GetPoint(ids[i + 1], b);
        vtkIdType ign[2];
        faces(i, ign);
        auto at = [&](double u, double* p) {
          for (int k = 0; k < 3; ++k)
          {
            p[k] = a[k] + u * (b[k] - a[k]);
          }
        };
        auto value = [&](double u) {
          double p[3];
          at(u, p);
          ++localRays;
          return evaluate(p, ign, 2);
        };
        double lengthPx = 0.0;
        if (onScreen[i] && onScreen[i + 1])
        {
          lengthPx = std::hypot(px[i + 1] - px[i], py[i + 1] - py[i]);
        }
        else
        {
          lengthPx = 0.5 * (this->ImageSize[0] + this->ImageSize[1]);
        }
        const int samples = static_cast<int>(std::min(4096.0, std::max(1.0, std::ceil(lengthPx / spacing))));
        double uPrev = 0.0;
        int vPrev = vertexValue[i];
        for (int k = 1; k <= samples; ++k)
        {
          const double uNext = static_cast<double>(k) / samples;
          const int vNext = k == samples ? vertexValue[i + 1] : value(uNext);
          double lo = uPrev, hi = uNext;
          int vLo = vPrev;
          while (vLo != vNext)
          {
            // Bisect for the first change after lo.
            int vHi = vNext;
            double h = hi;
            while ((h - lo) * std::max(lengthPx, 1e-9) > tol && (h - lo) > 1e-12)
            {
              const double mid = 0.5 * (lo + h);
              const int vm = value(mid);
              if (vm == vLo)
              {
                lo = mid;
              }
              else
              {
                h = mid;
                vHi = vm;
              }
            }
            const double u = 0.5 * (lo + h);
            out.push_back({ static_cast<vtkIdType>(i), u, vLo, false });
            out.push_back({ static_cast<vtkIdType>(i), u, vHi, true });
            lo = h;
            vLo = vHi;
          }
          uPrev = uNext;
          vPrev = vNext;
        }
        out.push_back({ static_cast<vtkIdType>(i + 1), 0.0, vertexValue[i + 1], false });
      }
      if (minPiece > 0.0)
      {
        auto screen = [&](const OutPoint& op, double& x, double& y) {
          double a[3], b[3], p[3];
          inPoints->GetPoint(ids[op.Segment], a);
          if (op.U == 0.0)
          {
            return proj.ToImage(a, x, y);
          }
          inPoints->GetPoint(ids[op.Segment + 1], b);
          for (int k = 0; k < 3; ++k)
          {
            p[k] = a[k] + op.U * (b[k] - a[k]);
          }
          return proj.ToImage(p, x, y);
        };
        AbsorbShortPieces(out, minPiece, screen);
      }
    }
    rays += localRays;
  });
  if (aborted)
  {
    return 1;
  }
  this->NumberOfRays = rays;
  this->UpdateProgress(0.8);

  // ---- Assemble the pieces.
  vtkPointData* inPD = input->GetPointData();
  vtkCellData* inCD = input->GetCellData();
  vtkPointData* outPD = output->GetPointData();
  vtkCellData* outCD = output->GetCellData();
  vtkIdType total = 0;
  for (const auto& r : results)
  {
    total += static_cast<vtkIdType>(r.size());
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(inPoints->GetDataType());
  outPoints->Allocate(total);
  outPD->InterpolateAllocate(inPD, total);
  outCD->CopyAllocate(inCD);
  vtkNew<vtkUnsignedCharArray> visibleP;
  visibleP->SetName(vtkIllustration::VisibleArray);
  visibleP->Allocate(total);
  vtkNew<vtkUnsignedCharArray> visibleC;
  visibleC->SetName(vtkIllustration::VisibleArray);
  vtkNew<vtkIntArray> qiP;
  qiP->SetName(vtkIllustration::QuantitativeInvisibilityArray);
  vtkNew<vtkIntArray> qiC;
  qiC->SetName(vtkIllustration::QuantitativeInvisibilityArray);
  vtkNew<vtkCellArray> outLines;
  std::vector<vtkIdType> piece;
  const vtkIdType cellOffset = input->GetNumberOfVerts();
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const std::vector<OutPoint>& r = results[c];
    const std::vector<vtkIdType>& ids = cellPointIds[c];
    piece.clear();
    int pieceValue = 0;
    auto flush = [&]() {
      if (piece.size() >= 2)
      {
        const vtkIdType cellId = outLines->InsertNextCell(static_cast<vtkIdType>(piece.size()), piece.data());
        outCD->CopyData(inCD, cellOffset + c, cellId);
        visibleC->InsertNextValue(pieceValue == 0 ? 1 : 0);
        qiC->InsertNextValue(pieceValue);
      }
      piece.clear();
    };
    for (size_t k = 0; k < r.size(); ++k)
    {
      const OutPoint& op = r[k];
      if (op.StartsRun)
      {
        flush();
        pieceValue = op.Value;
      }
      double x[3];
      vtkIdType id;
      if (op.U == 0.0)
      {
        inPoints->GetPoint(ids[op.Segment], x);
        id = outPoints->InsertNextPoint(x);
        outPD->CopyData(inPD, ids[op.Segment], id);
      }
      else
      {
        double a[3], b[3];
        inPoints->GetPoint(ids[op.Segment], a);
        inPoints->GetPoint(ids[op.Segment + 1], b);
        for (int j = 0; j < 3; ++j)
        {
          x[j] = a[j] + op.U * (b[j] - a[j]);
        }
        id = outPoints->InsertNextPoint(x);
        outPD->InterpolateEdge(inPD, id, ids[op.Segment], ids[op.Segment + 1], op.U);
      }
      visibleP->InsertNextValue(pieceValue == 0 ? 1 : 0);
      qiP->InsertNextValue(pieceValue);
      piece.push_back(id);
    }
    flush();
  }
  output->SetPoints(outPoints);
  output->SetLines(outLines);
  outPD->AddArray(visibleP);
  outCD->AddArray(visibleC);
  if (countQI)
  {
    outPD->AddArray(qiP);
    outCD->AddArray(qiC);
  }
  traceTimer->StopTimer();
  this->TraceTime = traceTimer->GetElapsedTime();
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkIllustration::CanHandlePieces(outputVector);
  return 1;
}

//------------------------------------------------------------------------------
int vtkLineVisibilityFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkIllustration::RequestSamePiece(inputVector[0], outputVector->GetInformationObject(0));
  vtkIllustration::RequestWholeInput(inputVector[1]); // every occluder
  return 1;
}

//------------------------------------------------------------------------------
void vtkLineVisibilityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MinimumPieceLength: " << this->MinimumPieceLength << "\n";
  os << indent << "RelativeOffset: " << this->RelativeOffset << "\n";
  os << indent << "ComputeQuantitativeInvisibility: " << this->ComputeQuantitativeInvisibility << "\n";
  os << indent << "UseFaceIds: " << this->UseFaceIds << "\n";
  os << indent << "BuildQuality: " << this->BuildQuality << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
}
