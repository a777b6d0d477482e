// SPDX-License-Identifier: BSD-3-Clause
// PNG and TIFF encoders of vtkLineDrawingWriter's raster images, with libpng and libtiff
// (both already loaded with Cairo and VTK): 8-bit RGB or straight-alpha RGBA pixels,
// the resolution in dots per inch, and the date of SOURCE_DATE_EPOCH in TIFF files.
// OpenImageIO, which wrote them before, cost every raster image ~0.5 s and ~125 MB of
// library start-up; it is now loaded only to assemble animated GIFs.
#include "vtkIllustrationFiles.h"
#include "vtkLineDrawingLayers.h"

#include <png.h>
#include <tiffio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace vtkLineDrawing
{
namespace
{
// libpng reports errors through a callback that must not return: keep the message and
// jump back to WritePNG's setjmp.
void PngError(png_structp png, png_const_charp message)
{
  auto* error = static_cast<std::string*>(png_get_error_ptr(png));
  if (error)
  {
    *error = message ? message : "PNG encoding failed";
  }
  png_longjmp(png, 1);
}
void PngWarning(png_structp, png_const_charp) {}

#if TIFFLIB_VERSION >= 20221213
// libtiff 4.5's per-file handlers: the message of the last error, for the caller.
int TiffError(TIFF*, void* user, const char* module, const char* format, va_list args)
{
  char text[512];
  std::vsnprintf(text, sizeof(text), format, args);
  auto* error = static_cast<std::string*>(user);
  if (error->empty()) // the first error is the cause; later ones follow from it
  {
    *error = module && *module ? std::string(module) + ": " + text : std::string(text);
  }
  return 1;
}
int TiffWarning(TIFF*, void*, const char*, const char*, va_list)
{
  return 1;
}
#endif
}

//------------------------------------------------------------------------------
bool WritePNG(const std::string& path, int width, int height, int channels,
  const unsigned char* pixels, double dpi, std::string& error)
{
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    error = std::string("cannot open the file for writing: ") + std::strerror(errno);
    return false;
  }
  std::string reason;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &reason, PngError, PngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  bool ok = png && info;
  if (ok)
  {
    if (setjmp(png_jmpbuf(png)))
    {
      ok = false;
    }
    else
    {
      png_init_io(png, file);
      png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
        channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
        PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      // Pixels per metre, as PNG stores the resolution.
      const auto perMetre = static_cast<png_uint_32>(std::lround(dpi / 0.0254));
      png_set_pHYs(png, info, perMetre, perMetre, PNG_RESOLUTION_METER);
      png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
      png_write_info(png, info);
      const size_t rowBytes = static_cast<size_t>(width) * channels;
      for (int y = 0; y < height; ++y)
      {
        png_write_row(png, pixels + static_cast<size_t>(y) * rowBytes);
      }
      png_write_end(png, info);
    }
  }
  else
  {
    reason = "out of memory";
  }
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  if (std::fclose(file) != 0 && ok)
  {
    ok = false;
    reason = "the file could not be written completely (disk full?)";
  }
  if (!ok)
  {
    error = reason.empty() ? std::string("PNG encoding failed") : reason;
  }
  return ok;
}

//------------------------------------------------------------------------------
bool WriteTIFF(const std::string& path, int width, int height, int channels,
  const unsigned char* pixels, double dpi, std::string& error)
{
  std::string reason;
#if TIFFLIB_VERSION >= 20221213
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  if (!options)
  {
    error = "out of memory";
    return false;
  }
  TIFFOpenOptionsSetErrorHandlerExtR(options, TiffError, &reason);
  TIFFOpenOptionsSetWarningHandlerExtR(options, TiffWarning, nullptr);
  TIFF* tiff = TIFFOpenExt(path.c_str(), "w", options);
  TIFFOpenOptionsFree(options);
#else
  TIFF* tiff = TIFFOpen(path.c_str(), "w");
#endif
  if (!tiff)
  {
    error = reason.empty() ? std::string("cannot open the file for writing") : reason;
    return false;
  }
  const uint32_t w = static_cast<uint32_t>(width), h = static_cast<uint32_t>(height);
  const size_t rowBytes = static_cast<size_t>(width) * channels;
  // Strips of about 64 KiB, as TIFF readers expect.
  const uint32_t rowsPerStrip =
    static_cast<uint32_t>(std::max<size_t>(1, std::min<size_t>(h, 65536 / rowBytes)));
  bool ok = TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, w) &&
    TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, h) &&
    TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, static_cast<uint16_t>(channels)) &&
    TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, static_cast<uint16_t>(8)) &&
    TIFFSetField(tiff, TIFFTAG_SAMPLEFORMAT, static_cast<uint16_t>(SAMPLEFORMAT_UINT)) &&
    TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, static_cast<uint16_t>(PHOTOMETRIC_RGB)) &&
    TIFFSetField(tiff, TIFFTAG_PLANARCONFIG, static_cast<uint16_t>(PLANARCONFIG_CONTIG)) &&
    TIFFSetField(tiff, TIFFTAG_ORIENTATION, static_cast<uint16_t>(ORIENTATION_TOPLEFT)) &&
    TIFFSetField(tiff, TIFFTAG_COMPRESSION, static_cast<uint16_t>(COMPRESSION_ADOBE_DEFLATE)) &&
    TIFFSetField(tiff, TIFFTAG_PREDICTOR, static_cast<uint16_t>(PREDICTOR_HORIZONTAL)) &&
    TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, rowsPerStrip) &&
    TIFFSetField(tiff, TIFFTAG_XRESOLUTION, static_cast<float>(dpi)) &&
    TIFFSetField(tiff, TIFFTAG_YRESOLUTION, static_cast<float>(dpi)) &&
    TIFFSetField(tiff, TIFFTAG_RESOLUTIONUNIT, static_cast<uint16_t>(RESUNIT_INCH));
  if (ok && channels == 4)
  {
    // Straight (not premultiplied) alpha.
    const uint16_t extra[1] = { EXTRASAMPLE_UNASSALPHA };
    ok = TIFFSetField(tiff, TIFFTAG_EXTRASAMPLES, static_cast<uint16_t>(1), extra);
  }
  // The date of SOURCE_DATE_EPOCH, or none: the same drawing gives the same bytes.
  const std::string date = vtkIllustration::DocumentDate("%Y:%m:%d %H:%M:%S");
  if (ok && !date.empty())
  {
    ok = TIFFSetField(tiff, TIFFTAG_DATETIME, date.c_str());
  }
  // The horizontal predictor differences the row it is given in place: hand it a copy.
  std::vector<unsigned char> row(rowBytes);
  for (uint32_t y = 0; ok && y < h; ++y)
  {
    std::copy_n(pixels + static_cast<size_t>(y) * rowBytes, rowBytes, row.data());
    ok = TIFFWriteScanline(tiff, row.data(), y, 0) == 1;
  }
  if (ok)
  {
    ok = TIFFWriteDirectory(tiff) == 1;
  }
  // TIFFClose flushes what is left; a failure there is reported through the handler.
  TIFFClose(tiff);
  if (!reason.empty())
  {
    ok = false;
  }
  if (!ok)
  {
    error = reason.empty() ? std::string("TIFF encoding failed") : reason;
  }
  return ok;
}
}
