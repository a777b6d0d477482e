// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationFiles.h
 * @brief  Temporary names for outputs that are renamed into place when complete, and
 *         the date documents carry.
 *
 * Every file the module or its programs write goes first to a temporary name in the
 * same folder (so that the final rename is atomic) with the same extension (some
 * writers pick their format from it), and is renamed only once complete: a failed
 * write never leaves a partial file behind. Documents that record a date (PDF, EPS,
 * TIFF) record SOURCE_DATE_EPOCH or none, so a drawing's bytes are the same on every
 * run. Not wrapped: an internal helper.
 */
#ifndef vtkIllustrationFiles_h
#define vtkIllustrationFiles_h

#include <cctype>
#include <cstdlib>
#include <ctime>
#include <string>
#include <unistd.h>

namespace vtkIllustration
{
/// "dir/name.ext" -> "dir/.name.part<pid>.ext". The name is shortened where the result
/// would pass the 255-byte limit of a file name (a long name is still writable; the
/// process id keeps the temporary name unique).
inline std::string TemporaryFileName(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  std::string stem = dot == std::string::npos ? base : base.substr(0, dot);
  std::string ext = dot == std::string::npos ? "" : base.substr(dot);
  const std::string part = ".part" + std::to_string(static_cast<long>(getpid()));
  const size_t limit = 255;
  if (ext.size() > 32)
  {
    ext.clear(); // an "extension" that long is part of the name
    stem = base;
  }
  if (1 + stem.size() + part.size() + ext.size() > limit)
  {
    stem.resize(limit - 1 - part.size() - ext.size());
  }
  return dir + "." + stem + part + ext;
}

/// SOURCE_DATE_EPOCH (seconds since 1970, UTC) formatted by strftime's `format`, or ""
/// when it is not set or not a whole number of seconds up to the year 9999.
inline std::string DocumentDate(const char* format)
{
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (!epoch || !*epoch)
  {
    return std::string();
  }
  long long seconds = 0;
  for (const char* c = epoch; *c; ++c)
  {
    if (!std::isdigit(static_cast<unsigned char>(*c)) || seconds > 253402300799LL / 10)
    {
      return std::string();
    }
    seconds = 10 * seconds + (*c - '0');
  }
  if (seconds > 253402300799LL)
  {
    return std::string();
  }
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm utc;
  char buf[64];
  if (!gmtime_r(&t, &utc) || std::strftime(buf, sizeof(buf), format, &utc) == 0)
  {
    return std::string();
  }
  return buf;
}
}

#endif
