// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSceneSurfaceFilter.h"

#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationFaceNormal.h"
#include "vtkIllustrationObjects.h"
#include "vtkIllustrationParallel.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationTriangulate.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSceneSurfaceFilter);
vtkCxxSetObjectMacro(vtkSceneSurfaceFilter, Controller, vtkMultiProcessController);

namespace
{
using Vec3 = std::array<double, 3>;
using Tri = std::array<int, 3>;

// The normals an output holds (ComputeCellNormals, ComputePointNormals).
struct NormalArrays
{
  bool Faces = true;
  bool Vertices = true;
};

inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// The most points and triangles a scene may have: ids are ints, and the edge slots
// (3 a triangle) and their neighbours must stay within one.
constexpr vtkIdType MaximumIds = INT32_MAX / 4;

// Hash of an exact position (coordinates read from floats have zero low bits: a
// splitmix64 avalanche spreads them over every bit).
uint64_t HashPosition(const double x[3])
{
  uint64_t h = 1469598103934665603ull;
  for (int k = 0; k < 3; ++k)
  {
    uint64_t b;
    std::memcpy(&b, &x[k], sizeof(b));
    h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  }
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

// Where one object's points and faces lie in a mesh or an output.
struct Range
{
  vtkIdType FirstPoint = 0, NumPoints = 0, FirstTri = 0, NumTris = 0;
};

// Sets the number of tuples of `a` to n, keeping its values (SetNumberOfTuples alone
// drops them when the array grows beyond what it has allocated), with room for at least
// `room` tuples allocated.
void SetTuplesKeeping(vtkDataArray* a, vtkIdType n, vtkIdType room)
{
  if (room * a->GetNumberOfComponents() > a->GetSize())
  {
    a->Resize(room);
  }
  a->SetNumberOfTuples(n);
}

// The welded points: in single precision when every input point is (half the memory),
// read back as doubles (exactly). Resized, then filled in parallel. They are kept in the
// VTK array that becomes the output's points (no copy).
struct WeldedPoints
{
  bool Float = true;
  vtkSmartPointer<vtkDataArray> Array; // a vtkFloatArray or vtkDoubleArray of 3 components
  size_t size() const
  {
    return this->Array ? static_cast<size_t>(this->Array->GetNumberOfTuples()) : 0;
  }
  void resize(size_t n)
  {
    if (!this->Array)
    {
      this->Array = vtk::TakeSmartPointer(
        this->Float ? static_cast<vtkDataArray*>(vtkFloatArray::New()) : vtkDoubleArray::New());
      this->Array->SetNumberOfComponents(3);
    }
    // (A point's room to spare: see AllocateArrays.)
    SetTuplesKeeping(this->Array, static_cast<vtkIdType>(n), static_cast<vtkIdType>(n) + 1);
    this->Values();
  }
  void Set(size_t i, const double x[3])
  {
    if (this->Float)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->F[3 * i + k] = static_cast<float>(x[k]);
      }
    }
    else
    {
      std::copy(x, x + 3, this->D + 3 * i);
    }
  }
  Vec3 operator[](size_t i) const
  {
    return this->Float ? Vec3{ this->F[3 * i], this->F[3 * i + 1], this->F[3 * i + 2] }
                       : Vec3{ this->D[3 * i], this->D[3 * i + 1], this->D[3 * i + 2] };
  }
  // Exactly the room the output keeps: the points and, in single precision, one spare
  // (growing over several objects may have left more).
  void Trim()
  {
    const vtkIdType n = static_cast<vtkIdType>(this->size()) + (this->Float ? 1 : 0);
    if (this->Array && this->Array->GetSize() > 3 * n)
    {
      this->Array->Resize(n); // (keeps the points and their number)
      this->Values();
    }
  }
  void Release()
  {
    this->Array = nullptr;
    this->F = nullptr;
    this->D = nullptr;
  }

private:
  float* F = nullptr; // the array's values (after each resize)
  double* D = nullptr;
  void Values()
  {
    this->F = this->Float ? static_cast<vtkFloatArray*>(this->Array.Get())->GetPointer(0) : nullptr;
    this->D =
      this->Float ? nullptr : static_cast<vtkDoubleArray*>(this->Array.Get())->GetPointer(0);
  }
};

// The welded faces (3 point ids each), kept in the VTK array that becomes the output's
// connectivity (no copy). Reserve before the first face; resize and push_back keep what
// is there.
struct WeldedTris
{
  vtkSmartPointer<vtkTypeInt32Array> Ids = vtkSmartPointer<vtkTypeInt32Array>::New();
  size_t size() const { return static_cast<size_t>(this->Ids->GetNumberOfValues() / 3); }
  void reserve(size_t n) { this->Ids->Allocate(3 * static_cast<vtkIdType>(n)); }
  void resize(size_t n)
  {
    SetTuplesKeeping(this->Ids, 3 * static_cast<vtkIdType>(n), 3 * static_cast<vtkIdType>(n));
  }
  void push_back(const Tri& t)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Ids->InsertNextValue(t[k]);
    }
  }
  Tri* data() { return reinterpret_cast<Tri*>(this->Ids->GetPointer(0)); }
  // Exactly the room the faces need (see WeldedPoints::Trim).
  void Trim()
  {
    if (this->Ids->GetSize() > this->Ids->GetNumberOfValues())
    {
      this->Ids->Resize(this->Ids->GetNumberOfValues());
    }
  }
  Tri& operator[](size_t f) { return this->data()[f]; }
  void Release() { this->Ids = vtkSmartPointer<vtkTypeInt32Array>::New(); }
};

// The scene as the stages below build it.
struct Mesh
{
  WeldedPoints Points;
  WeldedTris Tris;
  std::vector<double> TriLabel; // empty without a label array
  // Distributed runs (Keyed): per point the smallest input global id welded into it, per
  // face its input cell (TriCell, while welding) and that cell's global id (-1: none).
  bool Keyed = false;
  std::vector<vtkIdType> PointKeys, TriCell, TriKeys;
  std::vector<std::string> Names;
  bool AllFloat = true;
  NormalArrays Normals; // which normals the output holds
  // Once the output is allocated (AllocateOutput) the points, faces and their objects
  // are read from its arrays, and Points and Tris are released (the peak memory of the
  // stages after welding). Each object's faces are one run (WeldAndTriangulate::Ranges).
  const float* FloatXYZ = nullptr;   // 3 per point, when the output's points are floats
  const double* DoubleXYZ = nullptr; // otherwise
  const Tri* Faces = nullptr;        // the output's connectivity (the same layout)
  const int* FaceObjects = nullptr;
  int NumPoints = 0, NumFaces = 0;
  Vec3 P(int v) const
  {
    const size_t i = 3 * static_cast<size_t>(v);
    return this->FloatXYZ
      ? Vec3{ this->FloatXYZ[i], this->FloatXYZ[i + 1], this->FloatXYZ[i + 2] }
      : Vec3{ this->DoubleXYZ[i], this->DoubleXYZ[i + 1], this->DoubleXYZ[i + 2] };
  }
  // Twice the area vector of face t (its unnormalised normal), from the output's points.
  Vec3 AreaVector(const Tri& t) const
  {
    const Vec3 a = this->P(t[0]);
    return Cross(Sub(this->P(t[1]), a), Sub(this->P(t[2]), a));
  }
  // Written in place into the output's arrays (AllocateOutput).
  double* FaceNormals = nullptr;    // 3 per face; null without ComputeCellNormals
  double* VertexNormals = nullptr;  // 3 per point; null without ComputePointNormals
  int* Neighbors = nullptr;         // 3 per face
  unsigned char* Classes = nullptr; // 3 per face
};

// ---- Stage 1: weld each object's points and triangulate its polygons and strips.
struct WeldAndTriangulate
{
  const std::vector<vtkIllustration::SceneObject>& Leaves;
  const char* LabelArrayName;
  vtkSceneSurfaceFilter* Filter;
  Mesh& M;
  const std::vector<char>& Reused; // objects copied from the previous output: skipped
  std::vector<Range>& Ranges;      // of every welded object in M
  std::string Error;
  std::vector<std::string> Warnings;
  vtkIllustration::EarCutBudget Budget; // for every object's polygons

  // Single-precision points far from the origin for their object's size are rounded to a
  // coarse grid (1 unit apart at 1e7): the drawing shows that rounding, so the user hears why.
  void CheckSinglePrecision(size_t object, const double lo[3], const double hi[3])
  {
    double reach = 0.0, size = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      reach = std::max({ reach, std::fabs(lo[a]), std::fabs(hi[a]) });
      size = std::max(size, hi[a] - lo[a]);
    }
    const float far = static_cast<float>(reach);
    const double spacing =
      static_cast<double>(std::nextafter(far, std::numeric_limits<float>::infinity()) - far);
    char text[400];
    if (size == 0.0 && spacing >= 1.0)
    {
      // Every point rounded to one: the object may have been small, it is gone.
      std::snprintf(text, sizeof(text),
        "Object %zu (%s): its points are single precision and lie %.3g from the origin, "
        "where they are rounded to steps of %.3g: all of them fall on one point. Store the "
        "points in double precision or move the model near the origin.",
        object, this->Leaves[object].Name.substr(0, 200).c_str(), reach, spacing);
      this->Warnings.push_back(text);
      return;
    }
    if (!(size > 0.0) || spacing <= 1e-3 * size)
    {
      return;
    }
    const double percent = 100.0 * spacing / size;
    std::snprintf(text, sizeof(text),
      "Object %zu (%s): its points are single precision and lie up to %.3g from the origin, "
      "where they are rounded to steps of %.3g (%.*f%% of the object's size, %.3g); the "
      "drawing shows that rounding. Store the points in double precision or move the model "
      "near the origin.",
      object, this->Leaves[object].Name.substr(0, 200).c_str(), reach, spacing,
      percent < 1.0 ? 2 : 0, percent, size);
    this->Warnings.push_back(text);
  }

  // The points of one object welded (exact positions; -0 folded onto +0) into M.Points,
  // in the order of their first occurrence: welded[i] is the welded id of point i. In
  // parallel: each point's position hashed, the (hash, index) pairs sorted, each run of
  // one hash split by position; the first of each position is its representative, and
  // the representatives are numbered in index order (as one pass inserting the points
  // in order would). False, with Error, for a point that is not finite or lies too far.
  bool WeldPoints(size_t object, vtkPoints* pts, vtkIdType np, std::vector<int>& welded,
    double lo[3], double hi[3])
  {
    welded.assign(static_cast<size_t>(np), -1);
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = HUGE_VAL;
      hi[a] = -HUGE_VAL;
    }
    const vtkIdType limit = MaximumIds;
    if (np > limit || static_cast<vtkIdType>(this->M.Points.size()) + np > limit)
    {
      this->Error = "The scene is too large (" + std::to_string(this->M.Points.size() + np) +
        " points; at most " + std::to_string(limit) + ").";
      return false;
    }
    if (np == 0)
    {
      return true;
    }
    vtkDataArray* data = pts->GetData();
    const float* floats = data->GetNumberOfComponents() == 3 && vtkFloatArray::FastDownCast(data)
      ? vtkFloatArray::FastDownCast(data)->GetPointer(0)
      : nullptr;
    const double* doubles = data->GetNumberOfComponents() == 3 && vtkDoubleArray::FastDownCast(data)
      ? vtkDoubleArray::FastDownCast(data)->GetPointer(0)
      : nullptr;
    auto position = [&](vtkIdType i, double x[3])
    {
      if (floats)
      {
        x[0] = floats[3 * i];
        x[1] = floats[3 * i + 1];
        x[2] = floats[3 * i + 2];
      }
      else if (doubles)
      {
        x[0] = doubles[3 * i];
        x[1] = doubles[3 * i + 1];
        x[2] = doubles[3 * i + 2];
      }
      else
      {
        pts->GetPoint(i, x);
      }
      for (int k = 0; k < 3; ++k)
      {
        x[k] = x[k] == 0.0 ? 0.0 : x[k]; // -0 welds with +0
      }
    };
    struct Key
    {
      uint32_t Hash; // 32 bits of HashPosition: a few more positions share one, told apart below
      int Index;
    };
    vtkIllustration::Scratch<Key> keys(static_cast<size_t>(np));
    struct Local
    {
      double Lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, Hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
      vtkIdType Bad = std::numeric_limits<vtkIdType>::max();
    };
    vtkSMPThreadLocal<Local> locals;
    vtkSMPTools::For(0, np,
      [&](vtkIdType begin, vtkIdType end)
      {
        Local& l = locals.Local();
        for (vtkIdType i = begin; i < end; ++i)
        {
          double x[3];
          position(i, x);
          for (int a = 0; a < 3; ++a)
          {
            l.Lo[a] = std::min(l.Lo[a], x[a]);
            l.Hi[a] = std::max(l.Hi[a], x[a]);
          }
          if (!(std::fabs(x[0]) <= 1e18 && std::fabs(x[1]) <= 1e18 && std::fabs(x[2]) <= 1e18))
          {
            l.Bad = std::min(l.Bad, i);
          }
          const uint64_t h = HashPosition(x);
          keys[static_cast<size_t>(i)] = { static_cast<uint32_t>(h ^ (h >> 32)),
            static_cast<int>(i) };
        }
      });
    vtkIdType bad = std::numeric_limits<vtkIdType>::max();
    for (const Local& l : locals)
    {
      bad = std::min(bad, l.Bad);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], l.Lo[a]);
        hi[a] = std::max(hi[a], l.Hi[a]);
      }
    }
    if (bad < np)
    {
      double x[3];
      position(bad, x);
      const std::string which =
        "Object " + std::to_string(object) + " (" + this->Leaves[object].Name.substr(0, 200) + ")";
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        this->Error = which + ": point " + std::to_string(bad) + " has a non-finite coordinate.";
      }
      else
      {
        this->Error = which + ": point " + std::to_string(bad) +
          " lies beyond +-1e18, where single-precision rays cannot be traced (scale the model).";
      }
      return false;
    }
    // By hash, and by index within one hash: for many points a radix sort of two 16-bit
    // digits, stable (the keys are made in index order); for few (an object of a large
    // scene), a comparison sort, which does not go over 2^16 digits twice. The radix
    // passes go in parallel over a few consecutive parts of the keys: each part counts
    // its digits, and each digit's keys are laid out part by part, so every pass is
    // stable whatever the number of parts.
    if (np < vtkIllustration::ThreadedFrom)
    {
      std::sort(keys.begin(), keys.end(),
        [](const Key& a, const Key& b)
        { return a.Hash < b.Hash || (a.Hash == b.Hash && a.Index < b.Index); });
    }
    else
    {
      constexpr size_t Digits = 65536;
      const vtkIdType parts = std::max<vtkIdType>(1,
        std::min<vtkIdType>(
          { vtkSMPTools::GetEstimatedNumberOfThreads(), 8, np / vtkIllustration::ThreadedFrom }));
      vtkIllustration::Scratch<Key> sorted(keys.size());
      // start[p * Digits + d]: part p's count of digit d, then where its next key goes.
      std::vector<size_t> start(static_cast<size_t>(parts) * Digits);
      for (int shift = 0; shift < 32; shift += 16)
      {
        auto digit = [shift](const Key& k) { return (k.Hash >> shift) & 0xffff; };
        vtkSMPTools::For(0, parts, 1,
          [&](vtkIdType p0, vtkIdType p1)
          {
            for (vtkIdType p = p0; p < p1; ++p)
            {
              size_t* count = start.data() + static_cast<size_t>(p) * Digits;
              std::fill(count, count + Digits, 0);
              for (vtkIdType i = np * p / parts; i < np * (p + 1) / parts; ++i)
              {
                ++count[digit(keys[static_cast<size_t>(i)])];
              }
            }
          });
        size_t at = 0;
        for (size_t d = 0; d < Digits; ++d)
        {
          for (vtkIdType p = 0; p < parts; ++p)
          {
            size_t& c = start[static_cast<size_t>(p) * Digits + d];
            const size_t n = c;
            c = at;
            at += n;
          }
        }
        vtkSMPTools::For(0, parts, 1,
          [&](vtkIdType p0, vtkIdType p1)
          {
            for (vtkIdType p = p0; p < p1; ++p)
            {
              size_t* next = start.data() + static_cast<size_t>(p) * Digits;
              for (vtkIdType i = np * p / parts; i < np * (p + 1) / parts; ++i)
              {
                const Key& k = keys[static_cast<size_t>(i)];
                sorted[next[digit(k)]++] = k;
              }
            }
          });
        keys.swap(sorted);
      }
    }
    // Runs of one hash: each point's representative, the first point at its position.
    vtkIllustration::Scratch<int> rep(static_cast<size_t>(np));
    vtkSMPTools::For(0, np,
      [&](vtkIdType begin, vtkIdType end)
      {
        // Runs that start in [begin, end); a run starting before begin is another's.
        vtkIdType r = begin;
        while (r < end && r > 0 && keys[r].Hash == keys[r - 1].Hash)
        {
          ++r;
        }
        while (r < end)
        {
          vtkIdType q = r + 1;
          while (q < np && keys[q].Hash == keys[r].Hash)
          {
            ++q;
          }
          if (q == r + 1)
          {
            rep[keys[r].Index] = keys[r].Index;
          }
          else
          {
            for (vtkIdType k = r; k < q; ++k)
            {
              double x[3];
              position(keys[k].Index, x);
              int first = keys[k].Index;
              for (vtkIdType m = r; m < k; ++m)
              {
                double y[3];
                position(keys[m].Index, y);
                if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2])
                {
                  first = rep[keys[m].Index];
                  break;
                }
              }
              rep[keys[k].Index] = first;
            }
          }
          r = q;
        }
      });
    vtkIllustration::Scratch<Key>().swap(keys);
    // Representatives numbered in index order.
    const int base = static_cast<int>(this->M.Points.size());
    int count = 0;
    for (vtkIdType i = 0; i < np; ++i)
    {
      if (rep[i] == i)
      {
        welded[i] = base + count++;
      }
    }
    this->M.Points.resize(static_cast<size_t>(base) + static_cast<size_t>(count));
    vtkSMPTools::For(0, np,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          if (rep[i] == i)
          {
            double x[3];
            position(i, x);
            this->M.Points.Set(static_cast<size_t>(welded[i]), x);
          }
          else
          {
            welded[i] = -2 - rep[i]; // resolved below, once every representative has its id
          }
        }
      });
    vtkSMPTools::For(0, np,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          if (welded[i] < -1)
          {
            welded[i] = welded[-2 - welded[i]];
          }
        }
      });
    return true;
  }

  // The polygons of one object when every one is a triangle, in parallel: each mapped to
  // the welded points and kept unless two corners weld together or its area is zero,
  // appended to M in cell order (blocks counted, then written at their offsets). 1 when
  // done, 0 when some polygon is not a triangle (the caller triangulates them in order),
  // -1 with Error for an id that names no point.
  int WeldTriangles(size_t object, vtkCellArray* polys, vtkIdType np,
    const std::vector<int>& welded, vtkDataArray* labels, vtkIdType polyOffset)
  {
    const vtkIdType numCells = polys->GetNumberOfCells();
    if (numCells == 0 || polys->GetNumberOfConnectivityIds() != 3 * numCells)
    {
      return 0;
    }
    const bool wide = polys->IsStorage64Bit();
    const vtkTypeInt64* offsets64 = wide ? polys->GetOffsetsArray64()->GetPointer(0) : nullptr;
    const vtkTypeInt64* conn64 = wide ? polys->GetConnectivityArray64()->GetPointer(0) : nullptr;
    const vtkTypeInt32* offsets32 = wide ? nullptr : polys->GetOffsetsArray32()->GetPointer(0);
    const vtkTypeInt32* conn32 = wide ? nullptr : polys->GetConnectivityArray32()->GetPointer(0);
    auto offset = [&](vtkIdType k)
    { return wide ? static_cast<vtkIdType>(offsets64[k]) : static_cast<vtkIdType>(offsets32[k]); };
    auto id = [&](vtkIdType j)
    { return wide ? static_cast<vtkIdType>(conn64[j]) : static_cast<vtkIdType>(conn32[j]); };
    // A cell is kept unless two corners weld together or its area is zero (decided once,
    // in one pass with the checks: every cell a triangle, 3 ids each given the total, and
    // every id a point). The squared length of the normal is positive exactly when its
    // length is.
    auto kept = [&](vtkIdType k)
    {
      const Tri t = { welded[id(3 * k)], welded[id(3 * k + 1)], welded[id(3 * k + 2)] };
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      {
        return false;
      }
      const Vec3 n = Cross(Sub(this->M.Points[t[1]], this->M.Points[t[0]]),
        Sub(this->M.Points[t[2]], this->M.Points[t[0]]));
      return n[0] * n[0] + n[1] * n[1] + n[2] * n[2] > 0.0;
    };
    const vtkIdType block = 65536;
    const vtkIdType numBlocks = (numCells + block - 1) / block;
    std::vector<size_t> at(static_cast<size_t>(numBlocks) + 1, 0);
    std::vector<unsigned char> keep(static_cast<size_t>(numCells));
    std::atomic<bool> triangles(true);
    std::atomic<vtkIdType> badCell(std::numeric_limits<vtkIdType>::max());
    vtkSMPTools::For(0, numBlocks,
      [&](vtkIdType b0, vtkIdType b1)
      {
        vtkIdType bad = std::numeric_limits<vtkIdType>::max();
        for (vtkIdType b = b0; b < b1; ++b)
        {
          size_t n = 0;
          for (vtkIdType k = b * block; k < std::min(numCells, (b + 1) * block); ++k)
          {
            if (offset(k + 1) - offset(k) != 3)
            {
              triangles = false;
              return;
            }
            const vtkIdType v[3] = { id(3 * k), id(3 * k + 1), id(3 * k + 2) };
            if (v[0] < 0 || v[0] >= np || v[1] < 0 || v[1] >= np || v[2] < 0 || v[2] >= np)
            {
              bad = std::min(bad, k);
              keep[k] = 0;
              continue;
            }
            keep[k] = kept(k) ? 1 : 0;
            n += keep[k];
          }
          at[static_cast<size_t>(b) + 1] = n;
        }
        vtkIdType seen = badCell.load();
        while (bad < seen && !badCell.compare_exchange_weak(seen, bad))
        {
        }
      });
    if (!triangles)
    {
      return 0;
    }
    if (badCell.load() < numCells)
    {
      this->Error = "Object " + std::to_string(object) + ": polygon " +
        std::to_string(badCell.load()) + " refers to a point that does not exist.";
      return -1;
    }
    const size_t first = this->M.Tris.size();
    for (size_t b = 0; b < static_cast<size_t>(numBlocks); ++b)
    {
      at[b + 1] += at[b];
    }
    const bool useLabels = this->LabelArrayName && *this->LabelArrayName;
    this->M.Tris.resize(first + at.back());
    if (this->M.Keyed)
    {
      this->M.TriCell.resize(first + at.back());
    }
    if (useLabels)
    {
      this->M.TriLabel.resize(first + at.back());
    }
    Tri* tris = this->M.Tris.data();
    vtkSMPTools::For(0, numBlocks,
      [&](vtkIdType b0, vtkIdType b1)
      {
        for (vtkIdType b = b0; b < b1; ++b)
        {
          size_t out = first + at[static_cast<size_t>(b)];
          for (vtkIdType k = b * block; k < std::min(numCells, (b + 1) * block); ++k)
          {
            if (keep[k])
            {
              tris[out] = { welded[id(3 * k)], welded[id(3 * k + 1)], welded[id(3 * k + 2)] };
              if (this->M.Keyed)
              {
                this->M.TriCell[out] = polyOffset + k;
              }
              if (useLabels)
              {
                this->M.TriLabel[out] = labels ? labels->GetComponent(polyOffset + k, 0) : 0.0;
              }
              ++out;
            }
          }
        }
      });
    return 1;
  }

  // A global id read as a double: -1 unless it is a whole number that a vtkIdType holds.
  static vtkIdType KeyOf(double id)
  {
    return id >= 0 && id < 9.2e18 && id == std::floor(id) ? static_cast<vtkIdType>(id) : -1;
  }

  // Keyed: the points of one object just welded get the smallest of the input's point
  // GlobalIds welded into each (-1 without them).
  void KeyPoints(vtkPolyData* pd, vtkIdType np, const std::vector<int>& welded)
  {
    std::vector<vtkIdType>& keys = this->M.PointKeys;
    keys.resize(this->M.Points.size(), -1);
    vtkDataArray* ids = pd->GetPointData()->GetGlobalIds();
    if (!ids || ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() < np)
    {
      return;
    }
    for (vtkIdType i = 0; i < np; ++i)
    {
      const vtkIdType id = KeyOf(ids->GetComponent(i, 0));
      vtkIdType& key = keys[static_cast<size_t>(welded[static_cast<size_t>(i)])];
      if (id >= 0 && (key < 0 || id < key))
      {
        key = id;
      }
    }
  }

  // Keyed: the faces of one object just made (from `first`) get their cell's global id.
  void KeyTriangles(vtkPolyData* pd, vtkIdType first)
  {
    vtkDataArray* ids = pd->GetCellData()->GetGlobalIds();
    const vtkIdType numCells = pd->GetNumberOfCells();
    if (ids && (ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() < numCells))
    {
      ids = nullptr;
    }
    this->M.TriKeys.resize(this->M.Tris.size(), -1);
    for (size_t f = static_cast<size_t>(first); f < this->M.Tris.size(); ++f)
    {
      this->M.TriKeys[f] = ids ? KeyOf(ids->GetComponent(this->M.TriCell[f], 0)) : -1;
    }
  }

  bool operator()(vtkIllustration::AbortCheck& abort)
  {
    size_t estimate = 0;
    for (size_t object = 0; object < this->Leaves.size(); ++object)
    {
      const auto& leaf = this->Leaves[object];
      if (this->Reused[object])
      {
        continue;
      }
      for (vtkCellArray* cells : { leaf.Data->GetPolys(), leaf.Data->GetStrips() })
      {
        if (cells)
        {
          estimate += static_cast<size_t>(std::max<vtkIdType>(
            0, cells->GetNumberOfConnectivityIds() - 2 * cells->GetNumberOfCells()));
        }
      }
    }
    this->M.Tris.reserve(estimate);
    const bool useLabels = this->LabelArrayName && *this->LabelArrayName;
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> triIds;
    std::vector<std::array<vtkIdType, 3>> localTris;
    std::vector<int> welded;
    for (size_t object = 0; object < this->Leaves.size(); ++object)
    {
      vtkPolyData* pd = this->Leaves[object].Data;
      this->M.Names.push_back(this->Leaves[object].Name);
      Range& range = this->Ranges[object];
      range.FirstPoint = static_cast<vtkIdType>(this->M.Points.size());
      range.FirstTri = static_cast<vtkIdType>(this->M.Tris.size());
      if (this->Reused[object])
      {
        continue;
      }
      vtkPoints* pts = pd->GetPoints();
      const vtkIdType np = pd->GetNumberOfPoints();
      double lo[3], hi[3];
      if (!this->WeldPoints(object, pts, np, welded, lo, hi))
      {
        return false;
      }
      if (np > 1 && pts->GetDataType() == VTK_FLOAT)
      {
        this->CheckSinglePrecision(object, lo, hi);
      }
      if (this->M.Keyed)
      {
        this->KeyPoints(pd, np, welded);
      }
      vtkDataArray* labels = nullptr;
      if (useLabels)
      {
        labels = pd->GetCellData()->GetArray(this->LabelArrayName);
        const std::string which = "Object " + std::to_string(object) + " (" +
          this->Leaves[object].Name.substr(0, 200) + "): the label array '" +
          std::string(this->LabelArrayName).substr(0, 100) + "' ";
        if (!labels && pd->GetCellData()->GetAbstractArray(this->LabelArrayName))
        {
          this->Error = which + "is not numeric (labels are numbers)";
          return false;
        }
        if (!labels)
        {
          this->Warnings.push_back("Object " + std::to_string(object) + " has no cell array '" +
            this->LabelArrayName + "'; its faces get label 0.");
        }
        else if (labels->GetNumberOfComponents() != 1)
        {
          this->Error = which + "has " + std::to_string(labels->GetNumberOfComponents()) +
            " components (labels are one number a cell)";
          return false;
        }
        else
        {
          // Labels are compared as doubles: each must be finite and exact (|label| <= 2^53,
          // beyond which neighbouring int64 labels become equal and their borders vanish).
          for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
          {
            const double v = labels->GetComponent(c, 0);
            if (!std::isfinite(v) || std::fabs(v) > 9007199254740992.0)
            {
              this->Error = which + "holds " + std::to_string(v) + " at cell " + std::to_string(c) +
                " (labels must be finite and at most 2^53 in size)";
              return false;
            }
          }
        }
      }
      auto addTri = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType cellId)
      {
        const int ga = welded[a], gb = welded[b], gc = welded[c];
        if (ga == gb || gb == gc || ga == gc)
        {
          return;
        }
        const Vec3 n = Cross(
          Sub(this->M.Points[gb], this->M.Points[ga]), Sub(this->M.Points[gc], this->M.Points[ga]));
        if (!(Norm(n) > 0.0))
        {
          return; // zero area
        }
        this->M.Tris.push_back({ ga, gb, gc });
        if (this->M.Keyed)
        {
          this->M.TriCell.push_back(cellId);
        }
        if (useLabels)
        {
          this->M.TriLabel.push_back(labels ? labels->GetComponent(cellId, 0) : 0.0);
        }
      };
      // Every id of a cell names a point of the object; otherwise the reason, and false.
      auto validIds = [&](vtkIdType n, const vtkIdType* ids, const char* what, vtkIdType k)
      {
        for (vtkIdType j = 0; j < n; ++j)
        {
          if (ids[j] < 0 || ids[j] >= np)
          {
            this->Error = "Object " + std::to_string(object) + ": " + what + " " +
              std::to_string(k) + " refers to a point that does not exist.";
            return false;
          }
        }
        return true;
      };
      const vtkIdType polyOffset = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
      vtkCellArray* polys = pd->GetPolys();
      int fast = polys ? this->WeldTriangles(object, polys, np, welded, labels, polyOffset) : 0;
      if (fast < 0)
      {
        return false;
      }
      if (polys && !fast)
      {
        auto iter = vtk::TakeSmartPointer(polys->NewIterator());
        vtkIdType k = 0;
        for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++k)
        {
          vtkIdType n;
          const vtkIdType* ids;
          iter->GetCurrentCell(n, ids);
          if (!validIds(n, ids, "polygon", k))
          {
            return false;
          }
          vtkIllustration::TriangulatePolygon(
            n, ids, pts, polygon, triIds, localTris, &this->Budget);
          for (const auto& t : localTris)
          {
            addTri(t[0], t[1], t[2], polyOffset + k);
          }
        }
      }
      const vtkIdType stripOffset = polyOffset + pd->GetNumberOfPolys();
      if (vtkCellArray* strips = pd->GetStrips())
      {
        auto iter = vtk::TakeSmartPointer(strips->NewIterator());
        vtkIdType k = 0;
        for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++k)
        {
          vtkIdType n;
          const vtkIdType* ids;
          iter->GetCurrentCell(n, ids);
          if (!validIds(n, ids, "strip", k))
          {
            return false;
          }
          for (vtkIdType j = 0; j + 2 < n; ++j)
          {
            if (j % 2 == 0)
            {
              addTri(ids[j], ids[j + 1], ids[j + 2], stripOffset + k);
            }
            else
            {
              addTri(ids[j + 1], ids[j], ids[j + 2], stripOffset + k);
            }
          }
        }
      }
      range.NumPoints = static_cast<vtkIdType>(this->M.Points.size()) - range.FirstPoint;
      range.NumTris = static_cast<vtkIdType>(this->M.Tris.size()) - range.FirstTri;
      if (this->M.Keyed)
      {
        this->KeyTriangles(pd, range.FirstTri);
      }
      this->Filter->UpdateProgress(0.3 * (object + 1) / this->Leaves.size());
      if (abort())
      {
        return true;
      }
    }
    const size_t limit = static_cast<size_t>(MaximumIds);
    if (this->M.Points.size() > limit || this->M.Tris.size() > limit)
    {
      this->Error = "The scene is too large (" + std::to_string(this->M.Tris.size()) +
        " triangles, " + std::to_string(this->M.Points.size()) + " points; at most " +
        std::to_string(limit) + " each).";
      return false;
    }
    return true;
  }
};

// ---- Stage 2: unit face normals, vtkIllustration::UnitFaceNormals (the extractor's).

// ---- Stage 3: area-weighted vertex normals (only when the output holds them), each face
// counted with its sign (+1 or -1; all +1 without `sign`). Every vertex sums its faces in
// face order, as one serial pass would, so the normals do not depend on the threads:
// the vertices are split into ranges, and the thread of a range goes over every face and
// adds to the vertices of its range only.
void VertexNormals(Mesh& m, const signed char* sign = nullptr)
{
  constexpr int Ahead = 16; // faces
  const vtkIdType numPoints = m.NumPoints;
  const int numTris = m.NumFaces;
  const vtkIdType parts = std::max<vtkIdType>(1,
    std::min<vtkIdType>(
      { vtkSMPTools::GetEstimatedNumberOfThreads(), 8, numTris / vtkIllustration::ThreadedFrom }));
  vtkSMPTools::For(0, parts, 1,
    [&](vtkIdType p0, vtkIdType p1)
    {
      for (vtkIdType p = p0; p < p1; ++p)
      {
        const int lo = static_cast<int>(numPoints * p / parts);
        const int hi = static_cast<int>(numPoints * (p + 1) / parts);
        double* normals = m.VertexNormals;
        std::fill(
          normals + 3 * static_cast<size_t>(lo), normals + 3 * static_cast<size_t>(hi), 0.0);
        for (int f = 0; f < numTris; ++f)
        {
          if (f + Ahead < numTris)
          {
            // The points and sums of a face a few on (all over the vertices).
            // (Only those of a face with a corner in this range: the others are skipped.)
            const Tri& u = m.Faces[f + Ahead];
            if ((u[0] >= lo && u[0] < hi) || (u[1] >= lo && u[1] < hi) || (u[2] >= lo && u[2] < hi))
            {
              for (int k = 0; k < 3; ++k)
              {
                const size_t v = 3 * static_cast<size_t>(u[k]);
                if (u[k] >= lo && u[k] < hi)
                {
                  vtkIllustration::Prefetch(normals + v);
                }
                vtkIllustration::Prefetch(m.FloatXYZ ? static_cast<const void*>(m.FloatXYZ + v)
                                                     : static_cast<const void*>(m.DoubleXYZ + v));
              }
            }
          }
          const Tri& t = m.Faces[f];
          const bool in[3] = { t[0] >= lo && t[0] < hi, t[1] >= lo && t[1] < hi,
            t[2] >= lo && t[2] < hi };
          if (!(in[0] || in[1] || in[2]))
          {
            continue;
          }
          const Vec3 n = m.AreaVector(t);
          const double s = sign ? sign[f] : 1.0; // (1 * n and -1 * n are exact)
          for (int k = 0; k < 3; ++k)
          {
            if (in[k])
            {
              double* v = normals + 3 * static_cast<size_t>(t[k]);
              v[0] += s * n[0];
              v[1] += s * n[1];
              v[2] += s * n[2];
            }
          }
        }
        for (int v = lo; v < hi; ++v)
        {
          double* s = normals + 3 * static_cast<size_t>(v);
          const double l = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
          for (int k = 0; k < 3; ++k)
          {
            s[k] = l > 0 ? s[k] / l : 0.0;
          }
        }
      }
    });
}

// ---- Stage 4: the faces around every edge. Each side of a face (slot k runs from
// corner k to corner k + 1) is listed under the lower of its two ends, so a vertex's list
// holds the sides of the edges it is the lower end of; sorted by other end and face, the
// sides of one edge are together, lowest face first. Each slot is in one list, so it is
// written by one thread.
struct EdgeSides
{
  std::vector<int> RowStart; // per vertex, into Sides
  // One side of an edge from its lower end a, as a sort key:
  // (other end << 32) | (face << 3) | (slot << 1) | forward (the face runs a -> other).
  // Three a face: as many bytes as the faces' normals (three doubles), whose array holds
  // them until the normals are computed (`room` in List), when the output has one.
  uint64_t* Sides = nullptr;
  vtkIllustration::Scratch<uint64_t> Own; // the sides without that room

  // The side from corner a to corner b (a != b: the scene has no face with a repeated
  // corner), of slot `slot` of `face`.
  static uint64_t Side(int a, int b, vtkIdType face, int slot)
  {
    const bool forward = a < b;
    return (static_cast<uint64_t>(forward ? b : a) << 32) | (static_cast<uint64_t>(face) << 3) |
      (static_cast<uint64_t>(slot) << 1) | (forward ? 1u : 0u);
  }

  // In parallel without atomics: the faces are split into a few consecutive parts, each
  // counts its sides per vertex in its own row of counts, and each vertex's list takes
  // the parts' sides in part order (so every list is in face order, for any number of
  // threads; EdgeTopology sorts the lists, which needs no order).
  void List(const Mesh& m, void* room)
  {
    constexpr vtkIdType Ahead = 16; // faces
    static_assert(
      MaximumIds < (1 << 29), "a face, its slot and direction fit a side's low 32 bits");
    const vtkIdType numPoints = m.NumPoints;
    const vtkIdType numTris = m.NumFaces;
    const vtkIdType parts = std::max<vtkIdType>(1,
      std::min<vtkIdType>({ vtkSMPTools::GetEstimatedNumberOfThreads(), 4,
        numTris / vtkIllustration::ThreadedFrom }));
    // cursor[p * numPoints + v]: part p's count of vertex v's sides, then where they go.
    vtkIllustration::Scratch<int> cursor(static_cast<size_t>(parts * numPoints));
    vtkSMPTools::For(0, parts, 1,
      [&](vtkIdType p0, vtkIdType p1)
      {
        for (vtkIdType p = p0; p < p1; ++p)
        {
          int* count = cursor.data() + p * numPoints;
          std::fill(count, count + numPoints, 0);
          for (vtkIdType f = numTris * p / parts; f < numTris * (p + 1) / parts; ++f)
          {
            const Tri& t = m.Faces[f];
            ++count[std::min(t[0], t[1])];
            ++count[std::min(t[1], t[2])];
            ++count[std::min(t[2], t[0])];
          }
        }
      });
    this->RowStart.resize(static_cast<size_t>(numPoints) + 1);
    int at = 0;
    for (vtkIdType v = 0; v < numPoints; ++v)
    {
      this->RowStart[v] = at;
      for (vtkIdType p = 0; p < parts; ++p)
      {
        int& c = cursor[p * numPoints + v];
        const int n = c;
        c = at;
        at += n;
      }
    }
    this->RowStart[numPoints] = at;
    // (Every slot of every face is one side: `at` is 3 a face.)
    if (room)
    {
      this->Sides = static_cast<uint64_t*>(room);
    }
    else
    {
      this->Own.resize(static_cast<size_t>(at));
      this->Sides = this->Own.data();
    }
    vtkSMPTools::For(0, parts, 1,
      [&](vtkIdType p0, vtkIdType p1)
      {
        for (vtkIdType p = p0; p < p1; ++p)
        {
          int* fill = cursor.data() + p * numPoints;
          const vtkIdType last = numTris * (p + 1) / parts;
          for (vtkIdType f = numTris * p / parts; f < last; ++f)
          {
            if (f + Ahead < last)
            {
              // Where the sides of a face a few on go (all over the lists).
              const Tri& u = m.Faces[f + Ahead];
              for (int k = 0; k < 3; ++k)
              {
                vtkIllustration::Prefetch(this->Sides + fill[std::min(u[k], u[(k + 1) % 3])]);
              }
            }
            const Tri& t = m.Faces[f];
            for (int k = 0; k < 3; ++k)
            {
              const int a = t[k], b = t[(k + 1) % 3];
              this->Sides[fill[std::min(a, b)]++] = Side(a, b, f, k);
            }
          }
        }
      });
  }
};

struct EdgeTopology
{
  Mesh& M;
  EdgeSides& E;
  vtkIllustration::AbortCheck& Abort;

  static int Other(uint64_t side) { return static_cast<int>(side >> 32); }
  static int Face(uint64_t side) { return static_cast<int>((side >> 3) & 0x1fffffff); }
  static int Slot(uint64_t side) { return static_cast<int>((side >> 1) & 3); }
  static bool Forward(uint64_t side) { return (side & 1) != 0; }

  static constexpr vtkIdType Ahead = 8; // vertices

  void operator()(vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType a = begin; a < end; ++a)
    {
      if ((a - begin) % 65536 == 0 && this->Abort())
      {
        return;
      }
      if (a + Ahead < end)
      {
        // Where the sides of a list a few vertices on are written (all over the faces).
        for (int j = this->E.RowStart[a + Ahead]; j < this->E.RowStart[a + Ahead + 1]; ++j)
        {
          const size_t slot = 3 * static_cast<size_t>(Face(this->E.Sides[j]));
          vtkIllustration::Prefetch(this->M.Neighbors + slot);
          vtkIllustration::Prefetch(this->M.Classes + slot);
        }
      }
      // Unique keys, sorted in place: an insertion sort for the usual short lists
      // (about six), std::sort for a vertex of many faces (a fan's centre).
      uint64_t* row = this->E.Sides + this->E.RowStart[a];
      const size_t n = static_cast<size_t>(this->E.RowStart[a + 1] - this->E.RowStart[a]);
      if (n > 24)
      {
        std::sort(row, row + n);
      }
      else
      {
        for (size_t i = 1; i < n; ++i)
        {
          const uint64_t x = row[i];
          size_t j = i;
          for (; j > 0 && x < row[j - 1]; --j)
          {
            row[j] = row[j - 1];
          }
          row[j] = x;
        }
      }
      for (size_t i = 0; i < n;)
      {
        size_t j = i + 1;
        while (j < n && Other(row[j]) == Other(row[i]))
        {
          ++j;
        }
        this->Classify(row + i, j - i);
        i = j;
      }
    }
  }

  void Set(uint64_t side, int neighbor, unsigned char bits)
  {
    const size_t slot = 3 * static_cast<size_t>(Face(side)) + Slot(side);
    this->M.Neighbors[slot] = neighbor;
    this->M.Classes[slot] = bits;
  }

  // The corner of a side's face off its edge. Two sides of one edge whose apexes agree
  // are of faces with the same three corners (of one object: the weld gives every object
  // points of its own).
  int Apex(uint64_t side) const
  {
    const Tri& t = this->M.Faces[Face(side)];
    return t[(Slot(side) + 2) % 3];
  }

  // The n sides of one edge; the first is of the lowest face.
  void Classify(const uint64_t* sides, size_t n)
  {
    using S = vtkSceneSurfaceFilter;
    if (n > 2 && n <= 64)
    {
      // A face that repeats an earlier one of its object (a mesh saved twice over, a
      // shell duplicated: common in STL soups) adds nothing: the edge is classified among
      // the distinct faces, and each repeat's side points at the face it repeats, as a
      // non-manifold side that emits nothing (and that the orientation does not cross).
      uint64_t distinct[64];
      size_t d = 0;
      for (size_t p = 0; p < n; ++p)
      {
        size_t twin = 0;
        while (twin < d && this->Apex(sides[p]) != this->Apex(distinct[twin]))
        {
          ++twin;
        }
        if (twin < d)
        {
          this->Set(sides[p], Face(distinct[twin]), S::NON_MANIFOLD);
        }
        else
        {
          distinct[d++] = sides[p];
        }
      }
      if (d < n)
      {
        this->ClassifyDistinct(distinct, d);
        return;
      }
    }
    this->ClassifyDistinct(sides, n);
  }

  // The n sides of one edge of distinct faces; the first is of the lowest face.
  void ClassifyDistinct(const uint64_t* sides, size_t n)
  {
    using S = vtkSceneSurfaceFilter;
    if (n == 1)
    {
      this->Set(sides[0], -1, S::BOUNDARY | S::REPRESENTATIVE);
      return;
    }
    const unsigned char nonManifold = n > 2 ? S::NON_MANIFOLD : 0;
    for (size_t p = 0; p < n; ++p)
    {
      const uint64_t other = p == 0 ? sides[1] : sides[0];
      const unsigned char flip = Forward(sides[p]) == Forward(other) ? S::FLIP : 0;
      this->Set(sides[p], Face(other), nonManifold | flip | (p == 0 ? S::REPRESENTATIVE : 0));
    }
  }
};

// ---- Stage 4b: vertex normals of consistently oriented faces. Faces wound against their
// neighbours (a part of the mesh flipped by a bad export) would cancel in the vertex
// normals and make smooth contours loop around them: each connected part (over manifold
// edges) is oriented like the larger area of its faces, and the vertex normals are
// summed over the faces turned so. The faces themselves are left as they are.
void OrientVertexNormals(Mesh& m)
{
  using S = vtkSceneSurfaceFilter;
  const size_t numTris = static_cast<size_t>(m.NumFaces);
  // Most meshes are wound consistently: no manifold edge is FLIP, and nothing turns.
  std::atomic<bool> anyFlip(false);
  vtkSMPTools::For(0, static_cast<vtkIdType>(3 * numTris),
    [&](vtkIdType begin, vtkIdType end)
    {
      bool found = false;
      for (vtkIdType i = begin; i < end && !found; ++i)
      {
        const unsigned char c = m.Classes[i];
        found =
          m.Neighbors[i] >= 0 && (c & S::FLIP) && !(c & (S::NON_MANIFOLD | S::BOUNDARY | S::SEAM));
      }
      if (found)
      {
        anyFlip = true;
      }
    });
  if (!anyFlip)
  {
    return;
  }
  std::vector<signed char> sign(numTris, 0);
  std::vector<int> stack, part;
  std::vector<char> collected; // made only when some part is wound inconsistently
  bool anyFlipped = false;
  // The faces across manifold edges of face f, with the sign each should have.
  auto neighbours = [&](int f, auto&& visit)
  {
    for (int k = 0; k < 3; ++k)
    {
      const unsigned char c = m.Classes[3 * static_cast<size_t>(f) + k];
      const int nb = m.Neighbors[3 * static_cast<size_t>(f) + k];
      if (nb >= 0 && !(c & (S::NON_MANIFOLD | S::BOUNDARY | S::SEAM)))
      {
        visit(nb, (c & S::FLIP) ? static_cast<signed char>(-sign[f]) : sign[f]);
      }
    }
  };
  for (size_t seed = 0; seed < numTris; ++seed)
  {
    if (sign[seed])
    {
      continue;
    }
    // Flood the part from the seed, giving each face the sign that agrees with its
    // neighbour's winding; no memory beyond the stack unless a face turns out flipped.
    sign[seed] = 1;
    stack.assign(1, static_cast<int>(seed));
    bool flips = false, contradiction = false;
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      neighbours(f,
        [&](int nb, signed char want)
        {
          flips |= want < 0;
          if (!sign[nb])
          {
            sign[nb] = want;
            stack.push_back(nb);
          }
          else
          {
            contradiction |= sign[nb] != want;
          }
        });
    }
    if (!flips)
    {
      continue; // consistently wound (the usual case)
    }
    if (contradiction)
    {
      // No orientation agrees with every edge (a Moebius band, or a seam stitched the
      // wrong way round, as some parametric sources write theirs): the part's faces are
      // left as they are wound, each counting with its own sign.
      stack.assign(1, static_cast<int>(seed));
      sign[seed] = 2; // visited in this pass
      while (!stack.empty())
      {
        const int f = stack.back();
        stack.pop_back();
        neighbours(f,
          [&](int nb, signed char)
          {
            if (sign[nb] != 2)
            {
              sign[nb] = 2;
              stack.push_back(nb);
            }
          });
      }
      continue;
    }
    // Flood it again to collect its faces and their areas by sign.
    collected.resize(numTris, 0);
    part.clear();
    stack.assign(1, static_cast<int>(seed));
    collected[seed] = 1;
    double kept = 0.0, turned = 0.0;
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      part.push_back(f);
      const Tri& t = m.Faces[f];
      (sign[f] > 0 ? kept : turned) += Norm(m.AreaVector(t));
      neighbours(f,
        [&](int nb, signed char)
        {
          if (!collected[nb])
          {
            collected[nb] = 1;
            stack.push_back(nb);
          }
        });
    }
    const signed char keep = kept >= turned ? 1 : -1;
    for (int f : part)
    {
      sign[f] = static_cast<signed char>(sign[f] * keep);
      anyFlipped |= sign[f] < 0;
    }
  }
  if (!anyFlipped)
  {
    return;
  }
  std::replace(sign.begin(), sign.end(), static_cast<signed char>(2), static_cast<signed char>(1));
  VertexNormals(m, sign.data());
}

// ---- Stage 5: seams. Boundary edges of different objects at the same positions
// (exactly two of them) are each other's neighbours. `point(v)` gives point v; `conn`
// holds 3 point ids per face, `objects` each face's object.
template <typename PointFn>
void MatchSeams(size_t numTris, size_t numObjects, const int* conn, const int* objects,
  int* neighbors, unsigned char* classes, PointFn point)
{
  struct Open
  {
    Vec3 Lo, Hi; // end positions, Lo < Hi
    int Face, Slot;
    bool Forward; // the face runs Lo -> Hi
  };
  std::vector<Open> open;
  for (size_t f = 0; f < numTris; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (classes[3 * f + k] & vtkSceneSurfaceFilter::BOUNDARY)
      {
        const Vec3 p = point(conn[3 * f + k]);
        const Vec3 q = point(conn[3 * f + (k + 1) % 3]);
        const bool forward = p < q;
        open.push_back({ forward ? p : q, forward ? q : p, static_cast<int>(f), k, forward });
      }
    }
  }
  if (numObjects < 2 || open.size() < 2)
  {
    return;
  }
  std::sort(open.begin(), open.end(),
    [](const Open& x, const Open& y) {
      return x.Lo < y.Lo || (x.Lo == y.Lo && (x.Hi < y.Hi || (x.Hi == y.Hi && x.Face < y.Face)));
    });
  for (size_t i = 0; i < open.size();)
  {
    size_t j = i + 1;
    while (j < open.size() && open[j].Lo == open[i].Lo && open[j].Hi == open[i].Hi)
    {
      ++j;
    }
    if (j - i == 2 && objects[open[i].Face] != objects[open[i + 1].Face])
    {
      const Open& x = open[i];
      const Open& y = open[i + 1];
      const unsigned char flip = x.Forward == y.Forward ? vtkSceneSurfaceFilter::FLIP : 0;
      neighbors[3 * static_cast<size_t>(x.Face) + x.Slot] = y.Face;
      classes[3 * static_cast<size_t>(x.Face) + x.Slot] =
        vtkSceneSurfaceFilter::SEAM | vtkSceneSurfaceFilter::REPRESENTATIVE | flip;
      neighbors[3 * static_cast<size_t>(y.Face) + y.Slot] = x.Face;
      classes[3 * static_cast<size_t>(y.Face) + y.Slot] = vtkSceneSurfaceFilter::SEAM | flip;
    }
    i = j;
  }
}

void MatchSeams(Mesh& m)
{
  static_assert(sizeof(Tri) == 3 * sizeof(int), "faces are packed");
  if (m.NumFaces == 0)
  {
    return;
  }
  MatchSeams(static_cast<size_t>(m.NumFaces), m.Names.size(), m.Faces[0].data(), m.FaceObjects,
    m.Neighbors, m.Classes, [&m](int v) { return m.P(v); });
}

// ---- The output: points, triangles and cell arrays, allocated once the sizes are
// known; the stages after welding write normals and topology straight into them.
struct OutputArrays
{
  vtkPoints* Points = nullptr;
  double* VertexNormals = nullptr; // 3 per point; null without the Normals point array
  int* Conn = nullptr;             // 3 per face
  int* Objects = nullptr;
  double* FaceNormals = nullptr; // 3 per face; null without the Normals cell array
  int* Neighbors = nullptr;      // 3 per face
  unsigned char* Classes = nullptr;
  double* Labels = nullptr;       // null without a label array
  vtkIdType* PointKeys = nullptr; // SourcePointIds and SourceCellIds: null unless keyed
  vtkIdType* TriKeys = nullptr;
  vtkIdType NumPoints = 0, NumTris = 0;

  // The arrays of `pd` when it is an output of this filter (as AllocateArrays makes
  // them); false otherwise.
  bool Get(vtkPolyData* pd, bool labels, bool keyed, NormalArrays normals)
  {
    namespace N = vtkIllustration;
    this->Points = pd->GetPoints();
    this->NumPoints = pd->GetNumberOfPoints();
    this->NumTris = pd->GetNumberOfPolys();
    vtkCellArray* polys = pd->GetPolys();
    vtkCellData* cd = pd->GetCellData();
    auto* vn = vtkDoubleArray::SafeDownCast(pd->GetPointData()->GetNormals());
    auto* fn = vtkDoubleArray::SafeDownCast(cd->GetNormals());
    auto* objects = vtkIntArray::SafeDownCast(cd->GetArray(N::ObjectIdArray));
    auto* neighbors = vtkIntArray::SafeDownCast(cd->GetArray(N::EdgeNeighborsArray));
    auto* classes = vtkUnsignedCharArray::SafeDownCast(cd->GetArray(N::EdgeClassesArray));
    auto* lab = vtkDoubleArray::SafeDownCast(cd->GetArray(N::LabelArray));
    auto* pointKeys =
      vtkIdTypeArray::SafeDownCast(pd->GetPointData()->GetArray(N::SourcePointIdsArray));
    auto* triKeys = vtkIdTypeArray::SafeDownCast(cd->GetArray(N::SourceCellIdsArray));
    const vtkIdType nt = this->NumTris;
    if (!this->Points || !polys || polys->IsStorage64Bit() ||
      polys->GetNumberOfConnectivityIds() != 3 * nt || pd->GetNumberOfCells() != nt ||
      normals.Vertices != (vn != nullptr) ||
      (vn && vn->GetNumberOfValues() != 3 * this->NumPoints) || normals.Faces != (fn != nullptr) ||
      (fn && fn->GetNumberOfValues() != 3 * nt) || !objects || objects->GetNumberOfValues() != nt ||
      !neighbors || neighbors->GetNumberOfValues() != 3 * nt || !classes ||
      classes->GetNumberOfValues() != 3 * nt ||
      (labels && (!lab || lab->GetNumberOfValues() != nt)) ||
      (keyed &&
        (!pointKeys || pointKeys->GetNumberOfValues() != this->NumPoints || !triKeys ||
          triKeys->GetNumberOfValues() != nt)))
    {
      return false;
    }
    this->PointKeys = keyed ? pointKeys->GetPointer(0) : nullptr;
    this->TriKeys = keyed ? triKeys->GetPointer(0) : nullptr;
    this->VertexNormals = vn ? vn->GetPointer(0) : nullptr;
    this->Conn = polys->GetConnectivityArray32()->GetPointer(0);
    this->Objects = objects->GetPointer(0);
    this->FaceNormals = fn ? fn->GetPointer(0) : nullptr;
    this->Neighbors = neighbors->GetPointer(0);
    this->Classes = classes->GetPointer(0);
    this->Labels = labels ? lab->GetPointer(0) : nullptr;
    return true;
  }
};

// The Normals point and cell arrays of `out` that `normals` asks for (left for the
// stages to fill), pointed to by `a`. The scene stage allocates the cell normals before
// the edge topology, whose lists of sides they hold until the normals are computed,
// and the point normals after it, so that those and the lists are never held at once
// (the filter's peak).
void AllocateNormals(NormalArrays normals, vtkPolyData* out, OutputArrays& a)
{
  // A Normals array of `n` tuples (its values at `at`).
  auto newNormals = [](vtkIdType n, double*& at)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(vtkIllustration::NormalsArray);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(n);
    at = array->GetPointer(0);
    return vtkSmartPointer<vtkDoubleArray>(array);
  };
  if (normals.Vertices)
  {
    out->GetPointData()->SetNormals(newNormals(a.NumPoints, a.VertexNormals));
  }
  if (normals.Faces)
  {
    out->GetCellData()->SetNormals(newNormals(a.NumTris, a.FaceNormals));
  }
}

// Allocate the output's arrays for the sizes given (neighbours, classes and, with
// `withNormals`, the `normals` asked for, left for the stages to fill) and name the
// objects. `filled(a)` runs once the points, connectivity, objects, labels and keys are
// allocated and before the stages' arrays are: it fills them and frees what they were
// made from, whose memory the stages' arrays then reuse (the peak of the whole filter).
// The points and connectivity are `madePoints` and `madeConn` when given (adopted).
template <typename FilledFn>
OutputArrays AllocateArrays(vtkIdType numPoints, vtkIdType numTris, bool allFloat, bool labels,
  bool keyed, NormalArrays normals, const std::vector<std::string>& objectNames, vtkPolyData* out,
  FilledFn&& filled, bool withNormals = true, vtkDataArray* madePoints = nullptr,
  vtkTypeInt32Array* madeConn = nullptr)
{
  OutputArrays a;
  a.NumPoints = numPoints;
  a.NumTris = numTris;
  vtkNew<vtkPoints> points;
  points->SetDataType(allFloat ? VTK_FLOAT : VTK_DOUBLE);
  if (madePoints)
  {
    points->SetData(madePoints); // the welded points themselves
  }
  if (allFloat)
  {
    // One point's room to spare (zero): vtkEmbreeOccluderLocator then traces against the
    // float points in place (Embree reads 16 bytes at the last one) instead of copying.
    // (The welded points have that room already: WeldedPoints.)
    auto* xyz = vtkFloatArray::SafeDownCast(points->GetData());
    if (xyz->GetSize() < 3 * (numPoints + 1))
    {
      xyz->Resize(numPoints + 1); // (keeps any points, and their number)
    }
    std::fill_n(xyz->GetPointer(0) + 3 * numPoints, 3, 0.0f);
  }
  points->SetNumberOfPoints(numPoints);
  a.Points = points;

  vtkNew<vtkTypeInt32Array> offsets;
  offsets->SetNumberOfValues(numTris + 1);
  vtkSmartPointer<vtkTypeInt32Array> conn = madeConn;
  if (!conn)
  {
    conn = vtkSmartPointer<vtkTypeInt32Array>::New();
    conn->SetNumberOfValues(3 * numTris);
  }
  a.Conn = conn->GetPointer(0);
  {
    int* off = offsets->GetPointer(0);
    vtkSMPTools::For(0, numTris + 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType f = begin; f < end; ++f)
        {
          off[f] = static_cast<int>(3 * f);
        }
      });
  }
  vtkNew<vtkIntArray> objects;
  objects->SetName(vtkIllustration::ObjectIdArray);
  objects->SetNumberOfValues(numTris);
  a.Objects = objects->GetPointer(0);
  vtkNew<vtkDoubleArray> labelArray;
  if (labels)
  {
    labelArray->SetName(vtkIllustration::LabelArray);
    labelArray->SetNumberOfValues(numTris);
    a.Labels = labelArray->GetPointer(0);
  }
  vtkNew<vtkIdTypeArray> pointKeys, triKeys;
  if (keyed)
  {
    pointKeys->SetName(vtkIllustration::SourcePointIdsArray);
    pointKeys->SetNumberOfValues(numPoints);
    a.PointKeys = pointKeys->GetPointer(0);
    triKeys->SetName(vtkIllustration::SourceCellIdsArray);
    triKeys->SetNumberOfValues(numTris);
    a.TriKeys = triKeys->GetPointer(0);
  }
  filled(a);

  vtkNew<vtkIntArray> neighbors;
  neighbors->SetName(vtkIllustration::EdgeNeighborsArray);
  neighbors->SetNumberOfComponents(3);
  neighbors->SetNumberOfTuples(numTris);
  a.Neighbors = neighbors->GetPointer(0);
  vtkSMPTools::Fill(a.Neighbors, a.Neighbors + 3 * numTris, -1);
  vtkNew<vtkUnsignedCharArray> classes;
  classes->SetName(vtkIllustration::EdgeClassesArray);
  classes->SetNumberOfComponents(3);
  classes->SetNumberOfTuples(numTris);
  a.Classes = classes->GetPointer(0);
  vtkSMPTools::Fill(a.Classes, a.Classes + 3 * numTris, static_cast<unsigned char>(0));

  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, conn);
  out->SetPoints(points);
  out->SetPolys(polys);
  vtkCellData* cd = out->GetCellData();
  cd->AddArray(objects);
  cd->AddArray(neighbors);
  cd->AddArray(classes);
  if (labels)
  {
    cd->AddArray(labelArray);
  }
  if (keyed)
  {
    out->GetPointData()->AddArray(pointKeys);
    cd->AddArray(triKeys);
  }
  vtkNew<vtkStringArray> names;
  names->SetName(vtkIllustration::ObjectNamesArray);
  for (const std::string& n : objectNames)
  {
    names->InsertNextValue(n);
  }
  out->GetFieldData()->AddArray(names);
  if (withNormals)
  {
    AllocateNormals(normals, out, a);
  }
  return a;
}

OutputArrays AllocateArrays(vtkIdType numPoints, vtkIdType numTris, bool allFloat, bool labels,
  bool keyed, NormalArrays normals, const std::vector<std::string>& objectNames, vtkPolyData* out)
{
  return AllocateArrays(
    numPoints, numTris, allFloat, labels, keyed, normals, objectNames, out, [](OutputArrays&) {});
}

// The output of the welded mesh `m`: its points and faces are the welded arrays
// themselves, its labels and keys copied (and the mesh's copies released before the
// stages' arrays are made), each face's object from
// the objects' runs of faces `objects`, the arrays of the later stages pointed to by
// `m`, which reads the output's points and faces from then on.
void AllocateOutput(Mesh& m, const std::vector<Range>& objects, bool labels, vtkPolyData* out)
{
  const vtkIdType numPoints = static_cast<vtkIdType>(m.Points.size());
  const vtkIdType numTris = static_cast<vtkIdType>(m.Tris.size());
  auto fill = [&](OutputArrays& a)
  {
    if (m.Keyed)
    {
      std::copy(m.PointKeys.begin(), m.PointKeys.end(), a.PointKeys);
      std::copy(m.TriKeys.begin(), m.TriKeys.end(), a.TriKeys);
      std::vector<vtkIdType>().swap(m.PointKeys);
      std::vector<vtkIdType>().swap(m.TriKeys);
    }
    for (size_t o = 0; o < objects.size(); ++o)
    {
      int* first = a.Objects + objects[o].FirstTri;
      if (objects[o].NumTris > vtkIllustration::ThreadedFrom)
      {
        vtkSMPTools::Fill(first, first + objects[o].NumTris, static_cast<int>(o));
      }
      else
      {
        std::fill(first, first + objects[o].NumTris, static_cast<int>(o));
      }
    }
    if (labels)
    {
      std::copy(m.TriLabel.begin(), m.TriLabel.end(), a.Labels);
      std::vector<double>().swap(m.TriLabel);
    }
    // The stages after welding read the output's arrays; the mesh's copies go.
    static_assert(sizeof(Tri) == 3 * sizeof(int), "faces are packed");
    m.NumPoints = static_cast<int>(numPoints);
    m.NumFaces = static_cast<int>(numTris);
    m.FloatXYZ = m.AllFloat ? static_cast<const float*>(a.Points->GetVoidPointer(0)) : nullptr;
    m.DoubleXYZ = m.AllFloat ? nullptr : static_cast<const double*>(a.Points->GetVoidPointer(0));
    m.Faces = reinterpret_cast<const Tri*>(a.Conn);
    m.FaceObjects = a.Objects;
    m.Points.Release(); // (the output holds them)
    m.Tris.Release();
  };
  // The output's points and connectivity are the welded ones (an empty scene has none).
  if (!m.Points.Array)
  {
    m.Points.resize(0);
  }
  m.Points.Trim();
  m.Tris.Trim();
  OutputArrays a = AllocateArrays(numPoints, numTris, m.AllFloat, labels, m.Keyed, m.Normals,
    m.Names, out, fill, false, m.Points.Array, m.Tris.Ids);
  m.Neighbors = a.Neighbors;
  m.Classes = a.Classes;
}

// Copy object `object`, at `from` in `src`, to `to` in `dst`: every array, with point
// and face ids moved to their new places. Seams are undone (they are matched again
// over the whole scene).
void CopyObject(
  const OutputArrays& src, const Range& from, OutputArrays& dst, const Range& to, int object)
{
  const vtkIdType np = from.NumPoints, nt = from.NumTris;
  vtkDataArray* sp = src.Points->GetData();
  vtkDataArray* dp = dst.Points->GetData();
  if (sp->GetDataType() == dp->GetDataType())
  {
    const int size = sp->GetDataTypeSize();
    std::memcpy(static_cast<char*>(dp->GetVoidPointer(0)) + 3 * size * to.FirstPoint,
      static_cast<char*>(sp->GetVoidPointer(0)) + 3 * size * from.FirstPoint,
      static_cast<size_t>(3 * size * np));
  }
  else
  {
    for (vtkIdType v = 0; v < np; ++v)
    {
      double x[3];
      sp->GetTuple(from.FirstPoint + v, x);
      dp->SetTuple(to.FirstPoint + v, x);
    }
  }
  if (dst.VertexNormals && src.VertexNormals)
  {
    std::copy(src.VertexNormals + 3 * from.FirstPoint,
      src.VertexNormals + 3 * (from.FirstPoint + np), dst.VertexNormals + 3 * to.FirstPoint);
  }
  if (dst.FaceNormals && src.FaceNormals)
  {
    std::copy(src.FaceNormals + 3 * from.FirstTri, src.FaceNormals + 3 * (from.FirstTri + nt),
      dst.FaceNormals + 3 * to.FirstTri);
  }
  if (dst.Labels)
  {
    std::copy(
      src.Labels + from.FirstTri, src.Labels + from.FirstTri + nt, dst.Labels + to.FirstTri);
  }
  if (dst.PointKeys && src.PointKeys)
  {
    std::copy(src.PointKeys + from.FirstPoint, src.PointKeys + from.FirstPoint + np,
      dst.PointKeys + to.FirstPoint);
    std::copy(
      src.TriKeys + from.FirstTri, src.TriKeys + from.FirstTri + nt, dst.TriKeys + to.FirstTri);
  }
  const int pointShift = static_cast<int>(to.FirstPoint - from.FirstPoint);
  const int faceShift = static_cast<int>(to.FirstTri - from.FirstTri);
  vtkSMPTools::For(0, nt,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const size_t s = 3 * static_cast<size_t>(from.FirstTri + f);
        const size_t d = 3 * static_cast<size_t>(to.FirstTri + f);
        dst.Objects[to.FirstTri + f] = object;
        for (int k = 0; k < 3; ++k)
        {
          dst.Conn[d + k] = src.Conn[s + k] + pointShift;
          const unsigned char c = src.Classes[s + k];
          if (c & vtkSceneSurfaceFilter::SEAM)
          {
            dst.Classes[d + k] =
              vtkSceneSurfaceFilter::BOUNDARY | vtkSceneSurfaceFilter::REPRESENTATIVE;
            dst.Neighbors[d + k] = -1;
          }
          else
          {
            dst.Classes[d + k] = c;
            dst.Neighbors[d + k] = src.Neighbors[s + k] < 0 ? -1 : src.Neighbors[s + k] + faceShift;
          }
        }
      }
    });
}
}

// What the last execution made, for the next one to copy the objects that did not change.
struct vtkSceneSurfaceFilter::Internals
{
  struct Record
  {
    vtkWeakPointer<vtkPolyData> Data; // the input object
    vtkMTimeType MTime = 0;           // its modification time then
    Range Where;                      // its place in Previous
  };
  std::vector<Record> Objects;
  std::string LabelArrayName;
  vtkSmartPointer<vtkPolyData> Previous; // the last output (its arrays, shared)

  void Clear()
  {
    this->Objects.clear();
    this->Previous = nullptr;
  }
};

//------------------------------------------------------------------------------
vtkSceneSurfaceFilter::vtkSceneSurfaceFilter()
  : Impl(new Internals)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkSceneSurfaceFilter::~vtkSceneSurfaceFilter()
{
  this->SetController(nullptr);
  this->SetLabelArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkSceneSurfaceFilter::FillInputPortInformation(int, vtkInformation* info)
{
  vtkIllustration::AcceptScene(info);
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSceneSurfaceFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller);
  // A distributed run is not stopped midway: every process must reach the same steps.
  vtkIllustration::AbortCheck abort(distributed ? nullptr : this);
  std::vector<vtkIllustration::SceneObject> leaves;
  std::vector<vtkSmartPointer<vtkPolyData>> placeholders; // leaves other processes hold
  if (distributed)
  {
    // Every process has its piece of each object (ObjectId and names agree).
    std::vector<vtkDataObject*> inputs;
    for (int c = 0; c < inputVector[0]->GetNumberOfInformationObjects(); ++c)
    {
      inputs.push_back(inputVector[0]->GetInformationObject(c)->Get(vtkDataObject::DATA_OBJECT()));
    }
    const std::string why =
      vtkIllustration::CollectObjectsOfPieces(inputs, distributed, leaves, placeholders);
    if (!why.empty())
    {
      vtkErrorMacro(<< "Cannot make the scene surface: " << why << ".");
      return 0;
    }
  }
  else
  {
    for (int c = 0; c < inputVector[0]->GetNumberOfInformationObjects(); ++c)
    {
      vtkIllustration::CollectObjects(
        inputVector[0]->GetInformationObject(c)->Get(vtkDataObject::DATA_OBJECT()), leaves);
    }
  }
  const bool useLabels = this->LabelArrayName && *this->LabelArrayName;
  const std::string labelName = useLabels ? this->LabelArrayName : "";

  // The objects unchanged since the last execution are copied from its output.
  Internals& impl = *this->Impl;
  OutputArrays previous;
  std::vector<char> reused(leaves.size(), 0);
  std::vector<Range> from(leaves.size());
  if (this->ReuseUnchangedObjects && impl.Previous && impl.LabelArrayName == labelName &&
    previous.Get(impl.Previous, useLabels, distributed != nullptr,
      NormalArrays{ this->ComputeCellNormals, this->ComputePointNormals }))
  {
    for (size_t o = 0; o < leaves.size(); ++o)
    {
      for (const Internals::Record& r : impl.Objects)
      {
        if (r.Data == leaves[o].Data && r.MTime == leaves[o].Data->GetMTime() &&
          r.Where.FirstPoint + r.Where.NumPoints <= previous.NumPoints &&
          r.Where.FirstTri + r.Where.NumTris <= previous.NumTris)
        {
          reused[o] = 1;
          from[o] = r.Where;
          break;
        }
      }
    }
  }
  const bool anyReused = std::find(reused.begin(), reused.end(), 1) != reused.end();
  const vtkSmartPointer<vtkPolyData> keep = impl.Previous; // `previous` points into it
  impl.Clear();
  impl.LabelArrayName = labelName;
  this->NumberOfRebuiltObjects = 0;

  Mesh mesh;
  mesh.Normals = NormalArrays{ this->ComputeCellNormals, this->ComputePointNormals };
  mesh.Keyed = distributed != nullptr;
  for (const auto& leaf : leaves)
  {
    vtkPoints* pts = leaf.Data->GetPoints();
    mesh.AllFloat &= !pts || pts->GetDataType() == VTK_FLOAT;
  }
  mesh.Points.Float = mesh.AllFloat;
  std::vector<Range> welded(leaves.size());
  WeldAndTriangulate weld{ leaves, this->LabelArrayName, this, mesh, reused, welded, {}, {}, {} };
  const bool ok = weld(abort);
  std::vector<vtkIdType>().swap(mesh.TriCell);
  if (weld.Budget.Fanned > 0)
  {
    weld.Warnings.push_back(vtkIllustration::FannedPolygons(weld.Budget.Fanned));
  }
  for (const std::string& w : weld.Warnings)
  {
    vtkWarningMacro(<< w);
  }
  if (!ok)
  {
    vtkErrorMacro(<< weld.Error);
  }
  // In a distributed run every process fails when one does, so that none waits for
  // the others' lines downstream.
  if (!vtkIllustration::AllSucceeded(distributed, ok))
  {
    if (ok)
    {
      vtkErrorMacro(<< "Cannot make the scene surface: another process failed.");
    }
    return 0;
  }
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  // The objects welded now: normals and topology. Without reused objects this is the
  // output itself; otherwise a scratch output that the objects are copied from.
  vtkNew<vtkPolyData> scratch;
  vtkPolyData* fresh = anyReused ? scratch.Get() : output;
  const vtkIdType numTris = static_cast<vtkIdType>(mesh.Tris.size());
  AllocateOutput(mesh, welded, useLabels, fresh);
  OutputArrays normals;
  normals.NumPoints = mesh.NumPoints;
  normals.NumTris = mesh.NumFaces;
  AllocateNormals(NormalArrays{ mesh.Normals.Faces, false }, fresh, normals);
  mesh.FaceNormals = normals.FaceNormals;
  static_assert(sizeof(uint64_t) == sizeof(double), "a face's sides fill its normal");
  EdgeSides sides;
  sides.List(mesh, mesh.FaceNormals);
  EdgeTopology topology{ mesh, sides, abort };
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.NumPoints), topology);
  vtkIllustration::Scratch<uint64_t>().swap(sides.Own);
  std::vector<int>().swap(sides.RowStart);
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  AllocateNormals(NormalArrays{ false, mesh.Normals.Vertices }, fresh, normals);
  mesh.VertexNormals = normals.VertexNormals;
  if (mesh.FaceNormals)
  {
    const int* tris = reinterpret_cast<const int*>(mesh.Faces);
    if (mesh.FloatXYZ)
    {
      vtkIllustration::UnitFaceNormals(mesh.FloatXYZ, tris, numTris, mesh.FaceNormals);
    }
    else
    {
      vtkIllustration::UnitFaceNormals(mesh.DoubleXYZ, tris, numTris, mesh.FaceNormals);
    }
  }
  if (mesh.VertexNormals)
  {
    VertexNormals(mesh);
  }
  this->UpdateProgress(0.5);
  if (mesh.VertexNormals)
  {
    OrientVertexNormals(mesh);
  }
  this->NumberOfRebuiltObjects =
    static_cast<vtkIdType>(std::count(reused.begin(), reused.end(), 0));
  std::vector<Range> placed = welded;
  // With reused objects: lay the objects out in order (each is copied from where it is).
  vtkIdType numPoints = 0, total = 0;
  if (anyReused)
  {
    for (size_t o = 0; o < leaves.size(); ++o)
    {
      const Range& r = reused[o] ? from[o] : welded[o];
      placed[o] = { numPoints, r.NumPoints, total, r.NumTris };
      numPoints += r.NumPoints;
      total += r.NumTris;
    }
  }
  const vtkIdType limit = MaximumIds;
  const bool fits = numPoints <= limit && total <= limit;
  if (!fits)
  {
    vtkErrorMacro(<< "The scene is too large (" << total << " triangles, " << numPoints
                  << " points; at most " << limit << " each).");
  }
  if (!vtkIllustration::AllSucceeded(distributed, fits)) // every process, reused or not
  {
    return 0;
  }
  if (!anyReused)
  {
    // A distributed run matches seams over every piece (vtkFeatureLineExtractor): an
    // edge open here may have its other face of the same object in another piece.
    if (!distributed)
    {
      MatchSeams(mesh);
    }
  }
  else
  {
    // Copy each object from where it is, match the seams again.
    OutputArrays made;
    made.Get(fresh, useLabels, mesh.Keyed, mesh.Normals);
    std::vector<std::string> names;
    for (const auto& leaf : leaves)
    {
      names.push_back(leaf.Name);
    }
    vtkNew<vtkPolyData> assembled;
    OutputArrays out = AllocateArrays(
      numPoints, total, mesh.AllFloat, useLabels, mesh.Keyed, mesh.Normals, names, assembled);
    for (size_t o = 0; o < leaves.size(); ++o)
    {
      CopyObject(reused[o] ? previous : made, reused[o] ? from[o] : welded[o], out, placed[o],
        static_cast<int>(o));
    }
    vtkDataArray* xyz = out.Points->GetData();
    MatchSeams(static_cast<size_t>(distributed ? 0 : total), leaves.size(), out.Conn, out.Objects,
      out.Neighbors, out.Classes,
      [xyz](int v)
      {
        Vec3 x;
        xyz->GetTuple(v, x.data());
        return x;
      });
    output->ShallowCopy(assembled);
  }
  // Remember what was made, for the next execution (without reuse, nothing is kept: the
  // output's arrays are freed with the output).
  if (this->ReuseUnchangedObjects)
  {
    impl.Previous = vtkSmartPointer<vtkPolyData>::New();
    impl.Previous->ShallowCopy(output);
    for (size_t o = 0; o < leaves.size(); ++o)
    {
      impl.Objects.push_back({ leaves[o].Data, leaves[o].Data->GetMTime(), placed[o] });
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSceneSurfaceFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Lines and visibility need the whole scene: every piece is the whole, except in a
  // distributed run, where each process holds its own piece.
  if (vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller))
  {
    vtkIllustration::RequestLocalPiece(inputVector[0], distributed);
  }
  else
  {
    vtkIllustration::RequestWholeInput(inputVector[0]);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSceneSurfaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
  os << indent << "ReuseUnchangedObjects: " << this->ReuseUnchangedObjects << "\n";
  os << indent << "ComputeCellNormals: " << this->ComputeCellNormals << "\n";
  os << indent << "ComputePointNormals: " << this->ComputePointNormals << "\n";
  os << indent << "NumberOfRebuiltObjects: " << this->NumberOfRebuiltObjects << "\n";
}
