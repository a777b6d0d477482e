// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLineExtractor.h"
#include "vtkSurfaceCurvature.h"
#include "vtkSurfaceIntersections.h"

#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationFaceNormal.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationParallel.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationProjection.h"
#include "vtkIllustrationView.h"
#include "vtkSceneSurfaceFilter.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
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
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFeatureLineExtractor);
vtkCxxSetObjectMacro(vtkFeatureLineExtractor, View, vtkIllustrationView);
vtkCxxSetObjectMacro(vtkFeatureLineExtractor, ObjectHierarchy, vtkIllustrationObjectHierarchy);
vtkCxxSetObjectMacro(vtkFeatureLineExtractor, Controller, vtkMultiProcessController);

namespace
{
using Vec3 = std::array<double, 3>;
using vtkIllustration::Projection;

inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline Vec3 Unit(const Vec3& a)
{
  const double l = Norm(a);
  return l > 0 ? Vec3{ a[0] / l, a[1] / l, a[2] / l } : a;
}

inline Vec3 Get(const double* p)
{
  return { p[0], p[1], p[2] };
}

// The scene surface as the extractor reads it, in world coordinates: the scene's own
// arrays where nothing moves, copies otherwise.
struct World
{
  vtkIdType NumPoints = 0, NumTris = 0;
  const double* Points = nullptr;        // 3 per point
  const double* FaceNormals = nullptr;   // 3 per face, unit (computed without the scene's)
  const double* VertexNormals = nullptr; // 3 per point, unit (smooth contours only)
  vtkIllustration::Scratch<double> PointStore, FaceNormalStore, VertexNormalStore;
  const int* Tris = nullptr;      // 3 per face
  const int* Neighbors = nullptr; // 3 per face
  const unsigned char* Classes = nullptr;
  const int* Objects = nullptr;
  vtkDataArray* Labels = nullptr;
  vtkStringArray* Names = nullptr;
  // Per object, which world transform places it (0: none); empty when nothing moves.
  // Objects placed differently no longer meet along a seam they share in the scene.
  std::vector<int> Placement;
  // Per object, whether it is hidden (not visible, or scaled to nothing: no lines; see
  // vtkIllustrationObjectHierarchy::IsHidden); empty when none is.
  std::vector<char> Hidden;

  bool HiddenFace(vtkIdType f) const
  {
    if (this->Hidden.empty() || f < 0)
    {
      return false;
    }
    const int o = this->Objects[f];
    return o >= 0 && o < static_cast<int>(this->Hidden.size()) && this->Hidden[o];
  }
};

struct FeatureEdge
{
  int A, B;   // vertex ids, A < B
  int F1, F2; // faces beside the edge, -1 when absent
  bool Flip;  // F2 is wound against F1
  unsigned char Type;
  unsigned char Flags;
  bool Open = false; // distributed: one face here, matched across the pieces (A, B in F1's winding)
};

// Reads the surface of vtkSceneSurfaceFilter; a reason when it is not one.
std::string ReadScene(vtkPolyData* in, vtkIntArray*& objects, vtkIntArray*& neighbors,
  vtkUnsignedCharArray*& classes, vtkDoubleArray*& faceNormals, vtkDoubleArray*& vertexNormals,
  bool checkIds)
{
  const char* notScene =
    "the input is not a scene surface (run vtkSceneSurfaceFilter on the meshes first)";
  vtkCellData* cd = in->GetCellData();
  objects = vtkIntArray::SafeDownCast(cd->GetArray(vtkIllustration::ObjectIdArray));
  neighbors = vtkIntArray::SafeDownCast(cd->GetArray(vtkIllustration::EdgeNeighborsArray));
  classes = vtkUnsignedCharArray::SafeDownCast(cd->GetArray(vtkIllustration::EdgeClassesArray));
  // The normals are optional (vtkSceneSurfaceFilter::ComputeCellNormals and
  // ComputePointNormals), but must be right when there.
  vtkDataArray* anyFaceNormals = cd->GetArray(vtkIllustration::NormalsArray);
  faceNormals = vtkDoubleArray::SafeDownCast(anyFaceNormals);
  vtkDataArray* anyVertexNormals = in->GetPointData()->GetArray(vtkIllustration::NormalsArray);
  vertexNormals = vtkDoubleArray::SafeDownCast(anyVertexNormals);
  const vtkIdType n = in->GetNumberOfPolys();
  if (in->GetNumberOfCells() != n || in->GetPolys()->GetNumberOfConnectivityIds() != 3 * n ||
    !objects || !neighbors || !classes || (anyFaceNormals && !faceNormals) ||
    (anyVertexNormals && !vertexNormals) || objects->GetNumberOfTuples() != n ||
    neighbors->GetNumberOfTuples() != n || neighbors->GetNumberOfComponents() != 3 ||
    classes->GetNumberOfTuples() != n || classes->GetNumberOfComponents() != 3 ||
    (faceNormals &&
      (faceNormals->GetNumberOfTuples() != n || faceNormals->GetNumberOfComponents() != 3)) ||
    (vertexNormals &&
      (vertexNormals->GetNumberOfTuples() != in->GetNumberOfPoints() ||
        vertexNormals->GetNumberOfComponents() != 3)) ||
    in->GetPolys()->IsStorage64Bit())
  {
    return notScene;
  }
  if (!checkIds)
  {
    return std::string();
  }
  if (n > 0 && in->GetPolys()->IsHomogeneous() != 3) // (a pass over the cells: once)
  {
    return notScene;
  }
  // The ids the stages index with: points of the triangles, faces across the edges,
  // objects (all checked once, so that a hand-edited surface is refused, not read past).
  const int numPoints = static_cast<int>(in->GetNumberOfPoints());
  const int numFaces = static_cast<int>(n);
  const int* tris = n > 0
    ? vtkTypeInt32Array::FastDownCast(in->GetPolys()->GetConnectivityArray())->GetPointer(0)
    : nullptr;
  const int* nb = neighbors->GetPointer(0);
  const int* obj = objects->GetPointer(0);
  std::atomic<bool> bad(false);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      bool outside = false;
      for (vtkIdType f = begin; f < end; ++f)
      {
        for (int k = 0; k < 3; ++k)
        {
          const int v = tris[3 * f + k], g = nb[3 * f + k];
          outside |= v < 0 || v >= numPoints || g < -1 || g >= numFaces;
        }
        outside |= obj[f] < 0;
      }
      if (outside)
      {
        bad = true;
      }
    });
  if (bad)
  {
    return "the scene surface refers to points, faces or objects that do not exist";
  }
  return std::string();
}

// The unit face normals of a scene surface made without them, as vtkSceneSurfaceFilter
// computes them (from the points in the objects' own coordinates).
void ComputeFaceNormals(vtkPolyData* in, const int* tris, vtkIdType numTris, double* out)
{
  vtkDataArray* points = in->GetPoints()->GetData();
  std::vector<double> converted; // points neither float nor double
  auto* floats = vtkFloatArray::FastDownCast(points);
  auto* doubles = vtkDoubleArray::FastDownCast(points);
  if (!floats && !doubles)
  {
    converted.resize(3 * static_cast<size_t>(points->GetNumberOfTuples()));
    for (vtkIdType v = 0; v < points->GetNumberOfTuples(); ++v)
    {
      points->GetTuple(v, converted.data() + 3 * v);
    }
  }
  if (floats)
  {
    vtkIllustration::UnitFaceNormals(floats->GetPointer(0), tris, numTris, out);
  }
  else
  {
    vtkIllustration::UnitFaceNormals(
      doubles ? doubles->GetPointer(0) : converted.data(), tris, numTris, out);
  }
}

// World positions and normals: the scene's own when no object moves; otherwise each
// object's points by its world transform, its normals by the inverse transpose. Face
// normals are computed where the scene has none.
void MakeWorld(vtkPolyData* in, vtkIllustrationObjectHierarchy* hierarchy, bool vertexNormals,
  vtkDoubleArray* faceNormalsIn, vtkDoubleArray* vertexNormalsIn, World& w)
{
  w.NumPoints = in->GetNumberOfPoints();
  w.NumTris = in->GetNumberOfPolys();
  const vtkIdType numObjects = w.Names ? w.Names->GetNumberOfValues() : 0;
  std::vector<std::array<double, 16>> xform(static_cast<size_t>(numObjects));
  std::vector<std::array<double, 9>> normalXform(static_cast<size_t>(numObjects));
  std::vector<char> moves(static_cast<size_t>(numObjects), 0);
  std::map<std::array<double, 16>, int> placements;
  bool anyMoves = false;
  for (vtkIdType o = 0; hierarchy && hierarchy->HasTransforms() && o < numObjects; ++o)
  {
    double* m = xform[o].data();
    moves[o] = hierarchy->GetWorldTransform(w.Names->GetValue(o).c_str(), m) ? 1 : 0;
    anyMoves |= moves[o] != 0;
    if (moves[o])
    {
      const auto it = placements.emplace(xform[o], static_cast<int>(placements.size()) + 1).first;
      w.Placement.resize(static_cast<size_t>(numObjects), 0);
      w.Placement[o] = it->second;
    }
    // Inverse transpose of the linear part: the cofactor matrix (its scale does not
    // matter, normals are normalised).
    double* n = normalXform[o].data();
    n[0] = m[5] * m[10] - m[6] * m[9];
    n[1] = m[6] * m[8] - m[4] * m[10];
    n[2] = m[4] * m[9] - m[5] * m[8];
    n[3] = m[2] * m[9] - m[1] * m[10];
    n[4] = m[0] * m[10] - m[2] * m[8];
    n[5] = m[1] * m[8] - m[0] * m[9];
    n[6] = m[1] * m[6] - m[2] * m[5];
    n[7] = m[2] * m[4] - m[0] * m[6];
    n[8] = m[0] * m[5] - m[1] * m[4];
  }
  for (vtkIdType o = 0; hierarchy && o < numObjects; ++o)
  {
    if (hierarchy->IsHidden(w.Names->GetValue(o).c_str()))
    {
      w.Hidden.resize(static_cast<size_t>(numObjects), 0);
      w.Hidden[o] = 1;
    }
  }
  auto* doublePoints = vtkDoubleArray::FastDownCast(in->GetPoints()->GetData());
  const bool computed = faceNormalsIn == nullptr;
  if (computed)
  {
    w.FaceNormalStore.resize(3 * static_cast<size_t>(w.NumTris));
    ComputeFaceNormals(in, w.Tris, w.NumTris, w.FaceNormalStore.data());
  }
  w.FaceNormals = computed ? w.FaceNormalStore.data() : faceNormalsIn->GetPointer(0);
  w.VertexNormals = vertexNormalsIn ? vertexNormalsIn->GetPointer(0) : nullptr;
  if (!anyMoves && doublePoints)
  {
    w.Points = doublePoints->GetPointer(0);
    return;
  }
  // Points as doubles, moved where their object moves.
  std::vector<int> pointObject;
  if (anyMoves)
  {
    pointObject.assign(static_cast<size_t>(w.NumPoints), 0);
    for (vtkIdType f = 0; f < w.NumTris; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        pointObject[w.Tris[3 * f + k]] = w.Objects[f];
      }
    }
  }
  auto movedBy = [&](vtkIdType object)
  { return anyMoves && object >= 0 && object < numObjects && moves[object]; };
  auto transformNormal = [&](vtkIdType o, const double* v, double* out)
  {
    const double* n = normalXform[o].data();
    const Vec3 t = Unit(Vec3{ n[0] * v[0] + n[3] * v[1] + n[6] * v[2],
      n[1] * v[0] + n[4] * v[1] + n[7] * v[2], n[2] * v[0] + n[5] * v[1] + n[8] * v[2] });
    out[0] = t[0];
    out[1] = t[1];
    out[2] = t[2];
  };
  vtkDataArray* points = in->GetPoints()->GetData();
  w.PointStore.resize(3 * static_cast<size_t>(w.NumPoints));
  auto* floatPoints = vtkFloatArray::FastDownCast(points);
  if (!anyMoves && floatPoints)
  {
    const float* from = floatPoints->GetPointer(0);
    double* to = w.PointStore.data();
    vtkSMPTools::For(0, 3 * w.NumPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          to[i] = from[i];
        }
      });
    w.Points = w.PointStore.data();
    return;
  }
  if (anyMoves && vertexNormals && w.VertexNormals)
  {
    w.VertexNormalStore.resize(3 * static_cast<size_t>(w.NumPoints));
  }
  vtkSMPTools::For(0, w.NumPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        double p[3];
        points->GetTuple(v, p);
        double* out = w.PointStore.data() + 3 * v;
        const int o = anyMoves ? pointObject[v] : -1;
        if (!movedBy(o))
        {
          std::copy(p, p + 3, out);
          if (!w.VertexNormalStore.empty())
          {
            std::copy(w.VertexNormals + 3 * v, w.VertexNormals + 3 * v + 3,
              w.VertexNormalStore.data() + 3 * v);
          }
          continue;
        }
        const double* m = xform[o].data();
        for (int r = 0; r < 3; ++r)
        {
          out[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
        }
        if (!w.VertexNormalStore.empty())
        {
          transformNormal(o, w.VertexNormals + 3 * v, w.VertexNormalStore.data() + 3 * v);
        }
      }
    });
  w.Points = w.PointStore.data();
  if (!anyMoves)
  {
    return;
  }
  w.FaceNormalStore.resize(3 * static_cast<size_t>(w.NumTris));
  vtkSMPTools::For(0, w.NumTris,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        double* out = w.FaceNormalStore.data() + 3 * f;
        if (movedBy(w.Objects[f]))
        {
          transformNormal(w.Objects[f], w.FaceNormals + 3 * f, out);
        }
        else if (!computed) // (computed ones are in place)
        {
          std::copy(w.FaceNormals + 3 * f, w.FaceNormals + 3 * f + 3, out);
        }
      }
    });
  w.FaceNormals = w.FaceNormalStore.data();
  if (!w.VertexNormalStore.empty())
  {
    w.VertexNormals = w.VertexNormalStore.data();
  }
}

// ---- Which faces face the viewer.
struct Facing
{
  const World& W;
  const Projection& View;
  std::vector<unsigned char>& Front;
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType f = begin; f < end; ++f)
    {
      double dir[3], dist;
      this->View.TowardsViewer(this->W.Points + 3 * this->W.Tris[3 * f], dir, dist);
      this->Front[f] =
        Dot(Get(this->W.FaceNormals + 3 * f), { dir[0], dir[1], dir[2] }) > 0.0 ? 1 : 0;
    }
  }
};

// ---- The view-independent part of every edge's classification, one byte per face
// slot (3 a face): the EdgeFlags bits of what the model makes it (all but CONTOUR's),
// PAIR_SLOT where two faces meet and a contour may run between them, OPEN_SLOT for the
// open edges of a distributed run. Kept while the scene, the hierarchy and the settings
// are the same (StaticEdgeCache), so that for a camera move ClassifyEdges only compares
// the faces' facing. Each edge belongs to its representative face (a boundary to each
// face that has it).
constexpr unsigned char OPEN_SLOT = 0x01; // (EdgeFlags of the types below use bits 1-6)
constexpr unsigned char PAIR_SLOT = 0x80;

// What the view-independent classification depends on besides the scene and hierarchy.
struct StaticEdgeSettings
{
  bool Borders = false, Creases = false, Boundaries = false, NonManifold = false,
       Distributed = false; // (edges with one face are open edges, matched across pieces)
  double CosCrease = 2.0;
  bool operator==(const StaticEdgeSettings& o) const
  {
    return this->Borders == o.Borders && this->Creases == o.Creases &&
      this->Boundaries == o.Boundaries && this->NonManifold == o.NonManifold &&
      this->Distributed == o.Distributed && this->CosCrease == o.CosCrease;
  }
};

struct ClassifyStatic
{
  const World& W;
  const StaticEdgeSettings& Set; // what to extract
  const double* Labels;          // per face, or null
  vtkIllustration::AbortCheck& Abort;
  unsigned char* Out; // 3 per face
  static constexpr vtkIdType Ahead = 16;

  // Whether the faces' objects are placed by the same world transform (and both shown).
  bool Together(int f1, int f2) const
  {
    const std::vector<int>& p = this->W.Placement;
    if (p.empty() || f2 < 0)
    {
      return true;
    }
    if (this->W.HiddenFace(f2))
    {
      return false;
    }
    const int o1 = this->W.Objects[f1], o2 = this->W.Objects[f2];
    const int p1 = o1 < static_cast<int>(p.size()) ? p[o1] : 0;
    const int p2 = o2 < static_cast<int>(p.size()) ? p[o2] : 0;
    return p1 == p2;
  }

  // Two faces beside an edge: a contour may run there; a border, a crease.
  unsigned char Pair(int f1, int f2, bool flip) const
  {
    using E = vtkFeatureLineExtractor;
    unsigned char flags = PAIR_SLOT;
    if (this->Set.Borders &&
      (this->W.Objects[f1] != this->W.Objects[f2] ||
        (this->Labels && this->Labels[f1] != this->Labels[f2])))
    {
      flags |= 1u << E::BORDER;
    }
    if (this->Set.Creases)
    {
      const double* a = this->W.FaceNormals + 3 * f1;
      const double* b = this->W.FaceNormals + 3 * f2;
      const double c = (flip ? -1.0 : 1.0) * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
      if (c < this->Set.CosCrease)
      {
        flags |= 1u << E::CREASE;
      }
    }
    return flags;
  }

  unsigned char Slot(int f, int k) const
  {
    using S = vtkSceneSurfaceFilter;
    using E = vtkFeatureLineExtractor;
    const unsigned char c = this->W.Classes[3 * f + k];
    const int nb = this->W.Neighbors[3 * f + k];
    const bool representative = (c & S::REPRESENTATIVE) != 0;
    const bool flip = (c & S::FLIP) != 0;
    const unsigned char boundary = this->Set.Boundaries ? 1u << E::BOUNDARY : 0;
    if (c & S::NON_MANIFOLD)
    {
      return representative && this->Set.NonManifold ? 1u << E::NON_MANIFOLD : 0;
    }
    if (c & S::SEAM)
    {
      // Two objects meet along their open edges: a border between them, or else a
      // boundary of each; objects placed by different transforms have moved apart, and
      // each keeps its edge as a boundary.
      if (!this->Together(f, nb) || !this->Set.Borders)
      {
        return boundary;
      }
      return representative ? this->Pair(f, nb, flip) : 0;
    }
    if (nb < 0)
    {
      return this->Set.Distributed ? OPEN_SLOT : boundary; // (the other face in another piece)
    }
    return representative ? this->Pair(f, nb, flip) : 0;
  }

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType f = begin; f < end; ++f)
    {
      if ((f - begin) % 65536 == 0 && this->Abort())
      {
        return;
      }
      if (f + Ahead < end)
      {
        // The neighbours' normals (read for creases, all over the faces) a few faces on.
        for (int k = 0; k < 3; ++k)
        {
          const int nb = this->W.Neighbors[3 * (f + Ahead) + k];
          if (nb >= 0)
          {
            vtkIllustration::Prefetch(this->W.FaceNormals + 3 * static_cast<size_t>(nb));
          }
        }
      }
      const bool hidden = this->W.HiddenFace(f);
      for (int k = 0; k < 3; ++k)
      {
        this->Out[3 * f + k] = hidden ? 0 : this->Slot(static_cast<int>(f), k);
      }
    }
  }
};

// ---- The edges of this view: the static classification, and contours where the faces
// beside a pair face different ways.
struct ClassifyEdges
{
  const World& W;
  const std::vector<unsigned char>& Front;
  const unsigned char* Static; // ClassifyStatic's
  bool Contours;
  vtkIllustration::AbortCheck& Abort;
  vtkSMPThreadLocal<std::vector<FeatureEdge>> Local;

  void operator()(vtkIdType begin, vtkIdType end)
  {
    using S = vtkSceneSurfaceFilter;
    using E = vtkFeatureLineExtractor;
    std::vector<FeatureEdge>& out = this->Local.Local();
    for (vtkIdType f = begin; f < end; ++f)
    {
      if ((f - begin) % 65536 == 0 && this->Abort())
      {
        return;
      }
      for (int k = 0; k < 3; ++k)
      {
        const unsigned char s = this->Static[3 * f + k];
        if (!s)
        {
          continue;
        }
        const int face = static_cast<int>(f);
        // The edge's ends, read only for an edge that is kept (most pairs of faces
        // face the same way).
        auto corner = [&](int j) { return this->W.Tris[3 * f + (k + j) % 3]; };
        if (s & OPEN_SLOT)
        {
          FeatureEdge e{ corner(0), corner(1), face, -1, false, E::BOUNDARY, 1u << E::BOUNDARY };
          e.Open = true;
          out.push_back(e);
          continue;
        }
        unsigned char flags = s & static_cast<unsigned char>(~PAIR_SLOT);
        int nb = -1;
        bool flip = false;
        if (!(flags & (1u << E::BOUNDARY)))
        {
          nb = this->W.Neighbors[3 * f + k];
          flip = (this->W.Classes[3 * f + k] & S::FLIP) != 0;
        }
        if ((s & PAIR_SLOT) && this->Contours &&
          (this->Front[f] != 0) != ((this->Front[nb] != 0) != flip))
        {
          flags |= 1u << E::CONTOUR;
        }
        if (!flags)
        {
          continue;
        }
        const int a = corner(0), b = corner(1);
        FeatureEdge e{ std::min(a, b), std::max(a, b), face, nb, flip, 0, flags };
        // Types anchored on the model win over the view's contours, so an edge keeps its
        // type (and its path) from frame to frame; CONTOUR stays in its flags.
        for (unsigned char type :
          { E::BOUNDARY, E::NON_MANIFOLD, E::BORDER, E::CREASE, E::CONTOUR })
        {
          if (flags & (1u << type))
          {
            e.Type = type;
            break;
          }
        }
        out.push_back(e);
      }
    }
  }
};

// The mean normal of two faces beside an edge (the second turned when `flip`: wound
// against the first); the first face's where they cancel.
Vec3 MeanNormal(const Vec3& n1, const Vec3& n2, bool flip)
{
  const double s = flip ? -1.0 : 1.0;
  const Vec3 n{ n1[0] + s * n2[0], n1[1] + s * n2[1], n1[2] + s * n2[2] };
  const double l = Norm(n);
  return l > 0 ? Vec3{ n[0] / l, n[1] / l, n[2] / l } : n1;
}

// A contour's normal: the part of `n` perpendicular to the view at the middle of a-b.
Vec3 OffView(const Vec3& n, const Vec3& a, const Vec3& b, const Projection& view)
{
  const Vec3 mid{ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
  double dir[3], dist;
  view.TowardsViewer(mid.data(), dir, dist);
  const Vec3 v{ dir[0], dir[1], dir[2] };
  const double d = Dot(n, v);
  return Unit(Vec3{ n[0] - d * v[0], n[1] - d * v[1], n[2] - d * v[2] });
}

// ---- The output lines.
class LineOutput
{
public:
  LineOutput(const World& w, const Projection& view)
    : W(w)
    , View(view)
    , OutId(static_cast<size_t>(w.NumPoints), -1)
  {
    this->Points->SetDataTypeToDouble();
    this->Types->SetName(vtkIllustration::EdgeTypeArray);
    this->Flags->SetName(vtkIllustration::EdgeFlagsArray);
    this->Objects->SetName(vtkIllustration::ObjectIdArray);
    this->Faces->SetName(vtkIllustration::FaceIdsArray);
    this->Faces->SetNumberOfComponents(2);
    this->Normals->SetName(vtkIllustration::NormalsArray);
    this->Normals->SetNumberOfComponents(3);
  }

  vtkIdType PointFor(int v)
  {
    if (this->OutId[v] < 0)
    {
      this->OutId[v] = this->Points->InsertNextPoint(this->W.Points + 3 * v);
      this->Source.push_back(v);
    }
    return this->OutId[v];
  }
  vtkIdType NewPoint(const Vec3& p)
  {
    this->Source.push_back(-1);
    return this->Points->InsertNextPoint(p.data());
  }

  void Add(vtkIdType p0, vtkIdType p1, unsigned char type, unsigned short flags, int object,
    vtkIdType f1, vtkIdType f2, const Vec3& normal)
  {
    const vtkIdType ids[2] = { p0, p1 };
    this->Lines->InsertNextCell(2, ids);
    this->Types->InsertNextValue(type);
    this->Flags->InsertNextValue(flags);
    this->Objects->InsertNextValue(object);
    const vtkIdType faces[2] = { f1, f2 };
    this->Faces->InsertNextTypedTuple(faces);
    this->Normals->InsertNextTuple3(normal[0], normal[1], normal[2]);
  }

  // A feature edge: the mean normal of its faces (for a contour, the part of it
  // perpendicular to the view).
  void AddEdge(const FeatureEdge& e)
  {
    Vec3 n = Get(this->W.FaceNormals + 3 * e.F1);
    int object = this->W.Objects[e.F1];
    if (e.F2 >= 0)
    {
      n = MeanNormal(n, Get(this->W.FaceNormals + 3 * e.F2), e.Flip);
      object = std::min(object, this->W.Objects[e.F2]);
    }
    if (e.Type == vtkFeatureLineExtractor::CONTOUR ||
      (e.Type == vtkFeatureLineExtractor::CREASE &&
        (e.Flags & (1u << vtkFeatureLineExtractor::CONTOUR))))
    {
      n = OffView(n, Get(this->W.Points + 3 * e.A), Get(this->W.Points + 3 * e.B), this->View);
    }
    this->Add(this->PointFor(e.A), this->PointFor(e.B), e.Type, e.Flags, object, e.F1, e.F2, n);
  }

  void Fill(vtkPolyData* out)
  {
    out->SetPoints(this->Points);
    out->SetLines(this->Lines);
    vtkCellData* cd = out->GetCellData();
    cd->AddArray(this->Types);
    cd->AddArray(this->Flags);
    cd->AddArray(this->Objects);
    cd->AddArray(this->Faces);
    cd->SetNormals(this->Normals);
  }

  // Distributed runs: the scene's SourcePointIds of each output point (-1 for a point
  // made on a face) and SourceCellIds of each line's faces, added to `out`.
  void FillKeys(const vtkIdType* pointKeys, const vtkIdType* faceKeys, vtkPolyData* out) const
  {
    vtkNew<vtkIdTypeArray> points;
    points->SetName(vtkIllustration::SourcePointIdsArray);
    points->SetNumberOfValues(static_cast<vtkIdType>(this->Source.size()));
    for (size_t i = 0; i < this->Source.size(); ++i)
    {
      points->SetValue(
        static_cast<vtkIdType>(i), this->Source[i] >= 0 ? pointKeys[this->Source[i]] : -1);
    }
    vtkNew<vtkIdTypeArray> faces;
    faces->SetName(vtkIllustration::SourceCellIdsArray);
    faces->SetNumberOfComponents(2);
    faces->SetNumberOfTuples(this->Faces->GetNumberOfTuples());
    for (vtkIdType i = 0; i < this->Faces->GetNumberOfValues(); ++i)
    {
      const vtkIdType f = this->Faces->GetValue(i);
      faces->SetValue(i, f >= 0 && f < this->W.NumTris ? faceKeys[f] : -1);
    }
    out->GetPointData()->AddArray(points);
    out->GetCellData()->AddArray(faces);
  }

private:
  const World& W;
  const Projection& View;
  std::vector<vtkIdType> OutId;
  std::vector<int> Source; // per output point: its scene point, or -1
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Lines;
  vtkNew<vtkUnsignedCharArray> Types;
  vtkNew<vtkUnsignedShortArray> Flags;
  vtkNew<vtkIntArray> Objects;
  vtkNew<vtkIdTypeArray> Faces;
  vtkNew<vtkFloatArray> Normals;
};

// ---- Intersection curves: the segments where triangles of the scene cross, their end
// points shared by name (an edge and the triangle it crosses).
void AddIntersections(const World& w,
  const std::vector<vtkIllustration::IntersectionSegment>& segments, LineOutput& out)
{
  std::map<vtkIllustration::IntersectionPoint, vtkIdType> ids;
  auto point = [&](const vtkIllustration::IntersectionPoint& key, const std::array<double, 3>& x)
  {
    const auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const vtkIdType id = out.NewPoint({ x[0], x[1], x[2] });
    ids.emplace(key, id);
    return id;
  };
  const unsigned short flags = 1u << vtkFeatureLineExtractor::INTERSECTION;
  for (const auto& s : segments)
  {
    const Vec3 na = Get(w.FaceNormals + 3 * s.FaceA), nb = Get(w.FaceNormals + 3 * s.FaceB);
    Vec3 n{ na[0] + nb[0], na[1] + nb[1], na[2] + nb[2] };
    const double l = Norm(n);
    n = l > 0 ? Vec3{ n[0] / l, n[1] / l, n[2] / l } : na;
    out.Add(point(s.Ends[0], s.Points[0]), point(s.Ends[1], s.Points[1]),
      vtkFeatureLineExtractor::INTERSECTION, flags,
      std::min(w.Objects[s.FaceA], w.Objects[s.FaceB]), s.FaceA, s.FaceB, n);
  }
}

// ---- Distributed runs: the edges of every piece, gathered on process 0.

// An edge with one face in its piece, in world coordinates, A to B as that face runs.
struct OpenEdge
{
  Vec3 A, B, Normal;
  double Label;
  vtkIdType Face; // in the whole scene (the pieces' faces numbered one after the other)
  int Object, Placement;
  unsigned char Front;
  vtkIdType KeyA = -1, KeyB = -1, FaceKey = -1; // SourcePointIds of A and B, SourceCellIds
};

// What the matching of open edges across the pieces needs of the extractor.
struct SeamRules
{
  bool Borders, Contours, Creases, Boundaries, NonManifold;
  double CosCrease;
  const Projection* View; // for the normals of contours; null without contours
};

// One line of the gathered output.
struct GatheredEdge
{
  Vec3 A, B; // A before B in lexicographic order
  unsigned char Type;
  unsigned short Flags;
  int Object;
  vtkIdType Faces[2];
  Vec3 Normal;
  vtkIdType KeyA, KeyB, FaceKey; // SourcePointIds of A and B, SourceCellIds of Faces[0]

  bool operator<(const GatheredEdge& o) const
  {
    if (this->A != o.A)
    {
      return this->A < o.A;
    }
    if (this->B != o.B)
    {
      return this->B < o.B;
    }
    if (this->Type != o.Type)
    {
      return this->Type < o.Type;
    }
    if (this->Object != o.Object)
    {
      return this->Object < o.Object;
    }
    if (this->Flags != o.Flags)
    {
      return this->Flags < o.Flags;
    }
    return this->Normal < o.Normal;
  }
};

GatheredEdge MakeGathered(const Vec3& a, const Vec3& b, vtkIdType keyA = -1, vtkIdType keyB = -1)
{
  GatheredEdge e{};
  const bool swap = b < a;
  e.A = swap ? b : a;
  e.B = swap ? a : b;
  e.KeyA = swap ? keyB : keyA;
  e.KeyB = swap ? keyA : keyB;
  e.FaceKey = -1;
  return e;
}

// The gathered edge of an open edge (f's end points, keys and face key).
GatheredEdge GatheredFrom(const OpenEdge& f)
{
  GatheredEdge e = MakeGathered(f.A, f.B, f.KeyA, f.KeyB);
  e.FaceKey = f.FaceKey;
  return e;
}

// fn(cell, a, b, ia, ib) for every two-point line cell of `pd` (a and b its end points,
// ia and ib their point ids).
template <typename Fn>
void ForTwoPointLines(vtkPolyData* pd, Fn&& fn)
{
  auto iter = vtk::TakeSmartPointer(pd->GetLines()->NewIterator());
  vtkIdType c = pd->GetNumberOfVerts();
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    iter->GetCurrentCell(n, ids);
    if (n == 2)
    {
      Vec3 a, b;
      pd->GetPoint(ids[0], a.data());
      pd->GetPoint(ids[1], b.data());
      fn(c, a, b, ids[0], ids[1]);
    }
  }
}

// The open edges of every piece in a vtkPolyData (for the controller's Gather): two
// points each, A then B, with cell arrays.
void PackOpenEdges(const std::vector<OpenEdge>& open, vtkPolyData* pd)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> normal, label;
  normal->SetName("Normal");
  normal->SetNumberOfComponents(3);
  label->SetName("Label");
  vtkNew<vtkIdTypeArray> face;
  face->SetName("Face");
  vtkNew<vtkIntArray> object, placement;
  object->SetName("Object");
  placement->SetName("Placement");
  vtkNew<vtkUnsignedCharArray> front;
  front->SetName("Front");
  vtkNew<vtkIdTypeArray> keys;
  keys->SetName("Keys");
  keys->SetNumberOfComponents(3);
  for (const OpenEdge& e : open)
  {
    const vtkIdType ids[2] = { pts->InsertNextPoint(e.A.data()), pts->InsertNextPoint(e.B.data()) };
    lines->InsertNextCell(2, ids);
    normal->InsertNextTuple(e.Normal.data());
    label->InsertNextValue(e.Label);
    face->InsertNextValue(e.Face);
    object->InsertNextValue(e.Object);
    placement->InsertNextValue(e.Placement);
    front->InsertNextValue(e.Front);
    const vtkIdType k[3] = { e.KeyA, e.KeyB, e.FaceKey };
    keys->InsertNextTypedTuple(k);
  }
  pd->SetPoints(pts);
  pd->SetLines(lines);
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ normal, label, face, object, placement, front, keys })
  {
    pd->GetCellData()->AddArray(a);
  }
}

void UnpackOpenEdges(vtkDataObject* obj, std::vector<OpenEdge>& open)
{
  auto* pd = vtkPolyData::SafeDownCast(obj);
  if (!pd || pd->GetNumberOfLines() == 0)
  {
    return;
  }
  vtkCellData* cd = pd->GetCellData();
  vtkDataArray* normal = cd->GetArray("Normal");
  vtkDataArray* label = cd->GetArray("Label");
  vtkDataArray* face = cd->GetArray("Face");
  vtkDataArray* object = cd->GetArray("Object");
  vtkDataArray* placement = cd->GetArray("Placement");
  vtkDataArray* front = cd->GetArray("Front");
  auto* keys = vtkIdTypeArray::SafeDownCast(cd->GetArray("Keys"));
  if (!normal || !label || !face || !object || !placement || !front || !keys ||
    keys->GetNumberOfComponents() != 3)
  {
    return;
  }
  ForTwoPointLines(pd,
    [&](vtkIdType c, const Vec3& a, const Vec3& b, vtkIdType, vtkIdType)
    {
      OpenEdge e;
      e.A = a;
      e.B = b;
      normal->GetTuple(c, e.Normal.data());
      e.Label = label->GetComponent(c, 0);
      e.Face = static_cast<vtkIdType>(face->GetComponent(c, 0));
      e.Object = static_cast<int>(object->GetComponent(c, 0));
      e.Placement = static_cast<int>(placement->GetComponent(c, 0));
      e.Front = static_cast<unsigned char>(front->GetComponent(c, 0));
      e.KeyA = keys->GetTypedComponent(c, 0);
      e.KeyB = keys->GetTypedComponent(c, 1);
      e.FaceKey = keys->GetTypedComponent(c, 2);
      open.push_back(e);
    });
}

// The lines of one piece (the extractor's output there) as gathered edges.
void ReadPieceLines(vtkDataObject* obj, std::vector<GatheredEdge>& out)
{
  auto* pd = vtkPolyData::SafeDownCast(obj);
  if (!pd || pd->GetNumberOfLines() == 0)
  {
    return;
  }
  vtkCellData* cd = pd->GetCellData();
  vtkDataArray* types = cd->GetArray(vtkIllustration::EdgeTypeArray);
  vtkDataArray* flags = cd->GetArray(vtkIllustration::EdgeFlagsArray);
  vtkDataArray* objects = cd->GetArray(vtkIllustration::ObjectIdArray);
  vtkDataArray* faces = cd->GetArray(vtkIllustration::FaceIdsArray);
  vtkDataArray* normals = cd->GetArray(vtkIllustration::NormalsArray);
  if (!types || !flags || !objects || !faces || !normals)
  {
    return;
  }
  auto* pointKeys = vtkIdTypeArray::SafeDownCast(
    pd->GetPointData()->GetArray(vtkIllustration::SourcePointIdsArray));
  auto* faceKeys = vtkIdTypeArray::SafeDownCast(cd->GetArray(vtkIllustration::SourceCellIdsArray));
  if (pointKeys && pointKeys->GetNumberOfValues() != pd->GetNumberOfPoints())
  {
    pointKeys = nullptr;
  }
  ForTwoPointLines(pd,
    [&](vtkIdType c, const Vec3& a, const Vec3& b, vtkIdType ia, vtkIdType ib)
    {
      GatheredEdge e = MakeGathered(
        a, b, pointKeys ? pointKeys->GetValue(ia) : -1, pointKeys ? pointKeys->GetValue(ib) : -1);
      e.FaceKey =
        faceKeys && faceKeys->GetNumberOfComponents() == 2 && c < faceKeys->GetNumberOfTuples()
        ? faceKeys->GetValue(2 * c)
        : -1;
      e.Type = static_cast<unsigned char>(types->GetComponent(c, 0));
      e.Flags = static_cast<unsigned short>(flags->GetComponent(c, 0));
      e.Object = static_cast<int>(objects->GetComponent(c, 0));
      e.Faces[0] = static_cast<vtkIdType>(faces->GetComponent(c, 0));
      e.Faces[1] = static_cast<vtkIdType>(faces->GetComponent(c, 1));
      normals->GetTuple(c, e.Normal.data());
      out.push_back(e);
    });
}

// The type of an edge from its flags, as the extractor chooses it (anchored types first).
unsigned char TypeOfFlags(unsigned short flags)
{
  using E = vtkFeatureLineExtractor;
  for (unsigned char type : { E::BOUNDARY, E::NON_MANIFOLD, E::BORDER, E::CREASE, E::CONTOUR })
  {
    if (flags & (1u << type))
    {
      return type;
    }
  }
  return E::BOUNDARY;
}

// Match the open edges of every piece, as the scene surface matches an object's edges
// and the seams between objects: at one position, an object with two faces has a
// manifold edge there (a crease, contour or label border, or nothing), with more a
// non-manifold one; objects with one face each have open edges, and exactly two of them
// meet along a seam (a border between the objects, when they stay together); any other
// open edge is a boundary. The classification is the extractor's own
// (ClassifyEdges::PairFlags, LineOutput::AddEdge) for faces held by different processes.
void MatchOpenEdges(
  std::vector<OpenEdge>& open, const SeamRules& rules, std::vector<GatheredEdge>& out)
{
  using E = vtkFeatureLineExtractor;
  std::map<std::pair<Vec3, Vec3>, std::vector<size_t>> byEdge;
  for (size_t i = 0; i < open.size(); ++i)
  {
    const Vec3& a = open[i].A;
    const Vec3& b = open[i].B;
    byEdge[{ std::min(a, b), std::max(a, b) }].push_back(i);
  }
  auto boundary = [&](const OpenEdge& e)
  {
    if (!rules.Boundaries)
    {
      return;
    }
    GatheredEdge g = GatheredFrom(e);
    g.Type = E::BOUNDARY;
    g.Flags = 1u << E::BOUNDARY;
    g.Object = e.Object;
    g.Faces[0] = e.Face;
    g.Faces[1] = -1;
    g.Normal = e.Normal;
    out.push_back(g);
  };
  // The edge between faces f and g (g runs it the same way as f when `flip`).
  auto pair = [&](const OpenEdge& f, const OpenEdge& g, unsigned short flags)
  {
    const bool flip = f.A == g.A;
    if (rules.Borders && (f.Object != g.Object || f.Label != g.Label))
    {
      flags |= 1u << E::BORDER;
    }
    if (rules.Contours && (f.Front != 0) != ((g.Front != 0) != flip))
    {
      flags |= 1u << E::CONTOUR;
    }
    if (rules.Creases)
    {
      const double c = (flip ? -1.0 : 1.0) * Dot(f.Normal, g.Normal);
      if (c < rules.CosCrease)
      {
        flags |= 1u << E::CREASE;
      }
    }
    if (!flags)
    {
      return;
    }
    GatheredEdge e = GatheredFrom(f);
    e.Flags = flags;
    e.Type = TypeOfFlags(flags);
    e.Object = std::min(f.Object, g.Object);
    e.Faces[0] = f.Face;
    e.Faces[1] = g.Face;
    e.Normal = MeanNormal(f.Normal, g.Normal, flip);
    if (rules.View &&
      (e.Type == E::CONTOUR || (e.Type == E::CREASE && (flags & (1u << E::CONTOUR)))))
    {
      e.Normal = OffView(e.Normal, f.A, f.B, *rules.View);
    }
    out.push_back(e);
  };
  for (auto& kv : byEdge)
  {
    std::vector<size_t>& group = kv.second;
    std::sort(group.begin(), group.end(),
      [&](size_t x, size_t y)
      {
        return open[x].Object < open[y].Object ||
          (open[x].Object == open[y].Object && open[x].Face < open[y].Face);
      });
    std::vector<size_t> single; // objects with one face here
    for (size_t i = 0; i < group.size();)
    {
      size_t j = i + 1;
      while (j < group.size() && open[group[j]].Object == open[group[i]].Object)
      {
        ++j;
      }
      if (j - i == 1)
      {
        single.push_back(group[i]);
      }
      else if (j - i == 2)
      {
        pair(open[group[i]], open[group[i + 1]], 0);
      }
      else if (rules.NonManifold)
      {
        // More than two faces of the object: non-manifold, from its first two faces.
        const OpenEdge& f = open[group[i]];
        const OpenEdge& g = open[group[i + 1]];
        GatheredEdge e = GatheredFrom(f);
        e.Type = E::NON_MANIFOLD;
        e.Flags = 1u << E::NON_MANIFOLD;
        e.Object = f.Object;
        e.Faces[0] = f.Face;
        e.Faces[1] = g.Face;
        e.Normal = MeanNormal(f.Normal, g.Normal, f.A == g.A);
        out.push_back(e);
      }
      i = j;
    }
    if (single.size() == 2 && open[single[0]].Placement == open[single[1]].Placement &&
      rules.Borders)
    {
      pair(open[single[0]], open[single[1]], 0); // a seam between two objects
    }
    else
    {
      for (size_t i : single)
      {
        boundary(open[i]);
      }
    }
  }
}

// The part of the extractor's output an edge of this type comes from, in its order: the
// feature edges, then smooth contours, suggestive contours and intersections.
int SectionOf(unsigned char type)
{
  using E = vtkFeatureLineExtractor;
  return type == E::SMOOTH_CONTOUR  ? 1
    : type == E::SUGGESTIVE_CONTOUR ? 2
    : type == E::INTERSECTION       ? 3
                                    : 0;
}

// Orders the gathered feature edges as one process orders them, when every end point
// has a key (SourcePointIds): one process numbers each object's points in the order of
// their first occurrence and sorts the edges by their end points' ids, the lower first
// (an edge between two objects by the lower object's, where its lowest face is), then
// by face. The keys of one position in one object are made the smallest any piece has
// (duplicate points held by different processes), the edges turned so that A has the
// lower key, and sorted by object, keys and face key; false (nothing changed) when some
// end point of a feature edge has no key. Every open edge of the pieces (`open`) takes
// part in the smallest keys, those that make no line too (a duplicate of a point may be
// held by a piece only through them).
bool OrderByKeys(std::vector<GatheredEdge>& edges, const std::vector<OpenEdge>& open)
{
  std::map<std::pair<int, Vec3>, vtkIdType> smallest;
  auto note = [&smallest](int object, const Vec3& x, vtkIdType key)
  {
    if (key >= 0)
    {
      auto it = smallest.emplace(std::make_pair(object, x), key).first;
      it->second = std::min(it->second, key);
    }
  };
  for (const OpenEdge& e : open)
  {
    note(e.Object, e.A, e.KeyA);
    note(e.Object, e.B, e.KeyB);
  }
  for (const GatheredEdge& e : edges)
  {
    if (SectionOf(e.Type) != 0)
    {
      continue;
    }
    if (e.KeyA < 0 || e.KeyB < 0)
    {
      return false;
    }
    note(e.Object, e.A, e.KeyA);
    note(e.Object, e.B, e.KeyB);
  }
  for (GatheredEdge& e : edges)
  {
    if (SectionOf(e.Type) != 0)
    {
      continue;
    }
    e.KeyA = smallest[{ e.Object, e.A }];
    e.KeyB = smallest[{ e.Object, e.B }];
    if (e.KeyB < e.KeyA)
    {
      std::swap(e.A, e.B);
      std::swap(e.KeyA, e.KeyB);
    }
  }
  std::stable_sort(edges.begin(), edges.end(),
    [](const GatheredEdge& x, const GatheredEdge& y)
    {
      const int sx = SectionOf(x.Type), sy = SectionOf(y.Type);
      if (sx != sy || sx != 0)
      {
        return sx < sy;
      }
      if (x.Object != y.Object)
      {
        return x.Object < y.Object;
      }
      if (x.KeyA != y.KeyA)
      {
        return x.KeyA < y.KeyA;
      }
      if (x.KeyB != y.KeyB)
      {
        return x.KeyB < y.KeyB;
      }
      return x.FaceKey < y.FaceKey;
    });
  return true;
}

// Process 0's output: every gathered line, points shared by position; the arrays of
// LineOutput. The lines are in the order one process gives them where the pieces have
// SourcePointIds (OrderByKeys), else in the order of their end points' positions (the
// same for any decomposition); each part (SectionOf) after the one before.
void FillGathered(
  std::vector<GatheredEdge>& edges, const std::vector<OpenEdge>& open, vtkPolyData* out)
{
  std::sort(edges.begin(), edges.end(),
    [](const GatheredEdge& x, const GatheredEdge& y)
    {
      const int sx = SectionOf(x.Type), sy = SectionOf(y.Type);
      return sx != sy ? sx < sy : x < y;
    });
  OrderByKeys(edges, open);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> types;
  types->SetName(vtkIllustration::EdgeTypeArray);
  vtkNew<vtkUnsignedShortArray> flags;
  flags->SetName(vtkIllustration::EdgeFlagsArray);
  vtkNew<vtkIntArray> objects;
  objects->SetName(vtkIllustration::ObjectIdArray);
  vtkNew<vtkIdTypeArray> faces;
  faces->SetName(vtkIllustration::FaceIdsArray);
  faces->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> normals;
  normals->SetName(vtkIllustration::NormalsArray);
  normals->SetNumberOfComponents(3);
  std::map<Vec3, vtkIdType> ids;
  auto point = [&](const Vec3& x)
  {
    auto it = ids.find(x);
    if (it == ids.end())
    {
      it = ids.emplace(x, pts->InsertNextPoint(x.data())).first;
    }
    return it->second;
  };
  for (const GatheredEdge& e : edges)
  {
    const vtkIdType cell[2] = { point(e.A), point(e.B) };
    lines->InsertNextCell(2, cell);
    types->InsertNextValue(e.Type);
    flags->InsertNextValue(e.Flags);
    objects->InsertNextValue(e.Object);
    faces->InsertNextTypedTuple(e.Faces);
    normals->InsertNextTuple3(e.Normal[0], e.Normal[1], e.Normal[2]);
  }
  out->SetPoints(pts);
  out->SetLines(lines);
  vtkCellData* cd = out->GetCellData();
  cd->AddArray(types);
  cd->AddArray(flags);
  cd->AddArray(objects);
  cd->AddArray(faces);
  cd->SetNormals(normals);
}

// ---- Zero sets of a per-vertex field over the faces (smooth and suggestive contours).
// Where the field changes sign on a face: its corners, the one whose sign differs from
// both others first.
bool SignChange(const int* t, const std::vector<double>& field, int corners[3])
{
  const bool s0 = field[t[0]] >= 0, s1 = field[t[1]] >= 0, s2 = field[t[2]] >= 0;
  if (s0 == s1 && s1 == s2)
  {
    return false;
  }
  const int lone = (s0 != s1 && s0 != s2) ? 0 : ((s1 != s0 && s1 != s2) ? 1 : 2);
  corners[0] = t[lone];
  corners[1] = t[(lone + 1) % 3];
  corners[2] = t[(lone + 2) % 3];
  return true;
}

// The point where the field is zero on each edge, made once for the faces on both sides.
class EdgeZeros
{
public:
  EdgeZeros(const World& w, const std::vector<double>& field, LineOutput& out)
    : W(w)
    , Field(field)
    , Out(out)
  {
  }
  struct Zero
  {
    vtkIdType Point;
    int A, B; // the edge's vertices, A < B
    double T; // the zero's parameter from A to B
  };
  const Zero& On(int a, int b)
  {
    if (a > b)
    {
      std::swap(a, b);
    }
    const uint64_t key = (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
    auto it = this->Zeros.find(key);
    if (it != this->Zeros.end())
    {
      return it->second;
    }
    const double t = this->Field[a] / (this->Field[a] - this->Field[b]);
    const Vec3 pa = Get(this->W.Points + 3 * a), pb = Get(this->W.Points + 3 * b);
    const Vec3 p{ pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]),
      pa[2] + t * (pb[2] - pa[2]) };
    return this->Zeros.emplace(key, Zero{ this->Out.NewPoint(p), a, b, t }).first->second;
  }

private:
  const World& W;
  const std::vector<double>& Field;
  LineOutput& Out;
  std::unordered_map<uint64_t, Zero> Zeros;
};

// ---- Suggestive contours: on front faces, the zero set of the radial curvature kr
// (interpolated from the vertices) where its derivative along the projected view
// direction is positive and large enough, away from where the view meets the surface
// squarely.
void SuggestiveContours(const World& w, const Projection& view,
  const std::vector<std::array<double, 6>>& tensor, const std::vector<double>& objectSize,
  double minDerivative, double minAngle, LineOutput& out)
{
  const size_t n = static_cast<size_t>(w.NumPoints);
  std::vector<double> kr(n), sinView(n), ndv(n);
  vtkSMPTools::For(0, w.NumPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        double dir[3], dist;
        view.TowardsViewer(w.Points + 3 * v, dir, dist);
        const Vec3 nv = Get(w.VertexNormals + 3 * v);
        const double d = Dot(nv, { dir[0], dir[1], dir[2] });
        const double t[3] = { dir[0] - d * nv[0], dir[1] - d * nv[1], dir[2] - d * nv[2] };
        ndv[v] = d;
        sinView[v] = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        kr[v] = vtkIllustration::NormalCurvature(tensor[v], t);
      }
    });
  const double sinMin = std::sin(vtkMath::RadiansFromDegrees(minAngle));
  EdgeZeros zeros(w, kr, out);
  for (vtkIdType f = 0; f < w.NumTris; ++f)
  {
    const int* c = w.Tris + 3 * f;
    int corners[3];
    if (!SignChange(c, kr, corners) || w.HiddenFace(f))
    {
      continue;
    }
    bool frontal = true;
    for (int k = 0; k < 3; ++k)
    {
      frontal = frontal && ndv[c[k]] > 0 && sinView[c[k]] >= sinMin;
    }
    if (!frontal)
    {
      continue;
    }
    // The derivative of kr along the projected view direction at the face's centre:
    // kr is linear over the face; its gradient in the face's plane.
    const Vec3 p0 = Get(w.Points + 3 * c[0]), p1 = Get(w.Points + 3 * c[1]),
               p2 = Get(w.Points + 3 * c[2]);
    const Vec3 e1{ p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const Vec3 e2{ p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
    const Vec3 nf = Get(w.FaceNormals + 3 * f);
    const double g11 = Dot(e1, e1), g12 = Dot(e1, e2), g22 = Dot(e2, e2);
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 0))
    {
      continue;
    }
    const double d1 = kr[c[1]] - kr[c[0]], d2 = kr[c[2]] - kr[c[0]];
    const double a = (g22 * d1 - g12 * d2) / det, b = (g11 * d2 - g12 * d1) / det;
    const Vec3 grad{ a * e1[0] + b * e2[0], a * e1[1] + b * e2[1], a * e1[2] + b * e2[2] };
    const Vec3 centre{ (p0[0] + p1[0] + p2[0]) / 3, (p0[1] + p1[1] + p2[1]) / 3,
      (p0[2] + p1[2] + p2[2]) / 3 };
    double dir[3], dist;
    view.TowardsViewer(centre.data(), dir, dist);
    const Vec3 v{ dir[0], dir[1], dir[2] };
    const double dv = Dot(v, nf);
    Vec3 wdir{ v[0] - dv * nf[0], v[1] - dv * nf[1], v[2] - dv * nf[2] };
    const double wl = Norm(wdir);
    if (!(wl > 0))
    {
      continue;
    }
    const int o = w.Objects[f];
    const double size = o >= 0 && o < static_cast<int>(objectSize.size()) ? objectSize[o] : 0.0;
    if (!(Dot(grad, wdir) / wl * size * size > minDerivative))
    {
      continue;
    }
    const unsigned short flags = 1u << vtkFeatureLineExtractor::SUGGESTIVE_CONTOUR;
    const vtkIdType z1 = zeros.On(corners[0], corners[1]).Point;
    const vtkIdType z2 = zeros.On(corners[0], corners[2]).Point;
    out.Add(z1, z2, vtkFeatureLineExtractor::SUGGESTIVE_CONTOUR, flags, w.Objects[f], f, -1, nf);
  }
}

// ---- Smooth contours: the zero set of the interpolated n.v over each face.
void SmoothContours(const World& w, const Projection& view, LineOutput& out)
{
  std::vector<double> g(static_cast<size_t>(w.NumPoints));
  vtkSMPTools::For(0, w.NumPoints,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        double dir[3], dist;
        view.TowardsViewer(w.Points + 3 * v, dir, dist);
        g[v] = Dot(Get(w.VertexNormals + 3 * v), { dir[0], dir[1], dir[2] });
      }
    });
  EdgeZeros zeros(w, g, out);
  // The vertex normals interpolated to a zero.
  auto normalAt = [&](const EdgeZeros::Zero& z)
  {
    const Vec3 na = Get(w.VertexNormals + 3 * z.A), nb = Get(w.VertexNormals + 3 * z.B);
    return Vec3{ na[0] + z.T * (nb[0] - na[0]), na[1] + z.T * (nb[1] - na[1]),
      na[2] + z.T * (nb[2] - na[2]) };
  };
  for (vtkIdType f = 0; f < w.NumTris; ++f)
  {
    int corners[3];
    if (!SignChange(w.Tris + 3 * f, g, corners) || w.HiddenFace(f))
    {
      continue;
    }
    const EdgeZeros::Zero z1 = zeros.On(corners[0], corners[1]);
    const EdgeZeros::Zero z2 = zeros.On(corners[0], corners[2]);
    const Vec3 n1 = normalAt(z1), n2 = normalAt(z2);
    Vec3 n{ n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2] };
    const double l = Norm(n);
    n = l > 0 ? Vec3{ n[0] / l, n[1] / l, n[2] / l } : Get(w.FaceNormals + 3 * f);
    const unsigned char flags = 1u << vtkFeatureLineExtractor::SMOOTH_CONTOUR;
    out.Add(
      z1.Point, z2.Point, vtkFeatureLineExtractor::SMOOTH_CONTOUR, flags, w.Objects[f], f, -1, n);
  }
}
}

//------------------------------------------------------------------------------
namespace
{
// What a result that does not depend on the view was computed for: the scene (by
// address and modification time) and the object hierarchy (its transforms).
struct SceneKey
{
  const void* Input = nullptr;
  vtkMTimeType InputTime = 0, HierarchyTime = 0;
  const void* Hierarchy = nullptr;
  static SceneKey Of(vtkPolyData* input, vtkIllustrationObjectHierarchy* hierarchy)
  {
    return { input, input->GetMTime(), hierarchy ? hierarchy->GetMTime() : 0, hierarchy };
  }
  bool operator==(const SceneKey& o) const
  {
    return this->Input == o.Input && this->InputTime == o.InputTime &&
      this->HierarchyTime == o.HierarchyTime && this->Hierarchy == o.Hierarchy;
  }
};
}

//------------------------------------------------------------------------------
struct vtkFeatureLineExtractor::IntersectionCache
{
  SceneKey Key;
  bool Within = false;
  std::vector<vtkIllustration::IntersectionSegment> Segments;
};

//------------------------------------------------------------------------------
struct vtkFeatureLineExtractor::CurvatureCache
{
  SceneKey Key;
  int Smoothing = -1;
  std::vector<std::array<double, 6>> Tensors;
  std::vector<double> ObjectSize; // bounding-box diagonal per object
};

//------------------------------------------------------------------------------
struct vtkFeatureLineExtractor::StaticEdgeCache
{
  SceneKey Key;
  StaticEdgeSettings For;
  std::vector<unsigned char> Slots; // ClassifyStatic's, 3 a face
};

//------------------------------------------------------------------------------
vtkFeatureLineExtractor::vtkFeatureLineExtractor()
  : Intersections(new IntersectionCache)
  , Curvatures(new CurvatureCache)
  , StaticEdges(new StaticEdgeCache)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkFeatureLineExtractor::~vtkFeatureLineExtractor()
{
  this->SetView(nullptr);
  this->SetObjectHierarchy(nullptr);
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkFeatureLineExtractor::GetEdgeTypeName(int type)
{
  switch (type)
  {
    case BOUNDARY:
      return "boundary";
    case NON_MANIFOLD:
      return "non_manifold";
    case BORDER:
      return "border";
    case CONTOUR:
      return "contour";
    case SMOOTH_CONTOUR:
      return "smooth_contour";
    case CREASE:
      return "crease";
    case INTERSECTION:
      return "intersection";
    case SUGGESTIVE_CONTOUR:
      return "suggestive_contour";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFeatureLineExtractor::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  // Only contours depend on the view, and only on its camera (not its image size).
  if (this->View &&
    (this->ExtractContours || this->ExtractSmoothContours || this->ExtractSuggestiveContours))
  {
    t = std::max(t, this->View->GetCameraMTime());
  }
  if (this->ObjectHierarchy)
  {
    t = std::max(t, this->ObjectHierarchy->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
struct vtkFeatureLineExtractor::OpenEdges
{
  std::vector<OpenEdge> Edges;
};

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkMultiProcessController* distributed = vtkIllustration::Distributed(this->Controller);
  if (!distributed)
  {
    return this->Extract(input, output, nullptr);
  }

  // A distributed run: this piece's lines, its open edges held back.
  OpenEdges open;
  vtkNew<vtkPolyData> local;
  const bool ok = this->Extract(input, local, &open) != 0;
  if (!vtkIllustration::AllSucceeded(distributed, ok))
  {
    if (ok)
    {
      vtkErrorMacro(<< "Cannot extract feature lines: another process failed.");
    }
    return 0;
  }
  if (!vtkIllustration::AllSucceeded(distributed, !this->GetAbortExecute()))
  {
    // Stopped on some process: nothing half-made goes downstream, on any process.
    output->GetFieldData()->PassData(input->GetFieldData());
    return 1;
  }
  const int rank = distributed->GetLocalProcessId();
  if (rank == 0 && this->ExtractIntersections)
  {
    vtkWarningMacro(<< "Intersections are found within each process's piece only.");
  }
  // Faces are numbered over the whole scene: the pieces' faces one after the other.
  const int numProcs = distributed->GetNumberOfProcesses();
  const long long mine = input->GetNumberOfPolys();
  std::vector<long long> counts(static_cast<size_t>(numProcs), 0);
  distributed->AllGather(&mine, counts.data(), 1);
  vtkIdType offset = 0;
  for (int r = 0; r < rank; ++r)
  {
    offset += static_cast<vtkIdType>(counts[static_cast<size_t>(r)]);
  }
  if (auto* faces =
        vtkIdTypeArray::SafeDownCast(local->GetCellData()->GetArray(vtkIllustration::FaceIdsArray)))
  {
    for (vtkIdType i = 0; i < faces->GetNumberOfValues(); ++i)
    {
      if (faces->GetValue(i) >= 0)
      {
        faces->SetValue(i, faces->GetValue(i) + offset);
      }
    }
  }
  for (OpenEdge& e : open.Edges)
  {
    e.Face += offset;
  }
  vtkNew<vtkPolyData> openData;
  PackOpenEdges(open.Edges, openData);
  std::vector<vtkSmartPointer<vtkDataObject>> pieces, openPieces;
  distributed->Gather(local, pieces, 0);
  distributed->Gather(openData, openPieces, 0);
  output->GetFieldData()->PassData(input->GetFieldData());
  if (rank != 0)
  {
    return 1; // process 0 holds the lines
  }
  std::vector<GatheredEdge> edges;
  std::vector<OpenEdge> allOpen;
  for (size_t r = 0; r < pieces.size(); ++r)
  {
    ReadPieceLines(pieces[r], edges);
    if (r < openPieces.size())
    {
      UnpackOpenEdges(openPieces[r], allOpen);
    }
  }
  Projection view;
  const bool contours = this->ExtractContours && this->View;
  if (contours)
  {
    view.Set(this->View->GetCamera(), 1, 1);
  }
  const SeamRules rules{ this->ExtractBorders, this->ExtractContours, this->ExtractCreases,
    this->ExtractBoundaries, this->ExtractNonManifold,
    std::cos(vtkMath::RadiansFromDegrees(this->CreaseAngle)), contours ? &view : nullptr };
  MatchOpenEdges(allOpen, rules, edges);
  FillGathered(edges, allOpen, output);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::Extract(vtkPolyData* input, vtkPolyData* output, OpenEdges* open)
{
  vtkIllustration::AbortCheck abort(this);
  output->GetFieldData()->PassData(input->GetFieldData());

  World w;
  vtkIntArray *objects, *neighbors;
  vtkUnsignedCharArray* classes;
  vtkDoubleArray *faceNormals, *vertexNormals;
  const bool checkIds = this->CheckedInput != input || this->CheckedInputTime != input->GetMTime();
  this->CheckedInput = nullptr;
  const std::string bad =
    ReadScene(input, objects, neighbors, classes, faceNormals, vertexNormals, checkIds);
  if (!bad.empty())
  {
    vtkErrorMacro(<< "Cannot extract feature lines: " << bad << ".");
    return 0;
  }
  this->CheckedInput = input;
  this->CheckedInputTime = input->GetMTime();
  if (!vertexNormals && (this->ExtractSmoothContours || this->ExtractSuggestiveContours))
  {
    vtkErrorMacro(<< "Cannot extract " << (this->ExtractSmoothContours ? "smooth" : "suggestive")
                  << " contours: the scene surface has no vertex normals (turn "
                     "vtkSceneSurfaceFilter's ComputePointNormals on).");
    return 0;
  }
  const bool wantContours =
    this->ExtractContours || this->ExtractSmoothContours || this->ExtractSuggestiveContours;
  Projection view;
  if (wantContours)
  {
    const std::string why = this->View
      ? vtkIllustrationView::ValidateCamera(this->View->GetCamera())
      : std::string("no view (SetView)");
    if (!why.empty())
    {
      vtkErrorMacro(<< "Cannot extract contours: " << why << ".");
      return 0;
    }
    view.Set(this->View->GetCamera(), 1, 1);
  }
  w.Tris =
    vtkTypeInt32Array::FastDownCast(input->GetPolys()->GetConnectivityArray())->GetPointer(0);
  w.Neighbors = neighbors->GetPointer(0);
  w.Classes = classes->GetPointer(0);
  w.Objects = objects->GetPointer(0);
  w.Labels = input->GetCellData()->GetArray(vtkIllustration::LabelArray);
  w.Names = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray));
  MakeWorld(input, this->ObjectHierarchy,
    this->ExtractSmoothContours || this->ExtractSuggestiveContours, faceNormals, vertexNormals, w);
  this->UpdateProgress(0.2);

  std::vector<unsigned char> front(static_cast<size_t>(w.NumTris), 1);
  if (wantContours)
  {
    Facing facing{ w, view, front };
    vtkSMPTools::For(0, w.NumTris, facing);
  }
  // Labels as one contiguous double array, so the per-edge test is a plain load.
  std::vector<double> labelCopy;
  const double* labels = nullptr;
  if (w.Labels && w.Labels->GetNumberOfTuples() < w.NumTris)
  {
    vtkErrorMacro(<< "Cannot extract feature lines: the " << vtkIllustration::LabelArray
                  << " cell array has " << w.Labels->GetNumberOfTuples() << " values for "
                  << w.NumTris << " faces.");
    return 0;
  }
  if (w.Labels && this->ExtractBorders)
  {
    if (auto* d = vtkDoubleArray::FastDownCast(w.Labels))
    {
      labels = d->GetPointer(0);
    }
    else
    {
      labelCopy.resize(static_cast<size_t>(w.Labels->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < w.Labels->GetNumberOfTuples(); ++i)
      {
        labelCopy[static_cast<size_t>(i)] = w.Labels->GetComponent(i, 0);
      }
      labels = labelCopy.data();
    }
  }
  // The view-independent classification, once for the scene, hierarchy and settings.
  StaticEdgeCache& fixed = *this->StaticEdges;
  const StaticEdgeSettings settings{ this->ExtractBorders, this->ExtractCreases,
    this->ExtractBoundaries, this->ExtractNonManifold, open != nullptr,
    std::cos(vtkMath::RadiansFromDegrees(this->CreaseAngle)) };
  const SceneKey key = SceneKey::Of(input, this->ObjectHierarchy); // (and the caches below)
  if (!(fixed.Key == key) || !(fixed.For == settings) ||
    fixed.Slots.size() != 3 * static_cast<size_t>(w.NumTris))
  {
    fixed.Key = SceneKey();
    fixed.For = settings;
    fixed.Slots.resize(3 * static_cast<size_t>(w.NumTris));
    const ClassifyStatic classifyStatic{ w, settings, labels, abort, fixed.Slots.data() };
    vtkSMPTools::For(0, w.NumTris, classifyStatic);
    if (abort())
    {
      output->Initialize(); // nothing half-made goes downstream
      return 1;
    }
    fixed.Key = key;
    ++this->NumberOfEdgeClassifications;
  }
  ClassifyEdges classify{ w, front, fixed.Slots.data(), this->ExtractContours, abort, {} };
  vtkSMPTools::For(0, w.NumTris, classify);
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  std::vector<FeatureEdge> edges;
  for (auto& local : classify.Local)
  {
    edges.insert(edges.end(), local.begin(), local.end());
  }
  std::sort(edges.begin(), edges.end(),
    [](const FeatureEdge& x, const FeatureEdge& y)
    { return x.A < y.A || (x.A == y.A && (x.B < y.B || (x.B == y.B && x.F1 < y.F1))); });
  this->UpdateProgress(0.7);

  LineOutput lines(w, view);
  // Distributed runs: the input's global ids of the scene's points and faces, if it has them.
  const vtkIdType* pointKeys = nullptr;
  const vtkIdType* faceKeys = nullptr;
  if (open)
  {
    auto* pk = vtkIdTypeArray::SafeDownCast(
      input->GetPointData()->GetArray(vtkIllustration::SourcePointIdsArray));
    auto* fk = vtkIdTypeArray::SafeDownCast(
      input->GetCellData()->GetArray(vtkIllustration::SourceCellIdsArray));
    if (pk && fk && pk->GetNumberOfValues() == w.NumPoints && fk->GetNumberOfValues() == w.NumTris)
    {
      pointKeys = pk->GetPointer(0);
      faceKeys = fk->GetPointer(0);
    }
  }
  for (const FeatureEdge& e : edges)
  {
    if (!e.Open)
    {
      lines.AddEdge(e);
      continue;
    }
    const int o = w.Objects[e.F1];
    const std::vector<int>& place = w.Placement;
    OpenEdge edge{ Get(w.Points + 3 * e.A), Get(w.Points + 3 * e.B), Get(w.FaceNormals + 3 * e.F1),
      w.Labels ? w.Labels->GetComponent(e.F1, 0) : 0.0, e.F1, o,
      o >= 0 && o < static_cast<int>(place.size()) ? place[o] : 0, front[e.F1] };
    if (pointKeys)
    {
      edge.KeyA = pointKeys[e.A];
      edge.KeyB = pointKeys[e.B];
      edge.FaceKey = faceKeys[e.F1];
    }
    open->Edges.push_back(edge);
  }
  if (this->ExtractSmoothContours)
  {
    SmoothContours(w, view, lines);
  }
  if (this->ExtractSuggestiveContours)
  {
    // Curvature does not depend on the view: computed again only for other geometry or
    // other transforms.
    CurvatureCache& cache = *this->Curvatures;
    if (!(cache.Key == key) || cache.Smoothing != this->CurvatureSmoothing)
    {
      cache.Smoothing = this->CurvatureSmoothing;
      cache.Tensors = vtkIllustration::CurvatureTensors(
        w.Points, w.NumPoints, w.Tris, w.NumTris, w.VertexNormals, this->CurvatureSmoothing);
      int numObjects = w.Names ? static_cast<int>(w.Names->GetNumberOfValues()) : 0;
      for (vtkIdType f = 0; f < w.NumTris; ++f)
      {
        numObjects = std::max(numObjects, w.Objects[f] + 1); // ids beyond the names too
      }
      std::vector<std::array<double, 6>> box(static_cast<size_t>(std::max(numObjects, 1)),
        { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL });
      for (vtkIdType f = 0; f < w.NumTris; ++f)
      {
        const int o = w.Objects[f];
        if (o < 0 || o >= static_cast<int>(box.size()))
        {
          continue;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double* p = w.Points + 3 * w.Tris[3 * f + k];
          for (int c = 0; c < 3; ++c)
          {
            box[o][2 * c] = std::min(box[o][2 * c], p[c]);
            box[o][2 * c + 1] = std::max(box[o][2 * c + 1], p[c]);
          }
        }
      }
      cache.ObjectSize.assign(box.size(), 0.0);
      for (size_t o = 0; o < box.size(); ++o)
      {
        const double dx = box[o][1] - box[o][0], dy = box[o][3] - box[o][2],
                     dz = box[o][5] - box[o][4];
        cache.ObjectSize[o] = box[o][1] >= box[o][0] ? std::sqrt(dx * dx + dy * dy + dz * dz) : 0.0;
      }
      cache.Key = key;
    }
    SuggestiveContours(w, view, cache.Tensors, cache.ObjectSize, this->SuggestiveContourDerivative,
      this->SuggestiveContourAngle, lines);
  }
  if (this->ExtractIntersections)
  {
    // They do not depend on the view: computed again only for other geometry, other
    // transforms or another choice.
    IntersectionCache& cache = *this->Intersections;
    if (!(cache.Key == key) || cache.Within != this->IntersectionsWithinObjects)
    {
      cache.Key = SceneKey();
      cache.Segments = vtkIllustration::IntersectSurfaces(
        w.Points, w.Tris, w.NumTris, w.Objects, this->IntersectionsWithinObjects,
        [&w](vtkIdType f) { return w.HiddenFace(f); }, [&abort]() { return abort(); },
        &this->NumberOfIntersectionPairs);
      if (abort())
      {
        output->Initialize();
        return 1;
      }
      cache.Key = key;
      cache.Within = this->IntersectionsWithinObjects;
      ++this->NumberOfIntersectionUpdates;
    }
    AddIntersections(w, cache.Segments, lines);
  }
  lines.Fill(output);
  if (pointKeys)
  {
    lines.FillKeys(pointKeys, faceKeys, output);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Lines and visibility need the whole scene: every piece is the whole, except in a
  // distributed run, where each process extracts its own piece.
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
void vtkFeatureLineExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "View: " << this->View << "\n";
  os << indent << "ObjectHierarchy: " << this->ObjectHierarchy << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ExtractContours: " << this->ExtractContours << "\n";
  os << indent << "ExtractSmoothContours: " << this->ExtractSmoothContours << "\n";
  os << indent << "ExtractBoundaries: " << this->ExtractBoundaries << "\n";
  os << indent << "ExtractNonManifold: " << this->ExtractNonManifold << "\n";
  os << indent << "ExtractBorders: " << this->ExtractBorders << "\n";
  os << indent << "ExtractCreases: " << this->ExtractCreases << "\n";
  os << indent << "ExtractSuggestiveContours: " << this->ExtractSuggestiveContours << "\n";
  os << indent << "SuggestiveContourDerivative: " << this->SuggestiveContourDerivative << "\n";
  os << indent << "SuggestiveContourAngle: " << this->SuggestiveContourAngle << "\n";
  os << indent << "CurvatureSmoothing: " << this->CurvatureSmoothing << "\n";
  os << indent << "ExtractIntersections: " << this->ExtractIntersections << "\n";
  os << indent << "IntersectionsWithinObjects: " << this->IntersectionsWithinObjects << "\n";
  os << indent << "NumberOfIntersectionUpdates: " << this->NumberOfIntersectionUpdates << "\n";
  os << indent << "NumberOfEdgeClassifications: " << this->NumberOfEdgeClassifications << "\n";
  os << indent << "NumberOfIntersectionPairs: " << this->NumberOfIntersectionPairs << "\n";
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
}
