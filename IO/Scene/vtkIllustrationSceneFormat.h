// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationSceneFormat.h
 * @brief  Private to the SceneIO module: the JSON scene document format (version 1),
 *         shared by vtkIllustrationSceneReader and vtkIllustrationSceneWriter.
 *
 * Reading walks the classes' parameter tables (vtkIllustrationParameters.h): every
 * numeric key is read, checked and set through its table entry, so the readers hold
 * only the structure of the format (which sections and sub-objects exist) and the rules
 * of VTK's own classes (implicit functions, colour maps). Every failure is a Failure
 * whose message starts with the key path of the offending value, e.g.
 * "effects.children[1].radius: out of range (must be greater than 0)". Writing walks
 * the same tables. Not installed.
 */
#ifndef vtkIllustrationSceneFormat_h
#define vtkIllustrationSceneFormat_h

#include "vtkIllustrationParameters.h"
#include "vtkSmartPointer.h"

#include <nlohmann/json.hpp>

#include <set>
#include <stdexcept>
#include <string>

class vtkCamera;
class vtkIllustrationAnimation;
class vtkImplicitFunction;
class vtkIllustrativeEffect;
class vtkLineStyle;

namespace vtkIllustrationSceneFormat
{
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

/// The format version this code reads and writes.
constexpr int Version = 1;

/// The deepest nesting of effect groups, implicit functions and style morphs.
constexpr int MaximumDepth = 256;

/// A failure at a key path.
struct Failure : std::runtime_error
{
  Failure(const std::string& path, const std::string& what)
    : std::runtime_error(path.empty() ? Cut(what) : Cut(path) + ": " + Cut(what))
  {
  }
  /// A key path or message of at most 200 characters (a deep path keeps its end).
  static std::string Cut(const std::string& text)
  {
    return text.size() <= 200 ? text : "..." + text.substr(text.size() - 197);
  }
};

/// 'text' in quotes, cut to at most 200 characters.
std::string Quote(const std::string& text);

/// Parse a JSON file (a regular file only; trailing content after the value is an error).
/// Throws a Failure without a key path.
json ReadFile(const std::string& path);

/// Refuse keys of the object `j` (at `path`) that are not in `allowed`.
void Keys(const json& j, const std::string& path, const std::set<std::string>& allowed);

std::string String(const json& j, const std::string& path);

/// Read the parameters of `table` present in `j` onto `target` (and `node`); refuse
/// unknown keys (the table's, its nested objects', and `structural` are known).
void ReadTable(const json& j, const std::string& path, const vtkIllustration::ParameterTable& table,
  vtkObject* target, const std::string& node, const std::set<std::string>& structural);

/// The parameters of `table` on `target` (those stored), nested by key segments. A value
/// that the reader would refuse (out of its range) is an error at `path`.key: what is
/// written can always be read back.
void WriteTable(ordered_json& j, const std::string& path,
  const vtkIllustration::ParameterTable& table, vtkObject* target, const std::string& node);

/// A camera object (vtkIllustrationView::GetCameraParameters), checked as a whole.
void ReadCamera(const json& j, const std::string& path, vtkCamera* camera);
ordered_json WriteCamera(vtkCamera* camera, const std::string& path);

/// An effect (and its children) of the "effects" section.
vtkSmartPointer<vtkIllustrativeEffect> ReadEffect(
  const json& j, const std::string& path, int depth);
ordered_json WriteEffect(vtkIllustrativeEffect* effect, const std::string& path, int depth);

/// An implicit function: plane, sphere, cylinder, box, union, intersection, difference.
vtkSmartPointer<vtkImplicitFunction> ReadImplicit(
  const json& j, const std::string& path, int depth);
ordered_json WriteImplicit(vtkImplicitFunction* f, const std::string& path, int depth);

/// The "animation" section: frame rate, interval and keyframe tracks, read into
/// `animation` (its tracks replaced; targets are bound by the caller).
void ReadAnimation(const json& j, const std::string& path, vtkIllustrationAnimation* animation);
ordered_json WriteAnimation(vtkIllustrationAnimation* animation, const std::string& path);

/// A style: a library name, or an object on a "base" style or a "morph" of two.
vtkSmartPointer<vtkLineStyle> ReadStyle(const json& j, const std::string& path, int depth);
ordered_json WriteStyle(vtkLineStyle* style, const std::string& path);
}

#endif
