// SPDX-License-Identifier: BSD-3-Clause
#include "IllustrateRender.h"

#include "vtkConnectedPartsFilter.h"
#include "vtkEmbreeOccluderLocator.h"
#include "vtkExecutive.h"
#include "vtkFeatureLineChainer.h"
#include "vtkFeatureLineExtractor.h"
#include "vtkIllustrationAnimation.h"
#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationFiles.h"
#include "vtkIllustrationGLTFReader.h"
#include "vtkIllustrationMeshReader.h"
#include "vtkIllustrationMessages.h"
#include "vtkIllustrationObjectHierarchy.h"
#include "vtkIllustrationObjects.h"
#include "vtkIllustrationSceneReader.h"
#include "vtkIllustrationView.h"
#include "vtkIllustrativeEffectFilter.h"
#include "vtkLineDrawingWriter.h"
#include "vtkLineStyle.h"
#include "vtkLineStyleFilter.h"
#include "vtkLineVisibilityFilter.h"
#include "vtkSceneSurfaceFilter.h"
#include "vtkStringArray.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataWriter.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <dirent.h>
#include <fnmatch.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h> // malloc_trim
#endif

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace illustrate
{
namespace
{
const char* const Version = "0.1.0";
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// Give the pages a stage freed back to the system. glibc keeps freed blocks of the
// sizes a large mesh's arrays have in its heap, resident, and Embree's BVH and the later
// stages allocate elsewhere: without this, the meshes as read and the scene surface's
// scratch arrays would still count in the peak memory of the visibility stage.
void ReturnFreedMemory()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

// Keeps the first error an algorithm reports (its last line).
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (!data)
    {
      return;
    }
    const std::string text = vtkIllustration::MessageText(static_cast<const char*>(data), 300);
    if (event == vtkCommand::WarningEvent)
    {
      // Warnings do not stop the drawing; the user hears of them once each.
      if (this->Warned.insert(text).second)
      {
        std::cerr << "illustrate: warning: " << text << std::endl;
      }
    }
    else if (this->Message.empty())
    {
      this->Message = text;
    }
  }
  std::string Message;
  std::set<std::string> Warned;
};

// Prints "illustrate: STAGE  NN%" on stderr while a filter runs.
class ProgressPrinter : public vtkCommand
{
public:
  static ProgressPrinter* New() { return new ProgressPrinter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    const int pct = static_cast<int>(100.0 * *static_cast<double*>(data));
    if (pct != this->Last)
    {
      this->Last = pct;
      std::fprintf(stderr, "\rillustrate: %-10s %3d%%", this->Stage.c_str(), pct);
      std::fflush(stderr);
    }
  }
  std::string Stage;
  int Last = -1;
};

// The length of the lines of one visibility class (vtkIllustration::VisibilityClasses),
// or of every visible one (-1).
double LineLength(vtkPolyData* lines, int visibility)
{
  vtkDataArray* vis = lines->GetCellData()->GetArray(vtkIllustration::VisibleArray);
  double total = 0.0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkIdType cell = lines->GetNumberOfVerts();
  vtkCellArray* ca = lines->GetLines();
  for (ca->InitTraversal(); ca->GetNextCell(n, ids); ++cell)
  {
    const double v = vis ? vis->GetComponent(cell, 0) : 1.0;
    if (visibility < 0 ? v == 0.0 : v != visibility)
    {
      continue;
    }
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double a[3], b[3];
      lines->GetPoint(ids[i], a);
      lines->GetPoint(ids[i + 1], b);
      total += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
  }
  return total;
}

// Several files named in one message: "a.ply, b.ply".
std::string JoinFiles(const std::vector<std::string>& files)
{
  std::string names;
  for (const std::string& f : files)
  {
    names += (names.empty() ? "" : ", ") + f;
  }
  return names;
}

// The files being written, removed if SIGINT or SIGTERM ends the program: the
// temporary names of outputs (ours and the writers'). Set before a write starts.
std::vector<std::string>& PendingFiles()
{
  static std::vector<std::string> files;
  return files;
}
volatile std::sig_atomic_t Writing = 0;

// An animated GIF or video: the folder of its frames (named frame_%06d.png, frames up
// to LastFrame), and the temporary name it is assembled under; set before the first
// frame, as fixed character buffers, so that the signal handler neither allocates nor
// formats (it may interrupt malloc itself).
char FrameFolder[4096] = "";
char AssemblyFile[4096] = "";
volatile std::sig_atomic_t LastFrame = -1;

void CopyPath(char* to, const std::string& from)
{
  const size_t n = std::min(from.size(), size_t(4095));
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

extern "C" void RemovePendingAndExit(int sig)
{
  if (Writing)
  {
    for (const std::string& f : PendingFiles())
    {
      unlink(f.c_str());
    }
  }
  if (FrameFolder[0])
  {
    // FOLDER/frame_NNNNNN.png for every frame begun (and its writer's temporary name is
    // not needed: frames are written straight under these names in that private folder).
    char name[4200];
    const size_t n = std::strlen(FrameFolder);
    std::memcpy(name, FrameFolder, n);
    std::memcpy(name + n, "/frame_", 7);
    for (int k = 0; k <= LastFrame; ++k)
    {
      char* d = name + n + 7;
      int digits = 6;
      for (int v = k / 1000000; v > 0; v /= 10)
      {
        ++digits;
      }
      for (int i = digits - 1, v = k; i >= 0; --i, v /= 10)
      {
        d[i] = static_cast<char>('0' + v % 10);
      }
      std::memcpy(d + digits, ".png", 5);
      unlink(name);
    }
    rmdir(FrameFolder);
  }
  if (AssemblyFile[0])
  {
    unlink(AssemblyFile);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Outputs written under temporary names and renamed into place together, only when
// every one of them was written: a failing extra output replaces nothing.
struct OutputSet
{
  std::vector<std::pair<std::string, std::string>> Files; // (temporary, final)

  // The name to write `path` to now.
  std::string Add(const std::string& path)
  {
    const std::string temp = vtkIllustration::TemporaryFileName(path + ".pending" +
      path.substr(
        path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.')));
    this->Files.emplace_back(temp, path);
    Writing = 0;
    PendingFiles().push_back(temp);
    PendingFiles().push_back(vtkIllustration::TemporaryFileName(temp)); // the writer's own
    Writing = 1;
    return temp;
  }
  bool Commit(std::string& failed)
  {
    for (const auto& f : this->Files)
    {
      if (std::rename(f.first.c_str(), f.second.c_str()) != 0)
      {
        failed = f.second;
        this->Discard();
        return false;
      }
    }
    this->Files.clear();
    Writing = 0;
    PendingFiles().clear();
    return true;
  }
  void Discard()
  {
    for (const auto& f : this->Files)
    {
      std::remove(f.first.c_str());
      std::remove(vtkIllustration::TemporaryFileName(f.first).c_str());
    }
    this->Files.clear();
    Writing = 0;
    PendingFiles().clear();
  }
  ~OutputSet() { this->Discard(); }
};

// The pipeline of one drawing, its stages run one by one (for errors, progress and
// times per stage).
struct Drawing
{
  const Options& O;
  bool ShowProgress;
  vtkNew<ProgressPrinter> Progress;
  vtkNew<vtkIllustrationMeshReader> Meshes;
  // The glTF scenes, each with its node tree as hierarchy and its own time; the other
  // meshes are read by Meshes, static.
  std::vector<vtkSmartPointer<vtkIllustrationGLTFReader>> GLTFs;
  vtkIllustrationGLTFReader* GLTF = nullptr;        // the first scene with a camera, or the first
  vtkSmartPointer<vtkMultiBlockDataSet> WorldScene; // every object in world coordinates
  bool UseGLTF = false;
  bool GLTFCamera = false; // the view follows that scene's first camera
  // --material-colors: the objects' base colours (sRGB), applied after the document.
  std::vector<std::pair<std::string, std::array<double, 3>>> MaterialColors;
  vtkNew<vtkConnectedPartsFilter> Parts;
  vtkNew<vtkIllustrationView> View;
  vtkNew<vtkIllustrationObjectHierarchy> Hierarchy;
  vtkNew<vtkSceneSurfaceFilter> Surface;
  vtkNew<vtkFeatureLineExtractor> Extractor;
  vtkNew<vtkFeatureLineChainer> Chainer;
  vtkNew<vtkLineVisibilityFilter> Visibility;
  vtkNew<vtkIllustrativeEffectFilter> Effects;
  vtkNew<vtkLineStyleFilter> Strokes;
  vtkNew<vtkLineDrawingWriter> Writer;
  vtkNew<vtkIllustrationAnimation> Animation;
  vtkSmartPointer<vtkLineStyle> Style; // --style
  vtkAlgorithm* Lines = nullptr;       // the last 3D stage: visibility or effects
  bool HasEffects = false;
  std::map<std::string, double> Times;

  explicit Drawing(const Options& o)
    : O(o)
    , ShowProgress(!o.Quiet && isatty(STDERR_FILENO))
  {
  }

  // Update one algorithm; false with its error message.
  bool Run(vtkAlgorithm* algorithm, const char* stage, std::string& error)
  {
    vtkNew<MessageCatcher> catcher;
    const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, catcher);
    const unsigned long warnings = algorithm->AddObserver(vtkCommand::WarningEvent, catcher);
    unsigned long progress = 0;
    if (this->ShowProgress)
    {
      this->Progress->Stage = stage;
      this->Progress->Last = -1;
      progress = algorithm->AddObserver(vtkCommand::ProgressEvent, this->Progress);
    }
    algorithm->Update();
    algorithm->RemoveObserver(tag);
    algorithm->RemoveObserver(warnings);
    if (progress)
    {
      algorithm->RemoveObserver(progress);
    }
    error = catcher->Message;
    return error.empty();
  }

  // ---- Stage: the meshes as named objects (one per part with --split-parts). A single
  // glTF scene keeps its node tree as the object hierarchy and its own time.
  // The memory a drawing of the scene read will take at its peak, estimated from its
  // triangles (40 MiB and, from bench_scale.sh, 100 bytes a triangle for one drawing,
  // 87 to 83 measured; 230 for an animation, which keeps every stage's arrays; more for
  // the options that keep more per triangle), against what the system has available (or
  // --max-memory): a drawing that cannot fit fails here, with both numbers, instead of
  // being killed for memory halfway.
  int CheckMemory()
  {
    const double triangles = static_cast<double>(this->SceneTriangles());
    double perTriangle = this->O.Animate ? 230.0 : 100.0;
    perTriangle += this->O.SmoothContours || this->O.SuggestiveContours ? 20.0 : 0.0;
    perTriangle += this->O.SuggestiveContours ? 120.0 : 0.0;
    perTriangle += this->O.SplitParts ? 60.0 : 0.0;
    perTriangle += this->O.Intersections || this->O.SelfIntersections ? 50.0 : 0.0;
    const double need = (40.0 * 1048576.0 + perTriangle * triangles) *
      (this->O.Animate ? 1.25 : 1.0); // an animation keeps the previous frame's paths
    const bool given = this->O.Has("--max-memory");
    const double have = given ? this->O.MaxMemory * 1073741824.0 : AvailableMemory();
    if (!(have > 0) || need <= have)
    {
      return 0;
    }
    char text[400];
    std::snprintf(text, sizeof(text),
      "the drawing of %.3g million triangles needs about %.3g GiB of memory, and %.3g GiB %s "
      "(draw fewer objects with --only, or use a machine with more memory)",
      triangles / 1e6, need / 1073741824.0, have / 1073741824.0,
      given ? "are allowed (--max-memory)" : "are available");
    return Fail(JoinFiles(this->O.Meshes), text);
  }

  // The triangles read: the mesh files' (n - 2 for an n-gon) and the glTF scenes' (their
  // primitives).
  vtkIdType SceneTriangles()
  {
    if (this->ReadTriangles >= 0)
    {
      return this->ReadTriangles; // (the readers' outputs may be released since)
    }
    vtkIdType triangles = this->Meshes->GetNumberOfTriangles();
    for (const auto& r : this->GLTFs)
    {
      std::vector<vtkIllustration::SceneObject> objects;
      vtkIllustration::CollectObjects(r->GetOutput(), objects);
      for (const auto& object : objects)
      {
        triangles += object.Data->GetNumberOfPolys();
      }
    }
    return this->ReadTriangles = triangles;
  }
  vtkIdType ReadTriangles = -1; // SceneTriangles(), once counted
  size_t ReadObjects = 0;       // the scene's objects, from ReadSceneAndView

  // What the process can still take: the system's available memory, within the limit of
  // its control group (cgroup v2 or v1) when it has one; 0 when none can be read.
  static double AvailableMemory()
  {
    double available = 0;
    std::ifstream meminfo("/proc/meminfo");
    for (std::string key; meminfo >> key;)
    {
      double kb = 0;
      meminfo >> kb;
      if (key == "MemAvailable:")
      {
        available = kb * 1024.0;
        break;
      }
      meminfo.ignore(256, '\n');
    }
    auto number = [](const char* path, double& value)
    {
      std::ifstream in(path);
      std::string text;
      if (!(in >> text) || text == "max" ||
        text.find_first_not_of("0123456789") != std::string::npos)
      {
        return false;
      }
      value = std::stod(text);
      return true;
    };
    // The page cache the group holds is given back when needed: not counted as used.
    auto cached = [](const char* path, const char* key)
    {
      std::ifstream in(path);
      std::string name;
      double value = 0;
      while (in >> name >> value)
      {
        if (name == key)
        {
          return value;
        }
      }
      return 0.0;
    };
    double limit = 0, used = 0;
    bool group = false;
    if (number("/sys/fs/cgroup/memory.max", limit) && number("/sys/fs/cgroup/memory.current", used))
    {
      used -= cached("/sys/fs/cgroup/memory.stat", "file");
      group = true;
    }
    else if (number("/sys/fs/cgroup/memory/memory.limit_in_bytes", limit) &&
      number("/sys/fs/cgroup/memory/memory.usage_in_bytes", used))
    {
      used -= cached("/sys/fs/cgroup/memory/memory.stat", "total_cache");
      group = true;
    }
    if (group && limit < 1e18) // v1 reports "no limit" as a huge number
    {
      const double left = std::max(0.0, limit - std::max(0.0, used));
      available = available > 0 ? std::min(available, left) : left;
    }
    return available;
  }

  int ReadMeshes()
  {
    const std::vector<std::string>& meshes = this->O.Meshes;
    std::vector<std::string> scenes, others;
    for (const std::string& m : meshes)
    {
      (IsGLTF(m) && !this->O.SplitParts ? scenes : others).push_back(m);
    }
    this->UseGLTF = !scenes.empty();
    if (this->O.MaterialColors && !this->UseGLTF)
    {
      return UsageError("--material-colors needs a glTF scene (without --split-parts)");
    }
    if (this->O.Has("--time") && !this->UseGLTF)
    {
      return UsageError("--time sets the time of a glTF scene: give a .gltf or .glb file "
                        "(without --split-parts)");
    }
    if (this->O.Has("--animation") && !this->UseGLTF)
    {
      return UsageError("--animation selects an animation of a glTF scene: give a .gltf or "
                        ".glb file (without --split-parts)");
    }
    vtkNew<vtkMultiBlockDataSet> world;
    for (const std::string& file : scenes)
    {
      if (const int status = this->ReadGLTF(file, world))
      {
        return status;
      }
    }
    if (this->UseGLTF && !this->O.Animation.empty() && this->O.Animation != "none" &&
      !this->AnimationFound)
    {
      return UsageError("--animation '" + this->O.Animation.substr(0, 100) +
        "': " + this->AnimationChoices + " (or use none)");
    }
    if (this->UseGLTF)
    {
      this->GLTF = this->GLTFs.front();
      for (const auto& r : this->GLTFs)
      {
        if (r->GetNumberOfCameras() > 0)
        {
          this->GLTF = r;
          break;
        }
      }
      this->WorldScene = world;
    }
    if (others.empty())
    {
      return 0;
    }
    for (const std::string& m : others)
    {
      this->Meshes->AddFileName(m.c_str());
    }
    if (this->ShowProgress)
    {
      std::fprintf(stderr, "\rillustrate: %-10s", "read");
    }
    vtkNew<MessageCatcher> warnings; // the readers' warnings, passed on
    const unsigned long tag = this->Meshes->AddObserver(vtkCommand::WarningEvent, warnings);
    this->Meshes->Update();
    this->Meshes->RemoveObserver(tag);
    if (*this->Meshes->GetLastError())
    {
      if (this->ShowProgress)
      {
        std::fprintf(stderr, "\n");
      }
      return Fail(this->Meshes->GetErrorFileName(), this->Meshes->GetLastError());
    }
    this->Parts->SetInputConnection(this->Meshes->GetOutputPort());
    this->Surface->AddInputConnection(
      this->O.SplitParts ? this->Parts->GetOutputPort() : this->Meshes->GetOutputPort());
    if (this->O.SplitParts)
    {
      this->Parts->SetMinimumPartTriangles(static_cast<vtkIdType>(this->O.MinPartTriangles));
      std::string error;
      if (!this->Run(this->Parts, "parts", error))
      {
        return Fail(JoinFiles(others), "--split-parts: " + error);
      }
      auto* parts = vtkMultiBlockDataSet::SafeDownCast(this->Parts->GetOutputDataObject(0));
      if (parts && parts->GetNumberOfBlocks() == 0 && this->Parts->GetNumberOfDroppedParts() > 0)
      {
        return Fail(JoinFiles(others),
          "--min-part-triangles: every part has fewer than " +
            std::to_string(static_cast<long long>(this->O.MinPartTriangles)) + " triangles");
      }
    }
    else if (this->O.Has("--min-part-triangles"))
    {
      return UsageError("--min-part-triangles needs --split-parts (it drops small parts)");
    }
    if (this->UseGLTF) // the static meshes beside the scenes, for the named views
    {
      world->SetBlock(world->GetNumberOfBlocks(), this->Meshes->GetOutputDataObject(0));
    }
    return 0;
  }

  static bool IsGLTF(const std::string& path)
  {
    std::string ext = path.substr(
      path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
    std::transform(ext.begin(), ext.end(), ext.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
  }

  bool AnimationFound = false;  // --animation NAME|N matched some scene's animation
  std::string AnimationChoices; // what the scenes have, for the message when none did

  // One glTF scene: its reader (time, animation choice), hierarchy, material colours, and
  // its objects in world coordinates added to `world`.
  int ReadGLTF(const std::string& file, vtkMultiBlockDataSet* world)
  {
    auto reader = vtkSmartPointer<vtkIllustrationGLTFReader>::New();
    this->GLTFs.push_back(reader);
    vtkIllustrationGLTFReader* r = reader;
    r->SetFileName(file.c_str());
    if (!r->Load())
    {
      return Fail(file, r->GetLastError());
    }
    const std::string& a = this->O.Animation;
    if (a == "none")
    {
      r->SetActiveAnimation(-2);
    }
    else if (!a.empty())
    {
      char* end = nullptr;
      const long index = std::strtol(a.c_str(), &end, 10);
      const int named = r->FindAnimation(a.c_str());
      if (named >= 0)
      {
        r->SetActiveAnimation(named);
        this->AnimationFound = true;
      }
      else if (end && *end == '\0' && index >= 0 && index < r->GetNumberOfAnimations())
      {
        r->SetActiveAnimation(static_cast<int>(index));
        this->AnimationFound = true;
      }
      else
      {
        r->SetActiveAnimation(-2); // this scene has no such animation: its rest pose
        std::string names;
        for (int i = 0; i < r->GetNumberOfAnimations(); ++i)
        {
          names += (i ? ", " : "") + std::to_string(i) +
            (*r->GetAnimationName(i) ? std::string(" '") + r->GetAnimationName(i) + "'" : "");
        }
        this->AnimationChoices += std::string(this->AnimationChoices.empty() ? "" : "; ") + file +
          " has " + (names.empty() ? std::string("no animations") : "the animations " + names);
      }
    }
    r->SetTime(this->O.Animate ? 0.0 : this->O.Time);
    vtkNew<MessageCatcher> catcher;
    r->AddObserver(vtkCommand::WarningEvent, catcher);
    r->AddObserver(vtkCommand::ErrorEvent, catcher);
    r->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
    r->Update();
    if (*r->GetLastError())
    {
      return Fail(file, r->GetLastError());
    }
    r->FillObjectHierarchy(this->Hierarchy);
    if (this->O.MaterialColors)
    {
      // glTF's base colours are linear; drawings are in sRGB, as a viewer shows them.
      auto sRGB = [](double c)
      { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; };
      std::vector<vtkIllustration::SceneObject> objects;
      vtkIllustration::CollectObjects(r->GetOutput(), objects);
      for (const auto& object : objects)
      {
        double rgb[3];
        if (r->GetObjectColor(object.Name.c_str(), rgb))
        {
          this->MaterialColors.push_back(
            { object.Name, { sRGB(rgb[0]), sRGB(rgb[1]), sRGB(rgb[2]) } });
        }
      }
    }
    // The same scene in world coordinates frames the named views.
    vtkNew<vtkIllustrationGLTFReader> baked;
    baked->SetFileName(file.c_str());
    baked->SetActiveAnimation(r->GetActiveAnimation());
    baked->SetTime(r->GetTime());
    baked->BakeTransformsOn();
    baked->Update();
    world->SetBlock(world->GetNumberOfBlocks(), baked->GetOutput());
    this->Surface->AddInputConnection(r->GetOutputPort());
    return 0;
  }

  vtkDataObject* Scene()
  {
    if (this->UseGLTF)
    {
      return this->WorldScene;
    }
    return this->O.SplitParts ? this->Parts->GetOutputDataObject(0)
                              : this->Meshes->GetOutputDataObject(0);
  }

  // ---- Object patterns (shell wildcards on an object's name or its first part, the
  // file): --only and --exclude leave objects out of the drawing (no lines, hiding
  // nothing, not framed); --context objects occlude only their own lines and are drawn
  // faint (width x0.75, saturation x0.35, hidden lines omitted) where the document does
  // not say. A pattern that matches no object is an error.
  int ApplyPatterns(const std::vector<vtkIllustration::SceneObject>& objects)
  {
    if (this->O.Context.empty() && this->O.Only.empty() && this->O.Exclude.empty() &&
      this->O.Colors.empty() && this->O.Widths.empty() && this->O.LabelsFor.empty())
    {
      return 0;
    }
    // --color PATTERN=R,G,B and --width PATTERN=F: split at the last '='.
    struct Setting
    {
      std::string Pattern;
      double Value[3];
      bool Color;
    };
    std::vector<Setting> settings;
    for (const auto* list : { &this->O.Colors, &this->O.Widths })
    {
      const bool color = list == &this->O.Colors;
      for (const std::string& given : *list)
      {
        const size_t eq = given.find_last_of('=');
        Setting s{ eq == std::string::npos ? std::string() : given.substr(0, eq), { 0, 0, 0 },
          color };
        const std::string value = eq == std::string::npos ? std::string() : given.substr(eq + 1);
        if (s.Pattern.empty() ||
          !ParseNumbers(value, color ? 3 : 1, 0.0, color ? 1.0 : 1000.0, s.Value))
        {
          return UsageError(std::string(color ? "--color" : "--width") + " needs " +
            (color ? "PATTERN=R,G,B (each in [0, 1])" : "PATTERN=F (F in [0, 1000])") + ", got '" +
            given.substr(0, 200) + "'");
        }
        settings.push_back(s);
      }
    }
    auto matches = [](const std::string& pattern, const std::string& name)
    {
      const std::string file = name.substr(0, name.find('/'));
      return fnmatch(pattern.c_str(), name.c_str(), 0) == 0 ||
        fnmatch(pattern.c_str(), file.c_str(), 0) == 0;
    };
    std::vector<std::string> colorPatterns, widthPatterns;
    for (const Setting& s : settings)
    {
      (s.Color ? colorPatterns : widthPatterns).push_back(s.Pattern);
    }
    const std::vector<std::string>* lists[] = { &this->O.Only, &this->O.Exclude, &this->O.Context,
      &colorPatterns, &widthPatterns, &this->O.LabelsFor };
    for (const std::vector<std::string>* list : lists)
    {
      const char* option = list == &this->O.Only ? "--only"
        : list == &this->O.Exclude               ? "--exclude"
        : list == &this->O.Context               ? "--context"
        : list == &colorPatterns                 ? "--color"
        : list == &widthPatterns                 ? "--width"
                                                 : "--labels";
      for (const std::string& pattern : *list)
      {
        const bool any = std::any_of(objects.begin(), objects.end(),
          [&](const vtkIllustration::SceneObject& object)
          { return matches(pattern, object.Name); });
        if (!any)
        {
          std::string some;
          for (size_t i = 0; i < objects.size() && i < 3; ++i)
          {
            some += (i ? ", '" : "'") + objects[i].Name.substr(0, 60) + "'";
          }
          return UsageError(std::string(option) + " '" + pattern.substr(0, 200) +
            "' matches no object (the scene's objects: " + some +
            (objects.size() > 3 ? ", ...)" : ")"));
        }
      }
    }
    int shown = 0;
    for (const auto& object : objects)
    {
      const char* n = object.Name.c_str();
      auto anyOf = [&](const std::vector<std::string>& patterns)
      {
        return std::any_of(patterns.begin(), patterns.end(),
          [&](const std::string& p) { return matches(p, object.Name); });
      };
      if ((!this->O.Only.empty() && !anyOf(this->O.Only)) || anyOf(this->O.Exclude))
      {
        this->Hierarchy->SetVisibility(n, false);
        continue;
      }
      ++shown;
      if (anyOf(this->O.LabelsFor))
      {
        this->Writer->AddLabelObject(n);
      }
      for (const Setting& s : settings) // the command line wins over the document
      {
        if (matches(s.Pattern, object.Name))
        {
          if (s.Color)
          {
            this->Strokes->SetObjectColor(n, s.Value[0], s.Value[1], s.Value[2]);
          }
          else
          {
            this->Strokes->SetObjectWidth(n, s.Value[0]);
          }
        }
      }
      if (!anyOf(this->O.Context))
      {
        continue;
      }
      this->Hierarchy->SetOccludes(n, false);
      if (this->Strokes->GetObjectWidth(n) < 0)
      {
        this->Strokes->SetObjectWidth(n, 0.75);
      }
      if (this->Strokes->GetObjectSaturation(n) < 0)
      {
        this->Strokes->SetObjectSaturation(n, 0.35);
      }
      if (this->Strokes->GetObjectHiddenLineMode(n) < 0)
      {
        this->Strokes->SetObjectHiddenLineMode(n, vtkLineStyleFilter::HIDDEN_OMIT);
      }
    }
    if (!shown)
    {
      return UsageError("--only and --exclude leave no object to draw");
    }
    return 0;
  }

  // The scene as the view frames it: without the objects left out.
  vtkSmartPointer<vtkDataObject> Framed(const std::vector<vtkIllustration::SceneObject>& objects)
  {
    auto kept = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    bool all = true;
    for (const auto& object : objects)
    {
      if (this->Hierarchy->IsHidden(object.Name.c_str()))
      {
        all = false;
        continue;
      }
      kept->SetBlock(kept->GetNumberOfBlocks(), object.Data);
    }
    if (all)
    {
      return this->Scene();
    }
    return kept;
  }

  // ---- Stage: the scene document, then the view: options given on the command line
  // win over the document, the document over the defaults.
  int ReadSceneAndView()
  {
    std::vector<vtkIllustration::SceneObject> objects; // the scene's, by name
    vtkIllustration::CollectObjects(this->Scene(), objects);
    this->ReadObjects = objects.size();
    if (!this->O.LabelArray.empty()) // an object without it gets label 0 (a warning)
    {
      bool found = false;
      for (const auto& object : objects)
      {
        found |=
          object.Data->GetCellData()->GetAbstractArray(this->O.LabelArray.c_str()) != nullptr;
      }
      if (!found)
      {
        return UsageError(
          "--label-array: no object has a cell array '" + this->O.LabelArray.substr(0, 200) + "'");
      }
    }
    this->View->SetImageSize(static_cast<int>(this->O.Width), static_cast<int>(this->O.Height));
    this->View->SetDPI(this->O.DPI);
    bool documentCamera = false;
    if (!this->O.EffectsFile.empty())
    {
      vtkNew<vtkIllustrationSceneReader> reader;
      reader->SetFileName(this->O.EffectsFile.c_str());
      reader->SetEffectFilter(this->Effects);
      reader->SetStyleFilter(this->Strokes);
      reader->SetObjectHierarchy(this->Hierarchy);
      reader->SetView(this->View);
      reader->SetAnimation(this->Animation);
      reader->SetDrawingWriter(this->Writer);
      if (!reader->Read())
      {
        return Fail(this->O.EffectsFile, reader->GetLastError());
      }
      this->DocumentLabels = reader->GetHasLabels();
      // Settings for an object the scene does not have (a misspelt name) would do nothing.
      vtkNew<vtkStringArray> names;
      for (const auto& object : objects)
      {
        names->InsertNextValue(object.Name);
      }
      if (!reader->CheckObjectNames(names))
      {
        std::string why = reader->GetLastError();
        if (!this->O.SplitParts && why.find("/part ") != std::string::npos)
        {
          why += "; the parts of a mesh are objects only with --split-parts";
        }
        return Fail(this->O.EffectsFile, why);
      }
      this->HasEffects = reader->GetHasEffects();
      documentCamera = reader->GetHasCamera();
      if (this->O.Has("--size"))
      {
        this->View->SetImageSize(static_cast<int>(this->O.Width), static_cast<int>(this->O.Height));
      }
      if (this->O.Has("--dpi"))
      {
        this->View->SetDPI(this->O.DPI);
      }
    }
    if (const int status = this->ReadLabelNames(objects))
    {
      return status;
    }
    if (const int status = this->ApplyPatterns(objects))
    {
      return status;
    }
    if (this->O.Labels)
    {
      this->Writer->RemoveAllLabelObjects(); // --labels without a pattern: every object
    }
    this->LabelZoom = this->ZoomForLabels(objects);
    this->AnyContext = std::any_of(objects.begin(), objects.end(),
      [this](const vtkIllustration::SceneObject& object)
      { return !this->Hierarchy->GetOccludes(object.Name.c_str()); });
    for (const auto& mc : this->MaterialColors) // where the document gives no colour
    {
      double rgb[3];
      if (!this->Strokes->GetObjectColor(mc.first.c_str(), rgb))
      {
        this->Strokes->SetObjectColor(mc.first.c_str(), mc.second[0], mc.second[1], mc.second[2]);
      }
    }
    double bounds[6];
    const vtkSmartPointer<vtkDataObject> framed = this->Framed(objects);
    vtkMultiBlockDataSet::SafeDownCast(framed)->GetBounds(bounds);
    const bool turned = this->O.Has("--azimuth") || this->O.Has("--elevation") ||
      this->O.Has("--zoom") || this->O.Has("--orientation") || this->O.Has("--up");
    const bool named = this->O.CameraFile.empty() && !(documentCamera && !this->O.Has("--view")) &&
      !(this->UseGLTF && this->GLTF->GetNumberOfCameras() > 0 && !this->O.Has("--view"));
    if (turned && !named)
    {
      return UsageError("--orientation, --up, --azimuth, --elevation and --zoom turn a named "
                        "view (--view), not a camera from a file or a scene");
    }
    if (!this->O.CameraFile.empty())
    {
      vtkNew<vtkIllustrationSceneReader> reader;
      reader->SetFileName(this->O.CameraFile.c_str());
      if (!reader->ReadCamera(this->View->GetCamera()))
      {
        return Fail(this->O.CameraFile, reader->GetLastError());
      }
      this->View->ResetClippingRange(bounds);
    }
    else if (documentCamera && !this->O.Has("--view"))
    {
      this->View->ResetClippingRange(bounds);
    }
    else if (this->UseGLTF && this->GLTF->GetNumberOfCameras() > 0 && !this->O.Has("--view") &&
      this->GLTF->GetCamera(0, this->View->GetCamera()))
    {
      this->GLTFCamera = true; // the scene's own camera
      this->View->ResetClippingRange(bounds);
    }
    else
    {
      double dir[3], up[3];
      const std::string& orientation = this->O.Orientation;
      if (!vtkIllustrationView::GetNamedViewDirection(
            this->O.View.c_str(), orientation.c_str(), dir, up))
      {
        return UsageError("--view: unknown view '" + this->O.View.substr(0, 200) + "' (use " +
          (orientation.empty()
              ? std::string(vtkIllustrationView::GetNamedViews()) +
                ", or with --orientation LPS|RAS anterior, posterior, left, right, superior, "
                "inferior"
              : std::string("anterior, posterior, left, right, superior or inferior with "
                            "--orientation ") +
                orientation) +
          ")");
      }
      // Turn the direction towards the eye: azimuth about the view's up, then elevation
      // towards it; the view is then fitted to the scene from there.
      auto rotate = [](double v[3], const double axis[3], double degrees)
      {
        double q[4] = { vtkMath::RadiansFromDegrees(degrees), axis[0], axis[1], axis[2] };
        vtkMath::Normalize(q + 1); // RotateVectorByWXYZ takes a unit axis
        const double was[3] = { v[0], v[1], v[2] };
        vtkMath::RotateVectorByWXYZ(was, q, v);
      };
      if (this->O.Has("--up"))
      {
        std::copy(this->O.Up.begin(), this->O.Up.end(), up);
      }
      rotate(dir, up, this->O.Azimuth);
      double right[3];
      vtkMath::Cross(up, dir, right);
      rotate(dir, right, -this->O.Elevation);
      rotate(up, right, -this->O.Elevation);
      if (!vtkIllustrationView::CanLookAlong(dir, up))
      {
        return UsageError("--up must be neither zero nor along the view direction");
      }
      if (!this->View->FrameScene(dir, up, framed, this->O.Parallel))
      {
        return Fail(JoinFiles(this->O.Meshes),
          "the points cannot be framed: they lie too far apart (a camera that sees them all "
          "would lie beyond double precision) or too close together (VTK's camera stays 1e-20 "
          "or more from what it looks at); drawable models lie within +-1e18 and are more "
          "than about 1e-19 across (scale the model)");
      }
      // Labels need room beside the drawing: it takes the middle two thirds.
      const double zoom = this->O.Zoom * this->LabelZoom;
      if (zoom != 1.0)
      {
        this->View->GetCamera()->Zoom(zoom);
        this->View->ResetClippingRange(bounds);
      }
    }
    return 0;
  }

  // ---- Stage: connect the pipeline and set every option.
  void Connect()
  {
    const Options& o = this->O;
    this->Surface->SetLabelArrayName(o.LabelArray.empty() ? nullptr : o.LabelArray.c_str());
    this->Extractor->SetInputConnection(this->Surface->GetOutputPort());
    this->Extractor->SetView(this->View);
    this->Extractor->SetObjectHierarchy(this->Hierarchy);
    this->Extractor->SetCreaseAngle(o.Crease);
    this->Extractor->SetExtractContours(!o.NoContours);
    this->Extractor->SetExtractSmoothContours(o.SmoothContours);
    this->Extractor->SetExtractSuggestiveContours(o.SuggestiveContours);
    this->Extractor->SetExtractIntersections(o.Intersections || o.SelfIntersections);
    this->Extractor->SetIntersectionsWithinObjects(o.SelfIntersections);
    this->Extractor->SetExtractCreases(!o.NoCreases);
    this->Extractor->SetExtractBoundaries(!o.NoBoundaries);
    this->Extractor->SetExtractBorders(!o.NoBorders);
    this->Chainer->SetInputConnection(this->Extractor->GetOutputPort());
    this->Visibility->SetInputConnection(this->Chainer->GetOutputPort());
    this->Visibility->SetOccluderConnection(this->Surface->GetOutputPort());
    this->Visibility->SetView(this->View);
    this->Visibility->SetObjectHierarchy(this->Hierarchy);
    this->Effects->SetInputConnection(this->Visibility->GetOutputPort());
    this->Effects->SetSurfaceConnection(this->Surface->GetOutputPort());
    this->Effects->SetObjectHierarchy(this->Hierarchy);
    this->Effects->SetView(this->View);
    this->Lines = this->HasEffects ? static_cast<vtkAlgorithm*>(this->Effects)
                                   : static_cast<vtkAlgorithm*>(this->Visibility);
    if (this->Style)
    {
      this->Strokes->SetDefaultStyle(this->Style); // --style, over the document's
    }
    this->Strokes->SetInputConnection(this->Lines->GetOutputPort());
    this->Strokes->SetView(this->View);
    this->Strokes->SetObjectHierarchy(this->Hierarchy);
    this->Strokes->SetFrame(static_cast<int>(o.Frame));
    if (o.Has("--line-width") || o.EffectsFile.empty())
    {
      this->Strokes->SetLineWidth(o.LineWidth);
    }
    if (o.Has("--min-path-length") || o.EffectsFile.empty())
    {
      this->Strokes->SetMinimumPathLength(o.MinPathLength);
    }
    if (o.Has("--hidden") || o.EffectsFile.empty())
    {
      this->Strokes->SetHiddenLineMode(o.Hidden == "dashed" ? vtkLineStyleFilter::HIDDEN_DASHED
          : o.Hidden == "faint"                             ? vtkLineStyleFilter::HIDDEN_FAINT
          : o.Hidden == "dashed_faint" ? vtkLineStyleFilter::HIDDEN_DASHED_FAINT
                                       : vtkLineStyleFilter::HIDDEN_OMIT);
    }
    if (o.Has("--hidden-width") || o.EffectsFile.empty())
    {
      this->Strokes->SetHiddenWidthFactor(o.HiddenWidth);
    }
    if (o.Has("--through-context") || o.EffectsFile.empty())
    {
      this->Strokes->SetThroughContextOpacity(o.ThroughContext);
    }
    vtkLineStyle* style = this->Strokes->GetDefaultStyle();
    if (style && style->GetDash()[0] > 0 && style->GetDash()[1] > 0 &&
      this->Strokes->GetHiddenLineMode() == vtkLineStyleFilter::HIDDEN_DASHED &&
      this->Strokes->GetHiddenWidthFactor() == 1.0)
    {
      std::cerr << "illustrate: warning: the style's lines are dashed, and so are hidden "
                   "lines: visible and hidden lines look alike (use --hidden faint or "
                   "dashed_faint, or --hidden-width)"
                << std::endl;
    }
    this->Writer->SetInputConnection(this->Strokes->GetOutputPort());
    this->Writer->SetFileName(o.Output.c_str());
    this->Writer->SetView(this->View);
    this->Writer->SetBackgroundColor(o.Background.data());
    this->Writer->SetTransparentBackground(o.Transparent);
    this->Writer->SetLabels(this->LabelsWanted());
    // The command line wins over the document's "labels" section.
    this->Writer->SetLabelFontSize(this->LabelFontSize());
    if (o.Has("--label-font") || !this->DocumentLabels)
    {
      this->Writer->SetLabelFont(o.LabelFont.c_str());
    }
    if (o.Has("--label-side") || !this->DocumentLabels)
    {
      this->Writer->SetLabelSide(o.LabelSide == "left" ? vtkLineDrawingWriter::LABELS_LEFT
          : o.LabelSide == "right"                     ? vtkLineDrawingWriter::LABELS_RIGHT
                                                       : vtkLineDrawingWriter::LABELS_AUTO);
    }
    if (o.Transparent && o.Has("--background"))
    {
      std::cerr << "illustrate: warning: --transparent leaves the background out, so "
                   "--background has no effect"
                << std::endl;
    }
    if (o.Has("--through-context") && !this->AnyContext)
    {
      std::cerr << "illustrate: warning: --through-context has no effect: no object is a "
                   "context object (--context PATTERN, or \"occludes\": false in a scene "
                   "document)"
                << std::endl;
    }
  }

  // One drawing keeps less than an animation, for its peak memory (bench_scale.sh):
  // - the meshes as read are not needed once the scene surface is made, so VTK releases
  //   them after the surface's execution (the framing is done and the counts are kept);
  // - the surface holds no face normals (the extractor computes them, once) and vertex
  //   normals only for the contours that need them.
  // An animation keeps everything: the surface re-executes for the objects that move or
  // deform and copies the others, which must still be the objects it read, and the
  // extractor runs for every frame.
  void LeanOneDrawing()
  {
    this->Surface->ComputeCellNormalsOff();
    this->Surface->ReuseUnchangedObjectsOff(); // (it would hold the surface's arrays)
    this->Surface->SetComputePointNormals(this->O.SmoothContours || this->O.SuggestiveContours);
    this->SceneTriangles();
    this->WorldScene = nullptr; // glTF: the scene in world coordinates framed the view
    for (int i = 0; i < this->Surface->GetNumberOfInputConnections(0); ++i)
    {
      this->Surface->GetInputAlgorithm(0, i)->ReleaseDataFlagOn();
    }
    if (this->O.SplitParts) // the parts were made from the meshes already
    {
      this->Meshes->GetOutputDataObject(0)->ReleaseData();
    }
  }

  // One drawing, once the lines are extracted: visibility and the effects' scopes read
  // the surface's triangles and objects only, so they get a copy of it without the edge
  // topology (a third of it) and the surface's output is released. Should anything
  // need the lines again, the pipeline makes the surface again.
  void KeepOccludersOnly()
  {
    vtkPolyData* surface = this->Surface->GetOutput();
    this->SurfaceTriangles = surface->GetNumberOfPolys();
    vtkNew<vtkPolyData> occluders;
    occluders->ShallowCopy(surface);
    occluders->GetCellData()->RemoveArray(vtkIllustration::EdgeNeighborsArray);
    occluders->GetCellData()->RemoveArray(vtkIllustration::EdgeClassesArray);
    this->Visibility->SetOccluderData(occluders);
    this->Effects->SetSurfaceData(occluders);
    surface->ReleaseData();
  }
  vtkIdType SurfaceTriangles = -1; // the scene surface's, once it is released

  vtkIdType SurfaceTriangleCount()
  {
    return this->SurfaceTriangles >= 0 ? this->SurfaceTriangles
                                       : this->Surface->GetOutput()->GetNumberOfPolys();
  }

  // ---- Stage: run the stages in order, timing each.
  int Execute()
  {
    struct Step
    {
      vtkAlgorithm* Algorithm;
      const char* Stage;
      const char* Timer;
      std::string Where;
    };
    const std::string mesh = this->O.Meshes.size() == 1 ? this->O.Meshes[0] : "";
    std::vector<Step> steps = { { this->Surface, "scene", "extract", mesh },
      { this->Extractor, "extract", "extract", mesh }, { this->Chainer, "chain", "chain", "" },
      { this->Visibility, "visibility", "visibility", "" } };
    if (this->HasEffects)
    {
      steps.push_back({ this->Effects, "effects", "effects", this->O.EffectsFile });
    }
    // The strokes are for the drawing, --strokes and the counts of --stats; --lines
    // alone needs none.
    if (this->NeedsStrokes())
    {
      steps.push_back({ this->Strokes, "style", "style", "" });
    }
    const bool oneDrawing = !this->O.Animate;
    if (oneDrawing)
    {
      this->LeanOneDrawing();
    }
    // One view: BVHs of only the faces that can hide these lines (the same drawing).
    this->Visibility->SetCullOccluders(oneDrawing);
    for (const Step& s : steps)
    {
      std::string error;
      const auto t = Clock::now();
      if (!this->Run(s.Algorithm, s.Stage, error))
      {
        const std::string prefix = "Effect hierarchy: ";
        const size_t at = error.find(prefix);
        return Fail(s.Where, at != std::string::npos ? error.substr(at + prefix.size()) : error);
      }
      this->Times[s.Timer] += Seconds(t, Clock::now());
      if (oneDrawing && s.Algorithm == this->Chainer.Get())
      {
        this->KeepOccludersOnly();
      }
      ReturnFreedMemory();
    }
    this->Times["bvh_build"] = this->Visibility->GetBuildSeconds();
    return 0;
  }

  // Whether an object of the scene hides nothing (a context object): found with the
  // object patterns, from the one walk over the scene's objects.
  bool AnyContext = false;

  bool LabelsWanted() const
  {
    return this->O.Labels || !this->O.LabelsFor.empty() || this->DocumentLabels;
  }
  bool DocumentLabels = false; // the scene document has labels

  // The labels' font size: --label-size, or the document's, or the default.
  double LabelFontSize() const
  {
    return this->O.Has("--label-size") || !this->DocumentLabels ? this->O.LabelSize
                                                                : this->Writer->GetLabelFontSize();
  }

  // How much to shrink a named view so that the labels fit beside the drawing: room for
  // the longest label (its width estimated at 0.55 font sizes a character) and its gap
  // on each side, at most two thirds of the width for the drawing.
  double ZoomForLabels(const std::vector<vtkIllustration::SceneObject>& objects)
  {
    if (!this->LabelsWanted())
    {
      return 1.0;
    }
    size_t longest = 0;
    for (const auto& object : objects)
    {
      if (this->Hierarchy->IsHidden(object.Name.c_str()) ||
        (this->Writer->GetNumberOfLabelObjects() > 0 &&
          !this->Writer->IsLabelObject(object.Name.c_str())))
      {
        continue;
      }
      const char* text = this->Writer->GetObjectLabelText(object.Name.c_str());
      longest = std::max(
        longest, text ? std::strlen(text) : object.Name.size() - object.Name.find_last_of('/') - 1);
    }
    const double width = this->View->GetImageSize()[0];
    const double margin = (0.55 * longest + 1.5) * this->LabelFontSize();
    return std::max(0.25, std::min(0.68, (width - 2 * margin) / width));
  }
  double LabelZoom = 1.0;

  // --label-names FILE.csv: a header with the columns name (the text: underscores become
  // spaces) and file (a mesh file of one structure) or label (its number); an object is
  // named by a row whose name or file stem is the object's own name (its last path
  // element), or whose label is the number its name starts with ("11_left_caudate...").
  int ReadLabelNames(const std::vector<vtkIllustration::SceneObject>& objects)
  {
    if (this->O.LabelNames.empty())
    {
      return 0;
    }
    std::ifstream in(this->O.LabelNames);
    std::string line;
    if (!in || !std::getline(in, line))
    {
      return Fail(this->O.LabelNames, "cannot read the file");
    }
    auto split = [](std::string text)
    {
      std::vector<std::string> cells;
      if (!text.empty() && text.back() == '\r')
      {
        text.pop_back();
      }
      std::stringstream ss(text);
      std::string cell;
      while (std::getline(ss, cell, ','))
      {
        if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"')
        {
          cell = cell.substr(1, cell.size() - 2);
        }
        cells.push_back(cell);
      }
      return cells;
    };
    const std::vector<std::string> header = split(line);
    auto column = [&](const char* name)
    {
      const auto it = std::find(header.begin(), header.end(), name);
      return it == header.end() ? -1 : static_cast<int>(it - header.begin());
    };
    const int nameColumn = column("name"), fileColumn = column("file"),
              labelColumn = column("label");
    if (nameColumn < 0)
    {
      return Fail(this->O.LabelNames, "the first line names no 'name' column");
    }
    std::map<std::string, std::string> texts;    // name or file stem -> text
    std::map<std::string, std::string> byNumber; // label number -> text
    int row = 1;
    while (std::getline(in, line))
    {
      ++row;
      const std::vector<std::string> cells = split(line);
      if (cells.empty() || (cells.size() == 1 && cells[0].empty()))
      {
        continue;
      }
      if (static_cast<int>(cells.size()) <= nameColumn)
      {
        return Fail(this->O.LabelNames, "line " + std::to_string(row) + " has no name");
      }
      std::string text = cells[nameColumn];
      std::replace(text.begin(), text.end(), '_', ' ');
      texts[cells[nameColumn]] = text;
      if (fileColumn >= 0 && static_cast<int>(cells.size()) > fileColumn)
      {
        const std::string& f = cells[fileColumn];
        texts[f.substr(0, f.find_last_of('.'))] = text;
      }
      if (labelColumn >= 0 && static_cast<int>(cells.size()) > labelColumn &&
        !cells[labelColumn].empty())
      {
        byNumber[cells[labelColumn]] = text;
      }
    }
    int named = 0;
    for (const auto& object : objects)
    {
      const std::string last = object.Name.substr(object.Name.find_last_of('/') + 1);
      // "11_left_caudate_nucleus": label 11 (a glTF atlas names its nodes so).
      const size_t digits = last.find_first_not_of("0123456789");
      const std::string number = digits != std::string::npos && digits > 0 && last[digits] == '_'
        ? last.substr(0, digits).erase(0, std::min(last.find_first_not_of('0'), digits - 1))
        : std::string();
      const auto byName = texts.find(last);
      const auto byLabel = number.empty() ? byNumber.end() : byNumber.find(number);
      const std::string* text = byName != texts.end() ? &byName->second
        : byLabel != byNumber.end()                   ? &byLabel->second
                                                      : nullptr;
      if (text)
      {
        this->Writer->SetObjectLabelText(object.Name.c_str(), text->c_str());
        ++named;
      }
    }
    if (!named)
    {
      return Fail(this->O.LabelNames, "names none of the scene's objects");
    }
    return 0;
  }

  bool NeedsStrokes() const
  {
    return !this->O.Output.empty() || !this->O.StrokesFile.empty() || !this->O.StatsFile.empty();
  }

  // ---- Stage: the drawing (when asked for), then the extra outputs, each under a
  // temporary name of `out` (renamed into place by out.Commit() once every output is
  // written).
  int Write(OutputSet& out)
  {
    const auto t = Clock::now();
    // The writer's file: -o, or the frame's name in an animation; none for data alone.
    const std::string output = this->O.Output.empty() || !this->Writer->GetFileName()
      ? std::string()
      : std::string(this->Writer->GetFileName());
    if (this->ShowProgress)
    {
      std::fprintf(stderr, "\rillustrate: %-10s %s", "write",
        (!output.empty()                   ? output
            : !this->O.LinesFile.empty()   ? this->O.LinesFile
            : !this->O.StrokesFile.empty() ? this->O.StrokesFile
                                           : this->O.StatsFile)
          .c_str());
    }
    if (!output.empty())
    {
      if (const int status = this->WriteDrawing(output, out))
      {
        return status;
      }
    }
    vtkPolyData* lines = vtkPolyData::SafeDownCast(this->Lines->GetOutputDataObject(0));
    if (!this->O.LinesFile.empty() && !this->WriteVtp(lines, out.Add(this->O.LinesFile)))
    {
      return Fail(this->O.LinesFile, "cannot write the file");
    }
    if (!this->O.StrokesFile.empty() &&
      !this->WriteVtp(this->Strokes->GetOutput(), out.Add(this->O.StrokesFile)))
    {
      return Fail(this->O.StrokesFile, "cannot write the file");
    }
    this->Times["write"] = Seconds(t, Clock::now());
    if (this->ShowProgress)
    {
      std::fprintf(stderr, "\rillustrate: done %-40s\n", "");
    }
    return 0;
  }

  int WriteDrawing(const std::string& output, OutputSet& out)
  {
    const std::string temp = out.Add(output);
    this->Writer->SetFileName(temp.c_str());
    vtkNew<MessageCatcher> catcher;
    const unsigned long tag = this->Writer->AddObserver(vtkCommand::ErrorEvent, catcher);
    this->Writer->Write();
    this->Writer->RemoveObserver(tag);
    this->Writer->SetFileName(output.c_str());
    if (this->Writer->GetErrorCode() != 0 || *this->Writer->GetLastError())
    {
      if (this->ShowProgress)
      {
        std::fprintf(stderr, "\n");
      }
      std::string msg = this->Writer->GetLastError();
      for (const std::string& name : { temp, output })
      {
        const std::string prefix = name + ": ";
        if (msg.compare(0, prefix.size(), prefix) == 0)
        {
          msg = msg.substr(prefix.size());
        }
      }
      for (size_t at = msg.find(temp); at != std::string::npos; at = msg.find(temp))
      {
        msg.replace(at, temp.size(), output); // the user's file, not the temporary one
      }
      return Fail(output, msg.empty() ? catcher->Message : msg);
    }
    return 0;
  }

  // Lines or strokes with the camera and image size as field data.
  bool WriteVtp(vtkPolyData* data, const std::string& file)
  {
    vtkNew<vtkPolyData> copy;
    copy->ShallowCopy(data);
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(data->GetFieldData());
    auto addVec = [&](const char* name, const double* v, int n)
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->SetNumberOfComponents(n);
      a->InsertNextTuple(v);
      fd->AddArray(a);
    };
    vtkCamera* camera = this->View->GetCamera();
    addVec("CameraPosition", camera->GetPosition(), 3);
    addVec("CameraFocalPoint", camera->GetFocalPoint(), 3);
    addVec("CameraViewUp", camera->GetViewUp(), 3);
    const double angle = camera->GetViewAngle(), scale = camera->GetParallelScale(),
                 par = camera->GetParallelProjection();
    addVec("CameraViewAngle", &angle, 1);
    addVec("CameraParallelProjection", &par, 1);
    addVec("CameraParallelScale", &scale, 1);
    const double size[2] = { static_cast<double>(this->View->GetImageSize()[0]),
      static_cast<double>(this->View->GetImageSize()[1]) };
    addVec("ImageSize", size, 2);
    copy->SetFieldData(fd);
    const std::string temp = vtkIllustration::TemporaryFileName(file);
    vtkNew<vtkXMLPolyDataWriter> lw;
    lw->SetInputData(copy);
    lw->SetFileName(temp.c_str());
    lw->SetDataModeToAppended();
    lw->EncodeAppendedDataOff();
    // A write error (a full disk) leaves a cut file: it must not be renamed into place.
    if (!lw->Write() || lw->GetErrorCode() != 0 || std::rename(temp.c_str(), file.c_str()) != 0)
    {
      std::remove(temp.c_str());
      return false;
    }
    return true;
  }

  // ---- Stage: counts, lengths and times.
  int WriteStats(Clock::time_point start, OutputSet& out)
  {
    vtkPolyData* lines = vtkPolyData::SafeDownCast(this->Lines->GetOutputDataObject(0));
    vtkDataArray* vis = lines->GetCellData()->GetArray(vtkIllustration::VisibleArray);
    long visiblePieces = 0, hiddenPieces = 0, throughPieces = 0;
    for (vtkIdType c = 0; vis && c < vis->GetNumberOfTuples(); ++c)
    {
      (vis->GetComponent(c, 0) != 0.0 ? visiblePieces : hiddenPieces)++;
      throughPieces += vis->GetComponent(c, 0) == vtkIllustration::VISIBLE_THROUGH_CONTEXT ? 1 : 0;
    }
    nlohmann::ordered_json s;
    s["version"] = Version;
    s["meshes"] = this->O.Meshes;
    s["objects"] = this->ReadObjects;
    s["triangles"] = this->SceneTriangles();
    s["surface_triangles"] = this->SurfaceTriangleCount();
    s["image_size"] = { this->View->GetImageSize()[0], this->View->GetImageSize()[1] };
    s["feature_edges"] = this->Extractor->GetOutput()->GetNumberOfLines();
    {
      // The feature edges by type (the extractor's EdgeTypes names).
      nlohmann::ordered_json byType = nlohmann::ordered_json::object();
      vtkDataArray* types =
        this->Extractor->GetOutput()->GetCellData()->GetArray(vtkIllustration::EdgeTypeArray);
      std::map<int, long> counts;
      for (vtkIdType c = 0; types && c < types->GetNumberOfTuples(); ++c)
      {
        ++counts[static_cast<int>(types->GetComponent(c, 0))];
      }
      for (const auto& kv : counts)
      {
        byType[vtkFeatureLineExtractor::GetEdgeTypeName(kv.first)] = kv.second;
      }
      s["edge_types"] = byType;
    }
    s["paths"] = this->Chainer->GetOutput()->GetNumberOfLines();
    s["dropped_paths"] = this->Strokes->GetNumberOfDroppedPaths();
    s["dropped_parts"] = this->O.SplitParts ? this->Parts->GetNumberOfDroppedParts() : 0;
    s["pieces"] = lines->GetNumberOfLines();
    s["visible_pieces"] = visiblePieces;
    s["hidden_pieces"] = hiddenPieces;
    s["through_context_pieces"] = throughPieces;
    s["visible_length"] = LineLength(lines, -1);
    s["hidden_length"] = LineLength(lines, vtkIllustration::HIDDEN);
    // Of the visible lines, those seen through a context object (--context).
    s["through_context_length"] = LineLength(lines, vtkIllustration::VISIBLE_THROUGH_CONTEXT);
    s["rays"] = this->Visibility->GetNumberOfRays();
    s["traced_triangles"] = this->Visibility->GetLocator()->GetNumberOfTracedTriangles();
    s["threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
    nlohmann::ordered_json times;
    for (const char* key :
      { "read", "extract", "chain", "visibility", "bvh_build", "effects", "style", "write" })
    {
      times[key] = this->Times[key];
    }
    times["total"] = Seconds(start, Clock::now());
    s["time"] = times;
    const std::string file = this->O.StatsFile;
    const std::string temp = out.Add(file);
    std::ofstream os(temp);
    os << s.dump(2) << "\n";
    os.close();
    if (!os.good())
    {
      return Fail(file, "cannot write the file");
    }
    return 0;
  }
};

// The file a path names: its real path when it exists, else its folder's real path and
// its name ("" when the folder does not exist).
std::string Canonical(const std::string& path)
{
  if (char* real = realpath(path.c_str(), nullptr))
  {
    std::string r = real;
    std::free(real);
    return r;
  }
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  char* real = realpath(dir.empty() ? "/" : dir.c_str(), nullptr);
  if (!real)
  {
    return std::string();
  }
  std::string r = std::string(real) + "/" + path.substr(slash == std::string::npos ? 0 : slash + 1);
  std::free(real);
  return r;
}

// Outputs must not be inputs or each other, and their folders must exist and be
// writable: checked before anything is read, so that nothing is overwritten by mistake.
int CheckOutputs(const Options& o)
{
  std::vector<std::pair<std::string, std::string>> outputs;
  if (!o.Output.empty())
  {
    outputs.emplace_back("-o", o.Output);
  }
  if (!o.LinesFile.empty())
  {
    outputs.emplace_back("--lines", o.LinesFile);
  }
  if (!o.StrokesFile.empty())
  {
    outputs.emplace_back("--strokes", o.StrokesFile);
  }
  if (!o.StatsFile.empty())
  {
    outputs.emplace_back("--stats", o.StatsFile);
  }
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const std::string& m : o.Meshes)
  {
    inputs.emplace_back("a mesh", m);
  }
  for (const auto& in : { std::make_pair(std::string("--effects"), o.EffectsFile),
         std::make_pair(std::string("--camera"), o.CameraFile),
         std::make_pair(std::string("--style"), o.StyleName) })
  {
    if (!in.second.empty())
    {
      inputs.push_back(in);
    }
  }
  for (size_t i = 0; i < outputs.size(); ++i)
  {
    const std::string& path = outputs[i].second;
    const std::string c = Canonical(path);
    if (c.empty())
    {
      return Fail(path, "the folder does not exist");
    }
    const size_t slash = c.find_last_of('/');
    const std::string dir = slash == 0 ? "/" : c.substr(0, slash);
    if (access(dir.c_str(), W_OK) != 0)
    {
      return Fail(path, "the folder cannot be written (" + std::string(std::strerror(errno)) + ")");
    }
    struct stat st;
    if (stat(c.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    {
      return Fail(path, "exists and is not a regular file");
    }
    for (size_t j = 0; j < i; ++j)
    {
      if (Canonical(outputs[j].second) == c)
      {
        return Fail(path, "is given as both " + outputs[j].first + " and " + outputs[i].first);
      }
    }
    for (const auto& in : inputs)
    {
      if (Canonical(in.second) == c)
      {
        return Fail(path,
          "is given as both " + in.first + " and " + outputs[i].first +
            " (an input would be overwritten)");
      }
    }
  }
  return 0;
}

// Without a mesh on the command line, the scene document's "meshes" section names them.
int MeshesFromDocument(Options& o)
{
  if (!o.Meshes.empty())
  {
    return 0;
  }
  vtkNew<vtkIllustrationSceneReader> reader;
  reader->SetFileName(o.EffectsFile.c_str());
  if (!reader->ReadMeshFileNames())
  {
    return Fail(o.EffectsFile, reader->GetLastError());
  }
  for (int i = 0; i < reader->GetNumberOfMeshFileNames(); ++i)
  {
    o.Meshes.emplace_back(reader->GetMeshFileName(i));
  }
  if (o.Meshes.empty())
  {
    return UsageError(
      "no mesh file given, and " + o.EffectsFile.substr(0, 200) + " has no \"meshes\" section");
  }
  return 0;
}

// Checks that need no mesh: output names, the --style argument.
int CheckOptions(const Options& o, vtkSmartPointer<vtkLineStyle>& style)
{
  if (const int status = CheckOutputs(o))
  {
    return status;
  }
  if (!o.Output.empty() &&
    vtkLineDrawingWriter::GetFormatFromFileName(o.Output.c_str()) ==
      vtkLineDrawingWriter::UNKNOWN_FORMAT)
  {
    return Fail(o.Output, "unknown output extension (use .svg, .pdf, .eps, .png, .tif or .tiff)");
  }
  for (const std::string* f : { &o.LinesFile, &o.StrokesFile })
  {
    if (!f->empty() && (f->size() < 4 || f->substr(f->size() - 4) != ".vtp"))
    {
      return Fail(*f, "the --lines and --strokes files must end in .vtp");
    }
  }
  if (o.StyleName.empty())
  {
    return o.Has("--randomness")
      ? UsageError("--randomness needs --style (the randomness of a style's strokes)")
      : 0;
  }
  style = vtk::TakeSmartPointer(vtkLineStyle::NewNamedStyle(o.StyleName.c_str()));
  vtkNew<vtkIllustrationSceneReader> reader;
  if (!style)
  {
    reader->SetFileName(o.StyleName.c_str());
    style = vtk::TakeSmartPointer(reader->ReadStyle());
  }
  if (style)
  {
    if (o.Has("--randomness"))
    {
      style->SetRandomness(o.Randomness);
    }
    if (o.Has("--line-width"))
    {
      style->SetWidth(o.LineWidth); // the width of the style's strokes
    }
    return 0;
  }
  const std::string why = reader->GetLastError();
  return UsageError(why == "cannot open the file" ? "'" + o.StyleName.substr(0, 200) +
        "' is neither a style (" + vtkLineStyle::GetNamedStyles() + ") nor a readable style file"
                                                  : o.StyleName + ": " + why);
}
}

//------------------------------------------------------------------------------
int Fail(const std::string& where, const std::string& what)
{
  std::cerr << "illustrate: error: " << (where.empty() ? "" : where + ": ") << what << std::endl;
  return 1;
}

//------------------------------------------------------------------------------
int UsageError(const std::string& what)
{
  std::cerr << "illustrate: error: " << what << "\n(see 'illustrate --help')" << std::endl;
  return 2;
}

//------------------------------------------------------------------------------
namespace
{
// The frame file of `pattern` (one printf directive for an integer: %d, %04d, ...).
bool FrameName(const std::string& pattern, int frame, std::string& name)
{
  const size_t at = pattern.find('%');
  if (at == std::string::npos || pattern.find('%', at + 1) != std::string::npos)
  {
    return false;
  }
  size_t k = at + 1;
  while (k < pattern.size() && (std::isdigit(static_cast<unsigned char>(pattern[k]))))
  {
    ++k;
  }
  if (k >= pattern.size() || pattern[k] != 'd' || k - at > 4)
  {
    return false;
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), pattern.substr(at, k - at + 1).c_str(), frame);
  name = pattern.substr(0, at) + buf + pattern.substr(k + 1);
  return true;
}
}

// What both commands do first: files being written are removed on SIGINT/SIGTERM; a
// scene document given as an input is the --effects document; without a mesh, the
// document's "meshes" section names them.
int PrepareInputs(Options& options)
{
  std::signal(SIGINT, RemovePendingAndExit);
  std::signal(SIGTERM, RemovePendingAndExit);
  for (auto it = options.Meshes.begin(); it != options.Meshes.end();)
  {
    if (it->size() > 5 && it->substr(it->size() - 5) == ".json" && options.EffectsFile.empty())
    {
      options.EffectsFile = *it;
      it = options.Meshes.erase(it);
    }
    else
    {
      ++it;
    }
  }
  return MeshesFromDocument(options);
}

//------------------------------------------------------------------------------
// Whether a frame on disk ends as a whole file of its format does (--resume keeps only
// those: frames this program writes are renamed into place whole, others may not be).
bool LooksWhole(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  auto endsWith = [&](const std::string& tail)
  {
    size_t end = data.size();
    while (end > 0 && std::isspace(static_cast<unsigned char>(data[end - 1])))
    {
      --end;
    }
    return end >= tail.size() && data.compare(end - tail.size(), tail.size(), tail) == 0;
  };
  if (ext == ".svg")
  {
    return data.compare(0, 5, "<?xml") == 0 && endsWith("</svg>");
  }
  if (ext == ".png")
  {
    return data.size() > 20 && data.compare(0, 4, "\x89PNG") == 0 &&
      data.compare(data.size() - 8, 4, "IEND") == 0;
  }
  if (ext == ".pdf" || ext == ".eps")
  {
    return endsWith("%%EOF");
  }
  if (ext == ".tif" || ext == ".tiff")
  {
    return data.size() > 8 &&
      (data.compare(0, 4, std::string("II*\0", 4)) == 0 ||
        data.compare(0, 4, std::string("MM\0*", 4)) == 0);
  }
  return !data.empty();
}

//------------------------------------------------------------------------------
int Animate(const Options& given)
{
  Options options = given;
  if (const int status = PrepareInputs(options))
  {
    return status;
  }
  // An animated GIF or a video: PNG frames in a temporary folder beside it, assembled at
  // the end.
  const std::string gif = options.Output;
  bool animatedImage = false;
  for (const char* ext : { ".gif", ".mp4", ".webm" })
  {
    const size_t n = std::strlen(ext);
    animatedImage |= gif.size() > n && gif.compare(gif.size() - n, n, ext) == 0 &&
      gif.find('%') == std::string::npos;
  }
  std::string frameFolder;
  if (animatedImage)
  {
    if (options.Resume)
    {
      return UsageError("--resume keeps frame files; an animated GIF or a video has none "
                        "(write frames with a %04d pattern to resume)");
    }
    // Before any frame is drawn: a missing encoder would otherwise be found at the end.
    const std::string why = vtkLineDrawingWriter::CanWriteAnimatedImage(gif);
    if (!why.empty())
    {
      return Fail(gif, why);
    }
    const size_t slash = gif.find_last_of('/');
    std::string folder = (slash == std::string::npos ? std::string(".") : gif.substr(0, slash)) +
      "/.illustrate-frames-XXXXXX";
    std::vector<char> buf(folder.begin(), folder.end());
    buf.push_back('\0');
    if (!mkdtemp(buf.data()))
    {
      return Fail(
        gif, std::string("cannot make a folder for the frames (") + std::strerror(errno) + ")");
    }
    frameFolder = buf.data();
    options.Output = frameFolder + "/frame_%06d.png";
    CopyPath(FrameFolder, frameFolder); // removed, with its frames, if a signal ends us
    CopyPath(AssemblyFile, vtkIllustration::TemporaryFileName(gif));
  }
  // The frames of the temporary folder go when this returns, whatever happens.
  struct Cleanup
  {
    std::string Folder;
    std::vector<std::string> Files;
    ~Cleanup()
    {
      for (const std::string& f : this->Files)
      {
        std::remove(f.c_str());
      }
      if (!this->Folder.empty())
      {
        rmdir(this->Folder.c_str());
      }
    }
  } cleanup{ frameFolder, {} };
  std::string first;
  if (!FrameName(options.Output, 0, first))
  {
    return UsageError("the output of 'animate' is a frame pattern with one %d (or %04d), e.g. "
                      "frames/frame_%04d.svg, got '" +
      options.Output.substr(0, 200) + "'");
  }
  std::string gltfFile; // the first glTF scene among the inputs
  for (const std::string& m : options.Meshes)
  {
    if (gltfFile.empty() && Drawing::IsGLTF(m))
    {
      gltfFile = m;
    }
  }
  const bool gltf = !gltfFile.empty();
  if (options.EffectsFile.empty() && !gltf)
  {
    return UsageError("'animate' needs a scene document with an \"animation\" section "
                      "(--effects scene.json, or scene.json as an input) or an animated glTF "
                      "scene");
  }
  if (gltf && options.SplitParts)
  {
    return UsageError("--split-parts cannot animate a glTF scene (its objects are its nodes)");
  }
  vtkSmartPointer<vtkLineStyle> style;
  // The 3D lines and the strokes of every frame: frame patterns like the drawing's.
  const std::string linesPattern = options.LinesFile, strokesPattern = options.StrokesFile;
  Options check = options;
  check.Output = first;
  for (auto extra : { std::make_pair("--lines", &check.LinesFile),
         std::make_pair("--strokes", &check.StrokesFile) })
  {
    std::string name;
    if (!extra.second->empty() && !FrameName(*extra.second, 0, name))
    {
      return UsageError(std::string("in 'animate', ") + extra.first +
        " takes a frame pattern with one %d (or %04d), e.g. lines_%04d.vtp, got '" +
        extra.second->substr(0, 200) + "'");
    }
    if (!extra.second->empty())
    {
      *extra.second = name;
    }
  }
  if (!options.StatsFile.empty())
  {
    return UsageError("--stats is an option of 'render' (time a frame with 'render --time')");
  }
  if (const int status = CheckOptions(check, style))
  {
    return status;
  }
  if (options.Threads > 0)
  {
    vtkSMPTools::Initialize(static_cast<int>(options.Threads));
  }
  Drawing d(options);
  d.Style = style;
  int status = d.ReadMeshes();
  status = status ? status : d.CheckMemory();
  status = status ? status : d.ReadSceneAndView();
  if (status)
  {
    return status;
  }
  vtkIllustrationAnimation* a = d.Animation;
  bool deforms = false;
  for (const auto& r : d.GLTFs)
  {
    r->FillAnimation(a); // the scenes' own animations, after the document's tracks
    deforms |= r->GetHasDeformations();
  }
  if (a->GetNumberOfTracks() == 0 && !deforms)
  {
    return d.UseGLTF && options.EffectsFile.empty()
      ? Fail(gltfFile, "the glTF scene has no animation that moves anything")
      : Fail(options.EffectsFile,
          "the scene document has no animation (an \"animation\" section with tracks)");
  }
  if (options.Has("--fps"))
  {
    a->SetFrameRate(options.Fps);
  }
  d.Connect();
  a->SetEffectFilter(d.Effects);
  a->SetStyleFilter(d.Strokes);
  a->SetObjectHierarchy(d.Hierarchy);
  a->SetView(d.View);
  if (!a->Bind())
  {
    return Fail(
      options.EffectsFile.empty() ? options.Meshes[0] : options.EffectsFile, a->GetLastError());
  }
  // At most a million frames (11.5 hours at 24 frames/s): an end time far in the future
  // would otherwise render for ever.
  const double frameCount =
    std::floor((a->GetEffectiveEndTime() - a->GetStartTime()) * a->GetFrameRate() + 1e-9) + 1;
  if (!(frameCount <= 1e6))
  {
    char why[256];
    std::snprintf(why, sizeof(why),
      "the animation has %.6g frames (from %.6g s to %.6g s at %.6g frames/s); at most "
      "1000000 are made: lower the end time or --fps",
      frameCount, a->GetStartTime(), a->GetEffectiveEndTime(), a->GetFrameRate());
    return Fail(options.EffectsFile.empty() ? gltfFile : options.EffectsFile, why);
  }
  int from = 0, to = a->GetNumberOfFrames() - 1;
  if (!options.Frames.empty())
  {
    int x = 0, y = 0;
    char tail = 0;
    if (std::sscanf(options.Frames.c_str(), "%d:%d%c", &x, &y, &tail) != 2 || x < 0 || y < x)
    {
      return UsageError(
        "--frames must be A:B with 0 <= A <= B, got '" + options.Frames.substr(0, 200) + "'");
    }
    from = x;
    to = std::min(y, to);
    if (from > to)
    {
      return UsageError("--frames " + options.Frames + ": the animation has frames 0 to " +
        std::to_string(a->GetNumberOfFrames() - 1));
    }
  }
  const bool progress = !options.Quiet && isatty(STDERR_FILENO);
  d.ShowProgress = false; // one line per frame instead of one per stage
  // Contours follow the previous frame's parameterisation, so every frame is chained in
  // order from frame 0: the frames before --frames A and those --resume keeps are chained
  // (not drawn), and a partial or resumed render equals the same frames of a whole one.
  d.Chainer->FollowPreviousContoursOn();
  auto setFrame = [&](int frame)
  {
    if (!a->SetFrame(frame))
    {
      return false;
    }
    if (d.GLTFCamera && d.GLTF->GetCamera(0, d.View->GetCamera())) // a camera node may move
    {
      double bounds[6];
      vtkMultiBlockDataSet::SafeDownCast(d.Scene())->GetBounds(bounds);
      d.View->ResetClippingRange(bounds);
    }
    return true;
  };
  const std::string animationSource =
    options.EffectsFile.empty() ? options.Meshes[0] : options.EffectsFile;
  // A frame not drawn: its lines chained and, with labels, its labels placed (each
  // frame's anchors follow the frame before).
  auto followFrame = [&]()
  {
    if (!d.Writer->GetLabels())
    {
      d.Chainer->Update();
      return true;
    }
    return d.Writer->UpdateLabelHistory() >= 0;
  };
  for (int frame = 0; frame < from; ++frame)
  {
    if (!setFrame(frame))
    {
      return Fail(animationSource, a->GetLastError());
    }
    if (!followFrame())
    {
      return Fail(animationSource, d.Writer->GetLastError());
    }
  }
  const auto start = Clock::now();
  int written = 0, kept = 0;
  for (int frame = from; frame <= to; ++frame)
  {
    std::string name;
    FrameName(options.Output, frame, name);
    LastFrame = frame;
    if (!setFrame(frame))
    {
      return Fail(animationSource, a->GetLastError());
    }
    struct stat st;
    if (options.Resume && stat(name.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0 &&
      LooksWhole(name))
    {
      ++kept; // written whole before (frames are renamed into place when complete)
      if (!followFrame())
      {
        return Fail(animationSource, d.Writer->GetLastError());
      }
      continue;
    }
    d.Writer->SetFileName(name.c_str());
    if (!linesPattern.empty())
    {
      FrameName(linesPattern, frame, options.LinesFile);
    }
    if (!strokesPattern.empty())
    {
      FrameName(strokesPattern, frame, options.StrokesFile);
    }
    status = d.Execute();
    OutputSet out;
    status = status ? status : d.Write(out);
    std::string failed;
    if (!status && !out.Commit(failed))
    {
      status = Fail(
        failed, std::string("cannot rename the file into place (") + std::strerror(errno) + ")");
    }
    if (status)
    {
      return status;
    }
    ++written;
    if (animatedImage)
    {
      cleanup.Files.push_back(name);
    }
    if (progress)
    {
      const double seconds = Seconds(start, Clock::now());
      const double fps = written / std::max(seconds, 1e-9);
      std::fprintf(stderr, "\rillustrate: frame %d of %d-%d  %.1f frames/s  %.0f s left   ", frame,
        from, to, fps, (to - frame) / std::max(fps, 1e-9));
    }
  }
  if (progress)
  {
    std::fprintf(stderr, "\n");
  }
  if (animatedImage)
  {
    const std::string why =
      vtkLineDrawingWriter::WriteAnimatedImage(gif, cleanup.Files, a->GetFrameRate());
    if (!why.empty())
    {
      return Fail(gif, why);
    }
    std::cout << written << " frame(s) written: " << gif << std::endl;
    return 0;
  }
  std::cout << written << " frame(s) written" << (kept ? ", " + std::to_string(kept) + " kept" : "")
            << ": " << options.Output << std::endl;
  return 0;
}

//------------------------------------------------------------------------------
int Render(const Options& given)
{
  Options options = given;
  if (const int status = PrepareInputs(options))
  {
    return status;
  }
  vtkSmartPointer<vtkLineStyle> style;
  if (const int status = CheckOptions(options, style))
  {
    return status;
  }
  if (options.Threads > 0)
  {
    vtkSMPTools::Initialize(static_cast<int>(options.Threads));
  }
  const auto start = Clock::now();
  Drawing d(options);
  d.Style = style;
  int status = d.ReadMeshes();
  d.Times["read"] = Seconds(start, Clock::now());
  status = status ? status : d.CheckMemory();
  status = status ? status : d.ReadSceneAndView();
  if (status)
  {
    return status;
  }
  d.Connect();
  status = d.Execute();
  if (!status && d.SurfaceTriangleCount() == 0)
  {
    // Every face collapsed (zero area, or points that single precision cannot tell apart):
    // an empty drawing would look like success.
    return Fail(
      JoinFiles(options.Meshes), "no face of non-zero area to draw (every face is degenerate)");
  }
  OutputSet out;
  status = status ? status : d.Write(out);
  status = status || options.StatsFile.empty() ? status : d.WriteStats(start, out);
  std::string failed;
  if (!status && !out.Commit(failed))
  {
    status =
      Fail(failed, std::string("cannot rename the file into place (") + std::strerror(errno) + ")");
  }
  if (!status)
  {
    // The drawing's name, or without one the first data file's.
    for (const std::string* f :
      { &options.Output, &options.LinesFile, &options.StrokesFile, &options.StatsFile })
    {
      if (!f->empty())
      {
        std::cout << *f << std::endl;
        break;
      }
    }
  }
  return status;
}
}
