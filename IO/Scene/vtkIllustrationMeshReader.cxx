// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationMeshReader.h"

#include "vtkIllustrationMessages.h"

#include "vtkIllustrationObjects.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkIllustrationGLTFReader.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

vtkStandardNewMacro(vtkIllustrationMeshReader);

namespace
{
// Keeps the first error or warning message an algorithm reports (its last line).
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string& message = event == vtkCommand::WarningEvent ? this->Warning : this->Message;
    if (message.empty() && data)
    {
      message = vtkIllustration::MessageText(static_cast<const char*>(data));
    }
  }
  std::string Message; // the first error: the file cannot be used
  std::string Warning; // the first warning: passed on, the file is still read
};

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  return Lower(path.substr(dot + 1));
}

std::string BaseName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

// vtkPLYReader (VTK 9.1) can crash on a truncated or inconsistent file, so every PLY
// file is walked once before it is read: the header must parse, and the body must hold
// every element it announces. Returns an empty string when the file is sound.
std::string CheckPly(const std::string& path)
{
  std::string data;
  if (FILE* f = std::fopen(path.c_str(), "rb"))
  {
    std::fseek(f, 0, SEEK_END);
    const long n = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    data.resize(n > 0 ? static_cast<size_t>(n) : 0);
    const size_t got = data.empty() ? 0 : std::fread(&data[0], 1, data.size(), f);
    std::fclose(f);
    data.resize(got);
  }
  if (data.compare(0, 3, "ply") != 0 || (data.size() > 3 && data[3] != '\n' && data[3] != '\r'))
  {
    return "not a PLY file (no 'ply' magic line)";
  }
  const size_t end = data.find("end_header");
  if (end == std::string::npos)
  {
    return "malformed PLY header (no end_header)";
  }
  size_t body = data.find('\n', end);
  if (body == std::string::npos)
  {
    return "the file is truncated (nothing after the header)";
  }
  ++body;
  struct Property
  {
    std::string Name;
    int Size = 0;      // scalar size, or item size of a list
    int CountSize = 0; // > 0 for a list
    char Kind = 'u';   // of the scalar or item: 'u' unsigned, 's' signed, 'f' float
    bool CountSigned = false;
    bool Index = false; // the face list whose items are vertex ids
  };
  struct Element
  {
    std::string Name;
    long long Count = 0;
    std::vector<Property> Properties;
  };
  auto typeSize = [](const std::string& t)
  {
    if (t == "char" || t == "int8" || t == "uchar" || t == "uint8")
    {
      return 1;
    }
    if (t == "short" || t == "int16" || t == "ushort" || t == "uint16")
    {
      return 2;
    }
    if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" ||
      t == "float32")
    {
      return 4;
    }
    if (t == "double" || t == "float64")
    {
      return 8;
    }
    return 0;
  };
  auto typeKind = [](const std::string& t)
  {
    if (t == "float" || t == "float32" || t == "double" || t == "float64")
    {
      return 'f';
    }
    return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32"
      ? 's'
      : 'u';
  };
  // Names VTK's reader matches with fixed buffers: printable, not too long.
  auto badName = [](const std::string& name)
  {
    if (name.empty() || name.size() > 64)
    {
      return true;
    }
    for (unsigned char c : name)
    {
      if (c < 33 || c > 126)
      {
        return true;
      }
    }
    return false;
  };
  std::vector<Element> elements;
  std::string format;
  std::istringstream header(data.substr(0, end));
  std::string line;
  std::getline(header, line);
  while (std::getline(header, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (line.size() > 1000)
    {
      return "malformed PLY header (a line longer than 1000 characters)";
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format")
    {
      words >> format;
    }
    else if (key == "element")
    {
      Element e;
      std::string count, extra;
      words >> e.Name >> count;
      bool digits = !count.empty() && count.size() <= 12;
      for (char c : count)
      {
        digits &= c >= '0' && c <= '9';
      }
      e.Count = digits ? std::stoll(count) : -1;
      if (!digits || (words >> extra) || e.Count > (1ll << 31) || badName(e.Name))
      {
        return "malformed PLY header line '" + line.substr(0, 200) + "'";
      }
      elements.push_back(e);
    }
    else if (key == "property")
    {
      std::string type;
      words >> type;
      Property prop;
      if (type == "list")
      {
        std::string countType, itemType;
        words >> countType >> itemType;
        prop.CountSize = typeSize(countType);
        prop.Size = typeSize(itemType);
        prop.Kind = typeKind(itemType);
        prop.CountSigned = typeKind(countType) == 's';
        if (!prop.CountSize || !prop.Size || typeKind(countType) == 'f')
        {
          return "malformed PLY header line '" + line.substr(0, 200) + "'";
        }
      }
      else if (!(prop.Size = typeSize(type)))
      {
        return "malformed PLY header line '" + line.substr(0, 200) + "'";
      }
      else
      {
        prop.Kind = typeKind(type);
      }
      std::string extra;
      words >> prop.Name;
      if (!words || badName(prop.Name) || (words >> extra))
      {
        return "malformed PLY header line '" + line.substr(0, 200) + "'";
      }
      if (elements.empty())
      {
        return "malformed PLY header: a property before any element";
      }
      prop.Index = elements.back().Name == "face" && prop.CountSize &&
        (prop.Name == "vertex_indices" || prop.Name == "vertex_index");
      elements.back().Properties.push_back(prop);
    }
    else if (!key.empty() && key != "comment" && key != "obj_info")
    {
      return "malformed PLY header line '" + line.substr(0, 200) + "'";
    }
  }
  // What VTK's reader needs: vertices with scalar x, y, z, and faces (if any) with a
  // list of vertex indices; each indexed vertex must exist (checked below).
  long long vertices = -1;
  for (const Element& e : elements)
  {
    if (e.Name == "vertex" && vertices < 0)
    {
      int xyz = 0;
      for (const Property& prop : e.Properties)
      {
        xyz += !prop.CountSize && (prop.Name == "x" || prop.Name == "y" || prop.Name == "z");
      }
      if (xyz != 3)
      {
        return "the PLY vertices have no scalar x, y and z properties";
      }
      vertices = e.Count;
    }
    if (e.Name == "face")
    {
      if (vertices < 0)
      {
        // Legal PLY, but VTK's reader fills the faces' cells before it has any points.
        return "the PLY face element comes before the vertex element, which VTK's PLY "
               "reader cannot read (write the vertices first)";
      }
      int lists = 0;
      for (const Property& prop : e.Properties)
      {
        lists += prop.Index;
      }
      if (lists != 1)
      {
        return "the PLY faces have no list property vertex_indices";
      }
    }
  }
  if (vertices < 0)
  {
    return "the PLY file has no vertex element";
  }
  auto badIndex = [&](double v) { return !(v >= 0 && v < static_cast<double>(vertices)); };
  const size_t size = data.size();
  if (format == "ascii")
  {
    // VTK's reader takes one line per element and reads as many words as the element
    // needs, past the end of a short line: every element must be one line that holds all
    // of its values, each a number.
    size_t pos = body;
    for (const Element& e : elements)
    {
      for (long long i = 0; i < e.Count; ++i)
      {
        const std::string where = " (element '" + e.Name + "' " + std::to_string(i) + ")";
        if (pos >= size)
        {
          return "the file is truncated" + where;
        }
        size_t eol = data.find('\n', pos);
        eol = eol == std::string::npos ? size : eol;
        // VTK's reader reads lines of at most 4095 bytes as C strings: a longer line is
        // split, and one with a NUL is cut short.
        if (eol - pos > 4000)
        {
          return "a line of the file is longer than 4000 characters" + where;
        }
        for (size_t k = pos; k < eol; ++k)
        {
          const unsigned char ch = static_cast<unsigned char>(data[k]);
          if (ch < 0x20 && ch != '\t' && ch != '\r')
          {
            return "a line of the file holds a control character (byte " + std::to_string(ch) +
              ")" + where;
          }
        }
        std::string line = data.substr(pos, eol - pos);
        pos = eol + 1;
        std::istringstream in(line);
        std::vector<std::string> tokens;
        for (std::string t; in >> t && tokens.size() <= 2000002;)
        {
          tokens.push_back(t);
        }
        size_t w = 0;
        auto number = [&](double& v)
        {
          if (w >= tokens.size())
          {
            return false;
          }
          const char* start = tokens[w].c_str();
          char* end = nullptr;
          v = std::strtod(start, &end);
          return end != start && end == start + tokens[w].size() && ++w > 0;
        };
        for (const Property& prop : e.Properties)
        {
          double v = 0;
          if (!number(v))
          {
            return "a line of the file has too few values or one that is not a number" + where;
          }
          if (!prop.CountSize)
          {
            continue;
          }
          if (!(v >= 0 && v <= 1e6 && v == std::floor(v)))
          {
            return "malformed list length in element '" + e.Name + "'";
          }
          for (long long k = 0; k < static_cast<long long>(v); ++k)
          {
            double item = 0;
            if (!number(item))
            {
              return "a line of the file has too few values or one that is not a number" + where;
            }
            if (prop.Index && badIndex(item))
            {
              return "face " + std::to_string(i) + " refers to vertex " +
                std::to_string(static_cast<long long>(item)) + ", which does not exist";
            }
          }
        }
      }
    }
    return std::string();
  }
  if (format != "binary_little_endian" && format != "binary_big_endian")
  {
    return "unknown PLY format '" + format + "'";
  }
  const bool little = format == "binary_little_endian";
  auto readCount = [&](size_t at, int bytes)
  {
    uint64_t v = 0;
    for (int k = 0; k < bytes; ++k)
    {
      const uint64_t byte = static_cast<unsigned char>(data[at + (little ? k : bytes - 1 - k)]);
      v |= byte << (8 * k);
    }
    return v;
  };
  size_t pos = body;
  for (const Element& e : elements)
  {
    bool fixed = true;
    size_t row = 0;
    for (const Property& prop : e.Properties)
    {
      fixed &= prop.CountSize == 0;
      row += static_cast<size_t>(prop.Size);
    }
    if (fixed)
    {
      if ((size - pos) / std::max<size_t>(row, 1) < static_cast<size_t>(e.Count))
      {
        return "the file is truncated (element '" + e.Name + "' ends early)";
      }
      pos += row * static_cast<size_t>(e.Count);
      continue;
    }
    for (long long i = 0; i < e.Count; ++i)
    {
      for (const Property& prop : e.Properties)
      {
        if (!prop.CountSize)
        {
          pos += static_cast<size_t>(prop.Size);
          continue;
        }
        if (pos + static_cast<size_t>(prop.CountSize) > size)
        {
          return "the file is truncated (element '" + e.Name + "' ends early)";
        }
        uint64_t n = readCount(pos, prop.CountSize);
        if (prop.CountSigned && (n >> (8 * prop.CountSize - 1)) != 0)
        {
          return "negative list length in element '" + e.Name + "'";
        }
        if (n > 1000000)
        {
          return "malformed list length in element '" + e.Name + "'";
        }
        pos += static_cast<size_t>(prop.CountSize);
        if (prop.Index)
        {
          if (pos + static_cast<size_t>(n) * prop.Size > size)
          {
            return "the file is truncated (element '" + e.Name + "' ends early)";
          }
          for (uint64_t k = 0; k < n; ++k)
          {
            const size_t at = pos + static_cast<size_t>(k) * prop.Size;
            double id = 0;
            if (prop.Kind == 'f')
            {
              uint64_t bits = readCount(at, prop.Size);
              if (prop.Size == 4)
              {
                uint32_t b32 = static_cast<uint32_t>(bits);
                float f;
                std::memcpy(&f, &b32, 4);
                id = f;
              }
              else
              {
                std::memcpy(&id, &bits, 8);
              }
            }
            else
            {
              const uint64_t u = readCount(at, prop.Size);
              const bool negative = prop.Kind == 's' && (u >> (8 * prop.Size - 1)) != 0;
              id = negative ? -1.0 : static_cast<double>(u);
            }
            if (badIndex(id))
            {
              return "face " + std::to_string(i) + " refers to vertex " +
                std::to_string(static_cast<long long>(id)) + ", which does not exist";
            }
          }
        }
        pos += static_cast<size_t>(n) * prop.Size;
      }
      if (pos > size)
      {
        return "the file is truncated (element '" + e.Name + "' ends early)";
      }
    }
  }
  if (pos > size)
  {
    return "the file is truncated";
  }
  return std::string();
}

// A binary STL must hold exactly the triangles its header announces (VTK reads a
// truncated one silently); an ASCII one starts with "solid".
// The triangle count of a binary STL whose 84-byte start is `head`, when the file's size
// is exactly what that count gives; -1 otherwise (ASCII, or truncated).
long long BinaryStlTriangles(const char* head, long long got, long long fileSize)
{
  if (got < 84)
  {
    return -1;
  }
  const uint32_t n = static_cast<uint32_t>(static_cast<unsigned char>(head[80])) |
    (static_cast<uint32_t>(static_cast<unsigned char>(head[81])) << 8) |
    (static_cast<uint32_t>(static_cast<unsigned char>(head[82])) << 16) |
    (static_cast<uint32_t>(static_cast<unsigned char>(head[83])) << 24);
  return 84 + 50ll * n == fileSize ? static_cast<long long>(n) : -1;
}

std::string CheckStl(const std::string& path, long long fileSize)
{
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof(head));
  const long long got = in.gcount();
  if (const long long n = BinaryStlTriangles(head, got, fileSize); n >= 0)
  {
    return n == 0 ? "the mesh has no triangles" : std::string();
  }
  if (got >= 5 && std::string(head, 5) == "solid")
  {
    // ASCII, unless it is a binary STL whose header happens to start with "solid" (and
    // is then truncated): text has no control bytes and has facets.
    std::ifstream text(path, std::ios::binary);
    std::string start(4096, '\0');
    text.read(&start[0], static_cast<std::streamsize>(start.size()));
    start.resize(static_cast<size_t>(text.gcount()));
    bool printable = true;
    for (unsigned char c : start)
    {
      printable &= c == '\n' || c == '\r' || c == '\t' || (c >= 32 && c < 127);
    }
    if (printable && (start.find("facet") != std::string::npos || start.size() < 4096))
    {
      return std::string();
    }
  }
  return "truncated or malformed binary STL (its header does not match its size)";
}

// VTK's OBJ reader reads words as zeros and wraps overflowing indices: every vertex
// must be finite numbers and every face index a vertex that exists.
std::string CheckObj(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  long long vertices = 0;
  for (std::string line; std::getline(in, line);)
  {
    if (line.size() >= 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t'))
    {
      ++vertices;
    }
  }
  in.clear();
  in.seekg(0);
  long long number = 0, seen = 0;
  for (std::string line; std::getline(in, line);)
  {
    ++number;
    const bool vertex = line.size() >= 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t');
    const bool face = line.size() >= 2 && line[0] == 'f' && (line[1] == ' ' || line[1] == '\t');
    if (!vertex && !face)
    {
      continue;
    }
    std::istringstream words(line.substr(2));
    std::string w;
    int count = 0;
    while (words >> w)
    {
      if (vertex)
      {
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (count < 3 && (*end != '\0' || !std::isfinite(v)))
        {
          return "line " + std::to_string(number) +
            ": a vertex coordinate is not a finite number ('" + w.substr(0, 40) + "')";
        }
      }
      else
      {
        const std::string first = w.substr(0, w.find('/'));
        char* end = nullptr;
        errno = 0;
        const long long i = std::strtoll(first.c_str(), &end, 10);
        const long long id = i < 0 ? seen + i + 1 : i;
        if (first.empty() || *end != '\0' || errno == ERANGE || i == 0 || id < 1 || id > vertices)
        {
          return "line " + std::to_string(number) + ": face index '" + first.substr(0, 40) +
            "' is not a vertex that exists";
        }
      }
      ++count;
    }
    if (vertex)
    {
      if (count < 3)
      {
        return "line " + std::to_string(number) + ": a vertex has fewer than 3 coordinates";
      }
      ++seen;
    }
  }
  return std::string();
}

// Checks one object; returns an empty string when it can be drawn.
std::string CheckObject(vtkPolyData* pd, long& triangles)
{
  if (!pd || pd->GetNumberOfPoints() == 0)
  {
    return "the mesh is empty (no points)";
  }
  if (pd->GetNumberOfPolys() + pd->GetNumberOfStrips() == 0)
  {
    return "the mesh has no polygons";
  }
  vtkPoints* pts = pd->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pts->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      return "point " + std::to_string(i) + " has a NaN or infinite coordinate";
    }
  }
  const vtkIdType np = pd->GetNumberOfPoints();
  vtkCellArray* polys = pd->GetPolys();
  auto checkIds = [&](auto* conn) -> std::string
  {
    const auto* ids = conn->GetPointer(0);
    const vtkIdType n = conn->GetNumberOfValues();
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (ids[i] < 0 || ids[i] >= np)
      {
        return "a polygon refers to point " + std::to_string(ids[i]) + ", which does not exist";
      }
    }
    return std::string();
  };
  const std::string bad = polys->IsStorage64Bit() ? checkIds(polys->GetConnectivityArray64())
                                                  : checkIds(polys->GetConnectivityArray32());
  if (!bad.empty())
  {
    return bad;
  }
  // Fan triangulation of an n-gon gives n - 2 triangles.
  triangles +=
    std::max<vtkIdType>(0, polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells());
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(npts, ids);)
  {
    triangles += std::max<vtkIdType>(0, npts - 2);
  }
  return std::string();
}

// One object of the scene, checked, as a block named `name`; false with `error`.
bool AddObject(vtkMultiBlockDataSet* scene, vtkPolyData* pd, const std::string& name,
  long& triangles, std::string& error)
{
  error = CheckObject(pd, triangles);
  if (!error.empty())
  {
    return false;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(pd);
  const unsigned int b = scene->GetNumberOfBlocks();
  scene->SetBlock(b, copy);
  scene->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name.c_str());
  return true;
}

// Text that some editors write and VTK's readers refuse: a UTF-8 byte-order mark before
// the first line, or lines ended by a lone CR (classic Mac OS). When the file (OBJ, ASCII
// STL, PLY) has either, `copy` names a copy without them in the temporary folder (the
// caller removes it), lines kept one for one so that messages name the same line numbers;
// of a binary PLY only the header is text. False, with why, when no copy can be made.
bool NormaliseText(const std::string& path, const std::string& ext, long long size,
  std::string& copy, std::string& error)
{
  copy.clear();
  std::ifstream in(path, std::ios::binary);
  std::string head(65536, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const bool bom = head.compare(0, 3, "\xEF\xBB\xBF") == 0;
  const size_t brk = head.find_first_of("\r\n");
  const bool crOnly = brk != std::string::npos && head[brk] == '\r' &&
    (brk + 1 >= head.size() || head[brk + 1] != '\n');
  if (!bom && !crOnly)
  {
    return true;
  }
  if (ext == "stl" &&
    BinaryStlTriangles(head.data(), static_cast<long long>(head.size()), size) >= 0)
  {
    return true; // binary: its header is any 80 bytes
  }
  in.clear();
  in.seekg(0);
  std::string data(static_cast<size_t>(size), '\0');
  in.read(&data[0], static_cast<std::streamsize>(data.size()));
  data.resize(static_cast<size_t>(in.gcount()));
  if (bom)
  {
    data.erase(0, 3);
  }
  size_t textEnd = data.size();
  if (ext == "ply")
  {
    // A binary body is not text: only the header, where the format is named, is changed.
    const size_t end = data.find("end_header");
    const size_t header = end == std::string::npos ? data.size() : std::min(data.size(), end + 11);
    const size_t ascii = data.rfind("format ascii", header);
    if (ascii == std::string::npos || ascii + 12 > header)
    {
      textEnd = header;
    }
  }
  for (size_t i = 0; crOnly && i < textEnd; ++i)
  {
    if (data[i] == '\r' && (i + 1 >= data.size() || data[i + 1] != '\n'))
    {
      data[i] = '\n';
    }
  }
  const char* dir = std::getenv("TMPDIR");
  std::string name = std::string(dir && *dir ? dir : "/tmp") + "/illustrate-text-XXXXXX";
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0)
  {
    error = std::string("cannot make a temporary copy without its ") +
      (bom ? "byte-order mark" : "CR line endings") + " (" + std::strerror(errno) + ")";
    return false;
  }
  copy = buf.data();
  size_t done = 0;
  while (done < data.size())
  {
    const ssize_t n = write(fd, data.data() + done, data.size() - done);
    if (n <= 0 && errno != EINTR)
    {
      break;
    }
    done += n > 0 ? static_cast<size_t>(n) : 0;
  }
  if (close(fd) != 0 || done != data.size())
  {
    error = std::string("cannot write a temporary copy of the file (") + std::strerror(errno) + ")";
    std::remove(copy.c_str());
    copy.clear();
    return false;
  }
  return true;
}

bool ReadMesh(const std::string& path, vtkMultiBlockDataSet* scene, long& triangles,
  std::string& error, std::string& warning)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    error = "no such file";
    return false;
  }
  if (!S_ISREG(st.st_mode))
  {
    error = "not a regular file";
    return false;
  }
  if (st.st_size == 0)
  {
    error = "the file is empty";
    return false;
  }
  const std::string ext = Extension(path);
  // What is read: the file, or its copy without a byte-order mark or lone CRs.
  struct Copy
  {
    std::string Path;
    ~Copy()
    {
      if (!this->Path.empty())
      {
        std::remove(this->Path.c_str());
      }
    }
  } copy;
  long long size = static_cast<long long>(st.st_size);
  if ((ext == "ply" || ext == "stl" || ext == "obj") &&
    !NormaliseText(path, ext, size, copy.Path, error))
  {
    return false;
  }
  const std::string& file = copy.Path.empty() ? path : copy.Path;
  if (!copy.Path.empty() && stat(file.c_str(), &st) == 0)
  {
    size = static_cast<long long>(st.st_size);
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "ply")
  {
    const std::string why = CheckPly(file);
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (ext == "stl")
  {
    const std::string why = CheckStl(file, size);
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(file.c_str());
    r->MergingOff(); // welding is done, exactly, by the extractor
    reader = r;
  }
  else if (ext == "obj")
  {
    const std::string why = CheckObj(file);
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (ext == "vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "gltf" || ext == "glb")
  {
    // The scene at time 0, in world coordinates, objects named after the file's nodes.
    vtkNew<vtkIllustrationGLTFReader> r;
    r->SetFileName(path.c_str());
    r->BakeTransformsOn();
    vtkNew<MessageCatcher> catcher;
    r->AddObserver(vtkCommand::ErrorEvent, catcher);
    r->AddObserver(vtkCommand::WarningEvent, catcher);
    r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
    r->Update();
    if (*r->GetLastError())
    {
      error = r->GetLastError();
      return false;
    }
    warning = r->GetLastWarning();
    vtkMultiBlockDataSet* out = r->GetOutput();
    for (unsigned int i = 0; i < out->GetNumberOfBlocks(); ++i)
    {
      if (!AddObject(scene, vtkPolyData::SafeDownCast(out->GetBlock(i)),
            out->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()), triangles, error))
      {
        return false;
      }
    }
    return true;
  }
  else
  {
    error = "unknown mesh format '." + ext + "' (use .ply, .stl, .obj, .vtp, .gltf or .glb)";
    return false;
  }
  vtkNew<MessageCatcher> catcher;
  reader->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->AddObserver(vtkCommand::WarningEvent, catcher);
  reader->Update();
  for (std::string* text : { &catcher->Warning, &catcher->Message })
  {
    // The readers name the file they read: the user's, not its temporary copy.
    for (size_t at; !copy.Path.empty() && (at = text->find(copy.Path)) != std::string::npos;)
    {
      text->replace(at, copy.Path.size(), path);
    }
  }
  warning = catcher->Warning;
  if (ext == "obj" && warning.find("Skipping") != std::string::npos)
  {
    // VTK's OBJ reader drops the faces it cannot read (a file that mixes "f 1//1" and
    // "f 1 2 3", say) with a warning: a drawing with faces missing is not a success.
    error = "VTK's OBJ reader dropped faces (" + warning.substr(0, 120) +
      "); faces that mix the forms v, v/vt, v//vn and v/vt/vn cannot be read";
    warning.clear(); // said in the error
    return false;
  }
  if (!catcher->Message.empty() || reader->GetErrorCode() != 0)
  {
    error =
      "cannot read the file" + (catcher->Message.empty() ? std::string() : ": " + catcher->Message);
    return false;
  }
  vtkDataObject* out = reader->GetOutputDataObject(0);
  const std::string base = BaseName(path);
  if (auto* pd = vtkPolyData::SafeDownCast(out))
  {
    return AddObject(scene, pd, base, triangles, error);
  }
  auto* cds = vtkCompositeDataSet::SafeDownCast(out);
  if (!cds)
  {
    error = "cannot read the file";
    return false;
  }
  std::vector<vtkIllustration::SceneObject> objects;
  vtkIllustration::CollectObjects(cds, objects, base);
  int added = 0;
  for (const auto& object : objects)
  {
    vtkPolyData* pd = object.Data;
    if (pd->GetNumberOfPolys() + pd->GetNumberOfStrips() == 0)
    {
      continue;
    }
    if (!AddObject(
          scene, pd, object.Name == base ? base : base + "/" + object.Name, triangles, error))
    {
      return false;
    }
    ++added;
  }
  if (added == 0)
  {
    error = "the scene has no meshes with polygons";
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkIllustrationMeshReader::vtkIllustrationMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkIllustrationMeshReader::~vtkIllustrationMeshReader() = default;

//------------------------------------------------------------------------------
void vtkIllustrationMeshReader::SetFileName(const char* name)
{
  std::vector<std::string> names;
  if (name && *name)
  {
    names.emplace_back(name);
  }
  if (names != this->FileNames)
  {
    this->FileNames = names;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkIllustrationMeshReader::AddFileName(const char* name)
{
  if (name && *name)
  {
    this->FileNames.emplace_back(name);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkIllustrationMeshReader::RemoveAllFileNames()
{
  if (!this->FileNames.empty())
  {
    this->FileNames.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkIllustrationMeshReader::GetFileName(int i) const
{
  return i >= 0 && i < static_cast<int>(this->FileNames.size()) ? this->FileNames[i].c_str()
                                                                : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkIllustrationMeshReader::GetSupportedExtensions()
{
  return "ply, stl, obj, vtp, gltf, glb";
}

//------------------------------------------------------------------------------
int vtkIllustrationMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  this->LastError.clear();
  this->ErrorFileName.clear();
  this->NumberOfTriangles = 0;
  this->SetErrorCode(0);
  if (this->FileNames.empty())
  {
    this->LastError = "no file name was given";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  vtkNew<vtkMultiBlockDataSet> scene;
  long triangles = 0;
  for (size_t i = 0; i < this->FileNames.size(); ++i)
  {
    std::string error, warning;
    const bool read = ReadMesh(this->FileNames[i], scene, triangles, error, warning);
    if (!warning.empty())
    {
      vtkWarningMacro(<< this->FileNames[i] << ": " << warning);
    }
    if (!read)
    {
      this->LastError = error;
      this->ErrorFileName = this->FileNames[i];
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      vtkErrorMacro(<< this->FileNames[i] << ": " << error);
      return 0;
    }
    this->UpdateProgress(static_cast<double>(i + 1) / this->FileNames.size());
  }
  this->NumberOfTriangles = triangles;
  output->ShallowCopy(scene);
  return 1;
}

//------------------------------------------------------------------------------
void vtkIllustrationMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const std::string& f : this->FileNames)
  {
    os << indent << "FileName: " << f << "\n";
  }
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
