// SPDX-License-Identifier: BSD-3-Clause
// Animated GIFs assembled through OpenImageIO, as a small plug-in that
// vtkLineDrawingWriter loads with dlopen the first time it writes one. OpenImageIO
// links some 260 shared libraries; loading them only for animated GIFs keeps every
// other output (and every program using the module) quick to start. Still images (PNG,
// TIFF) are encoded by vtkLineDrawingRaster.cxx.
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace
{
// 1 when nothing failed, else 0 with the reason copied into `error`.
int Report(const std::string& failure, char* error, int errorSize)
{
  if (failure.empty())
  {
    return 1;
  }
  if (error && errorSize > 0)
  {
    std::strncpy(error, failure.c_str(), static_cast<size_t>(errorSize) - 1);
    error[errorSize - 1] = '\0';
  }
  return 0;
}
}

extern "C"
{
  /// Assemble `count` image files of one size into an animated GIF at `fps` frames per
  /// second, looping. Returns 1 on success, else 0 with a reason in `error`.
  __attribute__((visibility("default"))) int vtkIllustrationWriteAnimation(
    const char* path, int count, const char* const* frames, double fps, char* error, int errorSize)
  {
    std::string failure;
    auto out = OIIO::ImageOutput::create(path);
    if (!out || !out->supports("multiimage"))
    {
      failure = "no writer of animated images for this format";
    }
    OIIO::ImageSpec spec;
    for (int i = 0; failure.empty() && i < count; ++i)
    {
      auto in = OIIO::ImageInput::open(frames[i]);
      if (!in)
      {
        failure = std::string("cannot read frame ") + frames[i];
        break;
      }
      OIIO::ImageSpec frameSpec = in->spec();
      std::vector<unsigned char> pixels(
        static_cast<size_t>(frameSpec.width) * frameSpec.height * frameSpec.nchannels);
      const bool read = in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, pixels.data());
      in->close();
      if (!read)
      {
        failure = std::string("cannot read frame ") + frames[i];
        break;
      }
      if (i == 0)
      {
        spec = OIIO::ImageSpec(
          frameSpec.width, frameSpec.height, frameSpec.nchannels, OIIO::TypeDesc::UINT8);
        const int num = static_cast<int>(std::lround(fps * 1000.0));
        const int rational[2] = { num, 1000 };
        spec.attribute("FramesPerSecond", OIIO::TypeRational, rational);
        spec.attribute("oiio:LoopCount", 0);
        spec.attribute("gif:LoopCount", 0);
        if (!out->open(path, spec))
        {
          failure = out->geterror();
          break;
        }
      }
      else
      {
        if (frameSpec.width != spec.width || frameSpec.height != spec.height ||
          frameSpec.nchannels != spec.nchannels)
        {
          failure = "the frames differ in size";
          break;
        }
        if (!out->open(path, spec, OIIO::ImageOutput::AppendSubimage))
        {
          failure = out->geterror();
          break;
        }
      }
      if (!out->write_image(OIIO::TypeDesc::UINT8, pixels.data()))
      {
        failure = out->geterror();
        break;
      }
    }
    if (out && !out->close() && failure.empty())
    {
      failure = out->geterror();
    }
    return Report(failure, error, errorSize);
  }
}
