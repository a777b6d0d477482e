// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIllustrationGLTFReader.h"

#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkKeyframeTrack.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <sys/stat.h>
#include <vector>

vtkStandardNewMacro(vtkIllustrationGLTFReader);

namespace
{
using Matrix = std::array<double, 16>; // row-major 4x4

constexpr size_t MaxCount = size_t(1) << 28; // elements of one accessor
constexpr int MaxTargets = 64;

Matrix Identity()
{
  Matrix m{};
  m[0] = m[5] = m[10] = m[15] = 1.0;
  return m;
}

Matrix Multiply(const Matrix& a, const Matrix& b)
{
  Matrix c{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double s = 0;
      for (int k = 0; k < 4; ++k)
      {
        s += a[4 * i + k] * b[4 * k + j];
      }
      c[4 * i + j] = s;
    }
  }
  return c;
}

// T * R * S of glTF (rotation x, y, z, w).
Matrix Compose(const double t[3], const double q[4], const double s[3])
{
  double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  n = n > 0 ? n : 1.0;
  const double x = q[0] / n, y = q[1] / n, z = q[2] / n, w = q[3] / n;
  const double r[9] = { 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 2 * (x * z - y * w),
    2 * (y * z + x * w), 1 - 2 * (x * x + y * y) };
  Matrix m = Identity();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m[4 * i + j] = r[3 * i + j] * s[j];
    }
    m[4 * i + 3] = t[i];
  }
  return m;
}

bool Invert(const Matrix& m, Matrix& inverse)
{
  vtkNew<vtkMatrix4x4> a;
  a->DeepCopy(m.data());
  if (a->Determinant() == 0.0)
  {
    return false;
  }
  a->Invert();
  std::copy(&a->GetData()[0], &a->GetData()[0] + 16, inverse.begin());
  return true;
}

bool Finite(const double* v, size_t n)
{
  for (size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(v[i]))
    {
      return false;
    }
  }
  return true;
}

std::string Stem(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

std::string Folder(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// ---- Reading with tinygltf, confined to the file's folder.
struct Confinement
{
  std::string Folder; // real path of the file's folder, with a trailing '/'
  std::string Error;
};

bool Inside(const std::string& path, Confinement* c)
{
  char* real = realpath(path.c_str(), nullptr);
  if (!real)
  {
    return false;
  }
  const std::string r = real;
  std::free(real);
  return r.compare(0, c->Folder.size(), c->Folder) == 0;
}

bool ConfinedExists(const std::string& path, void* user)
{
  auto* c = static_cast<Confinement*>(user);
  struct stat st;
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
  {
    return false;
  }
  if (!Inside(path, c))
  {
    c->Error = "refers to a file outside its folder";
    return false;
  }
  return true;
}

std::string ConfinedExpand(const std::string& path, void*)
{
  return path; // no ~ or $VAR expansion
}

bool ConfinedRead(
  std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user)
{
  auto* c = static_cast<Confinement*>(user);
  // Images are not decoded: their files are not read either (one byte stands for them).
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  for (const char* ext :
    { ".png", ".jpg", ".jpeg", ".ktx", ".ktx2", ".webp", ".basis", ".dds", ".gif", ".bmp", ".tga" })
  {
    const size_t n = std::strlen(ext);
    if (lower.size() > n && lower.compare(lower.size() - n, n, ext) == 0)
    {
      out->assign(1, 0);
      return true;
    }
  }
  struct stat st;
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || !Inside(path, c))
  {
    c->Error = "refers to a file outside its folder or not a regular file";
    if (err)
    {
      *err = c->Error;
    }
    return false;
  }
  if (st.st_size > (static_cast<off_t>(1) << 31))
  {
    c->Error = "a buffer or the file is larger than 2 GiB";
    return false;
  }
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
  {
    c->Error = "cannot open a file it refers to";
    return false;
  }
  out->resize(static_cast<size_t>(st.st_size));
  const size_t got = out->empty() ? 0 : std::fread(out->data(), 1, out->size(), f);
  std::fclose(f);
  if (got != out->size())
  {
    c->Error = "cannot read a file it refers to";
    return false;
  }
  return true;
}

// What tinygltf would read wrongly in a JSON text, found in one pass; empty when none:
// - nesting deeper than 256 levels (tinygltf's parser recurses: the stack would overflow);
// - a NUL character written \u0000 in a string (tinygltf keeps it, and a URI would then
//   open the file named by the part before it);
// - a top-level "extensionsRequired" or "extensionsUsed" that is not an array (tinygltf
//   ignores it, so a required extension would be skipped silently).
std::string JsonProblem(const char* text, size_t size)
{
  int depth = 0;
  bool inString = false;
  size_t stringStart = 0;
  std::string lastKey; // the last string closed at depth 1 (a top-level key or value)
  for (size_t i = 0; i < size; ++i)
  {
    const char c = text[i];
    if (inString)
    {
      if (c == '\\')
      {
        if (i + 5 < size && text[i + 1] == 'u' && std::memcmp(text + i + 2, "0000", 4) == 0)
        {
          return "a string of the file's JSON holds a NUL character (\\u0000)";
        }
        ++i;
      }
      else if (c == '"')
      {
        inString = false;
        if (depth == 1)
        {
          lastKey.assign(text + stringStart, i - stringStart);
        }
      }
    }
    else if (c == '"')
    {
      inString = true;
      stringStart = i + 1;
    }
    else if (c == ':' && depth == 1 &&
      (lastKey == "extensionsRequired" || lastKey == "extensionsUsed"))
    {
      size_t j = i + 1;
      while (j < size && std::isspace(static_cast<unsigned char>(text[j])))
      {
        ++j;
      }
      if (j >= size || text[j] != '[')
      {
        return "the file's " + lastKey + " is not an array";
      }
    }
    else if (c == '{' || c == '[')
    {
      if (++depth > 256)
      {
        return "the file's JSON nests deeper than 256 levels";
      }
    }
    else if (c == '}' || c == ']')
    {
      --depth;
    }
  }
  return std::string();
}

// A GLB's framing, checked before tinygltf reads it (tinygltf 2.7 lets a BIN chunk claim
// bytes past the end of the file): the header's length is the file's, the JSON chunk and
// an optional BIN chunk lie inside it. Empty when it is sound, else why not.
std::string CheckGlb(const std::string& path, long long fileSize)
{
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
  {
    return "cannot open the file";
  }
  unsigned char head[20];
  const size_t got = std::fread(head, 1, 20, f);
  auto u32 = [](const unsigned char* b)
  {
    return static_cast<uint64_t>(b[0]) | (static_cast<uint64_t>(b[1]) << 8) |
      (static_cast<uint64_t>(b[2]) << 16) | (static_cast<uint64_t>(b[3]) << 24);
  };
  std::string why;
  if (got < 20 || std::memcmp(head, "glTF", 4) != 0 || u32(head + 4) != 2)
  {
    why = "not a glTF 2.0 binary file (bad header)";
  }
  else if (static_cast<long long>(u32(head + 8)) != fileSize)
  {
    why = "the file is truncated or has trailing bytes (its header gives " +
      std::to_string(u32(head + 8)) + " bytes)";
  }
  else if (std::memcmp(head + 16, "JSON", 4) != 0 ||
    20 + static_cast<long long>(u32(head + 12)) > fileSize)
  {
    why = "the JSON chunk is missing or runs past the end of the file";
  }
  else
  {
    const long long bin = 20 + static_cast<long long>(u32(head + 12));
    unsigned char chunk[8];
    if (bin < fileSize &&
      (bin + 8 > fileSize || std::fseek(f, static_cast<long>(bin), SEEK_SET) != 0 ||
        std::fread(chunk, 1, 8, f) != 8 || bin + 8 + static_cast<long long>(u32(chunk)) > fileSize))
    {
      why = "the binary chunk runs past the end of the file";
    }
  }
  std::fclose(f);
  return why;
}

// What is wrong with the JSON of a .gltf file or of a GLB's first chunk (framing
// checked) for tinygltf (JsonProblem); empty when nothing is.
std::string CheckJson(const std::string& path, bool binary)
{
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
  {
    return std::string(); // tinygltf reports it
  }
  std::string text;
  if (binary)
  {
    unsigned char head[20];
    if (std::fread(head, 1, 20, f) == 20)
    {
      const uint32_t length = static_cast<uint32_t>(head[12]) |
        (static_cast<uint32_t>(head[13]) << 8) | (static_cast<uint32_t>(head[14]) << 16) |
        (static_cast<uint32_t>(head[15]) << 24);
      text.resize(std::min<uint32_t>(length, 1u << 30));
      text.resize(text.empty() ? 0 : std::fread(&text[0], 1, text.size(), f));
    }
  }
  else
  {
    char buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0)
    {
      text.append(buf, n);
    }
  }
  std::fclose(f);
  return JsonProblem(text.data(), text.size());
}

bool NoWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*)
{
  return false;
}

bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
  const unsigned char*, int, void*)
{
  return true; // images are not decoded
}

// An accessor's elements as doubles (normalized integers mapped as glTF defines), with
// every offset checked against its buffer view and buffer.
bool ReadAccessor(const tinygltf::Model& model, int index, std::vector<double>& out,
  int& components, std::string& why, bool integers = false)
{
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
  {
    why = "an accessor index is out of range";
    return false;
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  // At most 2^25 numbers (256 MiB as doubles) per accessor: an accessor without a buffer
  // view (zeros) or a sparse one could otherwise claim any amount of memory.
  if (components <= 0 || size <= 0 || a.count > MaxCount ||
    a.count * static_cast<size_t>(components) > (size_t(1) << 25))
  {
    why = "accessor " + std::to_string(index) + " has an unknown type or too many elements";
    return false;
  }
  if (integers && a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
  {
    why = "accessor " + std::to_string(index) + " holds floats where integers are required";
    return false;
  }
  if (components > 4 && size != 4)
  {
    why = "accessor " + std::to_string(index) + ": matrices must be floats";
    return false;
  }
  const size_t nc = static_cast<size_t>(components);
  out.assign(a.count * nc, 0.0);
  auto component = [&](const unsigned char* p, int type) -> double
  {
    switch (type)
    {
      case TINYGLTF_COMPONENT_TYPE_BYTE:
      {
        const int8_t v = static_cast<int8_t>(*p);
        return a.normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return a.normalized ? *p / 255.0 : *p;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
      {
        int16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_INT:
      {
        int32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      default:
      {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
    }
  };
  // The bytes of a buffer view from `offset` on, for `count` elements `stride` apart.
  auto view = [&](int v, size_t offset, size_t count, size_t stride, size_t element,
                const unsigned char*& data) -> bool
  {
    if (v < 0 || v >= static_cast<int>(model.bufferViews.size()))
    {
      why = "accessor " + std::to_string(index) + " refers to a buffer view that does not exist";
      return false;
    }
    const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(v)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
    {
      why = "buffer view " + std::to_string(v) + " refers to a buffer that does not exist";
      return false;
    }
    const std::vector<unsigned char>& b = model.buffers[static_cast<size_t>(bv.buffer)].data;
    if (bv.byteOffset > b.size() || bv.byteLength > b.size() - bv.byteOffset)
    {
      why = "buffer view " + std::to_string(v) + " lies outside its buffer";
      return false;
    }
    if (count > 0 &&
      (offset > bv.byteLength || element > bv.byteLength - offset ||
        (count - 1) > (bv.byteLength - offset - element) / std::max<size_t>(stride, 1)))
    {
      why = "accessor " + std::to_string(index) + " reads past the end of its buffer view";
      return false;
    }
    data = b.data() + bv.byteOffset + offset;
    return true;
  };
  const size_t element = nc * static_cast<size_t>(size);
  if (a.bufferView >= 0)
  {
    const size_t stride = model.bufferViews.size() > static_cast<size_t>(a.bufferView) &&
        model.bufferViews[static_cast<size_t>(a.bufferView)].byteStride
      ? model.bufferViews[static_cast<size_t>(a.bufferView)].byteStride
      : element;
    const unsigned char* data = nullptr;
    if (!view(a.bufferView, a.byteOffset, a.count, stride, element, data))
    {
      return false;
    }
    for (size_t i = 0; i < a.count; ++i)
    {
      for (size_t k = 0; k < nc; ++k)
      {
        out[i * nc + k] =
          component(data + i * stride + k * static_cast<size_t>(size), a.componentType);
      }
    }
  }
  if (a.sparse.isSparse)
  {
    const size_t n = static_cast<size_t>(std::max(0, a.sparse.count));
    const int isize =
      tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.sparse.indices.componentType));
    if (n > a.count || isize <= 0 || a.sparse.indices.byteOffset < 0 ||
      a.sparse.values.byteOffset < 0)
    {
      why = "accessor " + std::to_string(index) + " has invalid sparse values";
      return false;
    }
    const unsigned char *ids = nullptr, *values = nullptr;
    if (!view(a.sparse.indices.bufferView, static_cast<size_t>(a.sparse.indices.byteOffset), n,
          static_cast<size_t>(isize), static_cast<size_t>(isize), ids) ||
      !view(a.sparse.values.bufferView, static_cast<size_t>(a.sparse.values.byteOffset), n, element,
        element, values))
    {
      return false;
    }
    for (size_t i = 0; i < n; ++i)
    {
      const double at =
        component(ids + i * static_cast<size_t>(isize), a.sparse.indices.componentType);
      if (!(at >= 0 && at < static_cast<double>(a.count)))
      {
        why = "accessor " + std::to_string(index) + " has a sparse index out of range";
        return false;
      }
      for (size_t k = 0; k < nc; ++k)
      {
        out[static_cast<size_t>(at) * nc + k] =
          component(values + i * element + k * static_cast<size_t>(size), a.componentType);
      }
    }
  }
  return true;
}

enum Path
{
  TRANSLATION,
  ROTATION,
  SCALE,
  WEIGHTS
};

struct Node
{
  std::string Name; // the object or group name, "STEM/..."
  int Parent = -1;
  std::vector<int> Children;
  bool HasMatrix = false;
  Matrix Local = Identity();
  double T[3] = { 0, 0, 0 }, R[4] = { 0, 0, 0, 1 }, S[3] = { 1, 1, 1 };
  int Mesh = -1, Skin = -1, Camera = -1, Light = -1;
  std::vector<double> Weights;
  bool InScene = false;
};

struct Mesh
{
  std::vector<double> Positions; // 3 per vertex, every primitive appended
  std::vector<vtkIdType> Triangles;
  std::vector<std::vector<double>> Targets; // POSITION displacements, 3 per vertex
  std::vector<std::vector<std::pair<int, double>>> Influences; // per vertex (joint, weight)
  std::vector<double> Weights;                                 // default morph weights
  int Material = -1;
};

struct Skin
{
  std::vector<int> Joints;
  std::vector<Matrix> InverseBind;
};

struct Channel
{
  int Animation;
  int Node;
  Path Target;
  vtkSmartPointer<vtkKeyframeTrack> Track;
};

struct Object
{
  int Node;
  std::string Name;
  vtkSmartPointer<vtkPolyData> Data;
  std::vector<double> State; // the deformation the data was computed for
  bool Built = false;
};
}

struct vtkIllustrationGLTFReader::Internals
{
  // What was loaded: the file (name, size, modification time).
  std::string LoadedName;
  long long LoadedSize = -1;
  long long LoadedTime = -1;
  bool Loaded = false;

  std::vector<Node> Nodes;
  std::vector<Mesh> Meshes;
  std::vector<Skin> Skins;
  std::vector<Channel> Channels;
  std::vector<std::string> AnimationNames;
  std::vector<tinygltf::Camera> Cameras;
  std::vector<int> CameraNodes, LightNodes;
  std::vector<tinygltf::Light> Lights;
  std::vector<std::array<double, 3>> MaterialColors;
  std::vector<bool> HasMaterialColor;
  std::vector<Object> Objects;
  std::vector<int> Order;    // the scene's nodes, depth first
  std::vector<bool> Playing; // per animation

  void Clear() { *this = Internals(); }

  void SelectAnimations(int active)
  {
    const size_t n = this->AnimationNames.size();
    this->Playing.assign(n, false);
    if (active >= 0)
    {
      if (static_cast<size_t>(active) < n)
      {
        this->Playing[static_cast<size_t>(active)] = true;
      }
      return;
    }
    if (active == -2)
    {
      return;
    }
    std::set<std::pair<int, int>> driven;
    for (size_t a = 0; a < n; ++a)
    {
      std::set<std::pair<int, int>> mine;
      bool clash = false;
      for (const Channel& c : this->Channels)
      {
        if (c.Animation == static_cast<int>(a))
        {
          mine.insert({ c.Node, c.Target });
          clash |= driven.count({ c.Node, c.Target }) > 0;
        }
      }
      if (!clash)
      {
        this->Playing[a] = true;
        driven.insert(mine.begin(), mine.end());
      }
    }
  }

  // Every node's local matrix at `time`.
  std::vector<Matrix> LocalMatrices(double time) const
  {
    std::vector<Matrix> local(this->Nodes.size());
    std::vector<std::array<double, 10>> trs(this->Nodes.size());
    for (size_t i = 0; i < this->Nodes.size(); ++i)
    {
      const Node& n = this->Nodes[i];
      std::copy(n.T, n.T + 3, trs[i].begin());
      std::copy(n.R, n.R + 4, trs[i].begin() + 3);
      std::copy(n.S, n.S + 3, trs[i].begin() + 7);
    }
    std::vector<bool> animated(this->Nodes.size(), false);
    for (const Channel& c : this->Channels)
    {
      if (!this->Playing[static_cast<size_t>(c.Animation)] || c.Target == WEIGHTS)
      {
        continue;
      }
      const int offset = c.Target == TRANSLATION ? 0 : (c.Target == ROTATION ? 3 : 7);
      c.Track->Evaluate(time, trs[static_cast<size_t>(c.Node)].data() + offset);
      animated[static_cast<size_t>(c.Node)] = true;
    }
    for (size_t i = 0; i < this->Nodes.size(); ++i)
    {
      local[i] = this->Nodes[i].HasMatrix && !animated[i]
        ? this->Nodes[i].Local
        : Compose(trs[i].data(), trs[i].data() + 3, trs[i].data() + 7);
    }
    return local;
  }

  std::vector<Matrix> WorldMatrices(const std::vector<Matrix>& local) const
  {
    std::vector<Matrix> world(this->Nodes.size());
    std::vector<char> done(this->Nodes.size(), 0);
    for (size_t i = 0; i < this->Nodes.size(); ++i)
    {
      // The chain up to a root or a node already done (the graph has no cycles).
      std::vector<int> chain;
      for (int k = static_cast<int>(i); k >= 0 && !done[static_cast<size_t>(k)];
           k = this->Nodes[static_cast<size_t>(k)].Parent)
      {
        chain.push_back(k);
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      {
        const size_t k = static_cast<size_t>(*it);
        const int p = this->Nodes[k].Parent;
        world[k] = p < 0 ? local[k] : Multiply(world[static_cast<size_t>(p)], local[k]);
        done[k] = 1;
      }
    }
    return world;
  }

  // The morph weights of a node at `time`.
  std::vector<double> MorphWeights(int node, double time) const
  {
    const Node& n = this->Nodes[static_cast<size_t>(node)];
    const Mesh& m = this->Meshes[static_cast<size_t>(n.Mesh)];
    std::vector<double> w(m.Targets.size(), 0.0);
    const std::vector<double>& given = !n.Weights.empty() ? n.Weights : m.Weights;
    for (size_t k = 0; k < w.size() && k < given.size(); ++k)
    {
      w[k] = given[k];
    }
    for (const Channel& c : this->Channels)
    {
      if (c.Node == node && c.Target == WEIGHTS && this->Playing[static_cast<size_t>(c.Animation)])
      {
        std::vector<double> v(static_cast<size_t>(c.Track->GetNumberOfComponents()));
        c.Track->Evaluate(time, v.data());
        for (size_t k = 0; k < w.size() && k < v.size(); ++k)
        {
          w[k] = v[k];
        }
      }
    }
    return w;
  }

  // What an object's points depend on at `time`: morph weights, joint matrices (in the
  // mesh node's coordinates) and, baked, the node's world matrix.
  std::vector<double> State(
    const Object& o, double time, bool bake, const std::vector<Matrix>& world) const
  {
    const Node& n = this->Nodes[static_cast<size_t>(o.Node)];
    std::vector<double> state = this->MorphWeights(o.Node, time);
    if (n.Skin >= 0)
    {
      Matrix inverse = Identity();
      Invert(world[static_cast<size_t>(o.Node)], inverse);
      const Skin& s = this->Skins[static_cast<size_t>(n.Skin)];
      for (size_t j = 0; j < s.Joints.size(); ++j)
      {
        const Matrix m =
          Multiply(inverse, Multiply(world[static_cast<size_t>(s.Joints[j])], s.InverseBind[j]));
        state.insert(state.end(), m.begin(), m.end());
      }
    }
    if (bake)
    {
      const Matrix& m = world[static_cast<size_t>(o.Node)];
      state.insert(state.end(), m.begin(), m.end());
    }
    return state;
  }

  // Points of an object for a state.
  void Build(Object& o, const std::vector<double>& state, bool bake) const
  {
    const Node& n = this->Nodes[static_cast<size_t>(o.Node)];
    const Mesh& m = this->Meshes[static_cast<size_t>(n.Mesh)];
    const size_t nv = m.Positions.size() / 3;
    const size_t nt = m.Targets.size();
    std::vector<double> p = m.Positions;
    for (size_t k = 0; k < nt; ++k)
    {
      const double w = state[k];
      if (w != 0.0)
      {
        for (size_t i = 0; i < 3 * nv; ++i)
        {
          p[i] += w * m.Targets[k][i];
        }
      }
    }
    size_t at = nt;
    if (n.Skin >= 0)
    {
      const double* joints = state.data() + at;
      const size_t nj = this->Skins[static_cast<size_t>(n.Skin)].Joints.size();
      for (size_t i = 0; i < nv; ++i)
      {
        double sum[3] = { 0, 0, 0 }, total = 0;
        for (const auto& jw : m.Influences[i])
        {
          if (jw.second == 0.0 || static_cast<size_t>(jw.first) >= nj)
          {
            continue;
          }
          const double* j = joints + 16 * static_cast<size_t>(jw.first);
          for (int r = 0; r < 3; ++r)
          {
            sum[r] += jw.second *
              (j[4 * r] * p[3 * i] + j[4 * r + 1] * p[3 * i + 1] + j[4 * r + 2] * p[3 * i + 2] +
                j[4 * r + 3]);
          }
          total += jw.second;
        }
        if (total > 0.0) // weights that do not sum to 1 (truncated influences): normalized
        {
          for (int r = 0; r < 3; ++r)
          {
            p[3 * i + static_cast<size_t>(r)] = sum[r] / total;
          }
        }
      }
      at += 16 * nj;
    }
    if (bake)
    {
      const double* w = state.data() + at;
      for (size_t i = 0; i < nv; ++i)
      {
        double x[3];
        for (int r = 0; r < 3; ++r)
        {
          x[r] = w[4 * r] * p[3 * i] + w[4 * r + 1] * p[3 * i + 1] + w[4 * r + 2] * p[3 * i + 2] +
            w[4 * r + 3];
        }
        std::copy(x, x + 3, p.begin() + 3 * static_cast<long>(i));
      }
    }
    if (!o.Data)
    {
      o.Data = vtkSmartPointer<vtkPolyData>::New();
      vtkNew<vtkCellArray> polys;
      const vtkIdType ntri = static_cast<vtkIdType>(m.Triangles.size() / 3);
      polys->AllocateExact(ntri, 3 * ntri);
      for (vtkIdType t = 0; t < ntri; ++t)
      {
        polys->InsertNextCell(3, m.Triangles.data() + 3 * t);
      }
      o.Data->SetPolys(polys);
      vtkNew<vtkPoints> points;
      points->SetDataTypeToFloat();
      o.Data->SetPoints(points);
    }
    vtkPoints* points = o.Data->GetPoints();
    points->SetNumberOfPoints(static_cast<vtkIdType>(nv));
    auto* f = vtkFloatArray::SafeDownCast(points->GetData());
    for (size_t i = 0; i < 3 * nv; ++i)
    {
      f->SetValue(static_cast<vtkIdType>(i), static_cast<float>(p[i]));
    }
    points->Modified();
    o.Data->Modified();
    o.State = state;
    o.Built = true;
  }
};

//------------------------------------------------------------------------------
vtkIllustrationGLTFReader::vtkIllustrationGLTFReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkIllustrationGLTFReader::~vtkIllustrationGLTFReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkIllustrationGLTFReader::SetTime(double time)
{
  if (time == this->Time || !std::isfinite(time))
  {
    return;
  }
  this->Time = time;
  Internals& impl = *this->Impl;
  if (!impl.Loaded || impl.Objects.empty())
  {
    this->Modified();
    return;
  }
  const std::vector<Matrix> world = impl.WorldMatrices(impl.LocalMatrices(time));
  for (const Object& o : impl.Objects)
  {
    if (!o.Built || impl.State(o, time, this->BakeTransforms, world) != o.State)
    {
      this->Modified();
      return;
    }
  }
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::Load()
{
  Internals& impl = *this->Impl;
  this->LastError.clear();
  const std::string name = this->FileName ? this->FileName : "";
  struct stat st;
  if (name.empty())
  {
    this->LastError = "no file name";
    impl.Clear();
    return 0;
  }
  if (stat(name.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
  {
    this->LastError = "cannot open the file";
    impl.Clear();
    return 0;
  }
  if (impl.Loaded && impl.LoadedName == name && impl.LoadedSize == st.st_size &&
    impl.LoadedTime == static_cast<long long>(st.st_mtime))
  {
    impl.SelectAnimations(this->ActiveAnimation);
    return 1;
  }
  impl.Clear();
  this->LastWarning.clear();
  auto fail = [&](const std::string& why)
  {
    this->LastError = why;
    impl.Clear();
    return 0;
  };
  if (st.st_size == 0)
  {
    return fail("the file is empty");
  }
  // tinygltf reads the file and its external buffers through these, confined to the
  // file's folder.
  Confinement confinement;
  {
    char* real = realpath(Folder(name).c_str(), nullptr);
    if (!real)
    {
      return fail("cannot open the file");
    }
    confinement.Folder = std::string(real) + "/";
    std::free(real);
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(SkipImage, nullptr);
  tinygltf::FsCallbacks fs{ ConfinedExists, ConfinedExpand, ConfinedRead, NoWrite, &confinement };
  loader.SetFsCallbacks(fs);
  tinygltf::Model model;
  std::string err, warn;
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  bool binary = lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".glb") == 0;
  if (FILE* f = std::fopen(name.c_str(), "rb"))
  {
    char magic[4] = { 0, 0, 0, 0 };
    binary = std::fread(magic, 1, 4, f) == 4 && std::memcmp(magic, "glTF", 4) == 0;
    std::fclose(f);
  }
  if (binary)
  {
    const std::string why = CheckGlb(name, static_cast<long long>(st.st_size));
    if (!why.empty())
    {
      return fail(why);
    }
  }
  const std::string jsonProblem = CheckJson(name, binary);
  if (!jsonProblem.empty())
  {
    return fail(jsonProblem);
  }
  bool ok = false;
  try // tinygltf 2.7 throws on some malformed files (a zero-length buffer)
  {
    ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, name)
                : loader.LoadASCIIFromFile(&model, &err, &warn, name);
  }
  catch (const std::exception& e)
  {
    ok = false;
    err = std::string("malformed file (") + e.what() + ")";
  }
  if (!ok)
  {
    std::string why = !confinement.Error.empty() ? confinement.Error : err;
    why.erase(std::remove(why.begin(), why.end(), '\r'), why.end());
    const size_t nl = why.find('\n');
    why = why.substr(0, std::min<size_t>(nl, 300));
    return fail("cannot read the file" + (why.empty() ? std::string() : ": " + why));
  }
  for (const std::string& e : model.extensionsRequired)
  {
    if (e != "KHR_lights_punctual" && e != "KHR_mesh_quantization" && e != "KHR_materials_unlit" &&
      e != "KHR_texture_transform")
    {
      return fail(
        "the file requires the extension " + e.substr(0, 100) + ", which is not supported");
    }
  }
  // An extension (not required) that places more of the scene than the file's core says:
  // what the drawing lacks is said, when a node uses it.
  for (size_t i = 0; i < model.nodes.size() && this->LastWarning.empty(); ++i)
  {
    if (model.nodes[i].extensions.count("EXT_mesh_gpu_instancing"))
    {
      this->LastWarning = "node " + std::to_string(i) +
        " uses EXT_mesh_gpu_instancing, which is not read: each instanced mesh is drawn "
        "once, at its node";
    }
  }
  const std::string stem = Stem(name);
  const size_t nn = model.nodes.size();
  impl.Nodes.resize(nn);
  // Nodes: transforms, references, the tree (each node one parent, no cycles).
  for (size_t i = 0; i < nn; ++i)
  {
    const tinygltf::Node& g = model.nodes[i];
    Node& n = impl.Nodes[i];
    if (g.matrix.size() == 16)
    {
      Matrix m;
      for (int r = 0; r < 4; ++r)
      {
        for (int c = 0; c < 4; ++c)
        {
          m[4 * r + c] = g.matrix[4 * c + r]; // glTF is column-major
        }
      }
      if (!Finite(m.data(), 16))
      {
        return fail("node " + std::to_string(i) + " has a non-finite matrix");
      }
      n.HasMatrix = true;
      n.Local = m;
    }
    for (size_t k = 0; k < 3 && g.translation.size() == 3; ++k)
    {
      n.T[k] = g.translation[k];
    }
    for (size_t k = 0; k < 4 && g.rotation.size() == 4; ++k)
    {
      n.R[k] = g.rotation[k];
    }
    for (size_t k = 0; k < 3 && g.scale.size() == 3; ++k)
    {
      n.S[k] = g.scale[k];
    }
    if (!Finite(n.T, 3) || !Finite(n.R, 4) || !Finite(n.S, 3))
    {
      return fail("node " + std::to_string(i) + " has a non-finite transform");
    }
    if (!n.HasMatrix)
    {
      n.Local = Compose(n.T, n.R, n.S);
    }
    auto check = [&](int ref, size_t count, const char* what) -> bool
    {
      if (ref >= static_cast<int>(count) || ref < -1)
      {
        this->LastError =
          "node " + std::to_string(i) + " refers to a " + what + " that does not exist";
        return false;
      }
      return true;
    };
    if (!check(g.mesh, model.meshes.size(), "mesh") || !check(g.skin, model.skins.size(), "skin") ||
      !check(g.camera, model.cameras.size(), "camera"))
    {
      return fail(this->LastError);
    }
    n.Mesh = g.mesh;
    n.Skin = g.mesh >= 0 ? g.skin : -1;
    n.Camera = g.camera;
    n.Weights = g.weights;
    auto light = g.extensions.find("KHR_lights_punctual");
    if (light != g.extensions.end() && light->second.IsObject() && light->second.Has("light"))
    {
      const tinygltf::Value& index = light->second.Get("light");
      const int l = index.IsInt() ? index.GetNumberAsInt() : -2;
      if (!check(l, model.lights.size(), "light") || l < 0)
      {
        return fail(this->LastError);
      }
      n.Light = l;
    }
    for (int c : g.children)
    {
      if (c < 0 || c >= static_cast<int>(nn) || c == static_cast<int>(i) ||
        impl.Nodes[static_cast<size_t>(c)].Parent >= 0)
      {
        return fail("node " + std::to_string(i) +
          " has a child that does not exist, is itself or has another parent");
      }
      impl.Nodes[static_cast<size_t>(c)].Parent = static_cast<int>(i);
      n.Children.push_back(c);
    }
  }
  {
    // A cycle has no root: walk up from each node until a root or a node known to reach
    // one (each node is walked once: linear in the nodes).
    std::vector<char> state(nn, 0); // 0 unknown, 1 on the current walk, 2 reaches a root
    std::vector<int> walk;
    for (size_t i = 0; i < nn; ++i)
    {
      walk.clear();
      int k = static_cast<int>(i);
      while (k >= 0 && state[static_cast<size_t>(k)] == 0)
      {
        state[static_cast<size_t>(k)] = 1;
        walk.push_back(k);
        k = impl.Nodes[static_cast<size_t>(k)].Parent;
      }
      if (k >= 0 && state[static_cast<size_t>(k)] == 1)
      {
        return fail("the node graph has a cycle");
      }
      for (int w : walk)
      {
        state[static_cast<size_t>(w)] = 2;
      }
    }
  }
  // The scene's roots, then its nodes depth-first.
  std::vector<int> roots;
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (sceneIndex < static_cast<int>(model.scenes.size()))
  {
    for (int r : model.scenes[static_cast<size_t>(sceneIndex)].nodes)
    {
      if (r < 0 || r >= static_cast<int>(nn) || impl.Nodes[static_cast<size_t>(r)].Parent >= 0)
      {
        return fail("the scene lists a node that does not exist or is not a root");
      }
      roots.push_back(r);
    }
  }
  else
  {
    for (size_t i = 0; i < nn; ++i)
    {
      if (impl.Nodes[i].Parent < 0)
      {
        roots.push_back(static_cast<int>(i));
      }
    }
  }
  std::vector<int> order;
  {
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty())
    {
      const int k = stack.back();
      stack.pop_back();
      if (impl.Nodes[static_cast<size_t>(k)].InScene)
      {
        return fail("the scene lists node " + std::to_string(k) + " twice");
      }
      impl.Nodes[static_cast<size_t>(k)].InScene = true;
      order.push_back(k);
      const auto& ch = impl.Nodes[static_cast<size_t>(k)].Children;
      stack.insert(stack.end(), ch.rbegin(), ch.rend());
    }
  }
  impl.Order = order;
  // Names: node, mesh, or node_I; unique within the file.
  {
    std::set<std::string> taken;
    std::map<std::string, int> next;
    for (size_t i = 0; i < nn; ++i)
    {
      const tinygltf::Node& g = model.nodes[i];
      std::string base = g.name;
      if (base.empty() && g.mesh >= 0)
      {
        base = model.meshes[static_cast<size_t>(g.mesh)].name;
      }
      if (base.empty())
      {
        base = "node_" + std::to_string(i);
      }
      base = stem + "/" + base.substr(0, 200);
      std::string unique = base;
      int& k = next[base]; // the next suffix to try: linear, however many share a name
      while (taken.count(unique))
      {
        k = std::max(k, 2);
        unique = base + "#" + std::to_string(k++);
      }
      taken.insert(unique);
      impl.Nodes[i].Name = unique;
    }
  }
  // Meshes: triangles of every triangle primitive, morph targets, skin influences.
  impl.Meshes.resize(model.meshes.size());
  size_t budget = 0;
  std::vector<double> data;
  int nc = 0;
  std::string why;
  for (size_t mi = 0; mi < model.meshes.size(); ++mi)
  {
    const tinygltf::Mesh& gm = model.meshes[mi];
    Mesh& m = impl.Meshes[mi];
    m.Weights = gm.weights;
    size_t targets = 0;
    for (const auto& p : gm.primitives)
    {
      targets = std::max(targets, p.targets.size());
    }
    if (targets > static_cast<size_t>(MaxTargets))
    {
      return fail("mesh " + std::to_string(mi) + " has more than 64 morph targets");
    }
    {
      // The mesh's vertices and targets together: at most 2^26 numbers (512 MiB).
      size_t vertices = 0;
      for (const auto& p : gm.primitives)
      {
        auto pos = p.attributes.find("POSITION");
        if (pos != p.attributes.end() && pos->second >= 0 &&
          pos->second < static_cast<int>(model.accessors.size()))
        {
          vertices += model.accessors[static_cast<size_t>(pos->second)].count;
        }
      }
      if (vertices > MaxCount || 3 * vertices * (targets + 1) > (size_t(1) << 26))
      {
        return fail("mesh " + std::to_string(mi) + " is too large (" + std::to_string(vertices) +
          " vertices, " + std::to_string(targets) + " morph targets)");
      }
      budget += 3 * vertices * (targets + 1);
      if (budget > (size_t(1) << 27))
      {
        return fail("the scene's meshes are too large (over 2^27 coordinates in all)");
      }
    }
    m.Targets.resize(targets);
    for (const tinygltf::Primitive& p : gm.primitives)
    {
      const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
      {
        if (this->LastWarning.empty())
        {
          this->LastWarning = "mesh " + std::to_string(mi) +
            ": a primitive of points or lines is skipped (only triangles are drawn)";
        }
        continue;
      }
      auto pos = p.attributes.find("POSITION");
      if (pos == p.attributes.end())
      {
        continue; // nothing to draw
      }
      if (!ReadAccessor(model, pos->second, data, nc, why) || nc != 3)
      {
        return fail(why.empty() ? "mesh " + std::to_string(mi) + ": POSITION is not VEC3" : why);
      }
      const size_t first = m.Positions.size() / 3;
      const size_t nv = data.size() / 3;
      if (first + nv > MaxCount)
      {
        return fail("mesh " + std::to_string(mi) + " has too many vertices");
      }
      m.Positions.insert(m.Positions.end(), data.begin(), data.end());
      std::vector<double> ids;
      if (p.indices >= 0)
      {
        if (!ReadAccessor(model, p.indices, ids, nc, why, true) || nc != 1)
        {
          return fail(
            why.empty() ? "mesh " + std::to_string(mi) + ": indices are not scalars" : why);
        }
      }
      else
      {
        ids.resize(nv);
        for (size_t i = 0; i < nv; ++i)
        {
          ids[i] = static_cast<double>(i);
        }
      }
      for (double id : ids)
      {
        if (!(id >= 0 && id < static_cast<double>(nv)))
        {
          return fail(
            "mesh " + std::to_string(mi) + ": an index refers to a vertex that does not exist");
        }
      }
      auto add = [&](size_t a, size_t b, size_t c)
      {
        m.Triangles.push_back(static_cast<vtkIdType>(first + static_cast<size_t>(ids[a])));
        m.Triangles.push_back(static_cast<vtkIdType>(first + static_cast<size_t>(ids[b])));
        m.Triangles.push_back(static_cast<vtkIdType>(first + static_cast<size_t>(ids[c])));
      };
      if (mode == TINYGLTF_MODE_TRIANGLES)
      {
        for (size_t t = 0; t + 2 < ids.size(); t += 3)
        {
          add(t, t + 1, t + 2);
        }
      }
      else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
      {
        for (size_t t = 0; t + 2 < ids.size(); ++t)
        {
          t % 2 ? add(t + 1, t, t + 2) : add(t, t + 1, t + 2);
        }
      }
      else
      {
        for (size_t t = 1; t + 1 < ids.size(); ++t)
        {
          add(0, t, t + 1);
        }
      }
      for (size_t k = 0; k < targets; ++k)
      {
        std::vector<double>& d = m.Targets[k];
        d.resize(m.Positions.size(), 0.0);
        if (k < p.targets.size())
        {
          auto tp = p.targets[k].find("POSITION");
          if (tp != p.targets[k].end())
          {
            if (!ReadAccessor(model, tp->second, data, nc, why) || nc != 3 || data.size() != 3 * nv)
            {
              return fail(why.empty() ? "mesh " + std::to_string(mi) +
                    ": a morph target's POSITION does not match the vertices"
                                      : why);
            }
            std::copy(data.begin(), data.end(), d.begin() + static_cast<long>(3 * first));
          }
        }
      }
      m.Influences.resize(m.Positions.size() / 3);
      for (int set = 0;; ++set)
      {
        auto j = p.attributes.find("JOINTS_" + std::to_string(set));
        auto w = p.attributes.find("WEIGHTS_" + std::to_string(set));
        if (j == p.attributes.end() || w == p.attributes.end())
        {
          break;
        }
        std::vector<double> joints, weights;
        int njc = 0, nwc = 0;
        if (!ReadAccessor(model, j->second, joints, njc, why, true) ||
          !ReadAccessor(model, w->second, weights, nwc, why) || njc != 4 || nwc != 4 ||
          joints.size() != 4 * nv || weights.size() != 4 * nv)
        {
          return fail(why.empty()
              ? "mesh " + std::to_string(mi) + ": JOINTS and WEIGHTS do not match the vertices"
              : why);
        }
        for (size_t i = 0; i < nv; ++i)
        {
          for (size_t k = 0; k < 4; ++k)
          {
            if (weights[4 * i + k] != 0.0)
            {
              if (!std::isfinite(weights[4 * i + k]) || joints[4 * i + k] > INT_MAX)
              {
                return fail("mesh " + std::to_string(mi) + " has an invalid joint weight");
              }
              m.Influences[first + i].push_back(
                { static_cast<int>(joints[4 * i + k]), weights[4 * i + k] });
            }
          }
        }
      }
      if (m.Material < 0)
      {
        m.Material = p.material;
      }
    }
    for (const auto& d : m.Targets)
    {
      if (!Finite(d.data(), d.size()))
      {
        return fail("mesh " + std::to_string(mi) + " has a non-finite morph target");
      }
    }
  }
  // Skins.
  impl.Skins.resize(model.skins.size());
  for (size_t si = 0; si < model.skins.size(); ++si)
  {
    const tinygltf::Skin& gs = model.skins[si];
    Skin& s = impl.Skins[si];
    for (int j : gs.joints)
    {
      if (j < 0 || j >= static_cast<int>(nn))
      {
        return fail("skin " + std::to_string(si) + " has a joint that does not exist");
      }
      s.Joints.push_back(j);
    }
    s.InverseBind.assign(s.Joints.size(), Identity());
    if (gs.inverseBindMatrices >= 0)
    {
      if (!ReadAccessor(model, gs.inverseBindMatrices, data, nc, why) || nc != 16 ||
        data.size() < 16 * s.Joints.size() || !Finite(data.data(), data.size()))
      {
        return fail(why.empty() ? "skin " + std::to_string(si) +
              ": inverse bind matrices are not one finite MAT4 per joint"
                                : why);
      }
      for (size_t j = 0; j < s.Joints.size(); ++j)
      {
        for (int r = 0; r < 4; ++r)
        {
          for (int c = 0; c < 4; ++c)
          {
            s.InverseBind[j][4 * static_cast<size_t>(r) + static_cast<size_t>(c)] =
              data[16 * j + 4 * static_cast<size_t>(c) + static_cast<size_t>(r)];
          }
        }
      }
    }
  }
  // Animations: a keyframe track per channel.
  for (size_t ai = 0; ai < model.animations.size(); ++ai)
  {
    const tinygltf::Animation& ga = model.animations[ai];
    impl.AnimationNames.push_back(ga.name.substr(0, 200));
    for (const tinygltf::AnimationChannel& ch : ga.channels)
    {
      const std::string where = "animation " + std::to_string(ai) + ": ";
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(ga.samplers.size()))
      {
        return fail(where + "a channel refers to a sampler that does not exist");
      }
      if (ch.target_node < 0 || ch.target_node >= static_cast<int>(nn))
      {
        continue; // a channel without a node (an extension's target) is ignored
      }
      Path target;
      int components = 3;
      if (ch.target_path == "translation")
      {
        target = TRANSLATION;
      }
      else if (ch.target_path == "rotation")
      {
        target = ROTATION;
        components = 4;
      }
      else if (ch.target_path == "scale")
      {
        target = SCALE;
      }
      else if (ch.target_path == "weights")
      {
        target = WEIGHTS;
        const Node& n = impl.Nodes[static_cast<size_t>(ch.target_node)];
        components = n.Mesh >= 0
          ? static_cast<int>(impl.Meshes[static_cast<size_t>(n.Mesh)].Targets.size())
          : 0;
        if (components == 0)
        {
          continue; // weights of a node without morph targets move nothing
        }
      }
      else
      {
        continue; // an unknown path (e.g. "pointer") is ignored
      }
      if (target != WEIGHTS && impl.Nodes[static_cast<size_t>(ch.target_node)].HasMatrix)
      {
        if (this->LastWarning.empty())
        {
          this->LastWarning = where +
            "a channel animates a node with a matrix; the node's "
            "matrix is replaced by the animated transform";
        }
      }
      const tinygltf::AnimationSampler& gsm = ga.samplers[static_cast<size_t>(ch.sampler)];
      std::vector<double> times, values;
      int ic = 0, oc = 0;
      if (!ReadAccessor(model, gsm.input, times, ic, why) || ic != 1 || times.empty() ||
        !ReadAccessor(model, gsm.output, values, oc, why))
      {
        return fail(why.empty() ? where + "a sampler's input is not a list of times" : where + why);
      }
      for (size_t k = 0; k < times.size(); ++k)
      {
        if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1])))
        {
          return fail(where + "a sampler's times are not finite and increasing");
        }
      }
      const bool cubic = gsm.interpolation == "CUBICSPLINE";
      const int interp = gsm.interpolation == "STEP"
        ? vtkKeyframeTrack::STEP
        : (cubic ? vtkKeyframeTrack::HERMITE : vtkKeyframeTrack::LINEAR);
      if (gsm.interpolation != "STEP" && gsm.interpolation != "LINEAR" && !cubic)
      {
        return fail(where + "unknown interpolation '" + gsm.interpolation.substr(0, 40) + "'");
      }
      const size_t per = static_cast<size_t>(components) * (cubic ? 3 : 1);
      if (values.size() != per * times.size() || !Finite(values.data(), values.size()))
      {
        return fail(where + "a sampler's output does not have one finite value per key");
      }
      (void)oc;
      auto track = vtkSmartPointer<vtkKeyframeTrack>::New();
      if (target == ROTATION)
      {
        track->SetRotation(true);
      }
      else
      {
        track->SetNumberOfComponents(components);
      }
      for (size_t k = 0; k < times.size(); ++k)
      {
        const double* v = values.data() + per * k;
        const double* value = cubic ? v + components : v;
        if (target == ROTATION && value[0] == 0 && value[1] == 0 && value[2] == 0 && value[3] == 0)
        {
          return fail(where + "a rotation key is zero");
        }
        const int key = track->AddKey(times[k], value, interp);
        if (key < 0)
        {
          return fail(where + "a key cannot be used");
        }
        if (cubic)
        {
          track->SetKeyTangents(key, v, v + 2 * components);
        }
      }
      const std::string path = target == TRANSLATION
        ? "translation"
        : (target == ROTATION ? "rotation" : (target == SCALE ? "scale" : "weights"));
      track->SetTarget(
        ("objects." + impl.Nodes[static_cast<size_t>(ch.target_node)].Name + "." + path).c_str());
      impl.Channels.push_back({ static_cast<int>(ai), ch.target_node, target, track });
    }
  }
  // Cameras, lights and materials.
  for (int k : order)
  {
    const Node& n = impl.Nodes[static_cast<size_t>(k)];
    if (n.Camera >= 0)
    {
      const tinygltf::Camera& c = model.cameras[static_cast<size_t>(n.Camera)];
      const bool persp = c.type == "perspective";
      if (persp ? !(c.perspective.yfov > 0 && c.perspective.yfov < vtkMath::Pi())
                : !(c.orthographic.ymag != 0 && std::isfinite(c.orthographic.ymag)))
      {
        return fail("camera " + std::to_string(n.Camera) + " has an invalid field of view");
      }
      impl.Cameras.push_back(c);
      impl.CameraNodes.push_back(k);
    }
    if (n.Light >= 0)
    {
      impl.Lights.push_back(model.lights[static_cast<size_t>(n.Light)]);
      impl.LightNodes.push_back(k);
    }
  }
  for (const tinygltf::Material& mat : model.materials)
  {
    const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
    std::array<double, 3> rgb{ { 1, 1, 1 } };
    for (size_t k = 0; k < 3 && f.size() >= 3; ++k)
    {
      rgb[k] = std::isfinite(f[k]) ? std::min(1.0, std::max(0.0, f[k])) : 1.0;
    }
    impl.MaterialColors.push_back(rgb);
  }
  // The objects: nodes of the scene with a mesh that has triangles.
  for (int k : order)
  {
    const Node& n = impl.Nodes[static_cast<size_t>(k)];
    if (n.Mesh >= 0 && !impl.Meshes[static_cast<size_t>(n.Mesh)].Triangles.empty())
    {
      impl.Objects.push_back({ k, n.Name, nullptr, {}, false });
    }
  }
  if (impl.Objects.empty())
  {
    return fail("the scene has no meshes with polygons");
  }
  impl.Loaded = true;
  impl.LoadedName = name;
  impl.LoadedSize = st.st_size;
  impl.LoadedTime = static_cast<long long>(st.st_mtime);
  impl.SelectAnimations(this->ActiveAnimation);
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!this->Load())
  {
    vtkErrorMacro(<< (this->FileName ? this->FileName : "") << ": " << this->LastError);
    return 0;
  }
  if (!this->LastWarning.empty())
  {
    vtkWarningMacro(<< this->FileName << ": " << this->LastWarning);
  }
  Internals& impl = *this->Impl;
  const std::vector<Matrix> world = impl.WorldMatrices(impl.LocalMatrices(this->Time));
  for (size_t n = 0; n < world.size(); ++n)
  {
    for (double v : world[n])
    {
      if (!std::isfinite(v) || std::fabs(v) > 1e18)
      {
        char when[64];
        std::snprintf(when, sizeof(when), "%g", this->Time);
        this->LastError = "the transforms of node " + std::to_string(n) + " ('" +
          impl.Nodes[n].Name.substr(0, 200) +
          "') and its parents place it beyond +-1e18 (or at "
          "infinity) at time " +
          when + ", too far to draw";
        vtkErrorMacro(<< (this->FileName ? this->FileName : "") << ": " << this->LastError);
        output->Initialize();
        return 0;
      }
    }
  }
  output->SetNumberOfBlocks(static_cast<unsigned int>(impl.Objects.size()));
  for (size_t i = 0; i < impl.Objects.size(); ++i)
  {
    Object& o = impl.Objects[i];
    const std::vector<double> state = impl.State(o, this->Time, this->BakeTransforms, world);
    if (!o.Built || state != o.State)
    {
      impl.Build(o, state, this->BakeTransforms);
    }
    output->SetBlock(static_cast<unsigned int>(i), o.Data);
    output->GetMetaData(static_cast<unsigned int>(i))
      ->Set(vtkCompositeDataSet::NAME(), o.Name.c_str());
    if (i % 16 == 0)
    {
      this->UpdateProgress(static_cast<double>(i) / static_cast<double>(impl.Objects.size()));
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::GetNumberOfAnimations()
{
  return this->Load() ? static_cast<int>(this->Impl->AnimationNames.size()) : 0;
}

const char* vtkIllustrationGLTFReader::GetAnimationName(int i)
{
  return this->Load() && i >= 0 && i < static_cast<int>(this->Impl->AnimationNames.size())
    ? this->Impl->AnimationNames[static_cast<size_t>(i)].c_str()
    : nullptr;
}

int vtkIllustrationGLTFReader::FindAnimation(const char* name)
{
  if (!name || !this->Load())
  {
    return -1;
  }
  const auto& names = this->Impl->AnimationNames;
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

bool vtkIllustrationGLTFReader::GetAnimationPlaying(int i)
{
  return this->Load() && i >= 0 && i < static_cast<int>(this->Impl->Playing.size()) &&
    this->Impl->Playing[static_cast<size_t>(i)];
}

double vtkIllustrationGLTFReader::GetDuration()
{
  double end = 0;
  if (this->Load())
  {
    for (const Channel& c : this->Impl->Channels)
    {
      double range[2];
      if (this->Impl->Playing[static_cast<size_t>(c.Animation)] && c.Track->GetTimeRange(range))
      {
        end = std::max(end, range[1]);
      }
    }
  }
  return end;
}

bool vtkIllustrationGLTFReader::GetHasDeformations()
{
  if (!this->Load())
  {
    return false;
  }
  const Internals& impl = *this->Impl;
  // A skin deforms when a playing channel moves one of its joints or a joint's
  // ancestor; morph targets when their weights play.
  std::set<int> moved;
  for (const Channel& c : impl.Channels)
  {
    if (impl.Playing[static_cast<size_t>(c.Animation)] && c.Target != WEIGHTS)
    {
      moved.insert(c.Node);
    }
  }
  for (const Object& o : impl.Objects)
  {
    const Node& n = impl.Nodes[static_cast<size_t>(o.Node)];
    if (n.Skin >= 0)
    {
      for (int j : impl.Skins[static_cast<size_t>(n.Skin)].Joints)
      {
        for (int k = j; k >= 0; k = impl.Nodes[static_cast<size_t>(k)].Parent)
        {
          if (moved.count(k))
          {
            return true;
          }
        }
      }
    }
    for (const Channel& c : impl.Channels)
    {
      if (c.Node == o.Node && c.Target == WEIGHTS && impl.Playing[static_cast<size_t>(c.Animation)])
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::FillObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy)
{
  if (!hierarchy || !this->Load())
  {
    return 0;
  }
  const Internals& impl = *this->Impl;
  const std::vector<Matrix> local = impl.LocalMatrices(this->Time);
  // Deepest nodes first: each new parent link then finds no ancestors to check for a
  // cycle, so a chain of any depth is linked in linear time.
  for (auto it = impl.Order.rbegin(); it != impl.Order.rend(); ++it)
  {
    const size_t i = static_cast<size_t>(*it);
    const Node& n = impl.Nodes[i];
    hierarchy->SetParent(n.Name.c_str(),
      n.Parent >= 0 ? impl.Nodes[static_cast<size_t>(n.Parent)].Name.c_str() : nullptr);
    if (this->BakeTransforms)
    {
      continue;
    }
    const std::string why = vtkIllustrationObjectHierarchy::CheckTransform(local[i].data());
    if (why.empty())
    {
      hierarchy->SetTransform(n.Name.c_str(), local[i].data());
    }
    else if (this->LastWarning.empty())
    {
      this->LastWarning = "the transform of " + n.Name + " cannot be used (" + why + ")";
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::FillAnimation(vtkIllustrationAnimation* animation)
{
  if (!animation || !this->Load())
  {
    return -1;
  }
  int added = 0;
  const Internals& impl = *this->Impl;
  std::set<int> based;
  for (const Channel& c : impl.Channels)
  {
    if (!impl.Playing[static_cast<size_t>(c.Animation)] || c.Target == WEIGHTS ||
      !impl.Nodes[static_cast<size_t>(c.Node)].InScene || this->BakeTransforms)
    {
      continue;
    }
    const Node& n = impl.Nodes[static_cast<size_t>(c.Node)];
    if (based.insert(c.Node).second)
    {
      animation->SetObjectBase(n.Name.c_str(), n.T, n.R, n.S);
    }
    animation->AddTrack(c.Track);
    ++added;
  }
  animation->AddMeshSource(this);
  return added;
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::GetNumberOfCameras()
{
  return this->Load() ? static_cast<int>(this->Impl->Cameras.size()) : 0;
}

bool vtkIllustrationGLTFReader::GetCamera(int i, vtkCamera* camera)
{
  if (!camera || i < 0 || i >= this->GetNumberOfCameras())
  {
    return false;
  }
  const Internals& impl = *this->Impl;
  const Matrix m = impl.WorldMatrices(
    impl.LocalMatrices(this->Time))[static_cast<size_t>(impl.CameraNodes[static_cast<size_t>(i)])];
  const double p[3] = { m[3], m[7], m[11] };
  double d[3] = { -m[2], -m[6], -m[10] }, up[3] = { m[1], m[5], m[9] };
  if (vtkMath::Normalize(d) == 0.0 || vtkMath::Normalize(up) == 0.0)
  {
    return false;
  }
  const tinygltf::Camera& c = impl.Cameras[static_cast<size_t>(i)];
  camera->SetPosition(p);
  camera->SetFocalPoint(p[0] + d[0], p[1] + d[1], p[2] + d[2]);
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  if (c.type == "perspective")
  {
    camera->ParallelProjectionOff();
    camera->SetViewAngle(vtkMath::DegreesFromRadians(c.perspective.yfov));
  }
  else
  {
    camera->ParallelProjectionOn();
    camera->SetParallelScale(std::fabs(c.orthographic.ymag));
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkIllustrationGLTFReader::GetNumberOfLights()
{
  return this->Load() ? static_cast<int>(this->Impl->Lights.size()) : 0;
}

bool vtkIllustrationGLTFReader::GetLight(int i, vtkLight* light)
{
  if (!light || i < 0 || i >= this->GetNumberOfLights())
  {
    return false;
  }
  const Internals& impl = *this->Impl;
  const Matrix m = impl.WorldMatrices(
    impl.LocalMatrices(this->Time))[static_cast<size_t>(impl.LightNodes[static_cast<size_t>(i)])];
  const tinygltf::Light& l = impl.Lights[static_cast<size_t>(i)];
  const double p[3] = { m[3], m[7], m[11] };
  double d[3] = { -m[2], -m[6], -m[10] };
  vtkMath::Normalize(d);
  light->SetPosition(p);
  light->SetFocalPoint(p[0] + d[0], p[1] + d[1], p[2] + d[2]);
  double rgb[3] = { 1, 1, 1 };
  for (size_t k = 0; k < 3 && l.color.size() >= 3; ++k)
  {
    rgb[k] = std::isfinite(l.color[k]) ? std::min(1.0, std::max(0.0, l.color[k])) : 1.0;
  }
  light->SetColor(rgb);
  light->SetIntensity(std::isfinite(l.intensity) && l.intensity >= 0 ? l.intensity : 1.0);
  light->SetPositional(l.type != "directional");
  light->SetConeAngle(l.type == "spot"
      ? vtkMath::DegreesFromRadians(std::min(vtkMath::Pi() / 2, l.spot.outerConeAngle))
      : 180.0);
  return true;
}

//------------------------------------------------------------------------------
bool vtkIllustrationGLTFReader::GetObjectColor(const char* object, double rgb[3])
{
  if (!object || !this->Load())
  {
    return false;
  }
  const Internals& impl = *this->Impl;
  for (const Object& o : impl.Objects)
  {
    if (o.Name == object)
    {
      const int mat =
        impl.Meshes[static_cast<size_t>(impl.Nodes[static_cast<size_t>(o.Node)].Mesh)].Material;
      if (mat < 0 || mat >= static_cast<int>(impl.MaterialColors.size()))
      {
        return false;
      }
      std::copy(impl.MaterialColors[static_cast<size_t>(mat)].begin(),
        impl.MaterialColors[static_cast<size_t>(mat)].end(), rgb);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkIllustrationGLTFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "ActiveAnimation: " << this->ActiveAnimation << "\n";
  os << indent << "BakeTransforms: " << (this->BakeTransforms ? "on" : "off") << "\n";
}
