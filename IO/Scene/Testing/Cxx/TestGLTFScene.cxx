// SPDX-License-Identifier: BSD-3-Clause
// glTF scenes: a constructed file with STEP, LINEAR and CUBICSPLINE samplers, a node
// tree, a morph target and a skin, checked against the formulas of the glTF
// specification; the shared animated files checked point by point against VTK's own
// vtkGLTFReader at sampled times; frames that deform nothing re-read nothing; bad files
// refused with a message.
#include "IllustrationTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkGLTFReader.h"
#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationGLTFReader.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkInformation.h"
#include "vtkKeyframeTrack.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

std::string Base64(const std::string& bytes)
{
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3)
  {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
      (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k)
    {
      out += table[(v >> (6 * k)) & 63];
    }
  }
  if (i < bytes.size())
  {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
    {
      v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    }
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A binary buffer built view by view (each view 4-byte aligned).
struct Buffer
{
  std::string Bytes;
  std::string Views, Accessors;
  int NumberOfViews = 0, NumberOfAccessors = 0;

  int AddFloats(const std::vector<float>& v, const char* type, bool minmax = false)
  {
    const size_t at = this->Bytes.size();
    this->Bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
    const int n = static_cast<int>(v.size()) /
      (std::strcmp(type, "SCALAR") == 0    ? 1
          : std::strcmp(type, "VEC3") == 0 ? 3
          : std::strcmp(type, "VEC4") == 0 ? 4
                                           : 16);
    std::string extra;
    if (minmax)
    {
      extra = ",\"min\":[" + std::to_string(*std::min_element(v.begin(), v.end())) + "],\"max\":[" +
        std::to_string(*std::max_element(v.begin(), v.end())) + "]";
    }
    return this->Add(at, v.size() * 4, 5126, n, type, extra);
  }

  int AddBytes(const std::vector<unsigned char>& v, int componentType, const char* type, int count)
  {
    const size_t at = this->Bytes.size();
    this->Bytes.append(reinterpret_cast<const char*>(v.data()), v.size());
    while (this->Bytes.size() % 4)
    {
      this->Bytes += '\0';
    }
    return this->Add(at, v.size(), componentType, count, type, "");
  }

  int Add(size_t at, size_t length, int componentType, int count, const char* type,
    const std::string& extra)
  {
    this->Views += std::string(this->NumberOfViews ? "," : "") +
      "{\"buffer\":0,\"byteOffset\":" + std::to_string(at) +
      ",\"byteLength\":" + std::to_string(length) + "}";
    this->Accessors += std::string(this->NumberOfAccessors ? "," : "") +
      "{\"bufferView\":" + std::to_string(this->NumberOfViews) +
      ",\"componentType\":" + std::to_string(componentType) +
      ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}";
    ++this->NumberOfViews;
    return this->NumberOfAccessors++;
  }
};

std::string Write(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The constructed scene: parent (STEP translation) > child (mesh 0, scale 2, LINEAR
// rotation); morph (mesh 1, one target, LINEAR weights); skinned (mesh 2, joints j0 > j1,
// j1 with a CUBICSPLINE translation); animation "B" drives the parent again.
std::string ConstructedScene(const std::string& buffers = std::string(),
  const std::string& extra = std::string(), int badIndex = -1)
{
  Buffer b;
  const int pos = b.AddFloats({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, "VEC3");
  std::vector<unsigned char> idx = { 0, 0, 1, 0, 2, 0 };
  if (badIndex >= 0)
  {
    idx[4] = static_cast<unsigned char>(badIndex);
  }
  const int ind = b.AddBytes(idx, 5123, "SCALAR", 3);
  const int delta = b.AddFloats({ 0, 0, 1, 0, 0, 1, 0, 0, 1 }, "VEC3");
  const int joints = b.AddBytes({ 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0 }, 5121, "VEC4", 3);
  const int weights = b.AddFloats({ 1, 0, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0, 0 }, "VEC4");
  const int ibm = b.AddFloats({ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0,
                                0, 0, 0, 1, 0, 0, -1, 0, 1 },
    "MAT4");
  const int t3 = b.AddFloats({ 0, 1, 2 }, "SCALAR", true);
  const int stepValues = b.AddFloats({ 1, 0, 0, 2, 0, 0, 3, 0, 0 }, "VEC3");
  const int t2 = b.AddFloats({ 0, 2 }, "SCALAR", true);
  const double h = std::sqrt(0.5);
  const int rotValues = b.AddFloats({ 0, 0, 0, 1, 0, 0, float(h), float(h) }, "VEC4");
  const int cubicValues =
    b.AddFloats({ 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0 }, "VEC3");
  const int t01 = b.AddFloats({ 0, 1 }, "SCALAR", true);
  const int wValues = b.AddFloats({ 0, 1 }, "SCALAR");
  const int linValues = b.AddFloats({ 5, 0, 0, 6, 0, 0 }, "VEC3");
  auto s = [](int i) { return std::to_string(i); };
  const std::string uri =
    buffers.empty() ? "data:application/octet-stream;base64," + Base64(b.Bytes) : buffers;
  return std::string("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,") +
    "\"scenes\":[{\"nodes\":[0,2,3,4]}]," +
    "\"nodes\":[{\"name\":\"parent\",\"translation\":[1,0,0],\"children\":[1]}," +
    "{\"name\":\"child\",\"mesh\":0,\"scale\":[2,2,2]}," +
    "{\"name\":\"morph\",\"mesh\":1,\"weights\":[0]}," +
    "{\"name\":\"skinned\",\"mesh\":2,\"skin\":0}," +
    "{\"name\":\"j0\",\"children\":[5]},{\"name\":\"j1\",\"translation\":[0,1,0]}" + extra + "]," +
    "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + s(pos) +
    "},\"indices\":" + s(ind) + ",\"material\":0}]}," +
    "{\"primitives\":[{\"attributes\":{\"POSITION\":" + s(pos) + "},\"indices\":" + s(ind) +
    ",\"targets\":[{\"POSITION\":" + s(delta) + "}]}]}," +
    "{\"primitives\":[{\"attributes\":{\"POSITION\":" + s(pos) + ",\"JOINTS_0\":" + s(joints) +
    ",\"WEIGHTS_0\":" + s(weights) + "},\"indices\":" + s(ind) + "}]}]," +
    "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.25,0.5,0.75,1]}}]," +
    "\"skins\":[{\"joints\":[4,5],\"inverseBindMatrices\":" + s(ibm) + "}]," +
    "\"animations\":[{\"name\":\"A\",\"samplers\":[" + "{\"input\":" + s(t3) +
    ",\"output\":" + s(stepValues) + ",\"interpolation\":\"STEP\"}," + "{\"input\":" + s(t2) +
    ",\"output\":" + s(rotValues) + "}," + "{\"input\":" + s(t2) + ",\"output\":" + s(cubicValues) +
    ",\"interpolation\":\"CUBICSPLINE\"}," + "{\"input\":" + s(t01) + ",\"output\":" + s(wValues) +
    "}]," + "\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"translation\"}}," +
    "{\"sampler\":1,\"target\":{\"node\":1,\"path\":\"rotation\"}}," +
    "{\"sampler\":2,\"target\":{\"node\":5,\"path\":\"translation\"}}," +
    "{\"sampler\":3,\"target\":{\"node\":2,\"path\":\"weights\"}}]}," +
    "{\"name\":\"B\",\"samplers\":[{\"input\":" + s(t01) + ",\"output\":" + s(linValues) +
    "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"translation\"}}]}]," +
    "\"buffers\":[{\"byteLength\":" + std::to_string(b.Bytes.size()) + ",\"uri\":\"" + uri +
    "\"}]," + "\"bufferViews\":[" + b.Views + "],\"accessors\":[" + b.Accessors + "]}";
}

std::string ConstructedBytes()
{
  // The same buffer as ConstructedScene, for an external .bin (decoded from the URI).
  const std::string text = ConstructedScene();
  const std::string key = "base64,";
  const size_t at = text.find(key) + key.size();
  const std::string b64 = text.substr(at, text.find('"', at) - at);
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : b64)
  {
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(table, c);
    if (c == '=' || !p)
    {
      break;
    }
    v = (v << 6) | static_cast<unsigned>(p - table);
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 0xff);
    }
  }
  return out;
}

std::array<double, 16> TRS(const Vec& t, const std::array<double, 4>& q, const Vec& s)
{
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double r[9] = { 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 2 * (x * z - y * w),
    2 * (y * z + x * w), 1 - 2 * (x * x + y * y) };
  std::array<double, 16> m{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m[4 * i + j] = r[3 * i + j] * s[j];
    }
    m[4 * i + 3] = t[i];
  }
  m[15] = 1;
  return m;
}

void CheckMatrix(const double* got, const std::array<double, 16>& want, const char* what)
{
  double err = 0;
  for (int i = 0; i < 16; ++i)
  {
    err = std::max(err, std::fabs(got[i] - want[i]));
  }
  if (err > 1e-6)
  {
    std::cerr << what << ": transform off by " << err << std::endl;
  }
  CHECK(err <= 1e-6);
}

vtkPolyData* Block(vtkMultiBlockDataSet* mb, const char* name)
{
  for (unsigned i = 0; i < mb->GetNumberOfBlocks(); ++i)
  {
    if (std::string(mb->GetMetaData(i)->Get(vtkCompositeDataSet::NAME())) == name)
    {
      return vtkPolyData::SafeDownCast(mb->GetBlock(i));
    }
  }
  return nullptr;
}

Vec Point(vtkPolyData* pd, vtkIdType i)
{
  Vec p;
  pd->GetPoint(i, p.data());
  return p;
}

void Constructed(const std::string& dir)
{
  const std::string file = Write(dir + "/scene.gltf", ConstructedScene());
  vtkNew<vtkIllustrationGLTFReader> reader;
  reader->SetFileName(file.c_str());
  CHECK(reader->Load());
  CHECK_EQ(reader->GetNumberOfAnimations(), 2);
  CHECK_EQ(reader->FindAnimation("B"), 1);
  CHECK_NEAR(reader->GetDuration(), 2.0, 0); // B clashes with A: A plays alone
  CHECK(reader->GetHasDeformations());
  double rgb[3];
  CHECK(reader->GetObjectColor("scene/child", rgb) && rgb[1] == 0.5);
  CHECK(!reader->GetObjectColor("scene/morph", rgb));

  // The spec's interpolations at t = 0.5: STEP holds key 0; LINEAR rotation slerps (a
  // quarter of 90 degrees about z); CUBICSPLINE is Hermite with tangents x (t1 - t0).
  const double t = 0.5;
  const double half = vtkMath::RadiansFromDegrees(22.5 / 2);
  const std::array<double, 4> q = { 0, 0, std::sin(half), std::cos(half) };
  const double td = 2, u = t / td;
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u,
               h01 = -2 * u * u * u + 3 * u * u;
  const Vec j1 = { h10 * td * 1.0, h00 * 1 + h01 * 2, 0 }; // v0 (0,1,0) b0 (1,0,0) v1 (0,2,0)
  reader->SetTime(t);
  vtkNew<vtkIllustrationObjectHierarchy> h;
  CHECK(reader->FillObjectHierarchy(h));
  double m[16];
  CHECK(h->GetTransform("scene/parent", m));
  CheckMatrix(m, TRS({ 1, 0, 0 }, { 0, 0, 0, 1 }, { 1, 1, 1 }), "STEP");
  CHECK(h->GetTransform("scene/child", m));
  CheckMatrix(m, TRS({ 0, 0, 0 }, q, { 2, 2, 2 }), "LINEAR rotation");
  CHECK(h->GetTransform("scene/j1", m));
  CheckMatrix(m, TRS(j1, { 0, 0, 0, 1 }, { 1, 1, 1 }), "CUBICSPLINE");
  CHECK(std::string(h->GetParent("scene/child")) == "scene/parent");
  CHECK(h->GetWorldTransform("scene/child", m));
  CheckMatrix(m, TRS({ 1, 0, 0 }, q, { 2, 2, 2 }), "child in its parent");

  // The same through the animation engine: tracks bound to the hierarchy.
  vtkNew<vtkIllustrationObjectHierarchy> h2;
  reader->SetTime(0);
  CHECK(reader->FillObjectHierarchy(h2));
  vtkNew<vtkIllustrationAnimation> animation;
  animation->SetObjectHierarchy(h2);
  CHECK_EQ(reader->FillAnimation(animation), 3); // the weights deform in the reader
  CHECK(animation->GetMeshSource() == reader.GetPointer());
  {
    vtkNew<vtkIllustrationAnimation> two; // several scenes: every one is a mesh source
    vtkNew<vtkIllustrationGLTFReader> other;
    other->SetFileName(file.c_str());
    CHECK(reader->FillAnimation(two) > 0 && other->FillAnimation(two) > 0);
    reader->FillAnimation(two); // once each
    vtkNew<vtkIllustrationObjectHierarchy> h3;
    CHECK(reader->FillObjectHierarchy(h3));
    two->SetObjectHierarchy(h3);
    CHECK_EQ(two->GetNumberOfMeshSources(), 2);
    CHECK(two->GetMeshSource(1) == other.GetPointer());
    CHECK(two->SetTime(0.7));
    CHECK_NEAR(other->GetTime(), 0.7, 0);
    two->SetMeshSource(other);
    CHECK_EQ(two->GetNumberOfMeshSources(), 1);
    CHECK(two->GetMeshSource() == other.GetPointer());
  }
  CHECK(animation->FindTrack("objects.scene/j1.translation") != nullptr);
  CHECK_NEAR(animation->GetEffectiveEndTime(), 2.0, 0);
  CHECK(animation->SetTime(t));
  CHECK(h2->GetTransform("scene/child", m));
  CheckMatrix(m, TRS({ 0, 0, 0 }, q, { 2, 2, 2 }), "animated LINEAR rotation");
  CHECK(h2->GetTransform("scene/j1", m));
  CheckMatrix(m, TRS(j1, { 0, 0, 0, 1 }, { 1, 1, 1 }), "animated CUBICSPLINE");
  CHECK_NEAR(reader->GetTime(), t, 0);
  for (double k : { 1.0, 1.999, 2.0, 5.0 }) // STEP: keys hit exactly, held, then the end
  {
    CHECK(animation->SetTime(k));
    CHECK(h2->GetTransform("scene/parent", m));
    CHECK_NEAR(m[3], k < 1.999 ? 2.0 : (k < 2 ? 2.0 : 3.0), 0);
  }

  // Geometry at t: the morph at weight t, the skin by linear blend skinning.
  reader->SetTime(t);
  reader->Update();
  auto* mb = reader->GetOutput();
  CHECK_EQ(mb->GetNumberOfBlocks(), 3u);
  vtkPolyData* child = Block(mb, "scene/child");
  vtkPolyData* morph = Block(mb, "scene/morph");
  vtkPolyData* skin = Block(mb, "scene/skinned");
  CHECK(child && morph && skin);
  if (!child || !morph || !skin)
  {
    return;
  }
  CHECK_EQ(child->GetNumberOfCells(), 1);
  CHECK_NEAR(Point(morph, 1)[2], 0.5, 1e-7);
  const Vec shift = { j1[0], j1[1] - 1, 0 }; // G_j1 x IBM_j1 moves by j1 - rest
  CHECK_NEAR(Point(skin, 0)[0], 0.0, 1e-7);
  CHECK_NEAR(Point(skin, 1)[0], 1 + shift[0], 1e-6);
  CHECK_NEAR(Point(skin, 1)[1], 0 + shift[1], 1e-6);
  CHECK_NEAR(Point(skin, 2)[0], 0 + 0.5 * shift[0], 1e-6);
  CHECK_NEAR(Point(skin, 2)[1], 1 + 0.5 * shift[1], 1e-6);
  CHECK_NEAR(Point(child, 1)[0], 1.0, 0); // in its node's own coordinates

  // Frames: only deforming objects are rebuilt; a time that deforms nothing changes
  // nothing (after t = 2 every track holds its end).
  const vtkMTimeType childTime = child->GetMTime(), morphTime = morph->GetMTime();
  reader->SetTime(0.7);
  reader->Update();
  CHECK(Block(reader->GetOutput(), "scene/child") == child);
  CHECK_EQ(child->GetMTime(), childTime);
  CHECK(morph->GetMTime() > morphTime);
  CHECK_NEAR(Point(morph, 0)[2], 0.7, 1e-6);
  reader->SetTime(2);
  reader->Update();
  const vtkMTimeType readerTime = reader->GetMTime();
  reader->SetTime(3);
  CHECK_EQ(reader->GetMTime(), readerTime);

  // Downstream, a deforming frame analyses and builds again only the two deforming
  // objects (the morph and the skin), and draws what a fresh pipeline draws.
  {
    const double eye[3] = { 0.5, 0.5, 6 }, focal[3] = { 0.5, 0.5, 0 };
    auto camera = test::MakeCamera(eye, focal);
    test::Pipeline p(nullptr, camera, 300, 300);
    p.Surface->SetInputConnection(reader->GetOutputPort());
    reader->SetTime(0.5);
    p.Run();
    CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 3);
    const vtkIdType builds = p.Visibility->GetLocator()->GetNumberOfObjectBuilds();
    reader->SetTime(0.7);
    vtkPolyData* drawn = p.Run();
    CHECK_EQ(p.Surface->GetNumberOfRebuiltObjects(), 2);
    CHECK_EQ(p.Visibility->GetLocator()->GetNumberOfObjectBuilds(), builds + 2);
    vtkNew<vtkMultiBlockDataSet> copy;
    copy->DeepCopy(reader->GetOutput());
    test::Pipeline fresh(copy, camera, 300, 300);
    vtkPolyData* expected = fresh.Run();
    CHECK_EQ(drawn->GetNumberOfLines(), expected->GetNumberOfLines());
    CHECK_NEAR(test::Length(drawn, 1), test::Length(expected, 1), 1e-12);
  }

  // Baked: world coordinates; the child scaled, rotated and carried by its parent.
  vtkNew<vtkIllustrationGLTFReader> baked;
  baked->SetFileName(file.c_str());
  baked->BakeTransformsOn();
  baked->SetTime(t);
  baked->Update();
  vtkPolyData* bc = Block(baked->GetOutput(), "scene/child");
  CHECK(bc != nullptr);
  if (bc)
  {
    const double angle = vtkMath::RadiansFromDegrees(22.5);
    CHECK_NEAR(Point(bc, 1)[0], 1 + 2 * std::cos(angle), 1e-6);
    CHECK_NEAR(Point(bc, 1)[1], 2 * std::sin(angle), 1e-6);
  }

  // Another animation, and none.
  reader->SetActiveAnimation(1);
  CHECK_NEAR(reader->GetDuration(), 1.0, 0);
  CHECK(!reader->GetHasDeformations());
  reader->SetActiveAnimation(-2);
  CHECK_NEAR(reader->GetDuration(), 0.0, 0);

  // An external buffer in the file's folder is read; one outside it is refused.
  Write(dir + "/scene.bin", ConstructedBytes());
  const std::string external = Write(dir + "/external.gltf", ConstructedScene("scene.bin"));
  vtkNew<vtkIllustrationGLTFReader> ext;
  ext->SetFileName(external.c_str());
  CHECK(ext->Load());
  (void)mkdir((dir + "/sub").c_str(), 0755);
  const std::string escape = Write(dir + "/sub/escape.gltf", ConstructedScene("../scene.bin"));
  ext->SetFileName(escape.c_str());
  CHECK(!ext->Load());
  CHECK(std::string(ext->GetLastError()).find("outside its folder") != std::string::npos);
  const std::string absolute =
    Write(dir + "/sub/absolute.gltf", ConstructedScene(dir + "/scene.bin"));
  ext->SetFileName(absolute.c_str());
  CHECK(!ext->Load());
}

void BadFiles(const std::string& dir)
{
  struct Case
  {
    const char* Name;
    std::string Text;
    const char* Why;
  };
  std::string cut = ConstructedScene();
  std::string shortBuffer = ConstructedScene();
  {
    // A buffer that is shorter than its views: the data URI's bytes cut.
    const std::string bytes = ConstructedBytes();
    const std::string good = Base64(bytes), bad = Base64(bytes.substr(0, 40));
    shortBuffer.replace(shortBuffer.find(good), good.size(), bad);
    const std::string len = "\"byteLength\":" + std::to_string(bytes.size()) + ",\"uri\"";
    shortBuffer.replace(shortBuffer.find(len), len.size(), "\"byteLength\":40,\"uri\"");
  }
  const std::vector<Case> cases = {
    { "empty.gltf", "", "empty" },
    { "cut.gltf", cut.substr(0, cut.size() / 2), "cannot read" },
    { "notjson.gltf", "this is not glTF", "cannot read" },
    { "index.gltf", ConstructedScene("", "", 7), "does not exist" },
    { "cycle.gltf",
      ConstructedScene("", ",{\"name\":\"a\",\"children\":[7]},{\"name\":\"b\",\"children\":[6]}"),
      "cycle" },
    { "short.gltf", shortBuffer, "" },
    { "draco.gltf",
      "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],"
      "\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]}",
      "KHR_draco_mesh_compression" },
    { "nomesh.gltf", "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"name\":\"x\"}]}",
      "no meshes" },
    // tinygltf ignores a required extension that is not in an array ...
    { "draco_string.gltf",
      "{\"asset\":{\"version\":\"2.0\"},\"extensionsRequired\" : \"KHR_draco_mesh_compression\"}",
      "extensionsRequired is not an array" },
    // ... and opens the file named by a URI's part before a NUL.
    { "nul.gltf",
      "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":4,"
      "\"uri\":\"nomesh.gltf\\u0000.bin\"}]}",
      "NUL" },
  };
  for (const Case& c : cases)
  {
    const std::string path = Write(dir + "/" + c.Name, c.Text);
    vtkNew<vtkIllustrationGLTFReader> r;
    r->SetFileName(path.c_str());
    vtkNew<test::ErrorCatcher> errors;
    errors->Watch(r);
    errors->Watch(r->GetExecutive());
    r->Update();
    const std::string why = r->GetLastError();
    if (why.empty() || why.find(c.Why) == std::string::npos)
    {
      std::cerr << c.Name << ": '" << why << "'" << std::endl;
    }
    CHECK(!why.empty() && why.find(c.Why) != std::string::npos);
    CHECK_EQ(r->GetOutput()->GetNumberOfBlocks(), 0u);
  }
  // An escaped backslash before "u0000" is no NUL: the file reads.
  {
    const std::string path =
      Write(dir + "/backslash.gltf", ConstructedScene("", ",{\"name\":\"a\\\\u0000b\"}"));
    vtkNew<vtkIllustrationGLTFReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    CHECK_EQ(std::string(r->GetLastError()), std::string());
    CHECK(r->GetOutput()->GetNumberOfBlocks() > 0u);
  }
  // Instancing used (not required) is not read: the meshes are drawn once, and said so.
  {
    std::string text = ConstructedScene("", "");
    text.insert(text.find('{') + 1, "\"extensionsUsed\":[\"EXT_mesh_gpu_instancing\"],");
    // (on the first node: the extension's attributes are not read, any will do)
    const size_t node = text.find("\"nodes\":[{") + 10;
    text.insert(node, "\"extensions\":{\"EXT_mesh_gpu_instancing\":{\"attributes\":{}}},");
    const std::string path = Write(dir + "/instancing.gltf", text);
    vtkNew<vtkIllustrationGLTFReader> r;
    r->SetFileName(path.c_str());
    vtkNew<test::ErrorCatcher> errors;
    errors->Watch(r);
    r->Update();
    CHECK_EQ(std::string(r->GetLastError()), std::string());
    CHECK(r->GetOutput()->GetNumberOfBlocks() > 0u);
    CHECK(std::string(r->GetLastWarning()).find("EXT_mesh_gpu_instancing") != std::string::npos);
  }
  // A truncated GLB.
  const std::string data = test::DataDir();
  std::ifstream in(data + "/gltf/Fox.glb", std::ios::binary);
  if (in)
  {
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t n : { size_t(12), size_t(300), bytes.size() / 2, bytes.size() - 1 })
    {
      const std::string path = Write(dir + "/cut.glb", bytes.substr(0, n));
      vtkNew<vtkIllustrationGLTFReader> r;
      r->SetFileName(path.c_str());
      vtkNew<test::ErrorCatcher> errors;
      errors->Watch(r);
      errors->Watch(r->GetExecutive());
      r->Update();
      CHECK(*r->GetLastError() != '\0');
    }
  }
}

// Every point of every leaf.
std::vector<Vec> AllPoints(vtkDataObject* data)
{
  std::vector<Vec> out;
  auto* cds = vtkCompositeDataSet::SafeDownCast(data);
  vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(cds->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
    {
      if (pd->GetNumberOfPolys() + pd->GetNumberOfStrips() == 0)
      {
        continue;
      }
      for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
      {
        out.push_back(Point(pd, i));
      }
    }
  }
  return out;
}

// The shared files at sampled times, against vtkGLTFReader (its own glTF
// implementation, animations, skins and morph targets applied).
void SharedFiles(const std::string& data)
{
  for (const char* name : { "gltf/BoxAnimated.glb", "gltf/AnimatedTriangle.glb",
         "gltf/SimpleSkin.glb", "gltf/RiggedSimple.glb", "gltf/RiggedFigure.glb", "gltf/Fox.glb",
         "gltf/AnimatedMorphCube.glb", "gltf/bevy_animations.glb" })
  {
    // vtkGLTFReader 9.1 drops the animations of a path with "..": give it the real one.
    char* real = realpath((data + "/" + name).c_str(), nullptr);
    const std::string path = real ? real : data + "/" + name;
    std::free(real);
    vtkNew<vtkIllustrationGLTFReader> ours;
    ours->SetFileName(path.c_str());
    ours->BakeTransformsOn();
    CHECK(ours->Load());
    vtkNew<vtkGLTFReader> vtk;
    vtk->SetFileName(path.c_str());
    vtk->SetApplyDeformationsToGeometry(true);
    vtk->SetFrameRate(30);
    vtk->UpdateInformation();
    // The animations ours plays by default, enabled there too.
    const double duration = ours->GetDuration();
    CHECK(duration > 0);
    for (int a = 0; a < ours->GetNumberOfAnimations(); ++a)
    {
      if (ours->GetAnimationPlaying(a))
      {
        vtk->EnableAnimation(a);
      }
    }
    vtk->UpdateTimeStep(0);
    CHECK(vtk->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
    double worst = 0, size = 0;
    int samples = 0;
    for (double f : { 0.0, 0.13, 0.37, 0.5, 0.81, 1.0 })
    {
      const double t = f * duration;
      ours->SetTime(t);
      ours->Update();
      vtk->UpdateTimeStep(t);
      const std::vector<Vec> a = AllPoints(ours->GetOutput());
      const std::vector<Vec> b = AllPoints(vtk->GetOutputDataObject(0));
      CHECK_EQ(a.size(), b.size());
      if (a.size() != b.size())
      {
        break;
      }
      // The readers order blocks and points differently: each point is compared with
      // its nearest in the other list (the files are small).
      for (size_t i = 0; i < a.size(); ++i)
      {
        double best = HUGE_VAL;
        for (size_t k = 0; k < b.size(); ++k)
        {
          const double d = std::sqrt(vtkMath::Distance2BetweenPoints(a[i].data(), b[k].data()));
          best = std::min(best, d);
        }
        worst = std::max(worst, best);
        size = std::max(size, std::fabs(a[i][0]) + std::fabs(a[i][1]) + std::fabs(a[i][2]));
      }
      ++samples;
    }
    if (!(worst <= 1e-4 * std::max(1.0, size)))
    {
      std::cerr << name << ": points differ from vtkGLTFReader by " << worst << " (scene size "
                << size << ")" << std::endl;
    }
    CHECK(worst <= 1e-4 * std::max(1.0, size));
    CHECK_EQ(samples, 6);
  }
  // Cameras and lights are none in these files; the brain atlas is static and named.
  vtkNew<vtkIllustrationGLTFReader> brain;
  brain->SetFileName((data + "/anatomy/spl_brain_deep_structures_and_orbits.glb").c_str());
  brain->Update();
  CHECK_EQ(brain->GetOutput()->GetNumberOfBlocks(), 58u);
  CHECK(Block(brain->GetOutput(), "spl_brain_deep_structures_and_orbits/51_right_putamen"));
  CHECK(!brain->GetHasDeformations());
  CHECK_EQ(brain->GetNumberOfCameras(), 0);
}

void CamerasAndLights(const std::string& dir)
{
  const std::string text = std::string("{\"asset\":{\"version\":\"2.0\"},") +
    "\"extensionsUsed\":[\"KHR_lights_punctual\"]," +
    "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":[{\"type\":\"spot\",\"color\":[1,0.5,0]," +
    "\"intensity\":2,\"spot\":{\"outerConeAngle\":0.5}}]}}," +
    "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.5,\"znear\":0.1}}]," +
    "\"nodes\":[{\"camera\":0,\"translation\":[0,0,10]},{\"translation\":[0,5,0]," +
    "\"rotation\":[-0.7071068,0,0,0.7071068],\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}}"
    "}," +
    "{\"mesh\":0}]," + "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]," +
    "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}]," +
    "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}]," +
    "\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64," +
    Base64(std::string(
      reinterpret_cast<const char*>(std::array<float, 9>{ { 0, 0, 0, 1, 0, 0, 0, 1, 0 } }.data()),
      36)) +
    "\"}]}";
  vtkNew<vtkIllustrationGLTFReader> r;
  r->SetFileName(Write(dir + "/camera.gltf", text).c_str());
  CHECK(r->Load());
  CHECK_EQ(r->GetNumberOfCameras(), 1);
  vtkNew<vtkCamera> cam;
  CHECK(r->GetCamera(0, cam));
  CHECK_NEAR(cam->GetPosition()[2], 10.0, 1e-9);
  CHECK_NEAR(cam->GetDirectionOfProjection()[2], -1.0, 1e-9);
  CHECK_NEAR(cam->GetViewAngle(), vtkMath::DegreesFromRadians(0.5), 1e-9);
  CHECK_EQ(r->GetNumberOfLights(), 1);
  vtkNew<vtkLight> light;
  CHECK(r->GetLight(0, light));
  CHECK(light->GetPositional());
  CHECK_NEAR(light->GetConeAngle(), vtkMath::DegreesFromRadians(0.5), 1e-9);
  CHECK_NEAR(light->GetIntensity(), 2.0, 0);
  const double* lp = light->GetPosition();
  const double* lf = light->GetFocalPoint();
  CHECK_NEAR(lf[1] - lp[1], -1.0, 1e-6); // -Z of the node turned down by -90 degrees about x
  r->Update();
  CHECK_EQ(r->GetOutput()->GetNumberOfBlocks(), 1u); // a non-indexed triangle
}
}

// A chain of 20000 nodes (each moved by 1 along x) with a triangle at its end, and 20000
// nodes of one name: linked and named in linear time, placed where the chain leads.
void DeepAndCrowded(const std::string& dir)
{
  const int depth = 20000;
  std::string nodes;
  for (int i = 0; i < depth; ++i)
  {
    nodes += std::string(i ? "," : "") +
      "{\"name\":\"same\",\"translation\":[1,0,0],\"children\":[" + std::to_string(i + 1) + "]}";
  }
  nodes += ",{\"name\":\"leaf\",\"mesh\":0}";
  const std::string text =
    "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[" + nodes +
    "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]," +
    "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}]," +
    "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],\"buffers\":[{\"byteLength\":36,\"uri\":" +
    "\"data:application/octet-stream;base64," +
    Base64(std::string(
      reinterpret_cast<const char*>(std::array<float, 9>{ { 0, 0, 0, 1, 0, 0, 0, 1, 0 } }.data()),
      36)) +
    "\"}]}";
  vtkNew<vtkIllustrationGLTFReader> r;
  r->SetFileName(Write(dir + "/deep.gltf", text).c_str());
  CHECK(r->Load());
  vtkNew<vtkIllustrationObjectHierarchy> h;
  CHECK(r->FillObjectHierarchy(h));
  double m[16];
  CHECK(h->GetWorldTransform("deep/leaf", m));
  CHECK_NEAR(m[3], depth, 1e-6);
  CHECK(h->HasNode("deep/same#20000"));
}

// A scale key of 0 (glTF's way of making a node vanish) hides the node and its children
// at that time; a still node scaled to 0 is hidden, not refused.
void ZeroScale(const std::string& dir)
{
  Buffer b;
  const int pos = b.AddFloats({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, "VEC3");
  const int times = b.AddFloats({ 0, 1, 2 }, "SCALAR", true);
  const int scales = b.AddFloats({ 1, 1, 1, 0, 0, 0, 1, 1, 1 }, "VEC3");
  const std::string text = std::string("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,") +
    "\"scenes\":[{\"nodes\":[0,2]}]," +
    "\"nodes\":[{\"name\":\"shrinks\",\"mesh\":0,\"children\":[1]}," +
    "{\"name\":\"kid\",\"mesh\":0,\"translation\":[0,0,1]}," +
    "{\"name\":\"gone\",\"mesh\":0,\"scale\":[0,0,0]}]," +
    "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
    "}}]}],\"animations\":[{\"samplers\":[{\"input\":" + std::to_string(times) +
    ",\"output\":" + std::to_string(scales) +
    "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"scale\"}}]}]," +
    "\"buffers\":[{\"byteLength\":" + std::to_string(b.Bytes.size()) +
    ",\"uri\":\"data:application/octet-stream;base64," + Base64(b.Bytes) + "\"}]," +
    "\"bufferViews\":[" + b.Views + "],\"accessors\":[" + b.Accessors + "]}";
  const std::string file = Write(dir + "/zero.gltf", text);
  vtkNew<vtkIllustrationGLTFReader> reader;
  reader->SetFileName(file.c_str());
  CHECK(reader->Load());
  vtkNew<vtkIllustrationObjectHierarchy> h;
  CHECK(reader->FillObjectHierarchy(h));
  CHECK(std::string(reader->GetLastWarning() ? reader->GetLastWarning() : "").empty());
  CHECK(h->IsHidden("zero/gone"));
  CHECK(!h->IsHidden("zero/shrinks"));
  vtkNew<vtkIllustrationAnimation> animation;
  animation->SetObjectHierarchy(h);
  CHECK_EQ(reader->FillAnimation(animation), 1);
  CHECK(animation->SetTime(0.5));
  CHECK(!h->IsHidden("zero/shrinks") && !h->IsHidden("zero/kid"));
  CHECK(animation->SetTime(1.0));
  CHECK(h->IsHidden("zero/shrinks") && h->IsHidden("zero/kid"));
  CHECK(h->IsHidden("zero/gone")); // not animated: still hidden
  CHECK(animation->SetTime(1.5));
  CHECK(!h->IsHidden("zero/shrinks") && !h->IsHidden("zero/kid"));
}

int TestGLTFScene(int, char*[])
{
  char tmpl[] = "/tmp/illustration-gltf-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  Constructed(dir);
  BadFiles(dir);
  CamerasAndLights(dir);
  DeepAndCrowded(dir);
  ZeroScale(dir);
  const std::string data = test::DataDir();
  if (test::Exists(data + "/gltf/BoxAnimated.glb"))
  {
    SharedFiles(data);
  }
  else
  {
    std::cerr << "shared data not found; glTF comparisons with vtkGLTFReader skipped" << std::endl;
  }
  std::string cmd = "rm -rf '" + dir + "'";
  CHECK(std::system(cmd.c_str()) == 0);
  return test::Result("TestGLTFScene");
}
