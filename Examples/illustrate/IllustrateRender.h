// SPDX-License-Identifier: BSD-3-Clause
// `illustrate render`: meshes in, one line drawing out, through the library's classes.
#ifndef IllustrateRender_h
#define IllustrateRender_h

#include "IllustrateOptions.h"

namespace illustrate
{
/// Run the render command. Returns the process's exit status: 0, 1 (an error, reported
/// on one line as "illustrate: error: FILE: reason") or 2 (a usage error).
int Render(const Options& options);

/// Run the animate command: the frames of the scene document's animation, each written
/// (atomically) to the output pattern's file.
int Animate(const Options& options);

/// Print an error and return 1, or a usage error and return 2.
int Fail(const std::string& where, const std::string& what);
int UsageError(const std::string& what);
}

#endif
