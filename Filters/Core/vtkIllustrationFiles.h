// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationFiles.h
 * @brief  Temporary names for outputs that are renamed into place when complete.
 *
 * Every file the module or its programs write goes first to a temporary name in the
 * same folder (so that the final rename is atomic) with the same extension (some
 * writers pick their format from it), and is renamed only once complete: a failed
 * write never leaves a partial file behind. Not wrapped: an internal helper.
 */
#ifndef vtkIllustrationFiles_h
#define vtkIllustrationFiles_h

#include <string>
#include <unistd.h>

namespace vtkIllustration
{
/// "dir/name.ext" -> "dir/.name.part<pid>.ext".
inline std::string TemporaryFileName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  const std::string stem = dot == std::string::npos ? base : base.substr(0, dot);
  const std::string ext = dot == std::string::npos ? "" : base.substr(dot);
  return dir + "." + stem + ".part" + std::to_string(static_cast<long>(getpid())) + ext;
}
}

#endif
