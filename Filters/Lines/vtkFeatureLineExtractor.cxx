// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureLineExtractor.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationPieces.h"
#include "vtkIllustrationObjects.h"
#include "vtkIllustrationProjection.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkMath.h"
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
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkFeatureLineExtractor);
vtkCxxSetObjectMacro(vtkFeatureLineExtractor, Camera, vtkCamera);

namespace
{
using Vec3 = std::array<double, 3>;
using vtkIllustration::Projection;

inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

// Exact-position key for welding (bit-identical coordinates, -0 folded onto +0).
struct PointKey
{
  double X[3];
  bool operator==(const PointKey& o) const
  {
    return X[0] == o.X[0] && X[1] == o.X[1] && X[2] == o.X[2];
  }
};
struct PointKeyHash
{
  size_t operator()(const PointKey& k) const
  {
    uint64_t h = 1469598103934665603ull;
    for (double v : k.X)
    {
      double c = v == 0.0 ? 0.0 : v;
      uint64_t b;
      std::memcpy(&b, &c, sizeof(b));
      h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    // Final avalanche (splitmix64): coordinates read from floats have zero low bits,
    // and the table indexes by the low bits.
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 31;
    return static_cast<size_t>(h);
  }
};

// Open-addressing table from exact positions to welded point ids.
class WeldTable
{
public:
  explicit WeldTable(size_t expected)
  {
    size_t n = 16;
    while (n < 2 * expected)
    {
      n <<= 1;
    }
    this->Slots.assign(n, -1);
    this->Mask = n - 1;
  }
  // Id of the point at x, adding it to `points` when new.
  int Insert(const double x[3], std::vector<std::array<double, 3>>& points)
  {
    size_t h = PointKeyHash()(PointKey{ { x[0], x[1], x[2] } }) & this->Mask;
    for (;;)
    {
      const int id = this->Slots[h];
      if (id < 0)
      {
        const int added = static_cast<int>(points.size());
        points.push_back({ x[0], x[1], x[2] });
        this->Slots[h] = added;
        if (2 * points.size() > this->Slots.size())
        {
          this->Grow(points);
        }
        return added;
      }
      const auto& p = points[id];
      if (p[0] == x[0] && p[1] == x[1] && p[2] == x[2])
      {
        return id;
      }
      h = (h + 1) & this->Mask;
    }
  }

private:
  void Grow(const std::vector<std::array<double, 3>>& points)
  {
    this->Slots.assign(this->Slots.size() * 2, -1);
    this->Mask = this->Slots.size() - 1;
    for (size_t i = 0; i < points.size(); ++i)
    {
      size_t h = PointKeyHash()(PointKey{ { points[i][0], points[i][1], points[i][2] } }) & this->Mask;
      while (this->Slots[h] >= 0)
      {
        h = (h + 1) & this->Mask;
      }
      this->Slots[h] = static_cast<int>(i);
    }
  }
  std::vector<int> Slots;
  size_t Mask = 0;
};

struct FeatureEdge
{
  int A, B;     // welded vertex ids, A < B
  int F1, F2;   // adjacent faces, -1 when absent
  bool Flip;    // F2 is wound against F1
  unsigned char Type;
  unsigned char Flags;
};

struct Scene
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Tris;
  std::vector<int> TriObject;
  std::vector<double> TriLabel;
  std::vector<std::string> Names;
};

// Fan or ear-cut triangulation of one polygon (local indices into ids).
void TriangulatePolygon(vtkIdType n, const vtkIdType* ids, vtkPoints* pts, vtkPolygon* poly,
  vtkIdList* out, std::vector<std::array<vtkIdType, 3>>& tris)
{
  tris.clear();
  if (n < 3)
  {
    return;
  }
  if (n <= 4)
  {
    if (n == 3)
    {
      tris.push_back({ ids[0], ids[1], ids[2] });
      return;
    }
    // Quad: split along the shorter diagonal.
    double p[4][3];
    for (int i = 0; i < 4; ++i)
    {
      pts->GetPoint(ids[i], p[i]);
    }
    double d02 = vtkMath::Distance2BetweenPoints(p[0], p[2]);
    double d13 = vtkMath::Distance2BetweenPoints(p[1], p[3]);
    if (d02 <= d13)
    {
      tris.push_back({ ids[0], ids[1], ids[2] });
      tris.push_back({ ids[0], ids[2], ids[3] });
    }
    else
    {
      tris.push_back({ ids[0], ids[1], ids[3] });
      tris.push_back({ ids[1], ids[2], ids[3] });
    }
    return;
  }
  poly->Initialize(static_cast<int>(n), const_cast<vtkIdType*>(ids), pts);
  out->Reset();
  if (poly->Triangulate(out) && out->GetNumberOfIds() >= 3)
  {
    for (vtkIdType i = 0; i + 2 < out->GetNumberOfIds(); i += 3)
    {
      tris.push_back({ ids[out->GetId(i)], ids[out->GetId(i + 1)], ids[out->GetId(i + 2)] });
    }
    return;
  }
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    tris.push_back({ ids[0], ids[i], ids[i + 1] });
  }
}
}

// The view-independent part of an execution, kept for the next one.
struct vtkFeatureLineExtractor::Internals
{
  bool Valid = false;
  std::vector<std::pair<vtkPolyData*, vtkMTimeType>> Key;
  std::string Label;
  Scene SceneData;
  std::vector<Vec3> FaceNormals, VertexNormals;
  std::vector<int> RowStart, VertexFaces;
  vtkSmartPointer<vtkPolyData> Surface;
};

//------------------------------------------------------------------------------
vtkFeatureLineExtractor::vtkFeatureLineExtractor()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkFeatureLineExtractor::~vtkFeatureLineExtractor()
{
  this->Impl.reset();
  this->SetCamera(nullptr);
  this->SetLabelArrayName(nullptr);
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
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFeatureLineExtractor::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkFeatureLineExtractor::GetSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::FillInputPortInformation(int, vtkInformation* info)
{
  vtkIllustration::AcceptScene(info);
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* lines = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  const std::thread::id mainThread = std::this_thread::get_id();

  // ---- Collect the objects (leaves) of all input connections.
  std::vector<vtkIllustration::SceneObject> leaves;
  const int numConnections = inputVector[0]->GetNumberOfInformationObjects();
  for (int c = 0; c < numConnections; ++c)
  {
    vtkIllustration::CollectObjects(
      inputVector[0]->GetInformationObject(c)->Get(vtkDataObject::DATA_OBJECT()), leaves);
  }

  const bool wantContours = this->ExtractContours || this->ExtractSmoothContours;
  Projection projection;
  if (wantContours)
  {
    std::string why = Projection::Validate(this->Camera);
    if (!why.empty())
    {
      vtkErrorMacro(<< "Cannot extract contours: " << why << ".");
      return 0;
    }
    projection.Set(this->Camera, 1, 1);
  }

  // ---- The view-independent scene: reused when the inputs have not changed.
  Internals& impl = *this->Impl;
  std::vector<std::pair<vtkPolyData*, vtkMTimeType>> key;
  for (const auto& leaf : leaves)
  {
    key.emplace_back(leaf.Data, leaf.Data->GetMTime());
  }
  const std::string label = this->LabelArrayName ? this->LabelArrayName : "";
  const bool reuse = this->CacheScene && impl.Valid && impl.Key == key && impl.Label == label;
  impl.Valid = false;
  Scene& scene = impl.SceneData;
  std::vector<Vec3>& faceNormals = impl.FaceNormals;
  std::vector<int>& rowStart = impl.RowStart;
  std::vector<int>& vertexFaces = impl.VertexFaces;
  std::vector<Vec3>& vertexNormals = impl.VertexNormals;
  if (!reuse)
  {
  scene = Scene();
  // ---- Weld exactly coincident points and triangulate every polygon.
  {
    vtkIdType total = 0;
    for (const auto& leaf : leaves)
    {
      total += leaf.Data->GetNumberOfPoints();
    }
    WeldTable weld(static_cast<size_t>(total));
    scene.Points.reserve(static_cast<size_t>(total));
    vtkIdType polyEstimate = 0;
    for (const auto& leaf : leaves)
    {
      if (vtkCellArray* polys = leaf.Data->GetPolys())
      {
        // Fan triangulation: n - 2 triangles per polygon.
        polyEstimate += std::max<vtkIdType>(0, polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells());
      }
      if (vtkCellArray* strips = leaf.Data->GetStrips())
      {
        polyEstimate += std::max<vtkIdType>(0, strips->GetNumberOfConnectivityIds() - 2 * strips->GetNumberOfCells());
      }
    }
    scene.Tris.reserve(static_cast<size_t>(polyEstimate));
    scene.TriObject.reserve(static_cast<size_t>(polyEstimate));
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> triIds;
    std::vector<std::array<vtkIdType, 3>> localTris;
    std::vector<int> globalId;

    for (size_t objectId = 0; objectId < leaves.size(); ++objectId)
    {
      vtkPolyData* pd = leaves[objectId].Data;
      scene.Names.push_back(leaves[objectId].Name);
      vtkPoints* pts = pd->GetPoints();
      const vtkIdType np = pd->GetNumberOfPoints();
      globalId.assign(static_cast<size_t>(np), -1);
      for (vtkIdType i = 0; i < np; ++i)
      {
        double x[3];
        pts->GetPoint(i, x);
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        {
          vtkErrorMacro(<< "Object " << objectId << " (" << leaves[objectId].Name << "): point " << i
                        << " has a non-finite coordinate.");
          return 0;
        }
        const double key[3] = { x[0] == 0.0 ? 0.0 : x[0], x[1] == 0.0 ? 0.0 : x[1],
          x[2] == 0.0 ? 0.0 : x[2] };
        globalId[i] = weld.Insert(key, scene.Points);
      }

      vtkDataArray* labels = nullptr;
      const bool useLabels = this->LabelArrayName && *this->LabelArrayName;
      if (useLabels)
      {
        labels = pd->GetCellData()->GetArray(this->LabelArrayName);
        if (!labels)
        {
          vtkWarningMacro(<< "Object " << objectId << " has no cell array '" << this->LabelArrayName
                          << "'; its faces get label 0.");
        }
      }
      const vtkIdType cellOffsetPolys = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
      const vtkIdType cellOffsetStrips = cellOffsetPolys + pd->GetNumberOfPolys();

      auto addTri = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType cellId) {
        int ga = globalId[a], gb = globalId[b], gc = globalId[c];
        if (ga == gb || gb == gc || ga == gc)
        {
          return;
        }
        Vec3 n = Cross(Sub(scene.Points[gb], scene.Points[ga]), Sub(scene.Points[gc], scene.Points[ga]));
        if (!(Norm(n) > 0.0))
        {
          return;
        }
        scene.Tris.push_back({ ga, gb, gc });
        scene.TriObject.push_back(static_cast<int>(objectId));
        if (useLabels)
        {
          scene.TriLabel.push_back(labels ? labels->GetComponent(cellId, 0) : 0.0);
        }
      };

      if (vtkCellArray* polys = pd->GetPolys())
      {
        auto iter = vtk::TakeSmartPointer(polys->NewIterator());
        vtkIdType k = 0;
        for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++k)
        {
          vtkIdType n;
          const vtkIdType* ids;
          iter->GetCurrentCell(n, ids);
          bool bad = false;
          for (vtkIdType j = 0; j < n; ++j)
          {
            bad |= ids[j] < 0 || ids[j] >= np;
          }
          if (bad)
          {
            vtkErrorMacro(<< "Object " << objectId << ": polygon " << k
                          << " refers to a point that does not exist.");
            return 0;
          }
          TriangulatePolygon(n, ids, pts, polygon, triIds, localTris);
          for (const auto& t : localTris)
          {
            addTri(t[0], t[1], t[2], cellOffsetPolys + k);
          }
        }
      }
      if (vtkCellArray* strips = pd->GetStrips())
      {
        auto iter = vtk::TakeSmartPointer(strips->NewIterator());
        vtkIdType k = 0;
        for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++k)
        {
          vtkIdType n;
          const vtkIdType* ids;
          iter->GetCurrentCell(n, ids);
          for (vtkIdType j = 0; j + 2 < n; ++j)
          {
            if (ids[j] < 0 || ids[j] >= np || ids[j + 1] < 0 || ids[j + 1] >= np || ids[j + 2] < 0 ||
              ids[j + 2] >= np)
            {
              vtkErrorMacro(<< "Object " << objectId << ": strip " << k
                            << " refers to a point that does not exist.");
              return 0;
            }
            if (j % 2 == 0)
            {
              addTri(ids[j], ids[j + 1], ids[j + 2], cellOffsetStrips + k);
            }
            else
            {
              addTri(ids[j + 1], ids[j], ids[j + 2], cellOffsetStrips + k);
            }
          }
        }
      }
      if (this->GetAbortExecute())
      {
        return 1;
      }
    }
  }
  this->UpdateProgress(0.25);

  if (scene.Points.size() > static_cast<size_t>(INT32_MAX / 4) ||
    scene.Tris.size() > static_cast<size_t>(INT32_MAX / 4))
  {
    vtkErrorMacro(<< "The scene is too large (" << scene.Tris.size() << " triangles, "
                  << scene.Points.size() << " points; at most " << INT32_MAX / 4 << " each).");
    return 0;
  }
  {
    const int numPoints = static_cast<int>(scene.Points.size());
    const int numTris = static_cast<int>(scene.Tris.size());

  // ---- Face normals (unit).
  faceNormals.assign(static_cast<size_t>(numTris), Vec3{ 0, 0, 0 });
  vtkSMPTools::For(0, numTris, [&](int begin, int end) {
    for (int f = begin; f < end; ++f)
    {
      const auto& t = scene.Tris[f];
      Vec3 n = Cross(Sub(scene.Points[t[1]], scene.Points[t[0]]), Sub(scene.Points[t[2]], scene.Points[t[0]]));
      double l = Norm(n);
      faceNormals[f] = { n[0] / l, n[1] / l, n[2] / l };
    }
  });

  // ---- Vertex-to-face adjacency (compressed rows).
  rowStart.assign(static_cast<size_t>(numPoints) + 1, 0);
  for (const auto& t : scene.Tris)
  {
    ++rowStart[t[0] + 1];
    ++rowStart[t[1] + 1];
    ++rowStart[t[2] + 1];
  }
  for (int i = 0; i < numPoints; ++i)
  {
    rowStart[i + 1] += rowStart[i];
  }
  vertexFaces.assign(static_cast<size_t>(rowStart[numPoints]), 0);
  {
    std::vector<int> fill(rowStart.begin(), rowStart.end() - 1);
    for (int f = 0; f < numTris; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        vertexFaces[fill[scene.Tris[f][k]]++] = f;
      }
    }
  }

  // ---- Area-weighted vertex normals (a serial scatter: deterministic sums).
  vertexNormals.assign(static_cast<size_t>(numPoints), Vec3{ 0, 0, 0 });
  for (int f = 0; f < numTris; ++f)
  {
    const auto& t = scene.Tris[f];
    const Vec3 n = Cross(Sub(scene.Points[t[1]], scene.Points[t[0]]), Sub(scene.Points[t[2]], scene.Points[t[0]]));
    for (int k = 0; k < 3; ++k)
    {
      Vec3& v = vertexNormals[t[k]];
      v[0] += n[0];
      v[1] += n[1];
      v[2] += n[2];
    }
  }
  vtkSMPTools::For(0, numPoints, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      Vec3& s = vertexNormals[v];
      const double l = Norm(s);
      s = l > 0 ? Vec3{ s[0] / l, s[1] / l, s[2] / l } : Vec3{ 0, 0, 0 };
    }
  });
  }
  }
  const int numPoints = static_cast<int>(scene.Points.size());
  const int numTris = static_cast<int>(scene.Tris.size());

  // ---- Facing (depends on the view).
  std::vector<unsigned char> front(static_cast<size_t>(numTris), 1);
  if (wantContours)
  {
    vtkSMPTools::For(0, numTris, [&](int begin, int end) {
      for (int f = begin; f < end; ++f)
      {
        double dir[3], dist;
        projection.TowardsViewer(scene.Points[scene.Tris[f][0]].data(), dir, dist);
        front[f] = Dot(faceNormals[f], { dir[0], dir[1], dir[2] }) > 0.0 ? 1 : 0;
      }
    });
  }
  this->UpdateProgress(0.4);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  // ---- Classify every edge; keep the feature edges.
  const double cosCrease = std::cos(vtkMath::RadiansFromDegrees(this->CreaseAngle));
  vtkSMPThreadLocal<std::vector<FeatureEdge>> localEdges;
  struct Incident
  {
    int Other;
    int Face;
    bool Forward; // the face runs A -> Other along this edge
  };
  vtkSMPTools::For(0, numPoints, [&](int begin, int end) {
    std::vector<FeatureEdge>& out = localEdges.Local();
    std::vector<Incident> inc;
    for (int a = begin; a < end; ++a)
    {
      if (std::this_thread::get_id() == mainThread && (a - begin) % 65536 == 0)
      {
        if (this->GetAbortExecute())
        {
          return;
        }
      }
      inc.clear();
      for (int j = rowStart[a]; j < rowStart[a + 1]; ++j)
      {
        const int f = vertexFaces[j];
        const auto& t = scene.Tris[f];
        const int k = t[0] == a ? 0 : (t[1] == a ? 1 : 2);
        const int next = t[(k + 1) % 3], prev = t[(k + 2) % 3];
        if (next > a)
        {
          inc.push_back({ next, f, true });
        }
        if (prev > a)
        {
          inc.push_back({ prev, f, false });
        }
      }
      // Group by the other end point, then by object: topology is per object, so two
      // objects that touch along coincident points do not make non-manifold edges.
      std::sort(inc.begin(), inc.end(), [&](const Incident& x, const Incident& y) {
        if (x.Other != y.Other)
        {
          return x.Other < y.Other;
        }
        const int ox = scene.TriObject[x.Face], oy = scene.TriObject[y.Face];
        return ox < oy || (ox == oy && x.Face < y.Face);
      });
      auto emit = [&](const Incident& x, const Incident* y, unsigned char flags) {
        if (!flags)
        {
          return;
        }
        FeatureEdge e{ a, x.Other, x.Face, y ? y->Face : -1, y ? x.Forward == y->Forward : false, 0,
          flags };
        for (unsigned char type = BOUNDARY; type <= CREASE; ++type)
        {
          if (flags & (1u << type))
          {
            e.Type = type;
            break;
          }
        }
        out.push_back(e);
      };
      // Flags of an edge between two faces.
      auto pair = [&](const Incident& x, const Incident& y) {
        unsigned char flags = 0;
        const int f1 = x.Face, f2 = y.Face;
        const bool flip = x.Forward == y.Forward;
        if (this->ExtractBorders &&
          (scene.TriObject[f1] != scene.TriObject[f2] ||
            (!scene.TriLabel.empty() && scene.TriLabel[f1] != scene.TriLabel[f2])))
        {
          flags |= 1u << BORDER;
        }
        if (this->ExtractContours)
        {
          const bool f1Front = front[f1] != 0;
          const bool f2Front = (front[f2] != 0) != flip;
          if (f1Front != f2Front)
          {
            flags |= 1u << CONTOUR;
          }
        }
        if (this->ExtractCreases)
        {
          const double c = (flip ? -1.0 : 1.0) * Dot(faceNormals[f1], faceNormals[f2]);
          if (c < cosCrease)
          {
            flags |= 1u << CREASE;
          }
        }
        return flags;
      };
      std::vector<size_t> singles;
      for (size_t i = 0; i < inc.size();)
      {
        size_t j = i + 1;
        while (j < inc.size() && inc[j].Other == inc[i].Other)
        {
          ++j;
        }
        singles.clear();
        for (size_t p = i; p < j;)
        {
          const int object = scene.TriObject[inc[p].Face];
          size_t q = p + 1;
          while (q < j && scene.TriObject[inc[q].Face] == object)
          {
            ++q;
          }
          if (q - p == 1)
          {
            singles.push_back(p);
          }
          else if (q - p == 2)
          {
            emit(inc[p], &inc[p + 1], pair(inc[p], inc[p + 1]));
          }
          else if (this->ExtractNonManifold)
          {
            emit(inc[p], &inc[p + 1], 1u << NON_MANIFOLD);
          }
          p = q;
        }
        if (singles.size() == 2 && this->ExtractBorders)
        {
          // Two objects meet along their open edges: a border between them.
          emit(inc[singles[0]], &inc[singles[1]], pair(inc[singles[0]], inc[singles[1]]));
        }
        else if (this->ExtractBoundaries)
        {
          for (size_t p : singles)
          {
            emit(inc[p], nullptr, 1u << BOUNDARY);
          }
        }
        i = j;
      }
    }
  });
  if (this->GetAbortExecute())
  {
    return 1;
  }
  std::vector<FeatureEdge> edges;
  for (auto& v : localEdges)
  {
    edges.insert(edges.end(), v.begin(), v.end());
  }
  std::sort(edges.begin(), edges.end(), [](const FeatureEdge& x, const FeatureEdge& y) {
    return x.A < y.A || (x.A == y.A && (x.B < y.B || (x.B == y.B && x.F1 < y.F1)));
  });
  this->UpdateProgress(0.7);

  // ---- Assemble output 0: the feature lines.
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> outLines;
  vtkNew<vtkUnsignedCharArray> typeArray;
  typeArray->SetName(vtkIllustration::EdgeTypeArray);
  vtkNew<vtkUnsignedCharArray> flagsArray;
  flagsArray->SetName(vtkIllustration::EdgeFlagsArray);
  vtkNew<vtkIntArray> objectArray;
  objectArray->SetName(vtkIllustration::ObjectIdArray);
  vtkNew<vtkIdTypeArray> faceArray;
  faceArray->SetName(vtkIllustration::FaceIdsArray);
  faceArray->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> normalArray;
  normalArray->SetName(vtkIllustration::NormalsArray);
  normalArray->SetNumberOfComponents(3);

  std::vector<vtkIdType> outId(static_cast<size_t>(numPoints), -1);
  auto pointFor = [&](int v) {
    if (outId[v] < 0)
    {
      outId[v] = outPoints->InsertNextPoint(scene.Points[v].data());
    }
    return outId[v];
  };
  auto viewPerpendicular = [&](Vec3 n, const Vec3& at) {
    double dir[3], dist;
    projection.TowardsViewer(at.data(), dir, dist);
    Vec3 v{ dir[0], dir[1], dir[2] };
    double d = Dot(n, v);
    n = { n[0] - d * v[0], n[1] - d * v[1], n[2] - d * v[2] };
    double l = Norm(n);
    return l > 0 ? Vec3{ n[0] / l, n[1] / l, n[2] / l } : n;
  };
  auto addLine = [&](vtkIdType p0, vtkIdType p1, unsigned char type, unsigned char flags, int object,
                   vtkIdType f1, vtkIdType f2, const Vec3& normal) {
    vtkIdType ids[2] = { p0, p1 };
    outLines->InsertNextCell(2, ids);
    typeArray->InsertNextValue(type);
    flagsArray->InsertNextValue(flags);
    objectArray->InsertNextValue(object);
    faceArray->InsertNextTypedTuple(std::array<vtkIdType, 2>{ f1, f2 }.data());
    normalArray->InsertNextTuple3(normal[0], normal[1], normal[2]);
  };

  for (const FeatureEdge& e : edges)
  {
    Vec3 n = faceNormals[e.F1];
    int object = scene.TriObject[e.F1];
    if (e.F2 >= 0)
    {
      const Vec3& n2 = faceNormals[e.F2];
      const double s = e.Flip ? -1.0 : 1.0;
      n = { n[0] + s * n2[0], n[1] + s * n2[1], n[2] + s * n2[2] };
      double l = Norm(n);
      n = l > 0 ? Vec3{ n[0] / l, n[1] / l, n[2] / l } : faceNormals[e.F1];
      object = std::min(object, scene.TriObject[e.F2]);
    }
    if (e.Type == CONTOUR)
    {
      Vec3 mid{ 0.5 * (scene.Points[e.A][0] + scene.Points[e.B][0]),
        0.5 * (scene.Points[e.A][1] + scene.Points[e.B][1]),
        0.5 * (scene.Points[e.A][2] + scene.Points[e.B][2]) };
      n = viewPerpendicular(n, mid);
    }
    addLine(pointFor(e.A), pointFor(e.B), e.Type, e.Flags, object, e.F1, e.F2, n);
  }

  // ---- Smooth contours: zero set of the interpolated n.v over each face.
  if (this->ExtractSmoothContours)
  {
    std::vector<double> g(static_cast<size_t>(numPoints));
    vtkSMPTools::For(0, numPoints, [&](int begin, int end) {
      for (int v = begin; v < end; ++v)
      {
        double dir[3], dist;
        projection.TowardsViewer(scene.Points[v].data(), dir, dist);
        g[v] = Dot(vertexNormals[v], { dir[0], dir[1], dir[2] });
      }
    });
    std::unordered_map<uint64_t, vtkIdType> edgePoint;
    std::unordered_map<uint64_t, Vec3> edgeNormal;
    auto zeroOn = [&](int a, int b) -> std::pair<vtkIdType, Vec3> {
      if (a > b)
      {
        std::swap(a, b);
      }
      const uint64_t key = (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
      auto it = edgePoint.find(key);
      if (it != edgePoint.end())
      {
        return { it->second, edgeNormal[key] };
      }
      const double t = g[a] / (g[a] - g[b]);
      const Vec3& pa = scene.Points[a];
      const Vec3& pb = scene.Points[b];
      Vec3 p{ pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2]) };
      const Vec3& na = vertexNormals[a];
      const Vec3& nb = vertexNormals[b];
      Vec3 n{ na[0] + t * (nb[0] - na[0]), na[1] + t * (nb[1] - na[1]), na[2] + t * (nb[2] - na[2]) };
      vtkIdType id = outPoints->InsertNextPoint(p.data());
      edgePoint[key] = id;
      edgeNormal[key] = n;
      return { id, n };
    };
    for (int f = 0; f < numTris; ++f)
    {
      const auto& t = scene.Tris[f];
      const bool s0 = g[t[0]] >= 0, s1 = g[t[1]] >= 0, s2 = g[t[2]] >= 0;
      if (s0 == s1 && s1 == s2)
      {
        continue;
      }
      // The lone vertex is the one whose sign differs from both others.
      int lone = (s0 != s1 && s0 != s2) ? 0 : ((s1 != s0 && s1 != s2) ? 1 : 2);
      const int a = t[lone], b = t[(lone + 1) % 3], c = t[(lone + 2) % 3];
      auto z1 = zeroOn(a, b);
      auto z2 = zeroOn(a, c);
      Vec3 n{ z1.second[0] + z2.second[0], z1.second[1] + z2.second[1], z1.second[2] + z2.second[2] };
      double l = Norm(n);
      n = l > 0 ? Vec3{ n[0] / l, n[1] / l, n[2] / l } : faceNormals[f];
      const unsigned char flags = 1u << SMOOTH_CONTOUR;
      addLine(z1.first, z2.first, SMOOTH_CONTOUR, flags, scene.TriObject[f], f, -1, n);
    }
  }
  this->UpdateProgress(0.85);

  vtkNew<vtkStringArray> names;
  names->SetName(vtkIllustration::ObjectNamesArray);
  for (const std::string& n : scene.Names)
  {
    names->InsertNextValue(n);
  }

  lines->SetPoints(outPoints);
  lines->SetLines(outLines);
  lines->GetCellData()->AddArray(typeArray);
  lines->GetCellData()->AddArray(flagsArray);
  lines->GetCellData()->AddArray(objectArray);
  lines->GetCellData()->AddArray(faceArray);
  lines->GetCellData()->SetNormals(normalArray);
  lines->GetFieldData()->AddArray(names);

  // ---- Output 1: the welded, triangulated surface (built once per scene).
  if (!reuse || !impl.Surface)
  {
  vtkNew<vtkFloatArray> surfCoords;
  surfCoords->SetNumberOfComponents(3);
  surfCoords->SetNumberOfTuples(numPoints);
  vtkNew<vtkFloatArray> surfNormals;
  surfNormals->SetName(vtkIllustration::NormalsArray);
  surfNormals->SetNumberOfComponents(3);
  surfNormals->SetNumberOfTuples(numPoints);
  {
    float* xyz = surfCoords->GetPointer(0);
    float* nrm = surfNormals->GetPointer(0);
    vtkSMPTools::For(0, numPoints, [&](int begin, int end) {
      for (int v = begin; v < end; ++v)
      {
        for (int k = 0; k < 3; ++k)
        {
          xyz[3 * static_cast<size_t>(v) + k] = static_cast<float>(scene.Points[v][k]);
          nrm[3 * static_cast<size_t>(v) + k] = static_cast<float>(vertexNormals[v][k]);
        }
      }
    });
  }
  vtkNew<vtkPoints> surfPoints;
  surfPoints->SetData(surfCoords);
  // 32-bit cell storage: half the memory of vtkIdType for the same triangles.
  vtkNew<vtkTypeInt32Array> offsets;
  offsets->SetNumberOfValues(numTris + 1);
  vtkNew<vtkTypeInt32Array> conn;
  conn->SetNumberOfValues(3 * static_cast<vtkIdType>(numTris));
  vtkNew<vtkIntArray> surfObject;
  surfObject->SetName(vtkIllustration::ObjectIdArray);
  surfObject->SetNumberOfValues(numTris);
  {
    int* off = offsets->GetPointer(0);
    int* cn = conn->GetPointer(0);
    int* obj = surfObject->GetPointer(0);
    vtkSMPTools::For(0, numTris, [&](int begin, int end) {
      for (int f = begin; f < end; ++f)
      {
        off[f] = 3 * f;
        for (int k = 0; k < 3; ++k)
        {
          cn[3 * static_cast<size_t>(f) + k] = scene.Tris[f][k];
        }
        obj[f] = scene.TriObject[f];
      }
    });
  }
  offsets->SetValue(numTris, 3 * numTris);
  vtkNew<vtkCellArray> surfPolys;
  surfPolys->SetData(offsets, conn);
  impl.Surface = vtkSmartPointer<vtkPolyData>::New();
  impl.Surface->SetPoints(surfPoints);
  impl.Surface->SetPolys(surfPolys);
  impl.Surface->GetCellData()->AddArray(surfObject);
  impl.Surface->GetPointData()->SetNormals(surfNormals);
  impl.Surface->GetFieldData()->AddArray(names);
  }
  surface->ShallowCopy(impl.Surface);
  impl.Key = key;
  impl.Label = label;
  impl.Valid = this->CacheScene;
  if (!this->CacheScene)
  {
    // Free what a later execution will not reuse.
    impl.SceneData = Scene();
    impl.FaceNormals.clear();
    impl.VertexNormals.clear();
    impl.RowStart.clear();
    impl.VertexFaces.clear();
    impl.Surface = nullptr;
  }

  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureLineExtractor::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Lines and visibility need the whole scene: every piece is the whole.
  vtkIllustration::RequestWholeInput(inputVector[0]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkFeatureLineExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ExtractContours: " << this->ExtractContours << "\n";
  os << indent << "ExtractSmoothContours: " << this->ExtractSmoothContours << "\n";
  os << indent << "ExtractBoundaries: " << this->ExtractBoundaries << "\n";
  os << indent << "ExtractNonManifold: " << this->ExtractNonManifold << "\n";
  os << indent << "ExtractBorders: " << this->ExtractBorders << "\n";
  os << indent << "ExtractCreases: " << this->ExtractCreases << "\n";
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
}
