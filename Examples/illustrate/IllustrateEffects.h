// SPDX-License-Identifier: BSD-3-Clause
// The `--effects` scene file of `illustrate`: an effect hierarchy and attribute ranges
// in JSON (format version 1, documented in Docs/UserGuide.md, "Effects file").
#ifndef IllustrateEffects_h
#define IllustrateEffects_h

#include <nlohmann/json_fwd.hpp>

#include <string>

class vtkCamera;
class vtkIllustrativeEffectFilter;
class vtkIllustrationObjectHierarchy;
class vtkLineStyle;
class vtkLineStyleFilter;

namespace illustrate
{
/// Read a scene file once and configure the stages from it: the effect hierarchy,
/// attribute ranges and colours (`effects`), the styles and per-object settings
/// (`strokes`), and the object hierarchy from the objects' "parent" keys. `viewCamera` is
/// the drawing's camera (for depth cues). `hasEffects` and `hasStyles` tell which parts
/// the file has. Returns false with a reason that starts with the key path of the
/// offending value (e.g. "effects.children[1].radius: out of range").
bool ReadSceneFile(const std::string& path, vtkCamera* viewCamera, vtkIllustrativeEffectFilter* effects,
  vtkLineStyleFilter* strokes, vtkIllustrationObjectHierarchy* hierarchy, bool& hasEffects,
  bool& hasStyles, std::string& error);

/// Parse a JSON file; false with a one-line reason.
bool ReadJsonFile(const std::string& path, nlohmann::json& j, std::string& error);

/// `--style`: a library name ("clean", "sketchy", "calligraphic", "dashed") or a style
/// JSON file. The caller owns the result; nullptr with a reason on failure.
vtkLineStyle* MakeStyle(const std::string& nameOrFile, std::string& error);
}

#endif
