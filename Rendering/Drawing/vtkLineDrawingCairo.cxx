// SPDX-License-Identifier: BSD-3-Clause
// The Cairo back end of vtkLineDrawingWriter: PDF and EPS pages (points, scaled from
// pixels by 72 / DPI) and anti-aliased raster images, written as PNG or TIFF by
// vtkLineDrawingRaster.cxx. Animated GIFs are assembled by the OpenImageIO plug-in
// (vtkIllustrationRasterIO.cxx, loaded on first use).
#include "vtkIllustrationFiles.h"
#include "vtkLineDrawingLayers.h"
#include "vtkLineDrawingWriter.h"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>

namespace vtkLineDrawing
{
namespace
{
// Cairo writes the time of the run as %%CreationDate: put SOURCE_DATE_EPOCH there, or
// leave the comment out (it is optional in DSC).
bool SetPostScriptDate(const std::string& path, std::string& error)
{
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb"))
  {
    char buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0)
    {
      text.append(buf, n);
    }
    std::fclose(f);
  }
  const size_t at = text.find("%%CreationDate:");
  if (at == std::string::npos || at > 4096)
  {
    return true;
  }
  const size_t end = text.find('\n', at);
  if (end == std::string::npos)
  {
    return true;
  }
  const std::string date = vtkIllustration::DocumentDate("%a %b %d %H:%M:%S %Y");
  text.replace(at, end + 1 - at, date.empty() ? std::string() : "%%CreationDate: " + date + "\n");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(text.data(), 1, text.size(), f) != text.size())
  {
    error = std::string("cannot rewrite the EPS header: ") + std::strerror(errno);
    if (f)
    {
      std::fclose(f);
    }
    return false;
  }
  if (std::fclose(f) != 0)
  {
    error = std::string("cannot rewrite the EPS header: ") + std::strerror(errno);
    return false;
  }
  return true;
}

class CairoCanvas : public Canvas
{
public:
  explicit CairoCanvas(cairo_t* cr)
    : CR(cr)
  {
  }
  void BeginGroup(const std::string&, const std::string&) override {}
  void EndGroup() override {}
  void StrokePolyline(const std::vector<P2>& pts, double width, const RGBA& c, const double dash[2],
    double dashOffset, bool butt) override
  {
    cairo_new_path(this->CR);
    cairo_move_to(this->CR, pts[0].X, pts[0].Y);
    for (size_t i = 1; i < pts.size(); ++i)
    {
      cairo_line_to(this->CR, pts[i].X, pts[i].Y);
    }
    cairo_set_source_rgba(this->CR, c.R, c.G, c.B, c.A);
    cairo_set_line_width(this->CR, width);
    cairo_set_line_cap(this->CR, butt ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(this->CR, CAIRO_LINE_JOIN_ROUND);
    cairo_set_dash(this->CR, dash[0] > 0 ? dash : nullptr, dash[0] > 0 ? 2 : 0, dashOffset);
    cairo_stroke(this->CR);
  }
  void Text(const P2& at, const std::string& text, const std::string& font, double size,
    const RGBA& c) override
  {
    cairo_new_path(this->CR);
    cairo_select_font_face(
      this->CR, font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(this->CR, size);
    cairo_set_source_rgba(this->CR, c.R, c.G, c.B, c.A);
    cairo_move_to(this->CR, at.X, at.Y);
    cairo_show_text(this->CR, text.c_str());
    cairo_new_path(this->CR);
  }
  void FillOutline(const Outline& o, const RGBA& c) override
  {
    cairo_new_path(this->CR);
    for (const auto& q : o.Quads)
    {
      cairo_move_to(this->CR, q[0].X, q[0].Y);
      for (int k = 1; k < 4; ++k)
      {
        cairo_line_to(this->CR, q[k].X, q[k].Y);
      }
      cairo_close_path(this->CR);
    }
    for (const auto& d : o.Discs)
    {
      cairo_new_sub_path(this->CR);
      cairo_arc(this->CR, d.first.X, d.first.Y, d.second, 0.0, 2.0 * M_PI);
      cairo_close_path(this->CR);
    }
    cairo_set_fill_rule(this->CR, CAIRO_FILL_RULE_WINDING);
    cairo_set_source_rgba(this->CR, c.R, c.G, c.B, c.A);
    cairo_fill(this->CR);
  }

private:
  cairo_t* CR;
};

// The raster plug-in, loaded once, from the folder of this library first, then from
// the loader's search path; its functions by name.
void* RasterPlugin(std::string& error)
{
  static std::once_flag once;
  static void* handle = nullptr;
  static std::string loadError;
  std::call_once(once,
    []
    {
      const char* name = "libvtkIllustrationRasterIO.so";
      Dl_info info;
      if (dladdr(reinterpret_cast<void*>(&RasterPlugin), &info) && info.dli_fname)
      {
        std::string self = info.dli_fname;
        const size_t slash = self.find_last_of('/');
        if (slash != std::string::npos)
        {
          handle = dlopen((self.substr(0, slash + 1) + name).c_str(), RTLD_NOW | RTLD_LOCAL);
        }
      }
      if (!handle)
      {
        handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      }
      if (!handle)
      {
        const char* why = dlerror();
        loadError = std::string("cannot load the raster writer (") + (why ? why : name) + ")";
      }
    });
  error = loadError;
  return handle;
}

template <typename Function>
Function RasterFunction(const char* symbol, std::string& error)
{
  void* handle = RasterPlugin(error);
  if (!handle)
  {
    return nullptr;
  }
  auto f = reinterpret_cast<Function>(dlsym(handle, symbol));
  if (!f)
  {
    error = std::string("the raster writer plug-in has no ") + symbol;
  }
  return f;
}

using WriteAnimationFunction = int (*)(const char*, int, const char* const*, double, char*, int);

// Cairo's premultiplied ARGB32 to straight RGB(A) bytes, rows top to bottom.
std::vector<unsigned char> Pixels(cairo_surface_t* surface, int width, int height, int channels)
{
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * channels);
  for (int y = 0; y < height; ++y)
  {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < width; ++x)
    {
      const uint32_t v = row[x];
      const unsigned a = (v >> 24) & 0xff;
      unsigned r = (v >> 16) & 0xff, g = (v >> 8) & 0xff, b = v & 0xff;
      if (channels == 4 && a > 0 && a < 255)
      {
        r = std::min(255u, (r * 255 + a / 2) / a);
        g = std::min(255u, (g * 255 + a / 2) / a);
        b = std::min(255u, (b * 255 + a / 2) / a);
      }
      unsigned char* out = &pixels[(static_cast<size_t>(y) * width + x) * channels];
      out[0] = static_cast<unsigned char>(r);
      out[1] = static_cast<unsigned char>(g);
      out[2] = static_cast<unsigned char>(b);
      if (channels == 4)
      {
        out[3] = static_cast<unsigned char>(a);
      }
    }
  }
  return pixels;
}
}

//------------------------------------------------------------------------------
bool RasterizeTexts(const std::vector<TextItem>& texts, int width, int height,
  std::vector<std::array<int, 4>>& tiles, std::vector<std::array<int, 2>>& places, int imageSize[2],
  std::vector<unsigned char>& image, std::string& error)
{
  tiles.assign(texts.size(), { 0, 0, 0, 0 });
  places.assign(texts.size(), { 0, 0 });
  imageSize[0] = imageSize[1] = 0;
  image.clear();
  // Each text's ink box, in whole pixels with one to spare for anti-aliasing, on the page.
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  cairo_t* measure = cairo_create(scratch);
  for (size_t i = 0; i < texts.size(); ++i)
  {
    const TextItem& t = texts[i];
    cairo_select_font_face(
      measure, t.Font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(measure, t.Size);
    cairo_text_extents_t e;
    cairo_text_extents(measure, t.Text.c_str(), &e);
    if (!(e.width > 0 && e.height > 0 && std::isfinite(t.At.X) && std::isfinite(t.At.Y)))
    {
      continue;
    }
    const double x0 = std::max(0.0, std::floor(t.At.X + e.x_bearing) - 1.0);
    const double y0 = std::max(0.0, std::floor(t.At.Y + e.y_bearing) - 1.0);
    const double x1 = std::min<double>(width, std::ceil(t.At.X + e.x_bearing + e.width) + 1.0);
    const double y1 = std::min<double>(height, std::ceil(t.At.Y + e.y_bearing + e.height) + 1.0);
    if (x1 > x0 && y1 > y0)
    {
      tiles[i] = { static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0),
        static_cast<int>(y1 - y0) };
    }
  }
  // Columns of tiles, top to bottom, a new column where one would pass 4096 pixels.
  const int tallest = 4096;
  int column = 0, columnWidth = 0, row = 0;
  for (size_t i = 0; i < texts.size(); ++i)
  {
    const auto& tile = tiles[i];
    if (tile[2] == 0)
    {
      continue;
    }
    if (row > 0 && row + tile[3] > tallest)
    {
      column += columnWidth;
      columnWidth = row = 0;
    }
    places[i] = { column, row };
    row += tile[3];
    columnWidth = std::max(columnWidth, tile[2]);
    imageSize[0] = std::max(imageSize[0], column + columnWidth);
    imageSize[1] = std::max(imageSize[1], row);
  }
  const cairo_status_t measured = cairo_status(measure);
  cairo_destroy(measure);
  cairo_surface_destroy(scratch);
  if (measured != CAIRO_STATUS_SUCCESS)
  {
    error = std::string("text failed: ") + cairo_status_to_string(measured);
    return false;
  }
  if (imageSize[0] == 0 || imageSize[1] == 0)
  {
    return true;
  }
  // Coverage drawn once, each text at its offset in its tile; colour added after.
  cairo_surface_t* surface =
    cairo_image_surface_create(CAIRO_FORMAT_A8, imageSize[0], imageSize[1]);
  cairo_t* cr = cairo_create(surface);
  for (size_t i = 0; i < texts.size(); ++i)
  {
    const TextItem& t = texts[i];
    const auto& tile = tiles[i];
    if (tile[2] == 0)
    {
      continue;
    }
    const int x = places[i][0], y = places[i][1];
    cairo_save(cr);
    cairo_rectangle(cr, x, y, tile[2], tile[3]);
    cairo_clip(cr);
    cairo_select_font_face(cr, t.Font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, t.Size);
    cairo_set_source_rgba(cr, 0, 0, 0, 1);
    cairo_move_to(cr, x + t.At.X - tile[0], y + t.At.Y - tile[1]);
    cairo_show_text(cr, t.Text.c_str());
    cairo_restore(cr);
  }
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  if (drawn != CAIRO_STATUS_SUCCESS)
  {
    error = std::string("text failed: ") + cairo_status_to_string(drawn);
    cairo_surface_destroy(surface);
    return false;
  }
  cairo_surface_flush(surface);
  const unsigned char* a = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  image.assign(static_cast<size_t>(imageSize[0]) * imageSize[1] * 4, 0);
  auto byte = [](double v)
  { return static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, v)))); };
  for (size_t i = 0; i < texts.size(); ++i)
  {
    const auto& tile = tiles[i];
    const RGBA& c = texts[i].Color;
    const unsigned char rgb[3] = { byte(c.R), byte(c.G), byte(c.B) };
    for (int y = places[i][1]; y < places[i][1] + tile[3]; ++y)
    {
      for (int x = places[i][0]; x < places[i][0] + tile[2]; ++x)
      {
        unsigned char* p = &image[(static_cast<size_t>(y) * imageSize[0] + x) * 4];
        std::copy(rgb, rgb + 3, p);
        p[3] = static_cast<unsigned char>(
          std::lround(a[y * stride + x] * std::min(1.0, std::max(0.0, c.A))));
      }
    }
  }
  cairo_surface_destroy(surface);
  return true;
}

//------------------------------------------------------------------------------
bool WriteCairo(const std::string& path, int format, Layers& layers,
  const std::vector<std::string>& names, const std::vector<Label>& labels,
  const LabelOptions& labelOptions, int width, int height, double dpi, const double background[3],
  bool transparent, vtkIdType& visibleStrokes, vtkIdType& hiddenStrokes, std::string& error)
{
  const bool page = format == vtkLineDrawingWriter::PDF || format == vtkLineDrawingWriter::EPS;
  const double ptW = width * 72.0 / dpi, ptH = height * 72.0 / dpi;
  cairo_surface_t* surface = nullptr;
  // Documents carry the date of SOURCE_DATE_EPOCH, or none: the same drawing gives the
  // same bytes on every run.
  const std::string date = vtkIllustration::DocumentDate("%Y-%m-%dT%H:%M:%SZ");
  if (format == vtkLineDrawingWriter::PDF)
  {
    surface = cairo_pdf_surface_create(path.c_str(), ptW, ptH);
    if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS)
    {
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
    }
  }
  else if (format == vtkLineDrawingWriter::EPS)
  {
    surface = cairo_ps_surface_create(path.c_str(), ptW, ptH);
    if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS)
    {
      cairo_ps_surface_set_eps(surface, 1);
    }
  }
  else
  {
    if (width > 32767 || height > 32767)
    {
      error = "raster images are at most 32767 pixels wide and high (use SVG, PDF or EPS)";
      return false;
    }
    surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  }
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
  {
    error = cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    return false;
  }
  cairo_t* cr = cairo_create(surface);
  if (page)
  {
    // The drawing is in output pixels; the page in points. Widths and dashes scale with
    // everything else, so a line has the same physical weight as in SVG and raster.
    cairo_scale(cr, 72.0 / dpi, 72.0 / dpi);
  }
  if (!transparent)
  {
    cairo_set_source_rgb(cr, background[0], background[1], background[2]);
    cairo_paint(cr);
  }
  CairoCanvas canvas(cr);
  DrawLayers(canvas, layers, names, visibleStrokes, hiddenStrokes);
  DrawLabels(canvas, labels, labelOptions);
  // Cairo stops drawing at its first error (out of memory, an invalid value): report it
  // instead of writing a partial drawing.
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  if (drawn != CAIRO_STATUS_SUCCESS)
  {
    error = std::string("drawing failed: ") + cairo_status_to_string(drawn);
    cairo_surface_destroy(surface);
    return false;
  }
  bool ok = true;
  if (page)
  {
    cairo_surface_finish(surface);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    {
      ok = false;
      error = cairo_status_to_string(cairo_surface_status(surface));
    }
    else if (format == vtkLineDrawingWriter::EPS && !SetPostScriptDate(path, error))
    {
      ok = false;
    }
  }
  else
  {
    const int channels = transparent ? 4 : 3;
    const std::vector<unsigned char> pixels = Pixels(surface, width, height, channels);
    ok = format == vtkLineDrawingWriter::TIFF
      ? WriteTIFF(path, width, height, channels, pixels.data(), dpi, error)
      : WritePNG(path, width, height, channels, pixels.data(), dpi, error);
  }
  cairo_surface_destroy(surface);
  return ok;
}

//------------------------------------------------------------------------------
bool WriteAnimation(
  const std::string& path, const std::vector<std::string>& frames, double fps, std::string& error)
{
  auto write = RasterFunction<WriteAnimationFunction>("vtkIllustrationWriteAnimation", error);
  if (!write)
  {
    return false;
  }
  std::vector<const char*> names;
  for (const std::string& f : frames)
  {
    names.push_back(f.c_str());
  }
  char reason[512] = "";
  if (!write(
        path.c_str(), static_cast<int>(names.size()), names.data(), fps, reason, sizeof(reason)))
  {
    error = reason;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Runs ffmpeg with `args` (stdin and the other stream on /dev/null) and keeps the last line
// it writes on `stream` (at most 200 characters) in `said`. Returns its exit status, 127
// when it cannot be run, or -1.
static int RunFFmpeg(std::vector<std::string>& args, int stream, std::string& said)
{
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  int fds[2];
  if (pipe(fds) != 0)
  {
    return -1;
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    const int null = open("/dev/null", O_RDWR);
    if (null >= 0)
    {
      dup2(null, STDIN_FILENO);
      dup2(null, stream == STDOUT_FILENO ? STDERR_FILENO : STDOUT_FILENO);
    }
    dup2(fds[1], stream);
    close(fds[0]);
    close(fds[1]);
    execvp("ffmpeg", argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  ssize_t n;
  while (pid > 0 && ((n = read(fds[0], buf, sizeof(buf))) > 0 || (n < 0 && errno == EINTR)))
  {
    text.append(buf, static_cast<size_t>(std::max<ssize_t>(n, 0)));
    if (text.size() > 65536)
    {
      text.erase(0, text.size() - 65536); // the end is what matters
    }
  }
  close(fds[0]);
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid)
  {
    return -1;
  }
  said = text;
  if (stream == STDERR_FILENO)
  {
    // The last non-empty line, printable, shortened.
    while (!said.empty() && (said.back() == '\n' || said.back() == '\r' || said.back() == ' '))
    {
      said.pop_back();
    }
    const size_t nl = said.find_last_of("\r\n");
    said = said.substr(nl == std::string::npos ? 0 : nl + 1);
    for (char& c : said)
    {
      c = (c < 32 || c == 127) ? '?' : c;
    }
    said = said.size() > 200 ? said.substr(0, 200) + "..." : said;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

//------------------------------------------------------------------------------
bool CanWriteVideo(bool webm, std::string& error)
{
  std::vector<std::string> args = { "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error",
    "-encoders" };
  std::string list;
  const int status = RunFFmpeg(args, STDOUT_FILENO, list);
  if (status == 127)
  {
    error = "ffmpeg is not installed (Debian's package ffmpeg; setup.sh installs it)";
    return false;
  }
  const char* encoder = webm ? " libvpx-vp9 " : " libx264 ";
  if (status != 0 || list.find(encoder) == std::string::npos)
  {
    error = std::string("this ffmpeg cannot encode ") + (webm ? "WebM (VP9)" : "MP4 (H.264)") +
      ": it has no" + encoder + "encoder";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool WriteVideo(const std::string& path, const std::vector<std::string>& frames, double fps,
  bool webm, std::string& error)
{
  // ffmpeg reads numbered files: links to the frames in a folder of their own.
  std::string folder = path + ".frames-XXXXXX";
  std::vector<char> name(folder.begin(), folder.end());
  name.push_back('\0');
  if (!mkdtemp(name.data()))
  {
    error = std::string("cannot make a folder for the frames (") + std::strerror(errno) + ")";
    return false;
  }
  folder = name.data();
  std::vector<std::string> links;
  bool ok = true;
  for (size_t i = 0; i < frames.size() && ok; ++i)
  {
    char leaf[32];
    std::snprintf(leaf, sizeof(leaf), "/%08zu.png", i);
    links.push_back(folder + leaf);
    char* real = realpath(frames[i].c_str(), nullptr);
    ok = real && symlink(real, links.back().c_str()) == 0;
    std::free(real);
  }
  if (!ok)
  {
    error = "cannot link the frames for ffmpeg";
  }
  char rate[64];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  const std::string input = folder + "/%08d.png";
  std::vector<std::string> args = { "ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate",
    rate, "-i", input, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white" };
  if (webm)
  {
    args.insert(
      args.end(), { "-c:v", "libvpx-vp9", "-b:v", "0", "-crf", "32", "-pix_fmt", "yuv420p" });
  }
  else
  {
    args.insert(args.end(),
      { "-c:v", "libx264", "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart" });
  }
  args.push_back(path);
  if (ok)
  {
    std::string said;
    const int status = RunFFmpeg(args, STDERR_FILENO, said);
    if (status != 0)
    {
      ok = false;
      error = status == 127
        ? "ffmpeg is not installed (Debian's package ffmpeg; setup.sh installs it)"
        : status < 0 ? std::string("cannot run ffmpeg")
                     : "ffmpeg failed to encode the frames" +
          (said.empty() ? std::string() : " (it said: " + said + ")");
    }
  }
  for (const std::string& l : links)
  {
    unlink(l.c_str());
  }
  rmdir(folder.c_str());
  return ok;
}
}
