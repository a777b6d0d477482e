// SPDX-License-Identifier: BSD-3-Clause
// The command-line options of `illustrate`, parsed from one table.
#ifndef IllustrateOptions_h
#define IllustrateOptions_h

#include <array>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

namespace illustrate
{
struct Options
{
  std::vector<std::string> Meshes;
  std::vector<std::string> Context, Only, Exclude, LabelsFor; // object-name patterns
  std::vector<std::string> Colors, Widths;                    // PATTERN=VALUE
  std::string Output, View = "iso", CameraFile, Hidden = "omit", LinesFile, StatsFile, LabelArray,
                      EffectsFile, StyleName, StrokesFile, Frames, Animation, Orientation,
                      LabelSide = "auto", LabelFont = "sans-serif", LabelNames;
  double Frame = 0, Width = 1024, Height = 1024, DPI = 96, Crease = 60, LineWidth = 1.5,
         Threads = 0, MaxMemory = 0, Fps = 24, Time = 0, MinPathLength = 0, Azimuth = 0,
         Elevation = 0, Zoom = 1, HiddenWidth = 1, MinPartTriangles = 0, ThroughContext = 1,
         LabelSize = 12;
  bool Quiet = false, Parallel = false, SmoothContours = false, SplitParts = false,
       Intersections = false, SelfIntersections = false, SuggestiveContours = false, Labels = false,
       NoContours = false, NoCreases = false, NoBoundaries = false, NoBorders = false,
       Resume = false, MaterialColors = false, Transparent = false;
  double Randomness = 0;
  std::array<double, 3> Up{ { 0, 1, 0 } }, Background{ { 1, 1, 1 } };
  bool Animate = false;        // the animate command
  std::set<std::string> Given; // the options on the command line, by their long name

  bool Has(const std::string& option) const { return this->Given.count(option) > 0; }
};

/// `count` numbers separated by commas ("x,y,z"), each finite and in [min, max], into
/// `values`; false for anything else.
bool ParseNumbers(const std::string& text, int count, double min, double max, double* values);

/// The options' help text.
void PrintOptions(std::ostream& os);

/// Parse `args` (after the command word). Returns 0 on success, 1 when help was asked
/// for (and printed), 2 with `error` set for a usage error.
int ParseOptions(const std::vector<std::string>& args, Options& options, std::string& error);
}

#endif
