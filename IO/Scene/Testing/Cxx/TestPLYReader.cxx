// SPDX-License-Identifier: BSD-3-Clause
// vtkIllustrationPLYReader: the same points and polygons as VTK's vtkPLYReader on every
// PLY file of the shared data and the examples; ASCII, little- and big-endian files of
// one mesh read alike; what VTK's reader cannot read (faces before vertices, polygons
// of more than 256 corners, long lines, CR line ends, a byte-order mark, doubles kept
// as doubles) is read; every prefix of a file and every malformed file fails with a
// message, never a crash or a read past the end (the sanitizer build runs this too).
#include "IllustrationTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIllustrationPLYReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
std::string TempName(const std::string& what)
{
  return "TestPLYReader_" + std::to_string(getpid()) + "_" + what + ".ply";
}

void Write(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Reads `bytes` as a PLY file; the error (empty on success) in `error`.
vtkSmartPointer<vtkPolyData> Read(const std::string& bytes, std::string& error)
{
  const std::string path = TempName("case");
  Write(path, bytes);
  vtkNew<vtkIllustrationPLYReader> r;
  r->SetFileName(path.c_str());
  vtkNew<test::ErrorCatcher> catcher;
  catcher->Watch(r);
  catcher->Watch(r->GetExecutive());
  r->Update();
  std::remove(path.c_str());
  error = r->GetLastError();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(r->GetOutput());
  return out;
}

std::vector<std::vector<vtkIdType>> Polygons(vtkPolyData* pd)
{
  std::vector<std::vector<vtkIdType>> polys;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* cells = pd->GetPolys();
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
  {
    polys.emplace_back(ids, ids + n);
  }
  return polys;
}

// The points of both as floats, the polygons and the named point arrays equal.
bool Same(vtkPolyData* ours, vtkPolyData* vtk, const std::string& what)
{
  bool same = ours->GetNumberOfPoints() == vtk->GetNumberOfPoints();
  for (vtkIdType i = 0; same && i < ours->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    ours->GetPoint(i, a);
    vtk->GetPoint(i, b);
    for (int k = 0; k < 3; ++k)
    {
      same &= static_cast<float>(a[k]) == static_cast<float>(b[k]);
    }
  }
  same &= Polygons(ours) == Polygons(vtk);
  for (const char* name : { "Normals", "RGB" })
  {
    vtkDataArray* a = ours->GetPointData()->GetArray(name);
    vtkDataArray* b = vtk->GetPointData()->GetArray(name);
    if (!b)
    {
      continue;
    }
    same &= a && a->GetNumberOfTuples() == b->GetNumberOfTuples() &&
      a->GetNumberOfComponents() == b->GetNumberOfComponents();
    for (vtkIdType i = 0; same && i < a->GetNumberOfValues(); ++i)
    {
      same &= a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents()) ==
        b->GetComponent(i / b->GetNumberOfComponents(), i % b->GetNumberOfComponents());
    }
  }
  if (!same)
  {
    std::cerr << what << ": differs from vtkPLYReader's" << std::endl;
  }
  return same;
}

// A mesh written as ASCII or binary PLY, with the given vertex properties; its faces'
// lengths as `count` ("ushort" or "uchar").
struct Mesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::vector<int>> Faces;
};

template <typename T>
void Put(std::string& out, T v, bool big)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big)
  {
    std::reverse(b, b + sizeof(T));
  }
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string Ply(const Mesh& m, const std::string& format, const std::string& coord = "float",
  const std::string& eol = "\n", const std::string& before = "",
  const std::string& count = "ushort")
{
  std::string h = before + "ply" + eol + "format " + format + " 1.0" + eol + "comment test" + eol +
    "element vertex " + std::to_string(m.Points.size()) + eol;
  for (const char* c : { "x", "y", "z" })
  {
    h += "property " + coord + " " + c + eol;
  }
  h += "property uchar red" + eol + "property uchar green" + eol + "property uchar blue" + eol;
  h += "element face " + std::to_string(m.Faces.size()) + eol + "property list " + count +
    " int vertex_indices" + eol + "end_header" + eol;
  if (format == "ascii")
  {
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      char line[200];
      std::snprintf(line, sizeof(line), "%.17g %.17g %.17g %d %d %d", m.Points[i][0],
        m.Points[i][1], m.Points[i][2], int(i % 256), int((3 * i) % 256), 255);
      h += line + eol;
    }
    for (const auto& f : m.Faces)
    {
      h += std::to_string(f.size());
      for (int v : f)
      {
        h += " " + std::to_string(v);
      }
      h += eol;
    }
    return h;
  }
  const bool big = format == "binary_big_endian";
  for (size_t i = 0; i < m.Points.size(); ++i)
  {
    for (double x : m.Points[i])
    {
      if (coord == "double")
      {
        Put(h, x, big);
      }
      else
      {
        Put(h, static_cast<float>(x), big);
      }
    }
    Put(h, static_cast<uint8_t>(i % 256), big);
    Put(h, static_cast<uint8_t>((3 * i) % 256), big);
    Put(h, static_cast<uint8_t>(255), big);
  }
  for (const auto& f : m.Faces)
  {
    if (count == "uchar")
    {
      Put(h, static_cast<uint8_t>(f.size()), big);
    }
    else
    {
      Put(h, static_cast<uint16_t>(f.size()), big);
    }
    for (int v : f)
    {
      Put(h, static_cast<int32_t>(v), big);
    }
  }
  return h;
}

// A small mesh of triangles, a quad and a polygon of 300 corners.
Mesh Sample()
{
  Mesh m;
  for (int i = 0; i < 300; ++i)
  {
    const double a = 2 * M_PI * i / 300;
    m.Points.push_back({ std::cos(a), std::sin(a), 0.25 * i / 300.0 });
  }
  m.Points.push_back({ 0, 0, 1 });
  std::vector<int> big;
  for (int i = 0; i < 300; ++i)
  {
    big.push_back(i);
    m.Faces.push_back({ i, (i + 1) % 300, 300 });
  }
  m.Faces.push_back(big);
  m.Faces.push_back({ 0, 75, 150, 225 });
  return m;
}
}

int TestPLYReader(int, char*[])
{
  // ---- The shared meshes and the example: as VTK's reader reads them.
  {
    std::vector<std::string> files = { std::string(ILLUSTRATION_SOURCE_DIR) +
      "/Examples/Data/foot_bones_26.ply" };
    for (const char* folder : { "/meshes", "/anatomy" })
    {
      const std::string dir = test::DataDir() + folder;
      if (DIR* d = opendir(dir.c_str()))
      {
        while (dirent* e = readdir(d))
        {
          const std::string name = e->d_name;
          if (name.size() > 4 && name.substr(name.size() - 4) == ".ply")
          {
            files.push_back(dir + "/" + name);
          }
        }
        closedir(d);
      }
    }
    int compared = 0;
    for (const std::string& file : files)
    {
      vtkNew<vtkIllustrationPLYReader> ours;
      ours->SetFileName(file.c_str());
      ours->Update();
      CHECK_EQ(std::string(ours->GetLastError()), std::string());
      vtkNew<vtkPLYReader> vtk;
      vtk->SetFileName(file.c_str());
      vtk->Update();
      CHECK(ours->GetOutput()->GetNumberOfPolys() > 0);
      CHECK(Same(ours->GetOutput(), vtk->GetOutput(), file));
      ++compared;
    }
    CHECK(compared >= 1);
  }

  // ---- One mesh as ASCII, little and big endian, float and double, with LF, CRLF or
  // lone-CR header lines and a byte-order mark: the same points, polygons (a 300-gon
  // and a quad among triangles) and colours.
  {
    const Mesh m = Sample();
    std::string error;
    auto reference = Read(Ply(m, "binary_little_endian"), error);
    CHECK_EQ(error, std::string());
    CHECK_EQ(reference->GetNumberOfPoints(), vtkIdType(301));
    CHECK_EQ(reference->GetNumberOfPolys(), vtkIdType(302));
    const auto polys = Polygons(reference);
    CHECK(polys.size() == 302 && polys[300].size() == 300 && polys[301].size() == 4 &&
      polys[301][1] == 75);
    auto* rgb = vtkUnsignedCharArray::SafeDownCast(reference->GetPointData()->GetArray("RGB"));
    CHECK(rgb && rgb->GetNumberOfComponents() == 3 && rgb->GetValue(3 * 7 + 1) == 21);
    CHECK(reference->GetPoints()->GetDataType() == VTK_FLOAT);
    struct Variant
    {
      const char* Format;
      const char* Coord;
      const char* Eol;
      const char* Before;
    };
    for (const Variant& v :
      { Variant{ "binary_big_endian", "float", "\n", "" }, Variant{ "ascii", "float", "\n", "" },
        Variant{ "ascii", "float", "\r\n", "" }, Variant{ "ascii", "float", "\r", "" },
        Variant{ "binary_little_endian", "float", "\r\n", "\xEF\xBB\xBF" },
        Variant{ "binary_big_endian", "float", "\r", "" },
        Variant{ "binary_little_endian", "double", "\n", "" } })
    {
      auto read = Read(Ply(m, v.Format, v.Coord, v.Eol, v.Before), error);
      const std::string what = std::string(v.Format) + " " + v.Coord + " eol " +
        std::to_string(static_cast<int>(v.Eol[0])) + (*v.Before ? " bom" : "");
      if (!error.empty())
      {
        std::cerr << what << ": " << error << std::endl;
      }
      CHECK_EQ(error, std::string());
      CHECK(Same(read, reference, what));
      CHECK(read->GetPoints()->GetDataType() ==
        (std::strcmp(v.Coord, "double") == 0 ? VTK_DOUBLE : VTK_FLOAT));
    }
    // Doubles stay doubles: a point at 1e15 + 0.5 is read exactly.
    Mesh far = m;
    far.Points[5] = { 1e15 + 0.5, 0, 0 };
    auto read = Read(Ply(far, "binary_little_endian", "double"), error);
    CHECK(error.empty() && read->GetPoint(5)[0] == 1e15 + 0.5);
    read = Read(Ply(far, "ascii", "double"), error);
    CHECK(error.empty() && read->GetPoint(5)[0] == 1e15 + 0.5);
  }

  // ---- Valid PLY that VTK 9.1's reader cannot read: faces before the vertices, a long
  // ASCII line, values split over lines, normals and texture coordinates, face colours.
  {
    std::string error;
    auto read = Read("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int "
                     "vertex_indices\nproperty float red\nproperty float green\nproperty float "
                     "blue\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
                     "z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float "
                     "u\nproperty float v\nend_header\n3 0 1\n 2 1 0.5 0\n" +
        std::string(6000, ' ') + "0 0 0 0 0 1 0.25 0.5\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n",
      error);
    CHECK_EQ(error, std::string());
    CHECK(read->GetNumberOfPoints() == 3 && read->GetNumberOfPolys() == 1);
    CHECK(read->GetPoint(1)[0] == 1.0 && read->GetPoint(2)[1] == 1.0);
    vtkDataArray* normals = read->GetPointData()->GetNormals();
    vtkDataArray* tc = read->GetPointData()->GetTCoords();
    CHECK(normals && normals->GetComponent(2, 2) == 1.0);
    CHECK(tc && tc->GetComponent(0, 0) == 0.25 && tc->GetComponent(0, 1) == 0.5);
    auto* faceRGB = vtkUnsignedCharArray::SafeDownCast(read->GetCellData()->GetArray("RGB"));
    CHECK(faceRGB && faceRGB->GetValue(0) == 255 && faceRGB->GetValue(1) == 128 &&
      faceRGB->GetValue(2) == 0);
    // Another element between and after (edges, a list of its own), read past.
    read = Read("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                "property float y\nproperty float z\nelement edge 1\nproperty list uchar int "
                "vertex_pair\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n" +
        std::string("\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0"
                    "\0\0",
          36) +
        std::string("\x02\0\0\0\0\x01\0\0\0", 9) +
        std::string("\x03\0\0\0\0\x01\0\0\0\x02\0\0\0", 13),
      error);
    CHECK_EQ(error, std::string());
    CHECK(
      read->GetNumberOfPolys() == 1 && read->GetPoint(1)[0] == 1.0 && read->GetPoint(2)[1] == 1.0);
  }

  // ---- Faces of one length with uchar lengths and int indices (the usual binary PLY) are
  // read in parallel: the polygons are VTK's, the first bad index is the one named, and
  // a file whose lengths vary (only its last face) is read one face at a time, alike.
  // 90,000 points and 178,802 triangles or 89,401 quads: enough for several threads.
  {
    Mesh triangles, quads;
    const int side = 300;
    for (int j = 0; j < side; ++j)
    {
      for (int i = 0; i < side; ++i)
      {
        const std::array<double, 3> x = { 0.01 * i, 0.01 * j, 0.001 * ((i * j) % 17) };
        triangles.Points.push_back(x);
        quads.Points.push_back(x);
      }
    }
    for (int j = 0; j + 1 < side; ++j)
    {
      for (int i = 0; i + 1 < side; ++i)
      {
        const int v = j * side + i;
        triangles.Faces.push_back({ v, v + 1, v + side + 1 });
        triangles.Faces.push_back({ v, v + side + 1, v + side });
        quads.Faces.push_back({ v, v + 1, v + side + 1, v + side });
      }
    }
    Mesh mixed = triangles;
    mixed.Faces.back() = { 0, 1, side + 1, side };
    struct Case
    {
      const char* What;
      const Mesh* M;
    };
    for (const Case& c : { Case{ "triangles", &triangles }, Case{ "quads", &quads },
           Case{ "triangles and a last quad", &mixed } })
    {
      const std::string path = TempName("uniform");
      Write(path, Ply(*c.M, "binary_little_endian", "float", "\n", "", "uchar"));
      vtkNew<vtkIllustrationPLYReader> ours;
      ours->SetFileName(path.c_str());
      ours->Update();
      vtkNew<vtkPLYReader> vtk;
      vtk->SetFileName(path.c_str());
      vtk->Update();
      std::remove(path.c_str());
      CHECK_EQ(std::string(ours->GetLastError()), std::string());
      CHECK_EQ(ours->GetOutput()->GetNumberOfPolys(), static_cast<vtkIdType>(c.M->Faces.size()));
      CHECK(Same(ours->GetOutput(), vtk->GetOutput(), c.What));
    }
    // Indices that name no vertex at faces 150,000 and 100,000: the first is named.
    Mesh bad = triangles;
    bad.Faces[150000][0] = -5;
    bad.Faces[100000][2] = side * side;
    std::string error;
    auto read = Read(Ply(bad, "binary_little_endian", "float", "\n", "", "uchar"), error);
    CHECK(
      error.find("face 100000 refers to vertex 90000, which does not exist") != std::string::npos);
    CHECK_EQ(read->GetNumberOfPoints(), vtkIdType(0));
    bad.Faces[100000][2] = 7;
    read = Read(Ply(bad, "binary_little_endian", "float", "\n", "", "uchar"), error);
    CHECK(error.find("face 150000 refers to vertex -5") != std::string::npos);
    // Cut in the middle of the faces, or a byte short: truncated.
    const std::string whole = Ply(triangles, "binary_little_endian", "float", "\n", "", "uchar");
    for (size_t cut : { whole.size() / 2 + 3, whole.size() - 1 })
    {
      read = Read(whole.substr(0, cut), error);
      CHECK(error.find("truncated") != std::string::npos);
      CHECK_EQ(read->GetNumberOfPoints(), vtkIdType(0));
    }
  }

  // ---- Malformed files: a message each, an empty output.
  {
    const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty "
                             "float x\nproperty float y\nproperty float z\nelement face 1\n";
    const std::string vertices(36, '\0');
    struct Bad
    {
      std::string Bytes;
      const char* Says;
    };
    const std::vector<Bad> bad = {
      { "", "empty" },
      { "plx\n", "no 'ply'" },
      { "ply\nformat ascii 1.0\nelement vertex 1\n", "no end_header" },
      { "ply\nformat ascii 1.0\nelement vertex x\nend_header\n", "malformed PLY header line" },
      { "ply\nformat ascii 1.0\nproperty float x\nend_header\n", "a property before" },
      { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
        "no scalar x, y and z" },
      { "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n3 0 1 2\n",
        "no vertex element" },
      { "ply\nformat zip 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty "
        "float z\nend_header\n",
        "unknown PLY format" },
      { head + "property list uchar int corners\nend_header\n" + vertices +
          std::string("\x03\0\0\0\0\x01\0\0\0\x02\0\0\0", 13),
        "no list property vertex_indices" },
      { head + "property list uchar int vertex_indices\nend_header\n" + vertices +
          std::string("\x03\0\0\0\0\x01\0\0\0\x07\0\0\0", 13),
        "refers to vertex 7" },
      { head + "property list uchar int vertex_indices\nend_header\n" + vertices +
          std::string("\x03\0\0\0\0\x01\0\0\0\xfe\xff\xff\xff", 13),
        "refers to vertex -2" },
      { head + "property list char int vertex_indices\nend_header\n" + vertices +
          std::string("\xff\0\0\0\0", 5),
        "negative list length" },
      { head + "property list uint int vertex_indices\nend_header\n" + vertices +
          std::string("\xff\xff\xff\x0f", 4),
        "malformed list length" },
      { "ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float "
        "y\nproperty float z\nend_header\n0 0 0\n",
        "truncated" },
      { "ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty double x\n"
        "property double y\nproperty double z\nend_header\n0",
        "truncated" },
      { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
        "float z\nend_header\n0 zero 0\n",
        "not a number" },
      { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
        "float z\nend_header\n0 \x01 0\n",
        "control character" },
      { "ply\nformat ascii 1.0\ncomment " + std::string(5000, 'x') +
          "\nelement vertex 0\nend_header\n",
        "longer than 1000" },
      // Indices that are no vertex numbers are named as they are (no cast of a fraction
      // or of a huge value to an integer); echoed text has no control bytes.
      { "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar float vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n",
        "refers to vertex 2.5, which is not a vertex number" },
      { "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar double vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1e30\n",
        "refers to vertex 1e+30" },
      { "ply\nformat ascii 1.0\nelemen\x1b[31mt vertex 3\nend_header\n",
        "malformed PLY header line 'elemen?[31mt vertex 3'" },
      { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
        "float z\nend_header\n0 +-1 0\n",
        "not a number ('+-1'" },
      { "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
        "float z\nend_header\n0 1e400 0\n",
        "out of range ('1e400'" },
      // ASCII rows are lines: more values on a line than the header's properties (which
      // read out of step drew garbage), or values after the last element, are refused.
      { "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n",
        "element 'vertex' 0 has more values on its line" },
      { "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 \t\r\n3 0 2 1\n",
        "values after its last element" },
      // Triangle strips are not read: said, rather than a drawing with parts missing.
      { "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "element tristrips 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 "
        "0\n0 1 0\n1 1 0\n3 0 1 2\n4 1 3 2 0\n",
        "a 'tristrips' element of 1 rows), which are not read" },
    };
    for (const Bad& b : bad)
    {
      std::string error;
      auto read = Read(b.Bytes, error);
      if (error.find(b.Says) == std::string::npos)
      {
        std::cerr << "expected '" << b.Says << "', got '" << error << "'" << std::endl;
        ++test::Failures();
      }
      CHECK_EQ(read->GetNumberOfPoints(), vtkIdType(0));
    }
    // Elements of no properties take no bytes: billions of their rows are read at once
    // (counted one by one, these 200 took minutes: the test's time limit, 120 s, catches
    // that); a magic line with trailing blanks is a PLY file.
    {
      std::string elements;
      for (int k = 0; k < 200; ++k)
      {
        elements += "element e" + std::to_string(k) + " 2147483648\n";
      }
      std::string error;
      auto read = Read("ply \nformat ascii 1.0\n" + elements +
          "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement "
          "face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
          "0\n3 0 1 2\n",
        error);
      CHECK_EQ(error, std::string());
      CHECK(read->GetNumberOfPolys() == 1);
    }
    // Every prefix of a binary and an ASCII file: an error, or (ASCII cut after its last
    // value) the whole mesh.
    const Mesh m = Sample();
    for (const char* format : { "binary_little_endian", "ascii" })
    {
      const std::string whole = Ply(m, format);
      std::string error;
      auto full = Read(whole, error);
      const size_t step = std::max<size_t>(1, whole.size() / 700);
      int failures = 0;
      for (size_t n = 0; n < whole.size(); n += (n < 400 ? 1 : step))
      {
        auto cut = Read(whole.substr(0, n), error);
        const bool ok = error.empty() && Same(cut, full, "a whole prefix");
        failures += error.empty() == ok ? 0 : 1;
        if (error.empty() != ok || (!error.empty() && cut->GetNumberOfPoints() != 0))
        {
          std::cerr << format << " cut at " << n << ": " << error << std::endl;
          ++test::Failures();
        }
      }
      CHECK_EQ(failures, 0);
    }
  }
  return test::Result("TestPLYReader");
}
