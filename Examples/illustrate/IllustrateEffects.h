// SPDX-License-Identifier: BSD-3-Clause
// The `--effects` scene file of `illustrate`: an effect hierarchy and attribute ranges
// in JSON (format version 1, documented in Docs/UserGuide.md, "Effects file").
#ifndef IllustrateEffects_h
#define IllustrateEffects_h

#include <string>

class vtkCamera;
class vtkIllustrativeEffectFilter;

namespace illustrate
{
/// Read `path` and configure `filter` (effect hierarchy, attribute ranges, colours).
/// `viewCamera` is the drawing's camera (for depth cues). Returns false with a reason
/// that starts with the key path of the offending value (e.g.
/// "effects.children[1].radius: must be a positive number").
bool ReadEffects(const std::string& path, vtkCamera* viewCamera, vtkIllustrativeEffectFilter* filter,
  std::string& error);
}

#endif
