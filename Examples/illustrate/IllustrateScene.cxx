// SPDX-License-Identifier: BSD-3-Clause
#include "IllustrateScene.h"
#include "IllustrateEffects.h"

#include "vtkIllustrationObjects.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDataArray.h"
#include "vtkGLTFReader.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>
#include <set>
#include <sys/stat.h>

namespace illustrate
{
namespace
{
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
    int Size = 0;      // scalar size, or item size of a list
    int CountSize = 0; // > 0 for a list
  };
  struct Element
  {
    std::string Name;
    long long Count = 0;
    std::vector<Property> Properties;
  };
  auto typeSize = [](const std::string& t) {
    if (t == "char" || t == "int8" || t == "uchar" || t == "uint8")
    {
      return 1;
    }
    if (t == "short" || t == "int16" || t == "ushort" || t == "uint16")
    {
      return 2;
    }
    if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32")
    {
      return 4;
    }
    if (t == "double" || t == "float64")
    {
      return 8;
    }
    return 0;
  };
  std::vector<Element> elements;
  std::string format;
  std::istringstream header(data.substr(0, end));
  std::string line;
  std::getline(header, line);
  while (std::getline(header, line))
  {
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
      words >> e.Name >> e.Count;
      if (!words || e.Count < 0 || e.Count > (1ll << 31))
      {
        return "malformed PLY header line '" + line + "'";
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
        if (!prop.CountSize || !prop.Size)
        {
          return "malformed PLY header line '" + line + "'";
        }
      }
      else if (!(prop.Size = typeSize(type)))
      {
        return "malformed PLY header line '" + line + "'";
      }
      if (elements.empty())
      {
        return "malformed PLY header: a property before any element";
      }
      elements.back().Properties.push_back(prop);
    }
    else if (!key.empty() && key != "comment" && key != "obj_info")
    {
      return "malformed PLY header line '" + line + "'";
    }
  }
  const size_t size = data.size();
  if (format == "ascii")
  {
    size_t pos = body;
    auto token = [&](double& v) {
      while (pos < size && std::isspace(static_cast<unsigned char>(data[pos])))
      {
        ++pos;
      }
      if (pos >= size)
      {
        return false;
      }
      const char* startPtr = data.c_str() + pos;
      char* endPtr = nullptr;
      v = std::strtod(startPtr, &endPtr);
      if (endPtr == startPtr)
      {
        return false;
      }
      pos += static_cast<size_t>(endPtr - startPtr);
      return true;
    };
    for (const Element& e : elements)
    {
      for (long long i = 0; i < e.Count; ++i)
      {
        for (const Property& prop : e.Properties)
        {
          double v;
          if (!token(v))
          {
            return "the file is truncated or malformed (element '" + e.Name + "' " + std::to_string(i) + ")";
          }
          if (prop.CountSize)
          {
            if (!(v >= 0 && v <= 1e6))
            {
              return "malformed list length in element '" + e.Name + "'";
            }
            for (long long k = 0; k < static_cast<long long>(v); ++k)
            {
              double item;
              if (!token(item))
              {
                return "the file is truncated (element '" + e.Name + "' " + std::to_string(i) + ")";
              }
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
  auto readCount = [&](size_t at, int bytes) {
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
        const uint64_t n = readCount(pos, prop.CountSize);
        if (n > 1000000)
        {
          return "malformed list length in element '" + e.Name + "'";
        }
        pos += static_cast<size_t>(prop.CountSize) + static_cast<size_t>(n) * prop.Size;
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
std::string CheckStl(const std::string& path, long long fileSize)
{
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof(head));
  const long long got = in.gcount();
  if (got >= 84)
  {
    const uint32_t n = static_cast<uint32_t>(static_cast<unsigned char>(head[80])) |
      (static_cast<uint32_t>(static_cast<unsigned char>(head[81])) << 8) |
      (static_cast<uint32_t>(static_cast<unsigned char>(head[82])) << 16) |
      (static_cast<uint32_t>(static_cast<unsigned char>(head[83])) << 24);
    if (84 + 50ll * n == fileSize)
    {
      return n == 0 ? "the mesh has no triangles" : std::string();
    }
  }
  if (got >= 5 && std::string(head, 5) == "solid")
  {
    return std::string();
  }
  return "truncated or malformed binary STL (its header does not match its size)";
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
  auto checkIds = [&](auto* conn) -> std::string {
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
  triangles += std::max<vtkIdType>(0, polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells());
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(npts, ids);)
  {
    triangles += std::max<vtkIdType>(0, npts - 2);
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
bool ReadMesh(const std::string& path, vtkMultiBlockDataSet* scene, long& triangles, std::string& error)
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
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "ply")
  {
    const std::string why = CheckPly(path);
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "stl")
  {
    const std::string why = CheckStl(path, static_cast<long long>(st.st_size));
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    r->MergingOff(); // welding is done, exactly, by the extractor
    reader = r;
  }
  else if (ext == "obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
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
    auto r = vtkSmartPointer<vtkGLTFReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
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
  if (!catcher->Message.empty() || reader->GetErrorCode() != 0)
  {
    error = "cannot read the file" + (catcher->Message.empty() ? std::string() : ": " + catcher->Message);
    return false;
  }
  vtkDataObject* out = reader->GetOutputDataObject(0);
  const std::string base = BaseName(path);
  if (auto* pd = vtkPolyData::SafeDownCast(out))
  {
    std::string why = CheckObject(pd, triangles);
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(pd);
    const unsigned int b = scene->GetNumberOfBlocks();
    scene->SetBlock(b, copy);
    scene->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), base.c_str());
    return true;
  }
  auto* cds = vtkCompositeDataSet::SafeDownCast(out);
  if (!cds)
  {
    error = "cannot read the file";
    return false;
  }
  std::vector<vtkIllustration::SceneObject> objects;
  vtkIllustration::CollectObjects(cds, objects, base);
  // vtkGLTFReader 9.1 names blocks Node_<i> and Mesh_<i>; the file has real names
  // (anatomical structures, parts): read them with tinygltf and use them.
  std::map<std::string, std::string> gltfNames;
  if (ext == "gltf" || ext == "glb")
  {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(
      [](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
        void*) { return true; },
      nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool loaded = ext == "glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                     : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (loaded)
    {
      for (size_t i = 0; i < model.meshes.size(); ++i)
      {
        if (!model.meshes[i].name.empty())
        {
          gltfNames["Mesh_" + std::to_string(i)] = model.meshes[i].name;
        }
      }
      for (size_t i = 0; i < model.nodes.size(); ++i)
      {
        if (!model.nodes[i].name.empty())
        {
          gltfNames["Node_" + std::to_string(i)] = model.nodes[i].name;
        }
      }
    }
  }
  for (auto& object : objects)
  {
    // "Mesh_3#2" keeps its suffix.
    const size_t hash = object.Name.find('#');
    const std::string stem = object.Name.substr(0, hash);
    auto it = gltfNames.find(stem);
    if (it != gltfNames.end())
    {
      object.Name = it->second + (hash == std::string::npos ? "" : object.Name.substr(hash));
    }
  }
  int added = 0;
  for (const auto& object : objects)
  {
    vtkPolyData* pd = object.Data;
    if (pd->GetNumberOfPolys() + pd->GetNumberOfStrips() == 0)
    {
      continue;
    }
    std::string why = CheckObject(pd, triangles);
    if (!why.empty())
    {
      error = why;
      return false;
    }
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(pd);
    const unsigned int b = scene->GetNumberOfBlocks();
    scene->SetBlock(b, copy);
    const std::string name = object.Name == base ? base : base + "/" + object.Name;
    scene->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name.c_str());
    ++added;
  }
  if (added == 0)
  {
    error = "the scene has no meshes with polygons";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void SplitParts(vtkMultiBlockDataSet* scene)
{
  vtkNew<vtkMultiBlockDataSet> result;
  for (unsigned int b = 0; b < scene->GetNumberOfBlocks(); ++b)
  {
    auto* pd = vtkPolyData::SafeDownCast(scene->GetBlock(b));
    const std::string name = scene->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    auto keep = [&](vtkPolyData* part, const std::string& partName) {
      const unsigned int k = result->GetNumberOfBlocks();
      result->SetBlock(k, part);
      result->GetMetaData(k)->Set(vtkCompositeDataSet::NAME(), partName.c_str());
    };
    if (!pd || pd->GetNumberOfPolys() == 0)
    {
      keep(pd, name);
      continue;
    }
    // Union-find over point positions (bit-identical positions are one point).
    const vtkIdType np = pd->GetNumberOfPoints();
    std::vector<vtkIdType> parent(static_cast<size_t>(np));
    std::map<std::array<double, 3>, vtkIdType> firstAt;
    for (vtkIdType i = 0; i < np; ++i)
    {
      std::array<double, 3> x;
      pd->GetPoint(i, x.data());
      parent[i] = firstAt.emplace(x, i).first->second;
    }
    std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType i) {
      while (parent[i] != i)
      {
        parent[i] = parent[parent[i]];
        i = parent[i];
      }
      return i;
    };
    vtkCellArray* polys = pd->GetPolys();
    vtkIdType n;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 1; k < n; ++k)
      {
        const vtkIdType a = find(ids[0]), c = find(ids[k]);
        if (a != c)
        {
          parent[std::max(a, c)] = std::min(a, c);
        }
      }
    }
    std::map<vtkIdType, int> partOf; // root -> part number, in order of first polygon
    std::vector<int> cellPart;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      const vtkIdType root = find(ids[0]);
      auto it = partOf.emplace(root, static_cast<int>(partOf.size())).first;
      cellPart.push_back(it->second);
    }
    if (partOf.size() < 2)
    {
      keep(pd, name);
      continue;
    }
    std::vector<vtkSmartPointer<vtkPolyData>> parts(partOf.size());
    std::vector<std::map<vtkIdType, vtkIdType>> remap(partOf.size());
    for (auto& part : parts)
    {
      part = vtkSmartPointer<vtkPolyData>::New();
      vtkNew<vtkPoints> pts;
      pts->SetDataType(pd->GetPoints()->GetDataType());
      part->SetPoints(pts);
      vtkNew<vtkCellArray> cells;
      part->SetPolys(cells);
    }
    size_t c = 0;
    std::vector<vtkIdType> local;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++c)
    {
      const int k = cellPart[c];
      local.clear();
      for (vtkIdType j = 0; j < n; ++j)
      {
        auto ins = remap[k].emplace(ids[j], parts[k]->GetNumberOfPoints());
        if (ins.second)
        {
          double x[3];
          pd->GetPoint(ids[j], x);
          parts[k]->GetPoints()->InsertNextPoint(x);
        }
        local.push_back(ins.first->second);
      }
      parts[k]->GetPolys()->InsertNextCell(n, local.data());
    }
    for (size_t k = 0; k < parts.size(); ++k)
    {
      keep(parts[k], name + "/part " + std::to_string(k + 1));
    }
  }
  scene->ShallowCopy(result);
}

//------------------------------------------------------------------------------
const char* NamedViews()
{
  return "front, back, left, right, top, bottom, iso";
}

//------------------------------------------------------------------------------
bool MakeNamedView(const std::string& view, vtkMultiBlockDataSet* scene, double aspect,
  bool parallel, vtkCamera* camera, std::string& error)
{
  double b[6];
  scene->GetBounds(b);
  double dir[3], up[3] = { 0, 1, 0 };
  if (view == "front")
  {
    dir[0] = 0, dir[1] = 0, dir[2] = 1;
  }
  else if (view == "back")
  {
    dir[0] = 0, dir[1] = 0, dir[2] = -1;
  }
  else if (view == "left")
  {
    dir[0] = -1, dir[1] = 0, dir[2] = 0;
  }
  else if (view == "right")
  {
    dir[0] = 1, dir[1] = 0, dir[2] = 0;
  }
  else if (view == "top")
  {
    dir[0] = 0, dir[1] = 1, dir[2] = 0;
    up[0] = 0, up[1] = 0, up[2] = -1;
  }
  else if (view == "bottom")
  {
    dir[0] = 0, dir[1] = -1, dir[2] = 0;
    up[0] = 0, up[1] = 0, up[2] = 1;
  }
  else if (view == "iso")
  {
    const double s = 1.0 / std::sqrt(3.0);
    dir[0] = s, dir[1] = s, dir[2] = s;
  }
  else
  {
    error = "unknown view '" + view + "' (use " + NamedViews() + ")";
    return false;
  }
  // Camera axes: right = up x back, true up = back x right (back = dir, towards viewer).
  const double* back = dir;
  double right[3] = { up[1] * back[2] - up[2] * back[1], up[2] * back[0] - up[0] * back[2],
    up[0] * back[1] - up[1] * back[0] };
  const double rl = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
  for (double& v : right)
  {
    v /= rl;
  }
  const double trueUp[3] = { back[1] * right[2] - back[2] * right[1],
    back[2] * right[0] - back[0] * right[2], back[0] * right[1] - back[1] * right[0] };
  const double c0[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  auto forEachPoint = [&](auto&& fn) {
    auto it = vtk::TakeSmartPointer(scene->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      if (!pd || !pd->GetPoints())
      {
        continue;
      }
      vtkPoints* pts = pd->GetPoints();
      for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
      {
        double p[3];
        pts->GetPoint(i, p);
        const double d[3] = { p[0] - c0[0], p[1] - c0[1], p[2] - c0[2] };
        fn(d[0] * right[0] + d[1] * right[1] + d[2] * right[2],
          d[0] * trueUp[0] + d[1] * trueUp[1] + d[2] * trueUp[2],
          d[0] * back[0] + d[1] * back[1] + d[2] * back[2]);
      }
    }
  };
  // Centre the projected extents, then fit them.
  double rMin = HUGE_VAL, rMax = -HUGE_VAL, uMin = HUGE_VAL, uMax = -HUGE_VAL;
  forEachPoint([&](double r, double u, double) {
    rMin = std::min(rMin, r);
    rMax = std::max(rMax, r);
    uMin = std::min(uMin, u);
    uMax = std::max(uMax, u);
  });
  if (!(rMax >= rMin))
  {
    rMin = uMin = -1;
    rMax = uMax = 1;
  }
  const double rc = 0.5 * (rMin + rMax), uc = 0.5 * (uMin + uMax);
  const double c[3] = { c0[0] + rc * right[0] + uc * trueUp[0], c0[1] + rc * right[1] + uc * trueUp[1],
    c0[2] + rc * right[2] + uc * trueUp[2] };
  const double viewAngle = 30.0;
  const double margin = 1.05;
  const double tanV = std::tan(0.5 * viewAngle * M_PI / 180.0);
  const double tanH = tanV * aspect;
  double extent = std::max(1e-9, std::max(0.5 * (uMax - uMin), 0.5 * (rMax - rMin) / aspect));
  // Perspective: the distance at which every point lies inside the frustum.
  double dist = 0.0;
  forEachPoint([&](double r, double u, double z) {
    dist = std::max(dist, z + margin * std::fabs(r - rc) / tanH);
    dist = std::max(dist, z + margin * std::fabs(u - uc) / tanV);
  });
  dist = std::max(dist, margin * extent / tanV);
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + dist * dir[0], c[1] + dist * dir[1], c[2] + dist * dir[2]);
  camera->SetViewUp(trueUp[0], trueUp[1], trueUp[2]);
  camera->SetViewAngle(viewAngle);
  camera->SetParallelProjection(parallel ? 1 : 0);
  camera->SetParallelScale(margin * extent);
  ResetClippingRange(camera, b);
  return true;
}

//------------------------------------------------------------------------------
bool ReadCameraJson(const std::string& path, vtkCamera* camera, std::string& error)
{
  nlohmann::json j;
  if (!ReadJsonFile(path, j, error))
  {
    return false;
  }
  if (!j.is_object())
  {
    error = "the camera must be a JSON object";
    return false;
  }
  static const std::set<std::string> known = { "position", "focal_point", "view_up", "view_angle",
    "parallel", "parallel_scale" };
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    if (!known.count(it.key()))
    {
      error = "unknown key '" + it.key() + "'";
      return false;
    }
  }
  auto vec3 = [&](const char* key, double out[3], bool required) {
    if (!j.contains(key))
    {
      if (required)
      {
        error = std::string("missing key '") + key + "'";
      }
      return !required;
    }
    const auto& v = j[key];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    {
      error = std::string("'") + key + "' must be an array of three numbers";
      return false;
    }
    for (int i = 0; i < 3; ++i)
    {
      out[i] = v[i].get<double>();
    }
    return true;
  };
  double position[3], focal[3], up[3] = { 0, 1, 0 };
  if (!vec3("position", position, true) || !vec3("focal_point", focal, true) ||
    !vec3("view_up", up, false))
  {
    return false;
  }
  double angle = 30.0, scale = 1.0;
  bool parallel = false;
  if (j.contains("view_angle"))
  {
    if (!j["view_angle"].is_number())
    {
      error = "'view_angle' must be a number";
      return false;
    }
    angle = j["view_angle"].get<double>();
  }
  if (j.contains("parallel"))
  {
    if (!j["parallel"].is_boolean())
    {
      error = "'parallel' must be true or false";
      return false;
    }
    parallel = j["parallel"].get<bool>();
  }
  if (j.contains("parallel_scale"))
  {
    if (!j["parallel_scale"].is_number())
    {
      error = "'parallel_scale' must be a number";
      return false;
    }
    scale = j["parallel_scale"].get<double>();
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(up);
  camera->SetViewAngle(angle);
  camera->SetParallelProjection(parallel ? 1 : 0);
  camera->SetParallelScale(scale);
  return true;
}

//------------------------------------------------------------------------------
void ResetClippingRange(vtkCamera* camera, const double b[6])
{
  double pos[3], dop[3];
  camera->GetPosition(pos);
  camera->GetDirectionOfProjection(dop);
  double nearest = HUGE_VAL, farthest = -HUGE_VAL;
  for (int i = 0; i < 8; ++i)
  {
    const double p[3] = { b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)] };
    const double d = (p[0] - pos[0]) * dop[0] + (p[1] - pos[1]) * dop[1] + (p[2] - pos[2]) * dop[2];
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  const double span = std::max(farthest - nearest, 1e-6);
  farthest += 0.01 * span;
  nearest = std::max(nearest - 0.01 * span, farthest * 1e-4);
  camera->SetClippingRange(nearest, farthest);
}
}
