// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationMeshReader.h"

#include "vtkIllustrationMessages.h"

#include "vtkIllustrationObjects.h"
#include "vtkIllustrationParallel.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIllustrationGLTFReader.h"
#include "vtkIllustrationPLYReader.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <locale>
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

// Whether VTK 9.1's STL reader reads `head` (the file's first 256 bytes or fewer) as
// text: it does (kwsys' DetectFileType) when under 5 % of them are other than
// 0x20-0x7F, tab, CR and LF.
bool VtkReadsStlAsText(const std::string& head)
{
  const std::string first = head.substr(0, 256);
  size_t other = 0;
  for (unsigned char c : first)
  {
    other += (c >= 0x20 && c <= 0x7f) || c == '\n' || c == '\r' || c == '\t' ? 0 : 1;
  }
  return first.empty() || static_cast<double>(other) / static_cast<double>(first.size()) < 0.05;
}

// Whether `text` starts, after blanks from `from` on, with "solid" in any case: an ASCII
// STL, as VTK's reader takes it (unless too few of its bytes are text: VtkReadsStlAsText).
bool StartsSolid(const std::string& text, size_t from = 0)
{
  const size_t first = text.find_first_not_of(" \t\r\n", from);
  return first != std::string::npos && Lower(text.substr(first, 5)) == "solid";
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
  // ASCII ("solid" in any case, after blanks, as VTK's reader takes it), unless it is a
  // binary STL whose header happens to start so (and is then truncated): text has no
  // control bytes (a name may be UTF-8) and has facets.
  std::ifstream text(path, std::ios::binary);
  std::string start(4096, '\0');
  text.read(&start[0], static_cast<std::streamsize>(start.size()));
  start.resize(static_cast<size_t>(text.gcount()));
  if (StartsSolid(start))
  {
    bool printable = true;
    for (unsigned char c : start)
    {
      printable &= c == '\n' || c == '\r' || c == '\t' || c >= 32;
    }
    if (printable && (Lower(start).find("facet") != std::string::npos || start.size() < 4096))
    {
      // (A name of many UTF-8 bytes would make VTK read the text as binary: such a file
      // is read through a copy whose bytes beyond ASCII are '_', NormaliseText.)
      return VtkReadsStlAsText(start) ? std::string()
                                      : "an ASCII STL whose start VTK's reader takes for binary";
    }
  }
  return "truncated or malformed binary STL (its header does not match its size)";
}

// VTK's OBJ reader reads words as zeros, wraps overflowing indices and indexes its
// texture coordinates and normals without a check (a face naming one that does not exist
// crashes it): every vertex must be finite numbers, and every corner of a face, line or
// point a vertex (and texture coordinate, normal) that exists. Lines are read as VTK 9.1
// reads them: blanks before the command, a backslash at a line's end continuing it.
std::string CheckObj(const std::string& path)
{
  // The command of a line (its first word) and where its words start.
  auto command = [](const std::string& line, size_t& rest)
  {
    size_t b = 0;
    while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b])))
    {
      ++b;
    }
    size_t e = b;
    while (e < line.size() && !std::isspace(static_cast<unsigned char>(line[e])))
    {
      ++e;
    }
    rest = e;
    return line.substr(b, e - b);
  };
  std::ifstream in(path, std::ios::binary);
  long long total[3] = { 0, 0, 0 }; // v, vt, vn lines
  for (std::string line; std::getline(in, line);)
  {
    size_t rest;
    const std::string cmd = command(line, rest);
    total[0] += cmd == "v";
    total[1] += cmd == "vt";
    total[2] += cmd == "vn";
  }
  in.clear();
  in.seekg(0);
  static const char* const kinds[3] = { "vertex", "texture coordinate", "normal" };
  long long number = 0, seen[3] = { 0, 0, 0 };
  for (std::string line; std::getline(in, line);)
  {
    ++number;
    size_t rest;
    const std::string cmd = command(line, rest);
    const bool vertex = cmd == "v";
    const bool corners = cmd == "f" || cmd == "l" || cmd == "p";
    seen[1] += cmd == "vt";
    seen[2] += cmd == "vn";
    if (!vertex && !corners)
    {
      continue;
    }
    const std::string at = "line " + std::to_string(number) + ": ";
    std::istringstream words(line.substr(rest));
    std::string w;
    int count = 0;
    while (words >> w)
    {
      if (vertex)
      {
        // As VTK reads them: a float from a stream (no hexadecimal, as strtod reads).
        std::istringstream value(w);
        value.imbue(std::locale::classic());
        float v = 0;
        value >> v;
        const bool whole = !value.fail() && (value >> std::ws).eof();
        if (count < 3 && (!whole || !std::isfinite(v)))
        {
          return at + "a vertex coordinate is not a finite number ('" + w.substr(0, 40) + "')";
        }
        ++count;
        continue;
      }
      if (w == "\\" && !(words >> std::ws).good())
      {
        // A backslash ending the line: the corners go on on the next one.
        if (!std::getline(in, line))
        {
          return at + "a backslash continues the last line of the file";
        }
        ++number;
        words.clear();
        words.str(line);
        continue;
      }
      if (w[0] == '#')
      {
        return at + "a comment after the corners ('" + w.substr(0, 40) +
          "'): VTK's OBJ reader reads only comments on lines of their own";
      }
      // v, v/vt, v//vn or v/vt/vn (a line's corners: v or v/vt), each a non-zero integer.
      std::string part[3];
      int parts = 1;
      for (char c : w)
      {
        if (c == '/')
        {
          if (++parts > 3)
          {
            break;
          }
        }
        else
        {
          part[parts - 1] += c;
        }
      }
      const bool form = parts <= 3 && !part[0].empty() &&
        (parts == 1 || (parts == 2 && !part[1].empty()) ||
          (parts == 3 && !part[2].empty() && cmd == "f"));
      if (!form)
      {
        return at + "'" + w.substr(0, 40) +
          "' is not a corner (v, v/vt, v//vn or v/vt/vn, each a number)";
      }
      for (int k = 0; k < 3; ++k)
      {
        if (part[k].empty())
        {
          continue;
        }
        char* end = nullptr;
        errno = 0;
        const long long i = std::strtoll(part[k].c_str(), &end, 10);
        // Positive: of the whole file (VTK reads every one before it places the faces);
        // negative: counted back from the last one before this line.
        const long long id = i < 0 ? seen[k] + i + 1 : i;
        if (*end != '\0' || errno == ERANGE || i == 0 || id < 1 || id > total[k])
        {
          return at + (k == 0 ? "face index" : std::string(kinds[k]) + " index") + " '" +
            part[k].substr(0, 40) + "' is not a " + kinds[k] + " that exists";
        }
      }
      ++count;
    }
    if (vertex)
    {
      if (count < 3)
      {
        return at + "a vertex has fewer than 3 coordinates";
      }
      ++seen[0];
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
  // The points and ids are checked in parallel; a message names the first bad one.
  vtkDataArray* xyz = pd->GetPoints()->GetData();
  const vtkIdType np = pd->GetNumberOfPoints();
  auto* floats = xyz->GetNumberOfComponents() == 3 ? vtkFloatArray::FastDownCast(xyz) : nullptr;
  const float* f = floats ? floats->GetPointer(0) : nullptr;
  const vtkIdType badPoint = vtkIllustration::FirstWhere(np,
    [&](vtkIdType i)
    {
      double x[3];
      if (f)
      {
        x[0] = f[3 * i];
        x[1] = f[3 * i + 1];
        x[2] = f[3 * i + 2];
      }
      else
      {
        xyz->GetTuple(i, x);
      }
      return !std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]);
    });
  vtkCellArray* polys = pd->GetPolys();
  if (badPoint < np)
  {
    // The first polygon with that corner, which the user can find where the reader's
    // point numbers are not the file's (an STL file's, whose points are merged).
    auto polygonOf = [&](auto* offsets, auto* conn) -> vtkIdType
    {
      const auto* ids = conn->GetPointer(0);
      const vtkIdType n = conn->GetNumberOfValues();
      const vtkIdType at =
        vtkIllustration::FirstWhere(n, [&](vtkIdType i) { return ids[i] == badPoint; });
      if (at >= n)
      {
        return -1;
      }
      const auto* first = offsets->GetPointer(0);
      const auto* last = first + offsets->GetNumberOfValues();
      return static_cast<vtkIdType>(std::upper_bound(first, last, at) - first) - 1;
    };
    const vtkIdType polygon = polys->IsStorage64Bit()
      ? polygonOf(polys->GetOffsetsArray64(), polys->GetConnectivityArray64())
      : polygonOf(polys->GetOffsetsArray32(), polys->GetConnectivityArray32());
    return "point " + std::to_string(badPoint) +
      (polygon >= 0 ? " (a corner of polygon " + std::to_string(polygon) + ")" : std::string()) +
      " has a NaN or infinite coordinate";
  }
  auto checkIds = [&](auto* conn) -> std::string
  {
    const auto* ids = conn->GetPointer(0);
    const vtkIdType n = conn->GetNumberOfValues();
    const vtkIdType bad =
      vtkIllustration::FirstWhere(n, [&](vtkIdType i) { return ids[i] < 0 || ids[i] >= np; });
    if (bad < n)
    {
      return "a polygon refers to point " + std::to_string(ids[bad]) + ", which does not exist";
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
// STL) has either, `copy` names a copy without them in the temporary folder (the caller
// removes it), lines kept one for one so that messages name the same line numbers (our
// PLY reader reads both itself). False, with why, when no copy can be made.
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
  const bool binaryStl =
    ext == "stl" && BinaryStlTriangles(head.data(), static_cast<long long>(head.size()), size) >= 0;
  // An ASCII STL whose name has many UTF-8 bytes, which VTK's reader would take for binary.
  const bool wideName = ext == "stl" && !binaryStl && StartsSolid(head, bom ? 3 : 0) &&
    !VtkReadsStlAsText(head.substr(bom ? 3 : 0));
  if ((!bom && !crOnly && !wideName) || binaryStl)
  {
    return true; // (binary: its header is any 80 bytes)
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
  const size_t textEnd = data.size();
  for (size_t i = 0; crOnly && i < textEnd; ++i)
  {
    if (data[i] == '\r' && (i + 1 >= data.size() || data[i + 1] != '\n'))
    {
      data[i] = '\n';
    }
  }
  for (size_t i = 0; wideName && i < textEnd; ++i)
  {
    data[i] = static_cast<unsigned char>(data[i]) >= 0x80 ? '_' : data[i];
  }
  const char* dir = std::getenv("TMPDIR");
  std::string name = std::string(dir && *dir ? dir : "/tmp") + "/illustrate-text-XXXXXX";
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0)
  {
    error = std::string("cannot make a temporary copy without its ") +
      (bom         ? "byte-order mark"
          : crOnly ? "CR line endings"
                   : "name's UTF-8 bytes") +
      " (" + std::strerror(errno) + ")";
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
  if ((ext == "stl" || ext == "obj") && !NormaliseText(path, ext, size, copy.Path, error))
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
    // Our own reader: it checks the whole file (VTK 9.1's crashes on a truncated or
    // inconsistent one), reads byte-order marks and CR line ends, and is fast.
    vtkNew<vtkIllustrationPLYReader> r;
    r->SetFileName(file.c_str());
    vtkNew<MessageCatcher> catcher;
    r->AddObserver(vtkCommand::ErrorEvent, catcher);
    r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
    r->Update();
    if (*r->GetLastError())
    {
      error = r->GetLastError();
      return false;
    }
    return AddObject(scene, r->GetOutput(), BaseName(path), triangles, error);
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
