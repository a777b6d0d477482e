// SPDX-License-Identifier: BSD-3-Clause
// Raster image output (PNG, TIFF, ...) through OpenImageIO, as a small plug-in that
// vtkLineDrawingWriter loads with dlopen the first time it writes a raster file.
// OpenImageIO links some 260 shared libraries; loading them only when a raster image
// is written keeps vector output (and every program using the module) quick to start.
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <string>

extern "C"
{
  /// Write 8-bit pixels (rows top to bottom, channels interleaved) to `path`; the
  /// format follows the extension. Returns 1 on success, else 0 with a reason in `error`.
  __attribute__((visibility("default"))) int vtkIllustrationWriteRaster(const char* path, int width,
    int height, int channels, const unsigned char* pixels, float dpi, char* error, int errorSize)
  {
    std::string failure;
    auto image = OIIO::ImageOutput::create(path);
    if (!image)
    {
      failure = "no image writer for this format";
    }
    else
    {
      OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
      spec.attribute("XResolution", dpi);
      spec.attribute("YResolution", dpi);
      spec.attribute("ResolutionUnit", "in");
      const std::string p = path;
      if (p.size() > 4 && (p.substr(p.size() - 4) == ".tif" || p.substr(p.size() - 5) == ".tiff"))
      {
        spec.attribute("compression", "zip");
      }
      if (!(image->open(path, spec) && image->write_image(OIIO::TypeDesc::UINT8, pixels) &&
            image->close()))
      {
        failure = image->geterror();
        if (failure.empty())
        {
          failure = "write failed";
        }
      }
    }
    if (!failure.empty())
    {
      if (error && errorSize > 0)
      {
        std::strncpy(error, failure.c_str(), static_cast<size_t>(errorSize) - 1);
        error[errorSize - 1] = '\0';
      }
      return 0;
    }
    return 1;
  }
}
