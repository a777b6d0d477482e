// SPDX-License-Identifier: BSD-3-Clause
#include "IllustrateOptions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace illustrate
{
namespace
{
enum Kind
{
  TEXT,   // a string
  FLAG,   // no value
  NUMBER, // a number in [Min, Max]
  WHOLE,  // a whole number in [Min, Max]
  SIZE,   // WxH, each in [Min, Max]
  CHOICE, // one of Choices
  LIST,   // a string, the option repeatable
  SOME,   // a flag with an optional string (--labels or --labels PATTERN), repeatable
  TRIPLE  // three numbers x,y,z, each in [Min, Max]
};

struct Spec
{
  const char* Name;
  const char* Alias;
  Kind Type;
  const char* Value; // what the value is, for help and errors
  const char* Help;
  std::string Options::*Text = nullptr;
  double Options::*Number = nullptr;
  bool Options::*Flag = nullptr;
  double Min = 0, Max = 0;
  std::vector<std::string> Choices = {};
  std::vector<std::string> Options::*List = nullptr;
  std::array<double, 3> Options::*Triple = nullptr;
};

const std::vector<Spec>& Specs()
{
  static const std::vector<Spec> specs = {
    { "--output", "-o", TEXT, "FILE",
      "the drawing to write (render: optional with --lines, --strokes or --stats)",
      &Options::Output },
    { "--view", nullptr, TEXT, "NAME", "front|back|left|right|top|bottom|iso (default iso; +Y up)",
      &Options::View },
    { "--camera", nullptr, TEXT, "CAM.json",
      "camera: {\"position\":[x,y,z],\"focal_point\":[x,y,z],\"view_up\":[x,y,z],\n"
      "                           \"view_angle\":30,\"parallel\":false,\"parallel_scale\":1}",
      &Options::CameraFile },
    { "--orientation", nullptr, CHOICE, "LPS|RAS",
      "the data's patient axes: --view then names anatomical views\n"
      "                           (anterior, posterior, left, right, superior, inferior)",
      &Options::Orientation, nullptr, nullptr, 0, 0, { "LPS", "RAS" } },
    { "--azimuth", nullptr, NUMBER, "DEG", "turn a named view about its up (default 0)", nullptr,
      &Options::Azimuth, nullptr, -360, 360 },
    { "--elevation", nullptr, NUMBER, "DEG", "then tilt it towards its up (default 0)", nullptr,
      &Options::Elevation, nullptr, -89, 89 },
    { "--zoom", nullptr, NUMBER, "F", "then enlarge it F times (default 1)", nullptr,
      &Options::Zoom, nullptr, 0.01, 100 },
    { "--up", nullptr, TRIPLE, "X,Y,Z", "the up of a named view, in place of its own", nullptr,
      nullptr, nullptr, -1e300, 1e300, {}, nullptr, &Options::Up },
    { "--parallel", nullptr, FLAG, "", "parallel projection for a named view", nullptr, nullptr,
      &Options::Parallel },
    { "--split-parts", nullptr, FLAG, "", "one object per connected part (e.g. each bone)", nullptr,
      nullptr, &Options::SplitParts },
    { "--size", nullptr, SIZE, "WxH", "image size in pixels (default 1024x1024)", nullptr, nullptr,
      nullptr, 1, 32768 },
    { "--dpi", nullptr, NUMBER, "N", "resolution (default 96): physical size is size/dpi", nullptr,
      &Options::DPI, nullptr, 1, 10000 },
    { "--crease", nullptr, NUMBER, "DEG", "crease angle between face normals (default 60)", nullptr,
      &Options::Crease, nullptr, 0, 180 },
    { "--smooth-contours", nullptr, FLAG, "", "also draw smooth contours (interpolated n.v = 0)",
      nullptr, nullptr, &Options::SmoothContours },
    { "--suggestive-contours", nullptr, FLAG, "",
      "also draw suggestive contours (radial curvature zero, DeCarlo 2003)", nullptr, nullptr,
      &Options::SuggestiveContours },
    { "--intersections", nullptr, FLAG, "", "also draw where objects pass through each other",
      nullptr, nullptr, &Options::Intersections },
    { "--self-intersections", nullptr, FLAG, "",
      "and where parts of one object do (implies --intersections)", nullptr, nullptr,
      &Options::SelfIntersections },
    { "--no-contours", nullptr, FLAG, "", "leave contours out", nullptr, nullptr,
      &Options::NoContours },
    { "--no-creases", nullptr, FLAG, "", "leave creases out", nullptr, nullptr,
      &Options::NoCreases },
    { "--no-boundaries", nullptr, FLAG, "", "leave boundaries out", nullptr, nullptr,
      &Options::NoBoundaries },
    { "--no-borders", nullptr, FLAG, "", "leave borders out", nullptr, nullptr,
      &Options::NoBorders },
    { "--label-array", nullptr, TEXT, "NAME", "cell array of part labels; borders between parts",
      &Options::LabelArray },
    { "--hidden", nullptr, CHOICE, "MODE", "omit|dashed|faint|dashed_faint (default omit)",
      &Options::Hidden, nullptr, nullptr, 0, 0, { "omit", "dashed", "faint", "dashed_faint" } },
    { "--hidden-width", nullptr, NUMBER, "F",
      "hidden lines F times as wide as visible ones (default 1)", nullptr, &Options::HiddenWidth,
      nullptr, 0, 10 },
    { "--through-context", nullptr, NUMBER, "F",
      "lines seen through a --context object F times as opaque (default 1)", nullptr,
      &Options::ThroughContext, nullptr, 0, 1 },
    { "--effects", nullptr, TEXT, "FILE.json",
      "a scene document: effects, styles, objects, camera (see the user guide)",
      &Options::EffectsFile },
    { "--style", nullptr, TEXT, "NAME|FILE.json",
      "line style: clean, sketchy, pen, calligraphic, dashed, or a file", &Options::StyleName },
    { "--frame", nullptr, WHOLE, "N",
      "render: frame number (seeds a style's randomness; default 0)", nullptr, &Options::Frame,
      nullptr, 0, 100000000 },
    { "--strokes", nullptr, TEXT, "FILE.vtp", "also write the styled strokes (image coordinates)",
      &Options::StrokesFile },
    { "--background", nullptr, TRIPLE, "R,G,B", "background colour, each in [0, 1] (default white)",
      nullptr, nullptr, nullptr, 0, 1, {}, nullptr, &Options::Background },
    { "--transparent", nullptr, FLAG, "", "no background (PNG, TIFF, SVG, PDF)", nullptr, nullptr,
      &Options::Transparent },
    { "--randomness", nullptr, NUMBER, "PX",
      "with --style: move its control vertices and path ends this far at random", nullptr,
      &Options::Randomness, nullptr, 0, 1000 },
    { "--line-width", nullptr, NUMBER, "W",
      "stroke width in px at the DPI, in every format (default 1.5;\n"
      "                           with --style, the style's width)",
      nullptr, &Options::LineWidth, nullptr, 0, 1000 },
    { "--min-part-triangles", nullptr, WHOLE, "N",
      "with --split-parts: leave out parts of fewer triangles (default 0)", nullptr,
      &Options::MinPartTriangles, nullptr, 0, 1e9 },
    { "--min-path-length", nullptr, NUMBER, "PX",
      "leave out paths whose image is shorter (scanner specks; default 0)", nullptr,
      &Options::MinPathLength, nullptr, 0, 1e6 },
    { "--only", nullptr, LIST, "PATTERN",
      "draw only the objects whose name (or file name) matches (repeatable)", nullptr, nullptr,
      nullptr, 0, 0, {}, &Options::Only },
    { "--exclude", nullptr, LIST, "PATTERN",
      "leave out the objects whose name (or file name) matches (repeatable)", nullptr, nullptr,
      nullptr, 0, 0, {}, &Options::Exclude },
    { "--color", nullptr, LIST, "PATTERN=R,G,B",
      "the lines of the matching objects in this colour (each in [0, 1]; repeatable)", nullptr,
      nullptr, nullptr, 0, 0, {}, &Options::Colors },
    { "--width", nullptr, LIST, "PATTERN=F",
      "the lines of the matching objects F times as wide (repeatable)", nullptr, nullptr, nullptr,
      0, 0, {}, &Options::Widths },
    { "--context", nullptr, LIST, "PATTERN",
      "objects whose name (or file name) matches are context: drawn faint,\n"
      "                           hiding nothing but their own lines (repeatable)",
      nullptr, nullptr, nullptr, 0, 0, {}, &Options::Context },
    { "--labels", nullptr, SOME, "[PATTERN]",
      "label every object, or those whose name (or file name) matches the\n"
      "                           pattern (repeatable; write --labels=PATTERN when a file\n"
      "                           has that name), with leader lines to their visible lines",
      nullptr, nullptr, &Options::Labels, 0, 0, {}, &Options::LabelsFor },
    { "--labels-for", nullptr, LIST, "PATTERN", "the same as --labels PATTERN", nullptr, nullptr,
      nullptr, 0, 0, {}, &Options::LabelsFor },
    { "--label-size", nullptr, NUMBER, "PX", "label font size (default 12)", nullptr,
      &Options::LabelSize, nullptr, 1, 1000 },
    { "--label-side", nullptr, CHOICE, "SIDE", "auto|left|right (default auto)",
      &Options::LabelSide, nullptr, nullptr, 0, 0, { "auto", "left", "right" } },
    { "--label-font", nullptr, TEXT, "FAMILY", "label font family (default sans-serif)",
      &Options::LabelFont },
    { "--label-names", nullptr, TEXT, "FILE.csv",
      "label texts: a CSV with a header naming the columns name (the text) and\n"
      "                           file or label (matched against the object names)",
      &Options::LabelNames },
    { "--lines", nullptr, TEXT, "FILE.vtp", "also write the 3D lines with their arrays",
      &Options::LinesFile },
    { "--stats", nullptr, TEXT, "FILE.json", "also write counts, lengths and time per stage",
      &Options::StatsFile },
    { "--threads", nullptr, WHOLE, "N", "number of threads (default: all cores)", nullptr,
      &Options::Threads, nullptr, 1, 1024 },
    { "--max-memory", nullptr, NUMBER, "GIB",
      "refuse, before the heavy stages, a drawing estimated to need more\n"
      "                           memory than this (default: what the system has available)",
      nullptr, &Options::MaxMemory, nullptr, 0.001, 1e6 },
    { "--quiet", "-q", FLAG, "", "no progress on stderr", nullptr, nullptr, &Options::Quiet },
    { "--frames", nullptr, TEXT, "A:B", "animate: frames A to B only (default: all)",
      &Options::Frames },
    { "--fps", nullptr, NUMBER, "N", "animate: frames per second (default: the scene's, or 24)",
      nullptr, &Options::Fps, nullptr, 0.001, 1000 },
    { "--animation", nullptr, TEXT, "NAME|N|none",
      "a glTF scene's animation to play (default: the first, and later ones\n"
      "                           that drive other nodes)",
      &Options::Animation },
    { "--material-colors", nullptr, FLAG, "",
      "a glTF scene: each object's lines in its material's base colour", nullptr, nullptr,
      &Options::MaterialColors },
    { "--time", nullptr, NUMBER, "SECONDS", "render: a glTF scene at this time (default 0)",
      nullptr, &Options::Time, nullptr, -1e9, 1e9 },
    { "--resume", nullptr, FLAG, "", "animate: keep frames already written", nullptr, nullptr,
      &Options::Resume },
  };
  return specs;
}

// The option named `name` (or its alias); null for none.
const Spec* FindSpec(const std::string& name)
{
  for (const Spec& s : Specs())
  {
    if (name == s.Name || (s.Alias && name == s.Alias))
    {
      return &s;
    }
  }
  return nullptr;
}

bool ParseNumber(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !s.empty() && std::isfinite(v);
}

std::string Number(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

// "--dpi must be a number from 1 to 10000"
std::string Expected(const Spec& s, const std::string& got)
{
  const std::string name = s.Name;
  switch (s.Type)
  {
    case NUMBER:
      return name + " must be a number from " + Number(s.Min) + " to " + Number(s.Max);
    case WHOLE:
      return name + " must be a whole number from " + Number(s.Min) + " to " + Number(s.Max);
    case SIZE:
      return name + " must be WxH with " + Number(s.Min) + " <= W, H <= " + Number(s.Max) +
        ", got '" + got.substr(0, 200) + "'";
    case CHOICE:
    {
      std::string all;
      for (size_t i = 0; i < s.Choices.size(); ++i)
      {
        all += (i == 0 ? "" : (i + 1 == s.Choices.size() ? " or " : ", ")) + s.Choices[i];
      }
      return name + " must be " + all;
    }
    default:
      return name + " needs " + std::string(s.Value);
  }
}
}

//------------------------------------------------------------------------------
bool ParseNumbers(const std::string& text, int count, double min, double max, double* values)
{
  size_t at = 0;
  for (int k = 0; k < count; ++k)
  {
    const bool last = k + 1 == count;
    const size_t comma = last ? std::string::npos : text.find(',', at);
    if (!last && comma == std::string::npos)
    {
      return false;
    }
    if (!ParseNumber(text.substr(at, last ? std::string::npos : comma - at), values[k]) ||
      values[k] < min || values[k] > max)
    {
      return false;
    }
    at = last ? text.size() : comma + 1;
  }
  return true;
}

//------------------------------------------------------------------------------
void PrintOptions(std::ostream& os)
{
  os << "options:\n";
  for (const Spec& s : Specs())
  {
    std::string head = s.Alias ? std::string(s.Alias) + ", " + s.Name : std::string("  ") + s.Name;
    if (*s.Value)
    {
      head += std::string(" ") + s.Value;
    }
    os << "  " << head << std::string(head.size() < 25 ? 25 - head.size() : 1, ' ') << s.Help
       << "\n";
  }
  os << "  -h, --help               this text;  --version  the version\n";
}

//------------------------------------------------------------------------------
int ParseOptions(const std::vector<std::string>& args, Options& o, std::string& error)
{
  for (size_t i = 0; i < args.size(); ++i)
  {
    std::string a = args[i];
    if (a == "-h" || a == "--help")
    {
      return 1;
    }
    // --name=value: the value given with the option.
    std::string inlineValue;
    bool hasInline = false;
    const size_t equals = a.find('=');
    if (a.compare(0, 2, "--") == 0 && equals != std::string::npos)
    {
      inlineValue = a.substr(equals + 1);
      a = a.substr(0, equals);
      hasInline = true;
    }
    const Spec* spec = FindSpec(a);
    if (!spec && hasInline)
    {
      error = "unknown option '" + a.substr(0, 200) + "'";
      return 2;
    }
    if (spec && hasInline && spec->Type == FLAG)
    {
      error = std::string(spec->Name) + " takes no value";
      return 2;
    }
    if (!spec)
    {
      if (!a.empty() && a[0] == '-')
      {
        error = "unknown option '" + a.substr(0, 200) + "'";
        return 2;
      }
      o.Meshes.push_back(a);
      continue;
    }
    if (o.Given.count(spec->Name) && spec->Type != FLAG && spec->Type != LIST && spec->Type != SOME)
    {
      error = std::string(spec->Name) + " is given twice (the last would silently win)";
      return 2;
    }
    // Options of the other command are errors, not silently ignored.
    const std::string help = spec->Help;
    if (help.compare(0, 8, "animate:") == 0 && !o.Animate)
    {
      error = std::string(spec->Name) + " is an option of 'animate', not of 'render'";
      return 2;
    }
    if (help.compare(0, 7, "render:") == 0 && o.Animate)
    {
      error = std::string(spec->Name) + " is an option of 'render' (an animation sets each " +
        "frame's time and style frame itself)";
      return 2;
    }
    o.Given.insert(spec->Name);
    if (spec->Type == FLAG)
    {
      o.*(spec->Flag) = true;
      continue;
    }
    if (spec->Type == SOME)
    {
      // The next argument is the pattern unless it is an option or a file (an input).
      std::string v = inlineValue;
      if (!hasInline && i + 1 < args.size() && !args[i + 1].empty() && args[i + 1][0] != '-' &&
        !std::ifstream(args[i + 1]).good())
      {
        v = args[++i];
      }
      else if (!hasInline)
      {
        o.*(spec->Flag) = true; // no pattern: every object
        continue;
      }
      if (v.empty())
      {
        error = std::string(spec->Name) + "= needs a pattern";
        return 2;
      }
      (o.*(spec->List)).push_back(v);
      continue;
    }
    if (i + 1 >= args.size() && !hasInline)
    {
      const bool text = spec->Type == TEXT || spec->Type == LIST;
      error = text || spec->Type == CHOICE ? std::string(spec->Name) + " needs " +
          (text ? "a value (" + std::string(spec->Value) + ")" : spec->Value)
                                           : Expected(*spec, "");
      return 2;
    }
    const std::string v = hasInline ? inlineValue : args[++i];
    // "--effects --quiet": the option's value is missing, not "--quiet".
    const bool isOption = !hasInline && FindSpec(v) != nullptr;
    const bool text = spec->Type == TEXT || spec->Type == LIST;
    if (isOption || (text && v.empty()))
    {
      error = std::string(spec->Name) + " needs " +
        (text ? "a value (" + std::string(spec->Value) + ")" : spec->Value) +
        (v.empty() ? std::string(", not an empty one") : ", not the option " + v);
      return 2;
    }
    double x = 0;
    switch (spec->Type)
    {
      case TEXT:
        o.*(spec->Text) = v;
        break;
      case LIST:
        (o.*(spec->List)).push_back(v);
        break;
      case TRIPLE:
      {
        std::array<double, 3> t{};
        if (!ParseNumbers(v, 3, spec->Min, spec->Max, t.data()))
        {
          error = std::string(spec->Name) + " needs " + spec->Value + " (three numbers" +
            (spec->Min == 0 && spec->Max == 1 ? " in [0, 1]" : "") + "), got '" + v.substr(0, 200) +
            "'";
          return 2;
        }
        o.*(spec->Triple) = t;
        break;
      }
      case CHOICE:
        if (std::find(spec->Choices.begin(), spec->Choices.end(), v) == spec->Choices.end())
        {
          error = Expected(*spec, v);
          return 2;
        }
        o.*(spec->Text) = v;
        break;
      case NUMBER:
      case WHOLE:
        if (!ParseNumber(v, x) || x < spec->Min || x > spec->Max ||
          (spec->Type == WHOLE && x != std::floor(x)))
        {
          error = Expected(*spec, v);
          return 2;
        }
        o.*(spec->Number) = x;
        break;
      case SIZE:
      {
        const size_t cross = v.find('x');
        double w = 0, h = 0;
        if (cross == std::string::npos || !ParseNumber(v.substr(0, cross), w) ||
          !ParseNumber(v.substr(cross + 1), h) || w != std::floor(w) || h != std::floor(h) ||
          w < spec->Min || h < spec->Min || w > spec->Max || h > spec->Max)
        {
          error = Expected(*spec, v);
          return 2;
        }
        o.Width = w;
        o.Height = h;
        break;
      }
      default:
        break;
    }
  }
  bool document = !o.EffectsFile.empty();
  for (const std::string& m : o.Meshes)
  {
    document |= m.size() > 5 && m.compare(m.size() - 5, 5, ".json") == 0;
  }
  if (o.Meshes.empty() && !document)
  {
    error = "no mesh file given (or a scene document with a \"meshes\" section)";
    return 2;
  }
  // render may write data alone: the lines, the strokes or the statistics, no drawing.
  const bool data = !o.LinesFile.empty() || !o.StrokesFile.empty() || !o.StatsFile.empty();
  if (o.Output.empty() && (o.Animate || !data))
  {
    error = o.Animate ? "no output file given (-o FILE)"
                      : "no output file given (-o FILE, or --lines, --strokes or --stats alone)";
    return 2;
  }
  return 0;
}
}
