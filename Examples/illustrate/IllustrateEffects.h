// SPDX-License-Identifier: BSD-3-Clause
// The `--effects` scene file of `illustrate`: an effect hierarchy and attribute ranges
// in JSON (format version 1, documented in Docs/UserGuide.md, "Effects file").
#ifndef IllustrateEffects_h
#define IllustrateEffects_h

#include <string>

class vtkCamera;
class vtkIllustrativeEffectFilter;
class vtkIllustrationObjectHierarchy;
class vtkLineStyle;
class vtkLineStyleFilter;

namespace illustrate
{
/// Read `path` and configure `filter` (effect hierarchy, attribute ranges, colours).
/// `viewCamera` is the drawing's camera (for depth cues). A file without an "effects"
/// section configures nothing (it may hold only styles). Returns false with a reason
/// that starts with the key path of the offending value (e.g.
/// "effects.children[1].radius: must be a positive number").
bool ReadEffects(const std::string& path, vtkCamera* viewCamera, vtkIllustrativeEffectFilter* filter,
  std::string& error);

/// The "styles" and "objects" sections of a scene file, if any, applied to `strokes`;
/// the objects' "parent" keys fill `hierarchy`. Returns false with a key-path reason;
/// `found` tells whether the file had styles or per-object settings.
bool ReadStyles(const std::string& path, vtkLineStyleFilter* strokes,
  vtkIllustrationObjectHierarchy* hierarchy, bool& found, std::string& error);

/// `--style`: a library name ("clean", "sketchy", "calligraphic", "dashed") or a style
/// JSON file. The caller owns the result; nullptr with a reason on failure.
vtkLineStyle* MakeStyle(const std::string& nameOrFile, std::string& error);
}

#endif
