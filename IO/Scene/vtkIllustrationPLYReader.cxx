// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationPLYReader.h"

#include "vtkIllustrationParallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <stdexcept>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

vtkStandardNewMacro(vtkIllustrationPLYReader);

namespace
{
struct Failure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

enum Type
{
  NONE,
  INT8,
  UINT8,
  INT16,
  UINT16,
  INT32,
  UINT32,
  FLOAT32,
  FLOAT64
};

int SizeOf(Type t)
{
  static const int sizes[] = { 0, 1, 1, 2, 2, 4, 4, 4, 8 };
  return sizes[t];
}

Type TypeOf(const std::string& t)
{
  if (t == "char" || t == "int8")
  {
    return INT8;
  }
  if (t == "uchar" || t == "uint8")
  {
    return UINT8;
  }
  if (t == "short" || t == "int16")
  {
    return INT16;
  }
  if (t == "ushort" || t == "uint16")
  {
    return UINT16;
  }
  if (t == "int" || t == "int32")
  {
    return INT32;
  }
  if (t == "uint" || t == "uint32")
  {
    return UINT32;
  }
  if (t == "float" || t == "float32")
  {
    return FLOAT32;
  }
  if (t == "double" || t == "float64")
  {
    return FLOAT64;
  }
  return NONE;
}

struct Property
{
  std::string Name;
  Type Scalar = NONE; // of the value, or of a list's items
  Type Count = NONE;  // of a list's length; NONE for a scalar
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Props;
  size_t RowSize = 0; // bytes of a row when it has no list; 0 otherwise
  int Find(const char* name) const
  {
    for (size_t i = 0; i < this->Props.size(); ++i)
    {
      if (this->Props[i].Count == NONE && this->Props[i].Name == name)
      {
        return static_cast<int>(i);
      }
    }
    return -1;
  }
  // The list of vertex indices (vertex_indices or vertex_index), -1 for none.
  int IndexList() const
  {
    int found = -1;
    for (size_t k = 0; k < this->Props.size(); ++k)
    {
      const Property& p = this->Props[k];
      if (p.Count != NONE && (p.Name == "vertex_indices" || p.Name == "vertex_index"))
      {
        found = static_cast<int>(k);
      }
    }
    return found;
  }
  // red, green, blue and alpha: their properties (all -1 without red, green and blue),
  // and how many there are (0, 3 or 4).
  int Colors(int color[4]) const
  {
    const char* names[4] = { "red", "green", "blue", "alpha" };
    for (int k = 0; k < 4; ++k)
    {
      color[k] = this->Find(names[k]);
    }
    if (color[0] < 0 || color[1] < 0 || color[2] < 0)
    {
      std::fill(color, color + 4, -1);
      return 0;
    }
    return color[3] < 0 ? 3 : 4;
  }
};

// Face rows of the common binary kind: a byte of length, then 32-bit indices in the
// machine's order, nothing else (read in two passes straight into a cell array).
bool PlainFaces(const Element& e, bool swap)
{
  return !swap && e.Props.size() == 1 && e.IndexList() == 0 && e.Props[0].Count == UINT8 &&
    (e.Props[0].Scalar == INT32 || e.Props[0].Scalar == UINT32);
}

// The file's bytes: mapped, or read when it cannot be mapped.
struct Bytes
{
  const unsigned char* Data = nullptr;
  size_t Size = 0;
  void* Map = MAP_FAILED;
  std::vector<unsigned char> Copy;
  ~Bytes()
  {
    if (this->Map != MAP_FAILED)
    {
      munmap(this->Map, this->Size);
    }
  }
  void Open(const char* name)
  {
    const int fd = open(name, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
    {
      throw Failure(std::string("cannot open the file (") + std::strerror(errno) + ")");
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    {
      close(fd);
      throw Failure("not a regular file");
    }
    this->Size = static_cast<size_t>(st.st_size);
    if (this->Size == 0)
    {
      close(fd);
      throw Failure("the file is empty");
    }
    // Populated at once: one call maps every page instead of a fault each.
    this->Map = mmap(nullptr, this->Size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (this->Map != MAP_FAILED)
    {
      this->Data = static_cast<const unsigned char*>(this->Map);
      close(fd);
      return;
    }
    this->Copy.resize(this->Size);
    size_t done = 0;
    while (done < this->Size)
    {
      const ssize_t n = read(fd, this->Copy.data() + done, this->Size - done);
      if (n <= 0)
      {
        const int why = errno;
        if (n < 0 && why == EINTR)
        {
          continue;
        }
        close(fd);
        throw Failure(n == 0 ? std::string("the file became shorter while it was read")
                             : std::string("cannot read the file (") + std::strerror(why) + ")");
      }
      done += static_cast<size_t>(n);
    }
    close(fd);
    this->Data = this->Copy.data();
  }
};

// The value of type T in the bytes `b`.
template <typename T>
inline double As(const unsigned char* b)
{
  T v;
  std::memcpy(&v, b, sizeof(T));
  return static_cast<double>(v);
}

// A binary value of type `t` at `p` (bytes swapped for the other endianness).
inline double Value(const unsigned char* p, Type t, bool swap)
{
  unsigned char b[8];
  const int n = SizeOf(t);
  if (swap)
  {
    for (int k = 0; k < n; ++k)
    {
      b[k] = p[n - 1 - k];
    }
  }
  else
  {
    std::memcpy(b, p, static_cast<size_t>(n));
  }
  switch (t)
  {
    case INT8:
      return As<int8_t>(b);
    case UINT8:
      return As<uint8_t>(b);
    case INT16:
      return As<int16_t>(b);
    case UINT16:
      return As<uint16_t>(b);
    case INT32:
      return As<int32_t>(b);
    case UINT32:
      return As<uint32_t>(b);
    case FLOAT32:
      return As<float>(b);
    case FLOAT64:
      return As<double>(b);
    default:
      return 0.0;
  }
}

// `text` as a message can show it: bytes outside printable ASCII as '?'.
std::string Printable(const std::string& text, size_t most = 200)
{
  std::string out = text.substr(0, most);
  for (char& c : out)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    c = u < 0x20 || u > 0x7e ? '?' : c;
  }
  return out;
}

// Names VTK's reader also reads: printable, not too long.
bool BadName(const std::string& name)
{
  if (name.empty() || name.size() > 64)
  {
    return true;
  }
  return std::any_of(name.begin(), name.end(),
    [](char c)
    { return static_cast<unsigned char>(c) < 33 || static_cast<unsigned char>(c) > 126; });
}

struct Header
{
  std::string Format;
  std::vector<Element> Elements;
  size_t Body = 0; // offset of the first byte after the header
};

Header ParseHeader(const unsigned char* data, size_t size)
{
  Header h;
  size_t pos = size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  // One header line, without its end (LF, CRLF or a lone CR); false at the end of the file.
  bool loneCR = false, first = true;
  auto nextLine = [&](std::string& line)
  {
    if (pos >= size)
    {
      return false;
    }
    size_t end = pos;
    while (end < size && data[end] != '\n' && data[end] != '\r')
    {
      if (end - pos > 1000)
      {
        throw Failure("malformed PLY header (a line longer than 1000 characters)");
      }
      ++end;
    }
    line.assign(reinterpret_cast<const char*>(data) + pos, end - pos);
    if (end >= size)
    {
      pos = end;
      return true;
    }
    if (data[end] == '\r' && end + 1 < size && data[end + 1] == '\n' && !loneCR)
    {
      pos = end + 2;
    }
    else
    {
      if (first && data[end] == '\r')
      {
        loneCR = true; // the header's lines end in lone CRs: so does end_header's
      }
      pos = end + 1;
    }
    first = false;
    return true;
  };
  std::string line;
  if (!nextLine(line) || line.substr(0, line.find_last_not_of(" \t") + 1) != "ply")
  {
    throw Failure("not a PLY file (no 'ply' magic line)");
  }
  bool ended = false;
  while (nextLine(line))
  {
    std::vector<std::string> words;
    for (size_t i = 0; i < line.size();)
    {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      {
        ++i;
      }
      const size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t')
      {
        ++i;
      }
      if (i > start)
      {
        words.push_back(line.substr(start, i - start));
      }
    }
    const std::string bad = "malformed PLY header line '" + Printable(line) + "'";
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
    {
      continue;
    }
    if (words[0] == "end_header")
    {
      ended = true;
      break;
    }
    if (words[0] == "format")
    {
      if (words.size() != 3)
      {
        throw Failure(bad);
      }
      h.Format = words[1];
    }
    else if (words[0] == "element")
    {
      if (words.size() != 3 || BadName(words[1]) || words[2].size() > 12 ||
        words[2].find_first_not_of("0123456789") != std::string::npos)
      {
        throw Failure(bad);
      }
      Element e;
      e.Name = words[1];
      e.Count = std::stoll(words[2]);
      if (e.Count > (1ll << 31))
      {
        throw Failure(bad);
      }
      h.Elements.push_back(e);
    }
    else if (words[0] == "property")
    {
      Property p;
      if (words.size() == 5 && words[1] == "list")
      {
        p.Count = TypeOf(words[2]);
        p.Scalar = TypeOf(words[3]);
        p.Name = words[4];
        if (p.Count == NONE || p.Scalar == NONE || p.Count == FLOAT32 || p.Count == FLOAT64)
        {
          throw Failure(bad);
        }
      }
      else if (words.size() == 3)
      {
        p.Scalar = TypeOf(words[1]);
        p.Name = words[2];
        if (p.Scalar == NONE)
        {
          throw Failure(bad);
        }
      }
      else
      {
        throw Failure(bad);
      }
      if (BadName(p.Name))
      {
        throw Failure(bad);
      }
      if (h.Elements.empty())
      {
        throw Failure("malformed PLY header: a property before any element");
      }
      h.Elements.back().Props.push_back(p);
    }
    else
    {
      throw Failure(bad);
    }
  }
  if (!ended)
  {
    throw Failure("malformed PLY header (no end_header)");
  }
  if (pos >= size && !h.Elements.empty())
  {
    bool any = false;
    for (const Element& e : h.Elements)
    {
      any |= e.Count > 0 && !e.Props.empty();
    }
    if (any)
    {
      throw Failure("the file is truncated (nothing after the header)");
    }
  }
  for (Element& e : h.Elements)
  {
    size_t row = 0;
    bool fixed = true;
    for (const Property& p : e.Props)
    {
      fixed &= p.Count == NONE;
      row += static_cast<size_t>(SizeOf(p.Scalar));
    }
    e.RowSize = fixed ? row : 0;
  }
  h.Body = pos;
  return h;
}

// What is read of the vertices: the property index of each value (-1: absent).
struct VertexLayout
{
  int XYZ[3] = { -1, -1, -1 };
  int Normal[3] = { -1, -1, -1 };
  int Color[4] = { -1, -1, -1, -1 }; // red, green, blue, alpha
  int ColorComponents = 0;
  int TCoord[2] = { -1, -1 };
  bool Double = false; // points stored as double
};

VertexLayout LayoutOf(const Element& e)
{
  VertexLayout l;
  const char* xyz[3] = { "x", "y", "z" };
  const char* n[3] = { "nx", "ny", "nz" };
  for (int k = 0; k < 3; ++k)
  {
    l.XYZ[k] = e.Find(xyz[k]);
    l.Normal[k] = e.Find(n[k]);
  }
  if (l.XYZ[0] < 0 || l.XYZ[1] < 0 || l.XYZ[2] < 0)
  {
    throw Failure("the PLY vertices have no scalar x, y and z properties");
  }
  for (int k = 0; k < 3; ++k)
  {
    const Type t = e.Props[static_cast<size_t>(l.XYZ[k])].Scalar;
    l.Double |= t == FLOAT64 || t == INT32 || t == UINT32;
  }
  if (l.Normal[0] < 0 || l.Normal[1] < 0 || l.Normal[2] < 0)
  {
    l.Normal[0] = l.Normal[1] = l.Normal[2] = -1;
  }
  l.ColorComponents = e.Colors(l.Color);
  const char* uv[3][2] = { { "u", "v" }, { "s", "t" }, { "texture_u", "texture_v" } };
  for (const auto& names : uv)
  {
    if (l.TCoord[0] < 0 && e.Find(names[0]) >= 0 && e.Find(names[1]) >= 0)
    {
      l.TCoord[0] = e.Find(names[0]);
      l.TCoord[1] = e.Find(names[1]);
    }
  }
  return l;
}

// A colour value as a byte: integers clamped to [0, 255], floats scaled from [0, 1].
inline unsigned char ColorByte(double v, Type t)
{
  if (t == FLOAT32 || t == FLOAT64)
  {
    v *= 255.0;
  }
  return static_cast<unsigned char>(std::min(255.0, std::max(0.0, std::round(v))));
}

// The vertices' arrays, filled row by row.
struct VertexArrays
{
  vtkSmartPointer<vtkDataArray> Points;
  vtkSmartPointer<vtkFloatArray> Normals, TCoords;
  vtkSmartPointer<vtkUnsignedCharArray> Colors;
  void Allocate(const VertexLayout& l, vtkIdType n)
  {
    if (l.Double)
    {
      this->Points = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      this->Points = vtkSmartPointer<vtkFloatArray>::New();
    }
    this->Points->SetNumberOfComponents(3);
    this->Points->SetNumberOfTuples(n);
    if (l.Normal[0] >= 0)
    {
      this->Normals = vtkSmartPointer<vtkFloatArray>::New();
      this->Normals->SetName("Normals");
      this->Normals->SetNumberOfComponents(3);
      this->Normals->SetNumberOfTuples(n);
    }
    if (l.ColorComponents)
    {
      this->Colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
      this->Colors->SetName(l.ColorComponents == 3 ? "RGB" : "RGBA");
      this->Colors->SetNumberOfComponents(l.ColorComponents);
      this->Colors->SetNumberOfTuples(n);
    }
    if (l.TCoord[0] >= 0)
    {
      this->TCoords = vtkSmartPointer<vtkFloatArray>::New();
      this->TCoords->SetName("TCoords");
      this->TCoords->SetNumberOfComponents(2);
      this->TCoords->SetNumberOfTuples(n);
    }
  }
  // Row i from its values (`value(p)`: the value of property p).
  template <typename ValueOf>
  void Set(const VertexLayout& l, const Element& e, vtkIdType i, ValueOf&& value)
  {
    if (l.Double)
    {
      double* x = static_cast<vtkDoubleArray*>(this->Points.Get())->GetPointer(3 * i);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = value(l.XYZ[k]);
      }
    }
    else
    {
      float* x = static_cast<vtkFloatArray*>(this->Points.Get())->GetPointer(3 * i);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = static_cast<float>(value(l.XYZ[k]));
      }
    }
    if (this->Normals)
    {
      float* n = this->Normals->GetPointer(3 * i);
      for (int k = 0; k < 3; ++k)
      {
        n[k] = static_cast<float>(value(l.Normal[k]));
      }
    }
    if (this->Colors)
    {
      const int nc = l.ColorComponents;
      unsigned char* c = this->Colors->GetPointer(nc * i);
      for (int k = 0; k < nc; ++k)
      {
        c[k] = ColorByte(value(l.Color[k]), e.Props[static_cast<size_t>(l.Color[k])].Scalar);
      }
    }
    if (this->TCoords)
    {
      float* t = this->TCoords->GetPointer(2 * i);
      t[0] = static_cast<float>(value(l.TCoord[0]));
      t[1] = static_cast<float>(value(l.TCoord[1]));
    }
  }
};

// The faces: polygons and their colours.
struct FaceArrays
{
  std::vector<int32_t> Connectivity;
  std::vector<int64_t> Offsets{ 0 };
  vtkSmartPointer<vtkUnsignedCharArray> Colors;
  int Color[4] = { -1, -1, -1, -1 };
  int ColorComponents = 0;
  long long Vertices = 0;
  void Prepare(const Element& e, long long vertices, size_t bodyBytes, bool ascii, bool swap)
  {
    this->Vertices = vertices;
    this->ColorComponents = e.Colors(this->Color);
    if (this->ColorComponents)
    {
      this->Colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
      this->Colors->SetName(this->ColorComponents == 3 ? "RGB" : "RGBA");
      this->Colors->SetNumberOfComponents(this->ColorComponents);
      this->Colors->SetNumberOfTuples(static_cast<vtkIdType>(e.Count));
    }
    // Room for the triangles the body can hold (the header's count alone is not trusted).
    size_t triangleBytes = ascii ? 8 : 0;
    for (const Property& p : e.Props)
    {
      triangleBytes += ascii ? 0
                             : static_cast<size_t>(SizeOf(p.Count)) +
          static_cast<size_t>(SizeOf(p.Scalar)) * (p.Count == NONE ? 1 : 3);
    }
    const size_t faces =
      std::min(static_cast<size_t>(e.Count), bodyBytes / std::max<size_t>(triangleBytes, 4) + 1);
    if (ascii || !PlainFaces(e, swap)) // plain rows go straight into the cell array
    {
      this->Connectivity.reserve(3 * faces);
      this->Offsets.reserve(faces + 1);
    }
  }
  void Index(long long face, double id)
  {
    if (!(id >= 0 && id < static_cast<double>(this->Vertices)) || id != std::floor(id))
    {
      char text[64];
      if (id == std::floor(id) && std::fabs(id) < 1e18)
      {
        std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(id));
      }
      else
      {
        std::snprintf(text, sizeof(text), "%.17g", id); // a fraction, inf, nan, huge
      }
      throw Failure("face " + std::to_string(face) + " refers to vertex " + text +
        (id == std::floor(id) ? ", which does not exist"
                              : ", which is not a vertex number (a whole number from 0)") +
        " (the file has " + std::to_string(this->Vertices) + " vertices)");
    }
    this->Connectivity.push_back(static_cast<int32_t>(id));
  }
  // Face `i` read, with its scalar properties' values.
  void EndFace(long long i, const Element& e, const std::vector<double>& scalars)
  {
    this->Offsets.push_back(static_cast<int64_t>(this->Connectivity.size()));
    for (int c = 0; c < this->ColorComponents; ++c)
    {
      const size_t p = static_cast<size_t>(this->Color[c]);
      this->Colors->SetValue(
        this->ColorComponents * i + c, ColorByte(scalars[p], e.Props[p].Scalar));
    }
  }
  vtkSmartPointer<vtkCellArray> Direct; // filled without the vectors
  vtkSmartPointer<vtkCellArray> Cells() const
  {
    if (this->Direct)
    {
      return this->Direct;
    }
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    const size_t n = this->Connectivity.size();
    if (n < static_cast<size_t>(std::numeric_limits<int32_t>::max()))
    {
      vtkNew<vtkTypeInt32Array> offsets, conn;
      offsets->SetNumberOfValues(static_cast<vtkIdType>(this->Offsets.size()));
      std::copy(this->Offsets.begin(), this->Offsets.end(), offsets->GetPointer(0));
      conn->SetNumberOfValues(static_cast<vtkIdType>(n));
      std::copy(this->Connectivity.begin(), this->Connectivity.end(), conn->GetPointer(0));
      cells->SetData(offsets, conn);
    }
    else
    {
      vtkNew<vtkTypeInt64Array> offsets, conn;
      offsets->SetNumberOfValues(static_cast<vtkIdType>(this->Offsets.size()));
      std::copy(this->Offsets.begin(), this->Offsets.end(), offsets->GetPointer(0));
      conn->SetNumberOfValues(static_cast<vtkIdType>(n));
      std::copy(this->Connectivity.begin(), this->Connectivity.end(), conn->GetPointer(0));
      cells->SetData(offsets, conn);
    }
    return cells;
  }
};

// A list length: a whole number in [0, 1e6].
long long Length(double n, const Element& e)
{
  if (n < 0)
  {
    throw Failure("negative list length in element '" + e.Name + "'");
  }
  if (!(n <= 1e6) || n != std::floor(n))
  {
    throw Failure("malformed list length in element '" + e.Name + "'");
  }
  return static_cast<long long>(n);
}

void ReadBinary(const unsigned char* data, size_t size, const Header& h, bool swap, int vertexIndex,
  int faceIndex, const VertexLayout& layout, VertexArrays& vertices, FaceArrays& faces)
{
  size_t pos = h.Body;
  auto truncated = [](const Element& e)
  { return Failure("the file is truncated (element '" + e.Name + "' ends early)"); };
  for (size_t ei = 0; ei < h.Elements.size(); ++ei)
  {
    const Element& e = h.Elements[ei];
    const bool isVertex = static_cast<int>(ei) == vertexIndex;
    const bool isFace = static_cast<int>(ei) == faceIndex;
    if (e.RowSize > 0 || e.Props.empty())
    {
      // Rows of one size: checked at once; the vertices converted in parallel.
      if (e.RowSize > 0 && (size - pos) / e.RowSize < static_cast<size_t>(e.Count))
      {
        throw truncated(e);
      }
      if (isVertex)
      {
        std::vector<size_t> at(e.Props.size());
        for (size_t k = 1; k < e.Props.size(); ++k)
        {
          at[k] = at[k - 1] + static_cast<size_t>(SizeOf(e.Props[k - 1].Scalar));
        }
        const unsigned char* base = data + pos;
        vtkSMPTools::For(0, static_cast<vtkIdType>(e.Count),
          [&](vtkIdType begin, vtkIdType end)
          {
            for (vtkIdType i = begin; i < end; ++i)
            {
              const unsigned char* row = base + static_cast<size_t>(i) * e.RowSize;
              vertices.Set(layout, e, i,
                [&](int p) {
                  return Value(
                    row + at[static_cast<size_t>(p)], e.Props[static_cast<size_t>(p)].Scalar, swap);
                });
            }
          });
      }
      if (isFace)
      {
        throw Failure("the PLY faces have no list property vertex_indices");
      }
      pos += e.RowSize * static_cast<size_t>(e.Count);
      continue;
    }
    // Rows with lists: walked one by one.
    const int indexList = isFace ? e.IndexList() : -1;
    const bool plain = isFace && PlainFaces(e, swap);
    if (plain)
    {
      const size_t start = pos;
      const bool isSigned = e.Props[0].Scalar == INT32;
      const uint32_t vertexCount = static_cast<uint32_t>(faces.Vertices);
      // A corner's id, checked (Index throws for the first one that names no vertex).
      auto bad = [&](long long face, uint32_t id)
      {
        int32_t s;
        std::memcpy(&s, &id, 4);
        faces.Index(face, isSigned ? static_cast<double>(s) : static_cast<double>(id));
      };
      vtkNew<vtkTypeInt32Array> offsets, conn;
      // Faces of one length n (all triangles, say): the rows lie 1 + 4n bytes apart
      // exactly when every row's length byte at those places is n (the walk below would
      // step from one to the next), which is checked, and the rows read, in parallel.
      const unsigned n0 = pos < size ? data[pos] : 0;
      const size_t row = 1 + 4ull * n0;
      const vtkIdType count = static_cast<vtkIdType>(e.Count);
      bool uniform = n0 > 0 && count > 0 && (size - pos) / row >= static_cast<size_t>(count) &&
        static_cast<double>(n0) * static_cast<double>(count) <
          static_cast<double>(std::numeric_limits<int32_t>::max());
      uniform = uniform &&
        vtkIllustration::FirstWhere(count,
          [&](vtkIdType i) { return data[start + row * static_cast<size_t>(i)] != n0; }) == count;
      if (uniform)
      {
        offsets->SetNumberOfValues(count + 1);
        conn->SetNumberOfValues(count * static_cast<vtkIdType>(n0));
        int32_t* o = offsets->GetPointer(0);
        int32_t* c = conn->GetPointer(0);
        std::atomic<bool> anyBad(false); // a corner that names no vertex
        vtkSMPTools::For(0, count,
          [&](vtkIdType begin, vtkIdType end)
          {
            for (vtkIdType i = begin; i < end; ++i)
            {
              const unsigned char* r = data + start + row * static_cast<size_t>(i) + 1;
              o[i] = static_cast<int32_t>(i * n0);
              for (unsigned k = 0; k < n0; ++k)
              {
                uint32_t id;
                std::memcpy(&id, r + 4 * k, 4);
                c[i * n0 + k] = static_cast<int32_t>(id);
                if (id >= vertexCount)
                {
                  anyBad.store(true, std::memory_order_relaxed);
                }
              }
            }
          });
        if (anyBad.load())
        {
          const vtkIdType corners = count * static_cast<vtkIdType>(n0);
          const vtkIdType corner = vtkIllustration::FirstWhere(
            corners, [&](vtkIdType j) { return static_cast<uint32_t>(c[j]) >= vertexCount; });
          bad(corner / n0, static_cast<uint32_t>(c[corner]));
        }
        o[count] = static_cast<int32_t>(count * n0);
        pos = start + row * static_cast<size_t>(count);
      }
      else
      {
        // Otherwise two passes: the lengths (to size the arrays once), then the indices,
        // straight into the cell array's own arrays.
        size_t total = 0;
        for (long long i = 0; i < e.Count; ++i)
        {
          if (pos >= size)
          {
            throw truncated(e);
          }
          const unsigned n = data[pos++];
          if (size - pos < 4ull * n)
          {
            throw truncated(e);
          }
          pos += 4ull * n;
          total += n;
        }
        if (total >= static_cast<size_t>(std::numeric_limits<int32_t>::max()))
        {
          throw Failure("the PLY faces have more than 2^31 corners in all");
        }
        offsets->SetNumberOfValues(static_cast<vtkIdType>(e.Count) + 1);
        conn->SetNumberOfValues(static_cast<vtkIdType>(total));
        int32_t* o = offsets->GetPointer(0);
        int32_t* c = conn->GetPointer(0);
        size_t at = start;
        int32_t filled = 0;
        o[0] = 0;
        for (long long i = 0; i < e.Count; ++i)
        {
          const unsigned n = data[at++];
          for (unsigned k = 0; k < n; ++k, at += 4)
          {
            uint32_t id;
            std::memcpy(&id, data + at, 4);
            if (id >= vertexCount)
            {
              bad(i, id);
            }
            c[filled++] = static_cast<int32_t>(id);
          }
          o[i + 1] = filled;
        }
      }
      faces.Direct = vtkSmartPointer<vtkCellArray>::New();
      faces.Direct->SetData(offsets, conn);
      continue;
    }
    std::vector<double> scalars(e.Props.size(), 0.0);
    for (long long i = 0; i < e.Count; ++i)
    {
      for (size_t k = 0; k < e.Props.size(); ++k)
      {
        const Property& p = e.Props[k];
        if (p.Count == NONE)
        {
          const size_t bytes = static_cast<size_t>(SizeOf(p.Scalar));
          if (size - pos < bytes)
          {
            throw truncated(e);
          }
          scalars[k] = Value(data + pos, p.Scalar, swap);
          pos += bytes;
          continue;
        }
        const size_t countBytes = static_cast<size_t>(SizeOf(p.Count));
        if (size - pos < countBytes)
        {
          throw truncated(e);
        }
        const long long n = Length(Value(data + pos, p.Count, swap), e);
        pos += countBytes;
        const size_t itemBytes = static_cast<size_t>(SizeOf(p.Scalar));
        if ((size - pos) / itemBytes < static_cast<size_t>(n))
        {
          throw truncated(e);
        }
        if (static_cast<int>(k) == indexList)
        {
          for (long long j = 0; j < n; ++j)
          {
            faces.Index(i, Value(data + pos + static_cast<size_t>(j) * itemBytes, p.Scalar, swap));
          }
        }
        pos += static_cast<size_t>(n) * itemBytes;
      }
      if (isVertex)
      {
        vertices.Set(layout, e, static_cast<vtkIdType>(i),
          [&](int p) { return scalars[static_cast<size_t>(p)]; });
      }
      if (isFace)
      {
        faces.EndFace(i, e, scalars);
      }
    }
    if (isFace && indexList < 0)
    {
      throw Failure("the PLY faces have no list property vertex_indices");
    }
  }
}

// The words of an ASCII body, one after another.
struct Words
{
  const unsigned char* Data;
  size_t Size, Pos;
  std::string Where; // "element 'vertex' 12", for messages
  // The next word as a number; throws at the end of the file or on a word that is not one.
  double Next(const Element& e, long long row)
  {
    while (this->Pos < this->Size)
    {
      const unsigned char c = this->Data[this->Pos];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
      {
        ++this->Pos;
        continue;
      }
      if (c < 0x20 || c == 0x7f)
      {
        throw Failure("a line of the file holds a control character (byte " + std::to_string(c) +
          ") (element '" + e.Name + "' " + std::to_string(row) + ")");
      }
      break;
    }
    if (this->Pos >= this->Size)
    {
      throw Failure(
        "the file is truncated (element '" + e.Name + "' " + std::to_string(row) + " ends early)");
    }
    size_t end = this->Pos;
    while (end<this->Size&& this->Data[end]> 0x20 && this->Data[end] != 0x7f)
    {
      ++end;
    }
    const char* first = reinterpret_cast<const char*>(this->Data) + this->Pos;
    const char* last = reinterpret_cast<const char*>(this->Data) + end;
    // A leading '+' is allowed (from_chars takes none), but not before another sign.
    const char* start =
      last - first > 1 && *first == '+' && first[1] != '-' && first[1] != '+' ? first + 1 : first;
    double v = 0;
    const auto r = std::from_chars(start, last, v);
    if (r.ec != std::errc() || r.ptr != last)
    {
      const std::string token(first, static_cast<size_t>(last - first));
      throw Failure(std::string("a value of the file is ") +
        (r.ec == std::errc::result_out_of_range && r.ptr == last ? "out of range"
                                                                 : "not a number") +
        " ('" + Printable(token, 40) + "', element '" + e.Name + "' " + std::to_string(row) + ")");
    }
    this->Pos = end;
    return v;
  }

  // A row ends its line (as VTK's reader reads rows, a line each): only blanks are left
  // before the line's end. More values there mean a header that does not say what the
  // rows hold, whose values would be read out of step.
  void EndRow(const Element& e, long long row)
  {
    size_t at = this->Pos;
    while (at < this->Size && (this->Data[at] == ' ' || this->Data[at] == '\t'))
    {
      ++at;
    }
    if (at < this->Size && this->Data[at] != '\n' && this->Data[at] != '\r') // (CR ends lines too)
    {
      throw Failure("element '" + e.Name + "' " + std::to_string(row) +
        " has more values on its line than its properties take (the header does not "
        "describe the rows)");
    }
  }

  // Nothing but blanks is left after the last element.
  void End() const
  {
    for (size_t at = this->Pos; at < this->Size; ++at)
    {
      const unsigned char c = this->Data[at];
      if (c != ' ' && c != '\t' && c != '\r' && c != '\n')
      {
        throw Failure("the file holds values after its last element (the header's counts "
                      "are fewer than the rows)");
      }
    }
  }
};

void ReadASCII(const unsigned char* data, size_t size, const Header& h, int vertexIndex,
  int faceIndex, const VertexLayout& layout, VertexArrays& vertices, FaceArrays& faces)
{
  Words words{ data, size, h.Body, {} };
  for (size_t ei = 0; ei < h.Elements.size(); ++ei)
  {
    const Element& e = h.Elements[ei];
    const bool isVertex = static_cast<int>(ei) == vertexIndex;
    const bool isFace = static_cast<int>(ei) == faceIndex;
    const int indexList = isFace ? e.IndexList() : -1;
    if (isFace && indexList < 0)
    {
      throw Failure("the PLY faces have no list property vertex_indices");
    }
    if (e.Props.empty())
    {
      continue; // rows of nothing take no words, however many
    }
    std::vector<double> scalars(e.Props.size(), 0.0);
    for (long long i = 0; i < e.Count; ++i)
    {
      for (size_t k = 0; k < e.Props.size(); ++k)
      {
        const Property& p = e.Props[k];
        const double v = words.Next(e, i);
        if (p.Count == NONE)
        {
          scalars[k] = v;
          continue;
        }
        const long long n = Length(v, e);
        for (long long j = 0; j < n; ++j)
        {
          const double item = words.Next(e, i);
          if (static_cast<int>(k) == indexList)
          {
            faces.Index(i, item);
          }
        }
      }
      if (isVertex)
      {
        vertices.Set(layout, e, static_cast<vtkIdType>(i),
          [&](int p) { return scalars[static_cast<size_t>(p)]; });
      }
      if (isFace)
      {
        faces.EndFace(i, e, scalars);
      }
      words.EndRow(e, i);
    }
  }
  words.End();
}
}

//------------------------------------------------------------------------------
vtkIllustrationPLYReader::vtkIllustrationPLYReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkIllustrationPLYReader::~vtkIllustrationPLYReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkIllustrationPLYReader::CanReadFile(const char* name)
{
  FILE* f = name ? std::fopen(name, "rb") : nullptr;
  if (!f)
  {
    return false;
  }
  char head[8] = {};
  const size_t n = std::fread(head, 1, sizeof(head), f);
  std::fclose(f);
  const size_t at = n >= 3 && std::memcmp(head, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  return n >= at + 4 && std::memcmp(head + at, "ply", 3) == 0 &&
    (head[at + 3] == '\n' || head[at + 3] == '\r');
}

//------------------------------------------------------------------------------
int vtkIllustrationPLYReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->LastError.clear();
  try
  {
    if (!this->FileName || !*this->FileName)
    {
      throw Failure("no file name was given");
    }
    Bytes bytes;
    bytes.Open(this->FileName);
    const Header h = ParseHeader(bytes.Data, bytes.Size);
    const bool ascii = h.Format == "ascii";
    if (!ascii && h.Format != "binary_little_endian" && h.Format != "binary_big_endian")
    {
      throw Failure("unknown PLY format '" + Printable(h.Format, 100) + "'");
    }
    int vertexIndex = -1, faceIndex = -1;
    for (size_t i = 0; i < h.Elements.size(); ++i)
    {
      if (h.Elements[i].Name == "vertex" && vertexIndex < 0)
      {
        vertexIndex = static_cast<int>(i);
      }
      if (h.Elements[i].Name == "face" && faceIndex < 0)
      {
        faceIndex = static_cast<int>(i);
      }
      if (h.Elements[i].Name == "tristrips" && h.Elements[i].Count > 0)
      {
        // Surface that is not read (VTK's reader leaves it out too): a drawing without
        // it would miss parts of the model.
        throw Failure("the file holds triangle strips (a 'tristrips' element of " +
          std::to_string(h.Elements[i].Count) +
          " rows), which are not read: save the mesh with faces only");
      }
    }
    if (vertexIndex < 0)
    {
      throw Failure("the PLY file has no vertex element");
    }
    const Element& vertexElement = h.Elements[static_cast<size_t>(vertexIndex)];
    const VertexLayout layout = LayoutOf(vertexElement);
    // The least each row takes (two bytes a value in ASCII, a list's length in binary)
    // bounds the rows the body can hold: a count it cannot is truncation, found before
    // anything is allocated for it.
    const size_t body = bytes.Size - h.Body;
    double least = 0;
    for (const Element& e : h.Elements)
    {
      double row = 0;
      for (const Property& p : e.Props)
      {
        row += ascii ? 2.0 : (p.Count == NONE ? SizeOf(p.Scalar) : SizeOf(p.Count));
      }
      least += row * static_cast<double>(e.Count);
      if (least > static_cast<double>(body) + 1.0)
      {
        throw Failure("the file is truncated (element '" + e.Name + "' ends early)");
      }
    }
    const uint16_t one = 1;
    unsigned char little = 0;
    std::memcpy(&little, &one, 1);
    const bool swap = !ascii && (h.Format == "binary_little_endian") != (little == 1);
    VertexArrays vertices;
    FaceArrays faces;
    vertices.Allocate(layout, static_cast<vtkIdType>(vertexElement.Count));
    if (faceIndex >= 0)
    {
      faces.Prepare(
        h.Elements[static_cast<size_t>(faceIndex)], vertexElement.Count, body, ascii, swap);
    }
    if (ascii)
    {
      ReadASCII(bytes.Data, bytes.Size, h, vertexIndex, faceIndex, layout, vertices, faces);
    }
    else
    {
      ReadBinary(bytes.Data, bytes.Size, h, swap, vertexIndex, faceIndex, layout, vertices, faces);
    }
    vtkNew<vtkPoints> points;
    points->SetData(vertices.Points);
    output->SetPoints(points);
    if (vertices.Normals)
    {
      output->GetPointData()->SetNormals(vertices.Normals);
    }
    if (vertices.Colors)
    {
      output->GetPointData()->SetScalars(vertices.Colors);
    }
    if (vertices.TCoords)
    {
      output->GetPointData()->SetTCoords(vertices.TCoords);
    }
    if (faceIndex >= 0)
    {
      output->SetPolys(faces.Cells());
      if (faces.Colors)
      {
        output->GetCellData()->SetScalars(faces.Colors);
      }
    }
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    this->LastError = e.what();
    vtkErrorMacro(<< (this->FileName ? this->FileName : "") << ": " << this->LastError);
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkIllustrationPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
