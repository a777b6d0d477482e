// SPDX-License-Identifier: BSD-3-Clause
// What the fuzz targets share: a private folder for the files a loader reads (loaders
// take file names, as the CLI gives them), removed at exit, and VTK kept quiet.
#ifndef FuzzCommon_h
#define FuzzCommon_h

#include "vtkObject.h"
#include "vtkOutputWindow.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace fuzz
{
/// The folder of this process's input files.
inline const std::string& Folder()
{
  static const std::string folder = []
  {
    char name[] = "/tmp/illustration-fuzz-XXXXXX";
    const char* made = mkdtemp(name);
    if (!made)
    {
      std::abort();
    }
    static std::string keep = made;
    std::atexit([] { std::system(("rm -rf '" + keep + "'").c_str()); });
    vtkObject::GlobalWarningDisplayOff();
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    return keep;
  }();
  return folder;
}

/// Write `size` bytes to FOLDER/NAME and return the path.
inline std::string WriteFile(const std::string& name, const uint8_t* data, size_t size)
{
  const std::string path = Folder() + "/" + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
  {
    std::abort();
  }
  if (size && std::fwrite(data, 1, size, f) != size)
  {
    std::abort();
  }
  std::fclose(f);
  return path;
}
}

#endif
