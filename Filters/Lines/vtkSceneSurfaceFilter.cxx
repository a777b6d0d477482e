// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSceneSurfaceFilter.h"

#include "vtkIllustrationAbort.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationObjects.h"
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
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSceneSurfaceFilter);

namespace
{
using Vec3 = std::array<double, 3>;
using Tri = std::array<int, 3>;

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

// Hash of an exact position (coordinates read from floats have zero low bits, and the
// table indexes by the low bits: a splitmix64 avalanche spreads them).
size_t HashPosition(const double x[3])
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
  return static_cast<size_t>(h);
}

// Open-addressing table from exact positions to welded point ids of one object.
class WeldTable
{
public:
  WeldTable(size_t expected, std::vector<Vec3>& points)
    : Points(points)
    , First(points.size())
  {
    size_t n = 16;
    while (n < 2 * expected)
    {
      n <<= 1;
    }
    this->Slots.assign(n, -1);
    this->Mask = n - 1;
  }
  // Id of the point at x (-0 already folded onto +0), adding it when new.
  int Insert(const double x[3])
  {
    size_t h = HashPosition(x) & this->Mask;
    for (;;)
    {
      const int id = this->Slots[h];
      if (id < 0)
      {
        const int added = static_cast<int>(this->Points.size());
        this->Points.push_back({ x[0], x[1], x[2] });
        this->Slots[h] = added;
        if (2 * (this->Points.size() - this->First) > this->Slots.size())
        {
          this->Grow();
        }
        return added;
      }
      const Vec3& p = this->Points[id];
      if (p[0] == x[0] && p[1] == x[1] && p[2] == x[2])
      {
        return id;
      }
      h = (h + 1) & this->Mask;
    }
  }

private:
  void Grow()
  {
    this->Slots.assign(this->Slots.size() * 2, -1);
    this->Mask = this->Slots.size() - 1;
    for (size_t i = this->First; i < this->Points.size(); ++i)
    {
      size_t h = HashPosition(this->Points[i].data()) & this->Mask;
      while (this->Slots[h] >= 0)
      {
        h = (h + 1) & this->Mask;
      }
      this->Slots[h] = static_cast<int>(i);
    }
  }
  std::vector<Vec3>& Points;
  size_t First; // the object's first point
  std::vector<int> Slots;
  size_t Mask = 0;
};

// The scene as the stages below build it.
struct Mesh
{
  std::vector<Vec3> Points;
  std::vector<Tri> Tris;
  std::vector<int> TriObject;
  std::vector<double> TriLabel; // empty without a label array
  std::vector<std::string> Names;
  bool AllFloat = true;
  std::vector<int> RowStart, VertexFaces; // vertex -> faces (compressed rows)
  // Written in place into the output's arrays (AllocateOutput).
  double* FaceNormals = nullptr;    // 3 per face
  double* VertexNormals = nullptr;  // 3 per point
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
  std::string Error;
  std::vector<std::string> Warnings;

  bool operator()(vtkIllustration::AbortCheck& abort)
  {
    size_t estimate = 0;
    for (const auto& leaf : this->Leaves)
    {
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
    this->M.TriObject.reserve(estimate);
    const bool useLabels = this->LabelArrayName && *this->LabelArrayName;
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> triIds;
    std::vector<std::array<vtkIdType, 3>> localTris;
    std::vector<int> welded;
    for (size_t object = 0; object < this->Leaves.size(); ++object)
    {
      vtkPolyData* pd = this->Leaves[object].Data;
      this->M.Names.push_back(this->Leaves[object].Name);
      vtkPoints* pts = pd->GetPoints();
      const vtkIdType np = pd->GetNumberOfPoints();
      this->M.AllFloat &= !pts || pts->GetDataType() == VTK_FLOAT;
      WeldTable weld(static_cast<size_t>(np), this->M.Points);
      welded.assign(static_cast<size_t>(np), -1);
      for (vtkIdType i = 0; i < np; ++i)
      {
        double x[3];
        pts->GetPoint(i, x);
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        {
          this->Error = "Object " + std::to_string(object) + " (" + this->Leaves[object].Name +
            "): point " + std::to_string(i) + " has a non-finite coordinate.";
          return false;
        }
        if (std::fabs(x[0]) > 1e18 || std::fabs(x[1]) > 1e18 || std::fabs(x[2]) > 1e18)
        {
          this->Error = "Object " + std::to_string(object) + " (" +
            this->Leaves[object].Name.substr(0, 200) + "): point " + std::to_string(i) +
            " lies beyond +-1e18, where single-precision rays cannot be traced (scale the "
            "model).";
          return false;
        }
        for (double& v : x)
        {
          v = v == 0.0 ? 0.0 : v; // -0 welds with +0
        }
        welded[i] = weld.Insert(x);
      }
      vtkDataArray* labels = nullptr;
      if (useLabels)
      {
        labels = pd->GetCellData()->GetArray(this->LabelArrayName);
        if (!labels)
        {
          this->Warnings.push_back("Object " + std::to_string(object) + " has no cell array '" +
            this->LabelArrayName + "'; its faces get label 0.");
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
        this->M.TriObject.push_back(static_cast<int>(object));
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
      if (vtkCellArray* polys = pd->GetPolys())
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
          vtkIllustration::TriangulatePolygon(n, ids, pts, polygon, triIds, localTris);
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
      this->Filter->UpdateProgress(0.3 * (object + 1) / this->Leaves.size());
      if (abort())
      {
        return true;
      }
    }
    const size_t limit = static_cast<size_t>(INT32_MAX / 4);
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

// ---- Stage 2: unit face normals.
struct FaceNormals
{
  Mesh& M;
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType f = begin; f < end; ++f)
    {
      const Tri& t = this->M.Tris[f];
      const Vec3 n = Cross(Sub(this->M.Points[t[1]], this->M.Points[t[0]]),
        Sub(this->M.Points[t[2]], this->M.Points[t[0]]));
      const double l = Norm(n);
      double* out = this->M.FaceNormals + 3 * f;
      out[0] = n[0] / l;
      out[1] = n[1] / l;
      out[2] = n[2] / l;
    }
  }
};

// ---- Stage 3: vertex-to-face adjacency (compressed rows) and area-weighted vertex
// normals (a serial scatter, so that the sums are deterministic).
void VertexFacesAndNormals(Mesh& m)
{
  const int numPoints = static_cast<int>(m.Points.size());
  const int numTris = static_cast<int>(m.Tris.size());
  m.RowStart.assign(static_cast<size_t>(numPoints) + 1, 0);
  for (const Tri& t : m.Tris)
  {
    ++m.RowStart[t[0] + 1];
    ++m.RowStart[t[1] + 1];
    ++m.RowStart[t[2] + 1];
  }
  for (int i = 0; i < numPoints; ++i)
  {
    m.RowStart[i + 1] += m.RowStart[i];
  }
  m.VertexFaces.assign(static_cast<size_t>(m.RowStart[numPoints]), 0);
  std::vector<int> fill(m.RowStart.begin(), m.RowStart.end() - 1);
  for (int f = 0; f < numTris; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      m.VertexFaces[fill[m.Tris[f][k]]++] = f;
    }
  }
  std::fill(m.VertexNormals, m.VertexNormals + 3 * static_cast<size_t>(numPoints), 0.0);
  for (const Tri& t : m.Tris)
  {
    const Vec3 n = Cross(Sub(m.Points[t[1]], m.Points[t[0]]), Sub(m.Points[t[2]], m.Points[t[0]]));
    for (int k = 0; k < 3; ++k)
    {
      double* v = m.VertexNormals + 3 * static_cast<size_t>(t[k]);
      v[0] += n[0];
      v[1] += n[1];
      v[2] += n[2];
    }
  }
  vtkSMPTools::For(0, numPoints,
    [&](int begin, int end)
    {
      for (int v = begin; v < end; ++v)
      {
        double* s = m.VertexNormals + 3 * static_cast<size_t>(v);
        const double l = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        for (int k = 0; k < 3; ++k)
        {
          s[k] = l > 0 ? s[k] / l : 0.0;
        }
      }
    });
}

// ---- Stage 4: the faces around every edge. Each edge (a, b), a < b, is looked at from
// vertex a only, so every slot (face, edge) is written by one thread.
struct EdgeTopology
{
  Mesh& M;
  vtkIllustration::AbortCheck& Abort;
  struct Incident
  {
    int Other; // the edge's other end
    int Face;
    int Slot;     // edge k of the face runs from corner k to corner k + 1
    bool Forward; // the face runs a -> Other along this edge
  };
  vtkSMPThreadLocal<std::vector<Incident>> Local;

  void operator()(vtkIdType begin, vtkIdType end)
  {
    std::vector<Incident>& inc = this->Local.Local();
    for (vtkIdType a = begin; a < end; ++a)
    {
      if ((a - begin) % 65536 == 0 && this->Abort())
      {
        return;
      }
      inc.clear();
      for (int j = this->M.RowStart[a]; j < this->M.RowStart[a + 1]; ++j)
      {
        const int f = this->M.VertexFaces[j];
        const Tri& t = this->M.Tris[f];
        const int k = t[0] == a ? 0 : (t[1] == a ? 1 : 2);
        const int next = t[(k + 1) % 3], prev = t[(k + 2) % 3];
        if (next > a)
        {
          inc.push_back({ next, f, k, true });
        }
        if (prev > a)
        {
          inc.push_back({ prev, f, (k + 2) % 3, false });
        }
      }
      std::sort(inc.begin(), inc.end(),
        [](const Incident& x, const Incident& y)
        { return x.Other < y.Other || (x.Other == y.Other && x.Face < y.Face); });
      for (size_t i = 0; i < inc.size();)
      {
        size_t j = i + 1;
        while (j < inc.size() && inc[j].Other == inc[i].Other)
        {
          ++j;
        }
        this->Classify(inc, i, j);
        i = j;
      }
    }
  }

  void Set(const Incident& x, int neighbor, unsigned char bits)
  {
    this->M.Neighbors[3 * static_cast<size_t>(x.Face) + x.Slot] = neighbor;
    this->M.Classes[3 * static_cast<size_t>(x.Face) + x.Slot] = bits;
  }

  // The faces inc[i, j) share one edge; the first has the lowest id.
  void Classify(const std::vector<Incident>& inc, size_t i, size_t j)
  {
    using S = vtkSceneSurfaceFilter;
    const Incident& first = inc[i];
    if (j - i == 1)
    {
      this->Set(first, -1, S::BOUNDARY | S::REPRESENTATIVE);
      return;
    }
    const unsigned char nonManifold = j - i > 2 ? S::NON_MANIFOLD : 0;
    for (size_t p = i; p < j; ++p)
    {
      const Incident& x = inc[p];
      const Incident& other = p == i ? inc[i + 1] : first;
      const unsigned char flip = x.Forward == other.Forward ? S::FLIP : 0;
      this->Set(x, other.Face, nonManifold | flip | (p == i ? S::REPRESENTATIVE : 0));
    }
  }
};

// ---- Stage 5: seams. Boundary edges of different objects at the same positions
// (exactly two of them) are each other's neighbours.
void MatchSeams(Mesh& m)
{
  struct Open
  {
    Vec3 Lo, Hi; // end positions, Lo < Hi
    int Face, Slot;
    bool Forward; // the face runs Lo -> Hi
  };
  std::vector<Open> open;
  const size_t numTris = m.Tris.size();
  for (size_t f = 0; f < numTris; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (m.Classes[3 * f + k] & vtkSceneSurfaceFilter::BOUNDARY)
      {
        const Vec3& p = m.Points[m.Tris[f][k]];
        const Vec3& q = m.Points[m.Tris[f][(k + 1) % 3]];
        const bool forward = p < q;
        open.push_back({ forward ? p : q, forward ? q : p, static_cast<int>(f), k, forward });
      }
    }
  }
  if (m.Names.size() < 2 || open.size() < 2)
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
    if (j - i == 2 && m.TriObject[open[i].Face] != m.TriObject[open[i + 1].Face])
    {
      const Open& x = open[i];
      const Open& y = open[i + 1];
      const unsigned char flip = x.Forward == y.Forward ? vtkSceneSurfaceFilter::FLIP : 0;
      m.Neighbors[3 * static_cast<size_t>(x.Face) + x.Slot] = y.Face;
      m.Classes[3 * static_cast<size_t>(x.Face) + x.Slot] =
        vtkSceneSurfaceFilter::SEAM | vtkSceneSurfaceFilter::REPRESENTATIVE | flip;
      m.Neighbors[3 * static_cast<size_t>(y.Face) + y.Slot] = x.Face;
      m.Classes[3 * static_cast<size_t>(y.Face) + y.Slot] = vtkSceneSurfaceFilter::SEAM | flip;
    }
    i = j;
  }
}

// ---- The output: points, triangles and cell arrays, allocated once the welded mesh
// is known; the stages after welding write normals and topology straight into them.
void AllocateOutput(Mesh& m, vtkPolyData* out)
{
  const vtkIdType numPoints = static_cast<vtkIdType>(m.Points.size());
  const vtkIdType numTris = static_cast<vtkIdType>(m.Tris.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(m.AllFloat ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(numPoints);
  if (m.AllFloat)
  {
    float* xyz = static_cast<float*>(points->GetVoidPointer(0));
    vtkSMPTools::For(0, numPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType v = begin; v < end; ++v)
        {
          for (int k = 0; k < 3; ++k)
          {
            xyz[3 * v + k] = static_cast<float>(m.Points[v][k]);
          }
        }
      });
  }
  else
  {
    double* xyz = static_cast<double*>(points->GetVoidPointer(0));
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      std::copy(m.Points[i].begin(), m.Points[i].end(), xyz + 3 * i);
    }
  }
  vtkNew<vtkDoubleArray> pointNormals;
  pointNormals->SetName(vtkIllustration::NormalsArray);
  pointNormals->SetNumberOfComponents(3);
  pointNormals->SetNumberOfTuples(numPoints);
  m.VertexNormals = pointNormals->GetPointer(0);

  vtkNew<vtkTypeInt32Array> offsets;
  offsets->SetNumberOfValues(numTris + 1);
  vtkNew<vtkTypeInt32Array> conn;
  conn->SetNumberOfValues(3 * numTris);
  vtkNew<vtkIntArray> objects;
  objects->SetName(vtkIllustration::ObjectIdArray);
  objects->SetNumberOfValues(numTris);
  {
    int* off = offsets->GetPointer(0);
    int* cn = conn->GetPointer(0);
    int* obj = objects->GetPointer(0);
    vtkSMPTools::For(0, numTris,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType f = begin; f < end; ++f)
        {
          off[f] = static_cast<int>(3 * f);
          cn[3 * f] = m.Tris[f][0];
          cn[3 * f + 1] = m.Tris[f][1];
          cn[3 * f + 2] = m.Tris[f][2];
          obj[f] = m.TriObject[f];
        }
      });
    off[numTris] = static_cast<int>(3 * numTris);
  }
  vtkNew<vtkDoubleArray> faceNormals;
  faceNormals->SetName(vtkIllustration::NormalsArray);
  faceNormals->SetNumberOfComponents(3);
  faceNormals->SetNumberOfTuples(numTris);
  m.FaceNormals = faceNormals->GetPointer(0);
  vtkNew<vtkIntArray> neighbors;
  neighbors->SetName(vtkIllustration::EdgeNeighborsArray);
  neighbors->SetNumberOfComponents(3);
  neighbors->SetNumberOfTuples(numTris);
  m.Neighbors = neighbors->GetPointer(0);
  std::fill(m.Neighbors, m.Neighbors + 3 * numTris, -1);
  vtkNew<vtkUnsignedCharArray> classes;
  classes->SetName(vtkIllustration::EdgeClassesArray);
  classes->SetNumberOfComponents(3);
  classes->SetNumberOfTuples(numTris);
  m.Classes = classes->GetPointer(0);
  std::fill(m.Classes, m.Classes + 3 * numTris, static_cast<unsigned char>(0));

  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, conn);
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetPointData()->SetNormals(pointNormals);
  vtkCellData* cd = out->GetCellData();
  cd->AddArray(objects);
  cd->SetNormals(faceNormals);
  cd->AddArray(neighbors);
  cd->AddArray(classes);
  if (!m.TriLabel.empty())
  {
    vtkNew<vtkDoubleArray> labels;
    labels->SetName(vtkIllustration::LabelArray);
    labels->SetNumberOfValues(numTris);
    std::copy(m.TriLabel.begin(), m.TriLabel.end(), labels->GetPointer(0));
    cd->AddArray(labels);
  }
  vtkNew<vtkStringArray> names;
  names->SetName(vtkIllustration::ObjectNamesArray);
  for (const std::string& n : m.Names)
  {
    names->InsertNextValue(n);
  }
  out->GetFieldData()->AddArray(names);
}
}

//------------------------------------------------------------------------------
vtkSceneSurfaceFilter::vtkSceneSurfaceFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkSceneSurfaceFilter::~vtkSceneSurfaceFilter()
{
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
  vtkIllustration::AbortCheck abort(this);
  std::vector<vtkIllustration::SceneObject> leaves;
  for (int c = 0; c < inputVector[0]->GetNumberOfInformationObjects(); ++c)
  {
    vtkIllustration::CollectObjects(
      inputVector[0]->GetInformationObject(c)->Get(vtkDataObject::DATA_OBJECT()), leaves);
  }

  Mesh mesh;
  WeldAndTriangulate weld{ leaves, this->LabelArrayName, this, mesh, {}, {} };
  const bool ok = weld(abort);
  for (const std::string& w : weld.Warnings)
  {
    vtkWarningMacro(<< w);
  }
  if (!ok)
  {
    vtkErrorMacro(<< weld.Error);
    return 0;
  }
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  const vtkIdType numTris = static_cast<vtkIdType>(mesh.Tris.size());
  AllocateOutput(mesh, output);
  FaceNormals faceNormals{ mesh };
  vtkSMPTools::For(0, numTris, faceNormals);
  VertexFacesAndNormals(mesh);
  this->UpdateProgress(0.5);

  EdgeTopology topology{ mesh, abort, {} };
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Points.size()), topology);
  if (abort())
  {
    output->Initialize(); // nothing half-made goes downstream
    return 1;
  }
  std::vector<int>().swap(mesh.VertexFaces);
  std::vector<int>().swap(mesh.RowStart);
  MatchSeams(mesh);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSceneSurfaceFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Lines and visibility need the whole scene: every piece is the whole.
  vtkIllustration::RequestWholeInput(inputVector[0]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSceneSurfaceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabelArrayName: " << (this->LabelArrayName ? this->LabelArrayName : "(none)")
     << "\n";
}
