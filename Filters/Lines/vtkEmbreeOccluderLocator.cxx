// SPDX-License-Identifier: BSD-3-Clause
#include "vtkEmbreeOccluderLocator.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationParallel.h"
#include "vtkIllustrationRayRegion.h"
#include "vtkIllustrationTriangulate.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTimerLog.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkEmbreeOccluderLocator);
vtkCxxSetObjectMacro(vtkEmbreeOccluderLocator, ObjectHierarchy, vtkIllustrationObjectHierarchy);

using vtkIllustration::RayRegion;

namespace
{
const double Identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

// Whether the process is exiting: exit() runs its handlers and the destructors of
// static objects in the reverse order of their registration, so this flag is set (by a
// handler registered when the first device is made) before the destructors of statics
// made earlier run. A locator destroyed by one of those (pvbatch ended by sys.exit()
// tears ParaView's proxies down that way) leaves its Embree objects to the operating
// system: releasing a device then joins a thread pool that the thread library may
// already have torn down, which aborts. Any program's locators destroyed during exit
// leave them so.
std::atomic<bool> Exiting{ false };
void WatchExit()
{
  static const bool registered = std::atexit([]() { Exiting = true; }) == 0;
  (void)registered;
}

// An array of the data set that a build uses in place (its BVHs are built from it, so it
// is held), with what tells that it changed since: its own and its owner's (the
// vtkPoints or vtkCellArray) modification times, and its buffer and size, which a
// reallocation changes.
struct HeldArray
{
  vtkSmartPointer<vtkDataArray> Array;
  vtkSmartPointer<vtkObject> Owner;
  vtkMTimeType Time = 0;
  const void* Data = nullptr;
  vtkIdType Size = 0;

  void Hold(vtkDataArray* array, vtkObject* owner)
  {
    this->Array = array;
    this->Owner = owner;
    this->Time = std::max(array->GetMTime(), owner->GetMTime());
    this->Data = array->GetVoidPointer(0);
    this->Size = array->GetSize();
  }
  bool Changed() const
  {
    return this->Array &&
      (std::max(this->Array->GetMTime(), this->Owner->GetMTime()) != this->Time ||
        this->Array->GetVoidPointer(0) != this->Data || this->Array->GetSize() != this->Size);
  }
};

// The float points and the triangles a build traces (its BVHs are built from them).
// The points are stored relative to Origin, so that single precision resolves a scene
// by its own size wherever it lies (a model 1 unit across at 1e9 traces as at 0), and
// divided by Scale, so that Embree's single-precision tests (products of three
// coordinates) neither overflow nor vanish for a scene of 1e15 or 1e-20 units.
struct Buffers
{
  std::vector<float> Vertices;       // 3 per point and one spare (Embree reads 16 bytes)
  std::vector<unsigned int> Indices; // 3 per triangle, when made here
  // The vertices in use: Vertices', or the data set's float points themselves when they
  // need no origin and their array has room for the spare (vtkSceneSurfaceFilter's do).
  const float* Vertex = nullptr;
  HeldArray SharedPoints;
  // The points in double precision when the data set stores them so, read in place for
  // confirming hits exactly (null: hits are confirmed on the float vertices).
  const double* ExactPoints = nullptr;
  HeldArray DoublePoints;
  // Or, when the data set's cells are all triangles with 32-bit ids (a scene surface):
  // its connectivity array itself.
  HeldArray Shared;
  const unsigned int* Index = nullptr; // the triangles in use: Indices' or Shared's
  size_t NumIndices = 0;
  size_t NumPoints = 0;           // of Vertex
  double Origin[3] = { 0, 0, 0 }; // of the vertices, in the data set's coordinates
  double Scale = 1.0;             // a power of two: a vertex is (x - Origin) / Scale

  void UseOwnIndices()
  {
    this->Shared = HeldArray();
    this->Index = this->Indices.data();
    this->NumIndices = this->Indices.size();
  }
  void UseShared(vtkTypeInt32Array* conn, vtkCellArray* cells)
  {
    static_assert(sizeof(unsigned int) == sizeof(vtkTypeInt32), "32-bit ids");
    this->Shared.Hold(conn, cells);
    this->Index = reinterpret_cast<const unsigned int*>(conn->GetPointer(0));
    this->NumIndices = static_cast<size_t>(conn->GetNumberOfValues());
  }
  // Whether an array a BVH was built from in place changed since it was read.
  bool SharedChanged() const { return this->Shared.Changed() || this->SharedPoints.Changed(); }
  // Whether any array read in place did (the double points too: they are read in place
  // for every hit, not built from).
  bool AnyInPlaceChanged() const { return this->SharedChanged() || this->DoublePoints.Changed(); }
  // Whether this build and `other` use one of the data set's arrays in place, the same
  // one: what it held then cannot be told from what it holds now.
  bool SharesWith(const Buffers& other) const
  {
    return (this->Shared.Array && this->Shared.Array == other.Shared.Array) ||
      (this->SharedPoints.Array && this->SharedPoints.Array == other.SharedPoints.Array);
  }
};

// Why the points cannot be traced, or nothing: a coordinate that is not a finite number
// (which would make every bound and offset of the scene infinite, and hide nothing).
std::string CheckTraceable(vtkDataArray* points)
{
  const vtkIdType n = points->GetNumberOfTuples();
  const auto tuples = vtk::DataArrayTupleRange<3>(points);
  const vtkIdType bad = vtkIllustration::FirstWhere(n,
    [&](vtkIdType i)
    {
      const double x = tuples[i][0], y = tuples[i][1], z = tuples[i][2];
      return !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z);
    });
  if (bad < n)
  {
    return "occluder point " + std::to_string(static_cast<long long>(bad)) +
      " has a coordinate that is not a finite number";
  }
  return std::string();
}

// The origin of the float vertices for points within `b`: 0 for a scene near the origin
// (within a few times its size: nothing changes), else its centre snapped to a grid as
// coarse as the scene, so that an object moving or deforming within the scene keeps the
// origin, and the unchanged objects their BVHs.
void LocalOrigin(const double b[6], double origin[3])
{
  double size = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    size = std::max(size, b[2 * k + 1] - b[2 * k]);
  }
  bool near = true;
  for (int k = 0; k < 3; ++k)
  {
    near &= std::fabs(b[2 * k]) <= 4.0 * size && std::fabs(b[2 * k + 1]) <= 4.0 * size;
  }
  if (near || !(size > 0.0) || !std::isfinite(size))
  {
    origin[0] = origin[1] = origin[2] = 0.0;
    return;
  }
  const double grid = std::ldexp(1.0, std::ilogb(size) + 1);
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = grid * std::round(0.5 * (b[2 * k] + b[2 * k + 1]) / grid);
  }
}

// The length of the diagonal of the box `b`.
double BoxDiagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

// The scale of the float vertices for points within `b`: 1 for a scene from 1e-6 to 1e6
// units across (nothing changes), else the power of two nearest its size, so that its
// vertices are about 1 across. A power of two scales floats exactly.
double LocalScale(const double b[6])
{
  const double size = BoxDiagonal(b);
  if (!(size > 0) || !std::isfinite(size) || (size >= 1e-6 && size <= 1e6))
  {
    return 1.0;
  }
  return std::ldexp(1.0, std::ilogb(size));
}

// Grow `box` by the corners of `bounds` moved by `shift`, then placed by `m` (row-major).
void GrowByPlacedBox(
  const double bounds[6], const double shift[3], const double m[16], double box[6])
{
  for (int corner = 0; corner < 8; ++corner)
  {
    const double x[3] = { bounds[corner & 1] + shift[0], bounds[2 + ((corner >> 1) & 1)] + shift[1],
      bounds[4 + ((corner >> 2) & 1)] + shift[2] };
    for (int r = 0; r < 3; ++r)
    {
      const double y = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3];
      box[2 * r] = std::min(box[2 * r], y);
      box[2 * r + 1] = std::max(box[2 * r + 1], y);
    }
  }
}

// One object: a run of faces, its own BVH, an instance placing it.
struct Instance
{
  vtkIdType FirstTri = 0;
  vtkIdType NumTris = 0;
  int Object = -1; // ObjectId, -1 without one
  RTCScene Scene = nullptr;
  RTCGeometry Geometry = nullptr; // the instance in the top-level scene
  double Transform[16];           // row-major, world
  bool IsIdentity = true;
  bool Hidden = false;  // scaled to nothing by its transform: disabled, hides nothing
  bool Occludes = true; // false: a context object, which hides only its own lines
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; // of its (single-precision) vertices
  // The buffers its BVH reads and where its triangles start in them: the current build's,
  // or an earlier build's when the object did not change since then.
  std::shared_ptr<const Buffers> Built;
  vtkIdType BuiltFirstTri = 0;
  // Culled to a ray region: the triangles in its BVH (their corners, and which of the
  // object's triangles each is). Null: all of them.
  struct Culled
  {
    std::vector<unsigned int> Indices; // 3 a triangle
    std::vector<unsigned int> Tri;     // from FirstTri
  };
  std::shared_ptr<const Culled> Kept;
  // With Kept: the ray region and the world transform (row-major) it was culled for.
  std::shared_ptr<const vtkIllustration::RayRegion> CulledFor;
  double CullTransform[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  // The object's triangle (from FirstTri) that Embree's primitive `prim` is.
  vtkIdType TriangleOf(unsigned int prim) const
  {
    return this->Kept ? static_cast<vtkIdType>(this->Kept->Tri[prim]) : prim;
  }
  vtkIdType TracedTriangles() const
  {
    return this->Kept ? static_cast<vtkIdType>(this->Kept->Tri.size()) : this->NumTris;
  }
};

// Whether a box is one Embree can build and trace in single precision: finite, within
// +-1e18 (Embree's FLT_LARGE is 1.8e18) and wider than the range where denormals are
// flushed to zero.
bool Traceable(const double b[6])
{
  double extent = 0;
  for (int k = 0; k < 3; ++k)
  {
    if (!std::isfinite(b[2 * k]) || !std::isfinite(b[2 * k + 1]) || std::fabs(b[2 * k]) > 1e18 ||
      std::fabs(b[2 * k + 1]) > 1e18)
    {
      return false;
    }
    extent = std::max(extent, b[2 * k + 1] - b[2 * k]);
  }
  return extent > 1e-30;
}

// What the locator holds: Embree's scenes and the buffers they share.
struct OccluderData
{
  RTCDevice Device = nullptr;
  RTCScene Top = nullptr;
  int DeviceThreads = 0;
  bool Interleaved = false; // objects not in runs: one BVH, which cannot move
  std::shared_ptr<Buffers> Buf = std::make_shared<Buffers>(); // of the current build
  std::vector<vtkIdType> TriCell; // the data set's cell of each triangle (empty: same)
  std::vector<Instance> Instances;
  std::vector<std::string> Names;
  vtkMTimeType TransformsFor = 0;
  int BuiltQuality = -1; // of the BVHs in Instances
  double Diagonal = 1.0;
  double Bounds[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  double WorldOrigin[3] = { 0, 0, 0 }; // of the rays' frame (see UpdateTransforms)
  bool AnyContext = false;             // an object that does not occlude
  std::string Error;
  // The ray region of the next builds (SetRayRegion), and the one the current BVHs were
  // culled to (null: they are whole).
  std::shared_ptr<const vtkIllustration::RayRegion> Region;
  std::shared_ptr<const vtkIllustration::RayRegion> CulledFor;

  static void Release(Instance& inst)
  {
    if (Exiting)
    {
      // The process is exiting: left to the operating system.
      inst.Geometry = nullptr;
      inst.Scene = nullptr;
      inst.Built = nullptr;
      return;
    }
    if (inst.Geometry)
    {
      rtcReleaseGeometry(inst.Geometry);
      inst.Geometry = nullptr;
    }
    if (inst.Scene)
    {
      rtcReleaseScene(inst.Scene);
      inst.Scene = nullptr;
    }
    inst.Built = nullptr;
  }

  // Everything but the device, which is kept for the next build.
  void ReleaseScenes()
  {
    for (Instance& inst : this->Instances)
    {
      Release(inst);
    }
    this->Instances.clear();
    if (this->Top)
    {
      if (!Exiting)
      {
        rtcReleaseScene(this->Top);
      }
      this->Top = nullptr;
    }
    this->Buf = std::make_shared<Buffers>(); // earlier ones live on while a BVH reads them
    this->TriCell.clear();
    this->Names.clear();
    this->Interleaved = false;
    this->Diagonal = 1.0;
    for (int k = 0; k < 6; ++k)
    {
      this->Bounds[k] = k % 2 ? -HUGE_VAL : HUGE_VAL;
    }
    this->AnyContext = false;
    this->CulledFor = nullptr;
  }

  void Release()
  {
    this->ReleaseScenes();
    if (this->Device)
    {
      if (!Exiting)
      {
        rtcReleaseDevice(this->Device);
      }
      this->Device = nullptr;
      this->DeviceThreads = 0;
    }
  }

  // The world bounds of the points the instance's triangles use, under `m` (row-major).
  void WorldBounds(const Instance& inst, const double m[16], double b[6]) const
  {
    struct BoundsReduce
    {
      const OccluderData& D;
      const double* M;
      vtkSMPThreadLocal<std::array<double, 6>> Local;
      void Initialize()
      {
        this->Local.Local() = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
      }
      void operator()(vtkIdType begin, vtkIdType end)
      {
        std::array<double, 6>& box = this->Local.Local();
        const double* m = this->M;
        for (vtkIdType i = 3 * begin; i < 3 * end; ++i)
        {
          const size_t v = this->D.Buf->Index[static_cast<size_t>(i)];
          double x[3];
          this->D.Point(v, x);
          for (int k = 0; k < 3; ++k)
          {
            const double w =
              m[4 * k] * x[0] + m[4 * k + 1] * x[1] + m[4 * k + 2] * x[2] + m[4 * k + 3];
            box[2 * k] = std::min(box[2 * k], w);
            box[2 * k + 1] = std::max(box[2 * k + 1], w);
          }
        }
      }
      void Reduce() {}
    };
    BoundsReduce r{ *this, m, {} };
    vtkSMPTools::For(inst.FirstTri, inst.FirstTri + inst.NumTris, r);
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = HUGE_VAL;
      b[2 * k + 1] = -HUGE_VAL;
    }
    for (const auto& box : r.Local)
    {
      for (int k = 0; k < 3; ++k)
      {
        b[2 * k] = std::min(b[2 * k], box[2 * k]);
        b[2 * k + 1] = std::max(b[2 * k + 1], box[2 * k + 1]);
      }
    }
  }

  // Point `v` in the data set's own precision (and coordinates).
  void Point(size_t v, double x[3]) const
  {
    if (this->Buf->ExactPoints)
    {
      const double* p = this->Buf->ExactPoints + 3 * v;
      x[0] = p[0];
      x[1] = p[1];
      x[2] = p[2];
    }
    else
    {
      const float* p = this->Buf->Vertex + 3 * v;
      const double* o = this->Buf->Origin;
      const double s = this->Buf->Scale;
      x[0] = p[0] * s + o[0];
      x[1] = p[1] * s + o[1];
      x[2] = p[2] * s + o[2];
    }
  }
};

}

struct vtkEmbreeOccluderLocator::Internals : OccluderData
{
};

namespace
{
// The world transform (row-major) of `object` in `hierarchy`: identity for an object
// without a name or without a hierarchy.
void WorldTransform(vtkIllustrationObjectHierarchy* hierarchy,
  const std::vector<std::string>& names, int object, double m[16])
{
  std::copy(Identity, Identity + 16, m);
  if (hierarchy && object >= 0 && object < static_cast<int>(names.size()))
  {
    hierarchy->GetWorldTransform(names[object].c_str(), m);
  }
}

// The triangles of `inst`, placed by `m`, that can stop a ray of `region`; null when
// every one can (the BVH is then built from the data set's triangles in place). Objects
// that are not moved read their corners' grid positions and depths from `grid` (3 a point, NaN at
// or behind the eye), made on first use for all the points.
std::shared_ptr<const Instance::Culled> CullTo(const OccluderData& impl, const Instance& inst,
  const double m[16], const RayRegion& region, vtkIllustration::Scratch<float>& grid)
{
  const bool identity = std::equal(m, m + 16, Identity);
  const size_t numPoints = impl.Buf->NumPoints;
  if (identity && grid.empty() && numPoints > 0)
  {
    grid.resize(3 * numPoints);
    vtkSMPTools::For(0, static_cast<vtkIdType>(numPoints),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType v = begin; v < end; ++v)
        {
          double x[3];
          impl.Point(static_cast<size_t>(v), x);
          float* g = grid.data() + 3 * v;
          if (!region.ToGrid(x, g[0], g[1], g[2]))
          {
            g[0] = g[1] = g[2] = std::numeric_limits<float>::quiet_NaN(); // kept
          }
        }
      });
  }
  const unsigned int* index = impl.Buf->Index + 3 * static_cast<size_t>(inst.FirstTri);
  auto canStop = [&](vtkIdType t)
  {
    const unsigned int* tri = index + 3 * t;
    if (identity)
    {
      const float* a = grid.data() + 3 * static_cast<size_t>(tri[0]);
      const float* b = grid.data() + 3 * static_cast<size_t>(tri[1]);
      const float* c = grid.data() + 3 * static_cast<size_t>(tri[2]);
      const float gx[3] = { a[0], b[0], c[0] }, gy[3] = { a[1], b[1], c[1] };
      const float gw[3] = { a[2], b[2], c[2] };
      return region.CanStopGrid(gx, gy, gw); // (NaN: kept)
    }
    double c[3][3];
    for (int k = 0; k < 3; ++k)
    {
      double x[3];
      impl.Point(tri[k], x);
      for (int r = 0; r < 3; ++r)
      {
        c[k][r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3];
      }
    }
    return region.CanStop(c[0], c[1], c[2]);
  };
  // In chunks: each one's kept triangles counted, then written from its offset.
  const vtkIdType n = inst.NumTris;
  const vtkIdType chunk = 16384;
  const vtkIdType numChunks = (n + chunk - 1) / chunk;
  vtkIllustration::Scratch<unsigned char> keep(static_cast<size_t>(n));
  std::vector<vtkIdType> offset(static_cast<size_t>(numChunks) + 1, 0);
  auto forChunks = [&](auto&& body)
  {
    auto run = [&](vtkIdType c0, vtkIdType c1)
    {
      for (vtkIdType c = c0; c < c1; ++c)
      {
        body(c, c * chunk, std::min(n, (c + 1) * chunk));
      }
    };
    if (n > vtkIllustration::ThreadedFrom)
    {
      vtkSMPTools::For(0, numChunks, 1, run);
    }
    else
    {
      run(0, numChunks);
    }
  };
  forChunks(
    [&](vtkIdType c, vtkIdType begin, vtkIdType end)
    {
      vtkIdType kept = 0;
      for (vtkIdType t = begin; t < end; ++t)
      {
        if (identity && t + 16 < end)
        {
          // The corners' grid positions lie all over: fetched a few triangles ahead.
          const unsigned int* ahead = index + 3 * (t + 16);
          vtkIllustration::Prefetch(grid.data() + 3 * static_cast<size_t>(ahead[0]));
          vtkIllustration::Prefetch(grid.data() + 3 * static_cast<size_t>(ahead[1]));
          vtkIllustration::Prefetch(grid.data() + 3 * static_cast<size_t>(ahead[2]));
        }
        const bool k = canStop(t);
        keep[static_cast<size_t>(t)] = k ? 1 : 0;
        kept += k ? 1 : 0;
      }
      offset[static_cast<size_t>(c) + 1] = kept;
    });
  for (size_t c = 0; c < static_cast<size_t>(numChunks); ++c)
  {
    offset[c + 1] += offset[c];
  }
  const vtkIdType kept = offset.back();
  if (kept == n)
  {
    return nullptr;
  }
  auto culled = std::make_shared<Instance::Culled>();
  culled->Indices.resize(3 * static_cast<size_t>(kept));
  culled->Tri.resize(static_cast<size_t>(kept));
  forChunks(
    [&](vtkIdType c, vtkIdType begin, vtkIdType end)
    {
      size_t at = static_cast<size_t>(offset[static_cast<size_t>(c)]);
      for (vtkIdType t = begin; t < end; ++t)
      {
        if (keep[static_cast<size_t>(t)])
        {
          std::copy(index + 3 * t, index + 3 * t + 3, culled->Indices.data() + 3 * at);
          culled->Tri[at++] = static_cast<unsigned int>(t);
        }
      }
    });
  return culled;
}
}

namespace
{
// Intersect context extended with the faces a ray must ignore and, when counting
// surfaces, the distinct hit distances seen so far.
struct RayContext
{
  RTCIntersectContext Context;
  const OccluderData* Impl = nullptr;
  vtkIdType Ignore[4];
  int NumIgnore = 0;
  bool Count = false;
  int Object = -1; // of the line the ray starts from
  // Whether to note the context surfaces of other objects the ray crosses (they are not
  // hits), and whether it crossed one.
  bool NoteContext = false;
  bool CrossedContext = false;
  // When counting: the nearest hits (up to MaxHits, sorted), whichever order Embree
  // reports them in.
  static constexpr int MaxHits = 256;
  int NumHits = 0;
  float Hits[MaxHits];
  float MergeDistance = 0.f;
  // The ray in double precision, to confirm Embree's float hits.
  double Org[3], Dir[3];
  double TNear = 0, TFar = 0;
};
}

namespace
{
// Does the double-precision ray cross the (world) triangle `prim` of `inst` in
// (TNear, TFar)? Embree works in float: where a line runs along a silhouette the ray
// grazes the neighbouring faces, and float rounding reports hits that are not there.
bool ExactHit(const RayContext* rc, const Instance& inst, unsigned int prim, double& t)
{
  const auto& impl = *rc->Impl;
  const unsigned int* tri =
    impl.Buf->Index + 3 * static_cast<size_t>(inst.FirstTri + inst.TriangleOf(prim));
  double v[3][3];
  for (int c = 0; c < 3; ++c)
  {
    double x[3];
    impl.Point(tri[c], x);
    if (inst.IsIdentity)
    {
      v[c][0] = x[0];
      v[c][1] = x[1];
      v[c][2] = x[2];
      continue;
    }
    const double* m = inst.Transform;
    for (int r = 0; r < 3; ++r)
    {
      v[c][r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3];
    }
  }
  double a[3], e1[3], e2[3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = v[0][k];
    e1[k] = v[1][k] - a[k];
    e2[k] = v[2][k] - a[k];
  }
  const double* d = rc->Dir;
  const double h[3] = { d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2],
    d[0] * e2[1] - d[1] * e2[0] };
  const double det = e1[0] * h[0] + e1[1] * h[1] + e1[2] * h[2];
  if (det == 0.0)
  {
    return false;
  }
  const double inv = 1.0 / det;
  const double s[3] = { rc->Org[0] - a[0], rc->Org[1] - a[1], rc->Org[2] - a[2] };
  const double u = inv * (s[0] * h[0] + s[1] * h[1] + s[2] * h[2]);
  const double q[3] = { s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2],
    s[0] * e1[1] - s[1] * e1[0] };
  const double w = inv * (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]);
  const double eps = 1e-9; // keeps rays through shared edges and vertices
  if (u < -eps || w < -eps || u + w > 1.0 + eps)
  {
    return false;
  }
  t = inv * (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]);
  return t > rc->TNear && t < rc->TFar;
}

// The distinct surfaces among the hits of a counting ray, nearest first: a hit within the
// merge distance of the nearest hit of the surface before it is that surface (a ray
// through a shared edge meets both triangles at the same distance). At most 64.
int SurfacesHit(const RayContext& rc)
{
  int surfaces = 0;
  float first = 0.f;
  for (int k = 0; k < rc.NumHits && surfaces < 64; ++k)
  {
    if (surfaces == 0 || rc.Hits[k] - first > rc.MergeDistance)
    {
      ++surfaces;
      first = rc.Hits[k];
    }
  }
  return surfaces;
}

void RayFilter(const RTCFilterFunctionNArguments* args)
{
  RayContext* rc = reinterpret_cast<RayContext*>(args->context);
  const auto& impl = *rc->Impl;
  for (unsigned int i = 0; i < args->N; ++i)
  {
    if (args->valid[i] != -1)
    {
      continue;
    }
    const unsigned int instID = RTCHitN_instID(args->hit, args->N, i, 0);
    const unsigned int prim = RTCHitN_primID(args->hit, args->N, i);
    if (instID >= impl.Instances.size())
    {
      args->valid[i] = 0;
      continue;
    }
    const Instance& inst = impl.Instances[instID];
    const bool context = !inst.Occludes && inst.Object != rc->Object;
    if (context && (!rc->NoteContext || rc->CrossedContext))
    {
      args->valid[i] = 0; // a context object hides only its own lines
      continue;
    }
    const vtkIdType tri = inst.FirstTri + inst.TriangleOf(prim);
    const vtkIdType face = impl.TriCell.empty() ? tri : impl.TriCell[tri];
    bool ignored = false;
    for (int k = 0; k < rc->NumIgnore; ++k)
    {
      ignored |= rc->Ignore[k] == face;
    }
    double exact = 0.0;
    if (ignored || !ExactHit(rc, inst, prim, exact))
    {
      args->valid[i] = 0;
      continue;
    }
    if (context)
    {
      rc->CrossedContext = true; // seen through, not hidden
      args->valid[i] = 0;
      continue;
    }
    if (rc->Count)
    {
      // Keep traversing: record the hit (among the nearest MaxHits, in order) and reject
      // it; the surfaces are counted once every hit is in (SurfacesHit).
      const float t = static_cast<float>(exact);
      int at = rc->NumHits < RayContext::MaxHits ? rc->NumHits++ : RayContext::MaxHits;
      if (at == RayContext::MaxHits && !(t < rc->Hits[RayContext::MaxHits - 1]))
      {
        args->valid[i] = 0; // beyond the nearest MaxHits
        continue;
      }
      at = std::min(at, RayContext::MaxHits - 1);
      for (; at > 0 && rc->Hits[at - 1] > t; --at)
      {
        rc->Hits[at] = rc->Hits[at - 1];
      }
      rc->Hits[at] = t;
      args->valid[i] = 0;
    }
  }
}
}

//------------------------------------------------------------------------------
vtkEmbreeOccluderLocator::vtkEmbreeOccluderLocator()
  : Impl(new Internals)
{
}

//------------------------------------------------------------------------------
vtkEmbreeOccluderLocator::~vtkEmbreeOccluderLocator()
{
  this->Impl->Release();
  this->SetObjectHierarchy(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkEmbreeOccluderLocator::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ObjectHierarchy)
  {
    t = std::max(t, this->ObjectHierarchy->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
const char* vtkEmbreeOccluderLocator::GetLastError() const
{
  return this->Impl->Error.c_str();
}

//------------------------------------------------------------------------------
vtkIdType vtkEmbreeOccluderLocator::GetNumberOfTriangles() const
{
  return static_cast<vtkIdType>(this->Impl->Buf->NumIndices / 3);
}

//------------------------------------------------------------------------------
vtkIdType vtkEmbreeOccluderLocator::GetNumberOfTracedTriangles() const
{
  if (!this->Impl->CulledFor)
  {
    return this->GetNumberOfTriangles();
  }
  vtkIdType traced = 0;
  for (const Instance& inst : this->Impl->Instances)
  {
    traced += inst.TracedTriangles();
  }
  return traced;
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::SetRayRegion(
  std::shared_ptr<const vtkIllustration::RayRegion> region)
{
  this->Impl->Region = std::move(region);
}

//------------------------------------------------------------------------------
bool vtkEmbreeOccluderLocator::HasContextObjects() const
{
  return this->Impl->AnyContext;
}

//------------------------------------------------------------------------------
double vtkEmbreeOccluderLocator::GetDiagonal() const
{
  return this->Impl->Diagonal;
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::GetWorldBounds(double bounds[6]) const
{
  std::copy(this->Impl->Bounds, this->Impl->Bounds + 6, bounds);
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::FreeSearchStructure()
{
  this->Impl->Release();
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::Update()
{
  this->LastBuildSeconds = 0.0;
  if (!this->DataSet)
  {
    this->Impl->Error = "no occluders";
    vtkErrorMacro(<< "No data set to locate occluders in.");
    return;
  }
  // A failed build is retried when anything it depends on changes, the hierarchy too;
  // the arrays read in place are looked at as well: one reallocated (grown, squeezed)
  // without a Modified() would otherwise be read where it was.
  const Internals& impl = *this->Impl;
  const bool moved =
    this->ObjectHierarchy && this->ObjectHierarchy->GetMTime() > impl.TransformsFor;
  if (this->OccludersChanged())
  {
    this->Build(true);
  }
  else if (impl.Top && impl.CulledFor &&
    (!impl.Region || !impl.Region->SameAs(*impl.CulledFor) || (moved && this->CulledMoved())))
  {
    // BVHs culled to other rays, or to objects placed otherwise: whole ones from now on.
    this->Build(false);
  }
  else if (impl.Top && moved)
  {
    if (!this->UpdateTransforms())
    {
      vtkErrorMacro(<< this->Impl->Error << ".");
      this->Impl->ReleaseScenes();
    }
  }
}

//------------------------------------------------------------------------------
bool vtkEmbreeOccluderLocator::OccludersChanged()
{
  const Internals& impl = *this->Impl;
  return this->MTime > this->BuildTime || this->DataSet->GetMTime() > this->BuildTime ||
    (!impl.Top && this->GetMTime() > this->BuildTime) ||
    (impl.Top && impl.Buf->AnyInPlaceChanged());
}

//------------------------------------------------------------------------------
bool vtkEmbreeOccluderLocator::WouldUseRayRegion()
{
  return !this->DataSet || this->OccludersChanged() || this->Impl->CulledFor;
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::BuildLocator()
{
  this->Build(true);
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::Build(bool cull)
{
  Internals& impl = *this->Impl;
  const std::shared_ptr<const vtkIllustration::RayRegion> region = cull ? impl.Region : nullptr;
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  // The objects of the last build: an object whose triangles have the same float
  // corners in the new data set keeps its BVH (and the buffers Embree built it from);
  // the rest are released when this build ends.
  struct Previous
  {
    std::vector<Instance> Instances;
    ~Previous()
    {
      for (Instance& inst : this->Instances)
      {
        OccluderData::Release(inst);
      }
    }
  } previous;
  previous.Instances.swap(impl.Instances);
  if (impl.BuiltQuality != this->BuildQuality)
  {
    for (Instance& inst : previous.Instances)
    {
      OccluderData::Release(inst); // built at another quality
    }
  }
  impl.ReleaseScenes();
  impl.Error.clear();
  this->BuildTime.Modified(); // even a failed build is not retried until something changes
  auto* pd = vtkPolyData::SafeDownCast(this->DataSet);
  if (!pd)
  {
    impl.Error = "the occluders must be a vtkPolyData";
    vtkErrorMacro(<< impl.Error << ".");
    return;
  }
  const vtkIdType numPoints = pd->GetNumberOfPoints();
  if (auto* names = vtkStringArray::SafeDownCast(
        pd->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray)))
  {
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
    {
      impl.Names.push_back(names->GetValue(i));
    }
  }
  if (!this->Triangulate(pd))
  {
    vtkErrorMacro(<< impl.Error << ".");
    impl.ReleaseScenes();
    return;
  }
  const vtkIdType numTris = static_cast<vtkIdType>(impl.Buf->NumIndices / 3);

  // Vertices, shared by every object's geometry.
  if (numPoints > 0)
  {
    vtkDataArray* data = pd->GetPoints()->GetData();
    const std::string bad = CheckTraceable(data);
    if (!bad.empty())
    {
      impl.Error = bad;
      vtkErrorMacro(<< impl.Error << ".");
      impl.ReleaseScenes();
      return;
    }
    impl.Buf->NumPoints = static_cast<size_t>(numPoints);
    double bounds[6];
    pd->GetPoints()->GetBounds(bounds);
    LocalOrigin(bounds, impl.Buf->Origin);
    impl.Buf->Scale = LocalScale(bounds);
    const double o[3] = { impl.Buf->Origin[0], impl.Buf->Origin[1], impl.Buf->Origin[2] };
    const double inv = 1.0 / impl.Buf->Scale; // (exact: a power of two)
    const bool atZero = o[0] == 0.0 && o[1] == 0.0 && o[2] == 0.0 && impl.Buf->Scale == 1.0;
    auto* f = vtkFloatArray::FastDownCast(data);
    if (f && atZero && f->GetSize() > 3 * numPoints)
    {
      impl.Buf->SharedPoints.Hold(f, pd->GetPoints()); // Embree reads the spare value
      impl.Buf->Vertex = f->GetPointer(0);
    }
    else
    {
      impl.Buf->Vertices.assign(3 * static_cast<size_t>(numPoints) + 1, 0.f);
      float* out = impl.Buf->Vertices.data();
      impl.Buf->Vertex = out;
      if (auto* d = vtkDoubleArray::FastDownCast(data))
      {
        impl.Buf->DoublePoints.Hold(d, pd->GetPoints());
        impl.Buf->ExactPoints = d->GetPointer(0);
        const double* in = d->GetPointer(0);
        vtkSMPTools::For(0, 3 * numPoints,
          [&](vtkIdType begin, vtkIdType end)
          {
            for (vtkIdType i = begin; i < end; ++i)
            {
              out[i] = static_cast<float>((in[i] - o[i % 3]) * inv);
            }
          });
      }
      else if (f && atZero)
      {
        std::copy(f->GetPointer(0), f->GetPointer(0) + 3 * numPoints, out);
      }
      else
      {
        const auto tuples = vtk::DataArrayTupleRange<3>(data);
        vtkSMPTools::For(0, numPoints,
          [&](vtkIdType begin, vtkIdType end)
          {
            for (vtkIdType i = begin; i < end; ++i)
            {
              for (int k = 0; k < 3; ++k)
              {
                out[3 * i + k] =
                  static_cast<float>((static_cast<double>(tuples[i][k]) - o[k]) * inv);
              }
            }
          });
      }
    }
  }

  // Objects: runs of faces with the same ObjectId (one run without the array, or when
  // an object's faces are not contiguous).
  vtkDataArray* objects = pd->GetCellData()->GetArray(vtkIllustration::ObjectIdArray);
  if (objects && objects->GetNumberOfTuples() != pd->GetNumberOfCells())
  {
    objects = nullptr;
  }
  auto* intObjects = vtkIntArray::FastDownCast(objects);
  std::vector<Instance> runs;
  for (vtkIdType f = 0; f < numTris; ++f)
  {
    const vtkIdType cell = impl.TriCell.empty() ? f : impl.TriCell[f];
    const int object = intObjects ? intObjects->GetValue(cell)
      : objects                   ? static_cast<int>(objects->GetComponent(cell, 0))
                                  : -1;
    if (runs.empty() || runs.back().Object != object)
    {
      Instance inst;
      inst.FirstTri = f;
      inst.Object = object;
      runs.push_back(inst);
    }
    ++runs.back().NumTris;
  }
  std::vector<int> seen;
  for (const Instance& r : runs)
  {
    seen.push_back(r.Object);
  }
  std::sort(seen.begin(), seen.end());
  if (std::adjacent_find(seen.begin(), seen.end()) != seen.end())
  {
    // Objects interleaved (not what vtkSceneSurfaceFilter makes): one BVH, which cannot
    // follow the objects' own transforms.
    impl.Interleaved = true;
    vtkWarningMacro(<< "The occluders' objects are not contiguous runs of faces: they are "
                       "traced as one, unmoved BVH.");
    runs.assign(1, Instance());
    runs[0].NumTris = numTris;
  }

  // One device for the locator's life (it owns Embree's thread pool), remade only when
  // the number of threads changes.
  const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  if (impl.Device && impl.DeviceThreads != threads)
  {
    rtcReleaseDevice(impl.Device);
    impl.Device = nullptr;
  }
  if (!impl.Device)
  {
    for (Instance& inst : previous.Instances)
    {
      OccluderData::Release(inst); // made by another device
    }
    const std::string config = "threads=" + std::to_string(threads);
    WatchExit();
    impl.Device = rtcNewDevice(config.c_str());
    impl.DeviceThreads = threads;
  }
  if (!impl.Device)
  {
    impl.Error = "cannot create an Embree device (error " +
      std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")";
    vtkErrorMacro(<< impl.Error << ".");
    return;
  }
  const RTCBuildQuality quality = this->BuildQuality == HIGH_QUALITY ? RTC_BUILD_QUALITY_HIGH
    : this->BuildQuality == MEDIUM_QUALITY                           ? RTC_BUILD_QUALITY_MEDIUM
                                                                     : RTC_BUILD_QUALITY_LOW;
  // Compact: the BVH's nodes and triangles take about 45 MiB less for a million triangles
  // (fewer pages to fault in), and the few rays of a drawing trace as fast.
  const RTCSceneFlags flags = static_cast<RTCSceneFlags>(
    RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_COMPACT);
  impl.Top = rtcNewScene(impl.Device);
  rtcSetSceneFlags(impl.Top, flags);
  rtcSetSceneBuildQuality(impl.Top, quality);
  impl.BuiltQuality = this->BuildQuality;
  const std::shared_ptr<const Buffers> current = impl.Buf;
  vtkIllustration::Scratch<float> pointGrid; // for culling (CullTo)
  // The previous build's culled objects were all culled for one region: whether it is
  // this build's, asked once.
  const vtkIllustration::RayRegion* previousRegion = nullptr;
  for (const Instance& old : previous.Instances)
  {
    previousRegion = old.Kept ? old.CulledFor.get() : previousRegion;
  }
  const bool sameRegion = region && previousRegion && previousRegion->SameAs(*region);
  // Whether `old` was built from the same triangles as `inst`, corner for corner (a
  // culled one only for the same rays, the object placed as it was).
  auto unchanged = [&](const Instance& old, const Instance& inst)
  {
    if (!old.Scene || old.Object != inst.Object || old.NumTris != inst.NumTris ||
      !std::equal(old.Built->Origin, old.Built->Origin + 3, current->Origin) ||
      old.Built->Scale != current->Scale || old.Built->SharedChanged() ||
      old.Built->SharesWith(*current))
    {
      return false; // (an array changed in place no longer says what the BVH was built from)
    }
    if (old.Kept)
    {
      // Culled: for the same rays, the object placed as it was, and (as it was culled in
      // double precision) the same double corners.
      double m[16];
      WorldTransform(this->ObjectHierarchy, impl.Names, inst.Object, m);
      if (!sameRegion || !std::equal(m, m + 16, old.CullTransform) ||
        (old.Built->ExactPoints == nullptr) != (current->ExactPoints == nullptr))
      {
        return false;
      }
    }
    const unsigned int* a = old.Built->Index + 3 * old.BuiltFirstTri;
    const unsigned int* b = current->Index + 3 * inst.FirstTri;
    const float* va = old.Built->Vertex;
    const float* vb = current->Vertex;
    const double* da = old.Kept ? old.Built->ExactPoints : nullptr;
    const double* db = current->ExactPoints;
    std::atomic<bool> same(true);
    vtkSMPTools::For(0, 3 * inst.NumTris,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end && same; ++k)
        {
          const size_t i = 3 * static_cast<size_t>(a[k]), j = 3 * static_cast<size_t>(b[k]);
          const float* x = va + i;
          const float* y = vb + j;
          if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2] ||
            (da && (da[i] != db[j] || da[i + 1] != db[j + 1] || da[i + 2] != db[j + 2])))
          {
            same = false;
          }
        }
      });
    return same.load();
  };
  for (size_t i = 0; i < runs.size(); ++i)
  {
    Instance& inst = runs[i];
    if (inst.NumTris == 0)
    {
      continue;
    }
    double* b = inst.Bounds;
    b[0] = b[2] = b[4] = HUGE_VAL;
    b[1] = b[3] = b[5] = -HUGE_VAL;
    {
      // The float corners' box (min and max are exact, so the threads do not matter); in
      // parallel for a large object only (a scene of many small ones goes object by object).
      struct Box
      {
        float B[6] = { HUGE_VALF, -HUGE_VALF, HUGE_VALF, -HUGE_VALF, HUGE_VALF, -HUGE_VALF };
      };
      const unsigned int* index = impl.Buf->Index;
      const float* vertex = impl.Buf->Vertex;
      auto grow = [index, vertex](vtkIdType begin, vtkIdType end, Box& box)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          const float* v = vertex + 3 * static_cast<size_t>(index[k]);
          for (int c = 0; c < 3; ++c)
          {
            box.B[2 * c] = std::min(box.B[2 * c], v[c]);
            box.B[2 * c + 1] = std::max(box.B[2 * c + 1], v[c]);
          }
        }
      };
      const vtkIdType begin = 3 * inst.FirstTri, end = 3 * (inst.FirstTri + inst.NumTris);
      std::vector<Box> found(1);
      if (inst.NumTris > vtkIllustration::ThreadedFrom)
      {
        vtkSMPThreadLocal<Box> boxes;
        vtkSMPTools::For(
          begin, end, [&](vtkIdType b0, vtkIdType b1) { grow(b0, b1, boxes.Local()); });
        found.assign(boxes.begin(), boxes.end());
      }
      else
      {
        grow(begin, end, found[0]);
      }
      for (const Box& box : found)
      {
        for (int c = 0; c < 3; ++c)
        {
          b[2 * c] = std::min(b[2 * c], static_cast<double>(box.B[2 * c]));
          b[2 * c + 1] = std::max(b[2 * c + 1], static_cast<double>(box.B[2 * c + 1]));
        }
      }
    }
    if (!Traceable(b))
    {
      // Collapsed to a point in single precision (or out of its range): it hides nothing,
      // and Embree's builders assert on such boxes.
      continue;
    }
    for (Instance& old : previous.Instances)
    {
      if (unchanged(old, inst))
      {
        inst.Scene = old.Scene;
        inst.Built = old.Built;
        inst.BuiltFirstTri = old.BuiltFirstTri;
        inst.Kept = old.Kept;
        inst.CulledFor = old.Kept ? region : nullptr;
        std::copy(old.CullTransform, old.CullTransform + 16, inst.CullTransform);
        old.Scene = nullptr;
        break;
      }
    }
    if (!inst.Scene)
    {
      inst.Built = current;
      inst.BuiltFirstTri = inst.FirstTri;
      if (region)
      {
        WorldTransform(this->ObjectHierarchy, impl.Names, inst.Object, inst.CullTransform);
        inst.Kept = CullTo(impl, inst, inst.CullTransform, *region, pointGrid);
        inst.CulledFor = inst.Kept ? region : nullptr;
      }
      const unsigned int* index = inst.Kept
        ? inst.Kept->Indices.data()
        : impl.Buf->Index + 3 * static_cast<size_t>(inst.FirstTri);
      const size_t traced = static_cast<size_t>(inst.TracedTriangles());
      inst.Scene = rtcNewScene(impl.Device);
      rtcSetSceneFlags(inst.Scene, flags);
      rtcSetSceneBuildQuality(inst.Scene, quality);
      if (traced > 0)
      {
        RTCGeometry geom = rtcNewGeometry(impl.Device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
          impl.Buf->Vertex, 0, 3 * sizeof(float), static_cast<size_t>(numPoints));
        rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, index, 0,
          3 * sizeof(unsigned int), traced);
        rtcSetGeometryBuildQuality(geom, quality);
        rtcCommitGeometry(geom);
        rtcAttachGeometry(inst.Scene, geom);
        rtcReleaseGeometry(geom);
      }
      rtcCommitScene(inst.Scene); // (empty when no triangle of the object can stop a ray)
      ++this->NumberOfObjectBuilds;
    }
    if (inst.Kept)
    {
      impl.CulledFor = region;
    }
    inst.Geometry = rtcNewGeometry(impl.Device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst.Geometry, inst.Scene);
    rtcSetGeometryTimeStepCount(inst.Geometry, 1);
    std::copy(Identity, Identity + 16, inst.Transform);
  }
  runs.erase(std::remove_if(runs.begin(), runs.end(), [](const Instance& r) { return !r.Scene; }),
    runs.end());
  impl.Instances = runs;
  for (size_t i = 0; i < impl.Instances.size(); ++i)
  {
    rtcAttachGeometryByID(impl.Top, impl.Instances[i].Geometry, static_cast<unsigned int>(i));
  }
  if (const RTCError error = rtcGetDeviceError(impl.Device))
  {
    impl.Error = "Embree failed to build the occluder scene (error " +
      std::to_string(static_cast<int>(error)) + ")";
    vtkErrorMacro(<< impl.Error << ".");
    impl.ReleaseScenes();
    return;
  }
  impl.TransformsFor = 0;
  if (!this->UpdateTransforms())
  {
    vtkErrorMacro(<< impl.Error << ".");
    impl.ReleaseScenes();
    return;
  }
  timer->StopTimer();
  this->LastBuildSeconds = timer->GetElapsedTime();
}

//------------------------------------------------------------------------------
bool vtkEmbreeOccluderLocator::Triangulate(vtkPolyData* pd)
{
  // Triangles index the points directly; other polygons and strips are triangulated,
  // and each triangle remembers its cell (faces to ignore are cells).
  Internals& impl = *this->Impl;
  const vtkIdType numPoints = pd->GetNumberOfPoints();
  const vtkIdType limit = static_cast<vtkIdType>(std::numeric_limits<unsigned int>::max() / 4);
  if (numPoints > limit || pd->GetNumberOfCells() > limit)
  {
    impl.Error = "too many occluders for 32-bit indices";
    return false;
  }
  vtkCellArray* polys = pd->GetPolys();
  const bool triangles = pd->GetNumberOfStrips() == 0 && pd->GetNumberOfVerts() == 0 &&
    pd->GetNumberOfLines() == 0 && (pd->GetNumberOfPolys() == 0 || polys->IsHomogeneous() == 3);
  if (triangles)
  {
    // Only triangles: the connectivity is the index buffer, once its ids are checked:
    // 32-bit ids are used where they are (no copy), 64-bit ones copied.
    const vtkIdType numIds = polys->GetNumberOfConnectivityIds();
    const bool wide = polys->IsStorage64Bit();
    impl.Buf->Indices.resize(wide ? static_cast<size_t>(numIds) : 0);
    std::atomic<bool> bad(false);
    auto check = [&](const auto* ids)
    {
      vtkSMPTools::For(0, numIds,
        [&](vtkIdType begin, vtkIdType end)
        {
          bool outside = false;
          for (vtkIdType i = begin; i < end; ++i)
          {
            const auto v = ids[i];
            outside |= v < 0 || v >= numPoints;
            if (wide)
            {
              impl.Buf->Indices[static_cast<size_t>(i)] = static_cast<unsigned int>(v);
            }
          }
          if (outside)
          {
            bad = true;
          }
        });
    };
    impl.Buf->UseOwnIndices();
    if (numIds > 0 && wide)
    {
      check(polys->GetConnectivityArray64()->GetPointer(0));
    }
    else if (numIds > 0)
    {
      vtkTypeInt32Array* conn = polys->GetConnectivityArray32();
      check(conn->GetPointer(0));
      impl.Buf->UseShared(conn, polys);
    }
    if (bad)
    {
      impl.Error = "an occluder face refers to a point that does not exist";
      return false;
    }
    return true;
  }
  impl.Buf->Indices.reserve(3 * static_cast<size_t>(pd->GetNumberOfPolys()));
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType cell)
  {
    for (vtkIdType v : { a, b, c })
    {
      if (v < 0 || v >= numPoints)
      {
        impl.Error = "an occluder face refers to a point that does not exist";
        return false;
      }
    }
    impl.Buf->Indices.push_back(static_cast<unsigned int>(a));
    impl.Buf->Indices.push_back(static_cast<unsigned int>(b));
    impl.Buf->Indices.push_back(static_cast<unsigned int>(c));
    impl.TriCell.push_back(cell);
    return true;
  };
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> triIds;
  std::vector<std::array<vtkIdType, 3>> local;
  vtkIllustration::EarCutBudget budget;
  vtkIdType cell = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  auto iter = vtk::TakeSmartPointer(polys->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    if (n == 3)
    {
      if (!add(ids[0], ids[1], ids[2], cell))
      {
        return false;
      }
      continue;
    }
    for (vtkIdType j = 0; j < n; ++j)
    {
      if (ids[j] < 0 || ids[j] >= numPoints)
      {
        impl.Error = "an occluder face refers to a point that does not exist";
        return false;
      }
    }
    vtkIllustration::TriangulatePolygon(n, ids, pd->GetPoints(), polygon, triIds, local, &budget);
    for (const auto& t : local)
    {
      if (!add(t[0], t[1], t[2], cell))
      {
        return false;
      }
    }
  }
  auto strips = vtk::TakeSmartPointer(pd->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    strips->GetCurrentCell(n, ids);
    for (vtkIdType j = 0; j + 2 < n; ++j)
    {
      const bool ok = j % 2 == 0 ? add(ids[j], ids[j + 1], ids[j + 2], cell)
                                 : add(ids[j + 1], ids[j], ids[j + 2], cell);
      if (!ok)
      {
        return false;
      }
    }
  }
  if (budget.Fanned > 0)
  {
    vtkWarningMacro(<< vtkIllustration::FannedPolygons(budget.Fanned));
  }
  impl.Buf->UseOwnIndices();
  if (impl.Buf->NumIndices / 3 > static_cast<size_t>(limit))
  {
    impl.Error = "too many occluders for 32-bit indices";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkEmbreeOccluderLocator::CulledMoved() const
{
  for (const Instance& inst : this->Impl->Instances)
  {
    if (inst.Kept)
    {
      double m[16];
      WorldTransform(this->ObjectHierarchy, this->Impl->Names, inst.Object, m);
      if (!std::equal(m, m + 16, inst.CullTransform))
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkEmbreeOccluderLocator::UpdateTransforms()
{
  Internals& impl = *this->Impl;
  if (impl.Interleaved && this->ObjectHierarchy && this->ObjectHierarchy->HasTransforms())
  {
    impl.Error = "the occluders' objects are not contiguous runs of faces, so they cannot "
                 "move by their own transforms (make the occluders with vtkSceneSurfaceFilter)";
    return false;
  }
  // First the world transforms, hidden objects and (roughly, by the corners of the objects'
  // boxes) where the placed scene lies: the origin rays are traced from.
  const double* o = impl.Buf->Origin; // of the vertices
  const double scale = impl.Buf->Scale;
  bool anyMoved = false;
  double corners[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (Instance& inst : impl.Instances)
  {
    double* m = inst.Transform;
    WorldTransform(this->ObjectHierarchy, impl.Names, inst.Object, m);
    const bool named = this->ObjectHierarchy && inst.Object >= 0 &&
      inst.Object < static_cast<int>(impl.Names.size());
    const bool hidden = named && this->ObjectHierarchy->IsHidden(impl.Names[inst.Object].c_str());
    inst.Occludes = !named || this->ObjectHierarchy->GetOccludes(impl.Names[inst.Object].c_str());
    if (hidden != inst.Hidden)
    {
      if (hidden)
      {
        rtcDisableGeometry(inst.Geometry);
      }
      else
      {
        rtcEnableGeometry(inst.Geometry);
      }
      inst.Hidden = hidden;
    }
    inst.IsIdentity = !hidden && std::equal(m, m + 16, Identity);
    anyMoved |= !inst.IsIdentity;
    if (!hidden)
    {
      double box[6]; // the vertices' box, in the data set's units
      for (int k = 0; k < 6; ++k)
      {
        box[k] = inst.Bounds[k] * scale;
      }
      GrowByPlacedBox(box, o, m, corners);
    }
  }
  if (anyMoved)
  {
    LocalOrigin(corners, impl.WorldOrigin);
  }
  else
  {
    std::copy(o, o + 3, impl.WorldOrigin);
  }
  const double* w = impl.WorldOrigin;
  for (Instance& inst : impl.Instances)
  {
    if (inst.Hidden)
    {
      rtcCommitGeometry(inst.Geometry);
      continue;
    }
    // From the vertices' frame to the rays' (both divided by the scale):
    // x -> (m (s x + o) - w) / s = R x + (R o + t - w) / s.
    const double* m = inst.Transform;
    double local[16];
    std::copy(m, m + 16, local);
    for (int r = 0; r < 3; ++r)
    {
      local[4 * r + 3] =
        (local[4 * r + 3] + m[4 * r] * o[0] + m[4 * r + 1] * o[1] + m[4 * r + 2] * o[2] - w[r]) /
        scale;
    }
    double box[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
    const double none[3] = { 0, 0, 0 };
    GrowByPlacedBox(inst.Bounds, none, local, box);
    if (!Traceable(box))
    {
      impl.Error = "the transform of object " +
        (inst.Object >= 0 && inst.Object < static_cast<int>(impl.Names.size())
            ? "'" + impl.Names[inst.Object].substr(0, 200) + "'"
            : std::to_string(inst.Object)) +
        " moves it beyond +-1e18 or shrinks it below 1e-30, which single-precision rays "
        "cannot trace";
      return false;
    }
    float columnMajor[16];
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        columnMajor[4 * c + r] = static_cast<float>(local[4 * r + c]);
      }
    }
    rtcSetGeometryTransform(inst.Geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, columnMajor);
    rtcCommitGeometry(inst.Geometry);
  }
  double world[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  rtcCommitScene(impl.Top);
  ++this->NumberOfSceneCommits;
  if (const RTCError error = rtcGetDeviceError(impl.Device))
  {
    impl.Error =
      "Embree failed to place the objects (error " + std::to_string(static_cast<int>(error)) + ")";
    return false;
  }
  const bool anyContext = std::any_of(impl.Instances.begin(), impl.Instances.end(),
    [](const Instance& inst) { return !inst.Occludes; });
  // Context tracing only for context objects that are shown.
  impl.AnyContext = std::any_of(impl.Instances.begin(), impl.Instances.end(),
    [](const Instance& inst) { return !inst.Occludes && !inst.Hidden; });
  if (anyMoved || anyContext)
  {
    // Exactly the bounds of the placed triangles, so that a moved object is measured
    // like the same object modelled in place; of the occluding ones, so that a context
    // object changes no offset the others' rays use.
    for (const Instance& inst : impl.Instances)
    {
      if (inst.Hidden || !inst.Occludes)
      {
        continue;
      }
      double b[6];
      impl.WorldBounds(inst, inst.Transform, b);
      for (int k = 0; k < 3; ++k)
      {
        world[2 * k] = std::min(world[2 * k], b[2 * k]);
        world[2 * k + 1] = std::max(world[2 * k + 1], b[2 * k + 1]);
      }
    }
  }
  else if (this->DataSet)
  {
    this->DataSet->GetBounds(world); // exactly the occluders' own bounds
  }
  for (int k = 0; k < 6; ++k)
  {
    impl.Bounds[k] = impl.Buf->NumIndices == 0 ? (k % 2 ? -HUGE_VAL : HUGE_VAL) : world[k];
  }
  impl.Diagonal = impl.Buf->NumIndices == 0 || !(world[1] >= world[0]) ? 1.0 : BoxDiagonal(world);
  impl.TransformsFor = this->ObjectHierarchy ? this->ObjectHierarchy->GetMTime() : 0;
  return true;
}

//------------------------------------------------------------------------------
int vtkEmbreeOccluderLocator::Occluders(const double p[3], const double dir[3], double tnear,
  double tfar, const vtkIdType* ignore, int numIgnore, bool count, double mergeDistance, int object,
  bool* throughContext) const
{
  const Internals& impl = *this->Impl;
  if (throughContext)
  {
    *throughContext = false;
  }
  if (!impl.Top || impl.Instances.empty())
  {
    return 0;
  }
  // A ray Embree would assert on (non-finite or beyond its range: a NaN or huge offset
  // given by a caller) finds nothing.
  const float limit = 1.8e18f;
  for (int k = 0; k < 3; ++k)
  {
    if (!(std::fabs(p[k]) <= limit) || !(std::fabs(dir[k]) <= limit))
    {
      return 0;
    }
  }
  if (!(tnear >= 0 && tnear <= 1e38) || std::isnan(tfar) || tfar < tnear)
  {
    return 0;
  }
  RayContext rc;
  rtcInitIntersectContext(&rc.Context);
  rc.Context.filter = RayFilter;
  rc.Impl = &impl;
  for (int k = 0; k < numIgnore && k < 4; ++k)
  {
    if (ignore[k] >= 0)
    {
      rc.Ignore[rc.NumIgnore++] = ignore[k];
    }
  }
  rc.Count = count;
  rc.Object = object;
  rc.NoteContext = throughContext != nullptr && impl.AnyContext;
  rc.MergeDistance = static_cast<float>(mergeDistance);
  for (int k = 0; k < 3; ++k)
  {
    rc.Org[k] = p[k];
    rc.Dir[k] = dir[k];
  }
  rc.TNear = static_cast<float>(tnear);
  rc.TFar = std::isfinite(tfar) ? tfar : HUGE_VAL;
  RTCRayHit rh;
  const double* o = impl.WorldOrigin;
  const double scale = impl.Buf->Scale; // (the rays' frame is the vertices', divided alike)
  rh.ray.org_x = static_cast<float>((p[0] - o[0]) / scale);
  rh.ray.org_y = static_cast<float>((p[1] - o[1]) / scale);
  rh.ray.org_z = static_cast<float>((p[2] - o[2]) / scale);
  rh.ray.dir_x = static_cast<float>(dir[0]);
  rh.ray.dir_y = static_cast<float>(dir[1]);
  rh.ray.dir_z = static_cast<float>(dir[2]);
  rh.ray.tnear = static_cast<float>(tnear / scale);
  rh.ray.tfar =
    std::isfinite(tfar) ? static_cast<float>(tfar / scale) : std::numeric_limits<float>::infinity();
  rh.ray.time = 0.f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  if (count)
  {
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl.Top, &rc.Context, &rh);
    if (throughContext)
    {
      *throughContext = rc.NumHits == 0 && rc.CrossedContext;
    }
    return SurfacesHit(rc);
  }
  rtcOccluded1(impl.Top, &rc.Context, &rh.ray);
  const int hidden = rh.ray.tfar < 0.f ? 1 : 0;
  if (throughContext)
  {
    // A ray stopped by an occluder may not have met every context surface: the class
    // is only kept for points that nothing hides.
    *throughContext = !hidden && rc.CrossedContext;
  }
  return hidden;
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::GenerateRepresentation(int, vtkPolyData* pd)
{
  if (!pd)
  {
    return;
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const Instance& inst : this->Impl->Instances)
  {
    if (inst.Hidden)
    {
      continue;
    }
    double b[6];
    this->Impl->WorldBounds(inst, inst.Transform, b);
    vtkIdType ids[8];
    for (int corner = 0; corner < 8; ++corner)
    {
      const double w[3] = { b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)] };
      ids[corner] = points->InsertNextPoint(w);
    }
    // The 12 edges of the box: corners differing in one bit.
    for (int a = 0; a < 8; ++a)
    {
      for (int bit = 1; bit < 8; bit <<= 1)
      {
        if (!(a & bit))
        {
          const vtkIdType edge[2] = { ids[a], ids[a | bit] };
          lines->InsertNextCell(2, edge);
        }
      }
    }
  }
  pd->Initialize();
  pd->SetPoints(points);
  pd->SetLines(lines);
}

//------------------------------------------------------------------------------
void vtkEmbreeOccluderLocator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildQuality: " << this->BuildQuality << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "Objects: " << this->Impl->Instances.size() << "\n";
  os << indent << "NumberOfObjectBuilds: " << this->NumberOfObjectBuilds << "\n";
  os << indent << "NumberOfSceneCommits: " << this->NumberOfSceneCommits << "\n";
  os << indent << "LastBuildSeconds: " << this->LastBuildSeconds << "\n";
  os << indent << "Triangles: " << this->GetNumberOfTriangles() << "\n";
  os << indent << "TracedTriangles: " << this->GetNumberOfTracedTriangles()
     << (this->Impl->CulledFor ? " (culled to a ray region)" : "") << "\n";
  os << indent << "RayRegion: " << (this->Impl->Region ? "set" : "(none)") << "\n";
  os << indent << "LastError: " << (this->Impl->Error.empty() ? "(none)" : this->Impl->Error)
     << "\n";
}
