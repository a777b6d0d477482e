// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationSetters.h
 * @brief  setters of numeric settings that refuse NaN (and, without a range, infinity).
 *
 * vtkSetClampMacro lets a NaN through (every comparison with it is false) and vtkSetMacro
 * takes any value, so a NaN set from Python or C++ reached the computations: sampling
 * loops that never end, empty drawings, non-finite numbers in files. The classes'
 * setters call these instead: a refused value is an error naming the setting, and the
 * setting keeps its value. Not wrapped: an internal helper of the modules.
 */
#ifndef vtkIllustrationSetters_h
#define vtkIllustrationSetters_h

#include "vtkObject.h"
#include "vtkSetGet.h"

#include <algorithm>
#include <cmath>

namespace vtkIllustration
{
/// `member` = `value` clamped to [lo, hi] (Modified() when it changes); NaN refused.
inline void SetClamped(
  vtkObject* self, const char* name, double& member, double value, double lo, double hi)
{
  if (std::isnan(value))
  {
    vtkErrorWithObjectMacro(
      self, << name << " must be a number, not NaN; it is kept at " << member << ".");
    return;
  }
  value = std::min(hi, std::max(lo, value));
  if (member != value)
  {
    member = value;
    self->Modified();
  }
}

/// SetClamped for a setting that infinity must not reach either (a DPI, a width):
/// non-finite values refused.
inline void SetFiniteClamped(
  vtkObject* self, const char* name, double& member, double value, double lo, double hi)
{
  if (!std::isfinite(value))
  {
    vtkErrorWithObjectMacro(
      self, << name << " must be a finite number; it is kept (" << value << " given).");
    return;
  }
  SetClamped(self, name, member, value, lo, hi);
}

/// `member[0, n)` = `value[0, n)` (Modified() when it changes); non-finite values refused.
inline void SetFinite(vtkObject* self, const char* name, double* member, const double* value, int n)
{
  for (int i = 0; i < n; ++i)
  {
    if (!std::isfinite(value[i]))
    {
      vtkErrorWithObjectMacro(
        self, << name << " must be finite numbers; it is kept (" << value[i] << " given).");
      return;
    }
  }
  if (!std::equal(value, value + n, member))
  {
    std::copy(value, value + n, member);
    self->Modified();
  }
}
}

#endif
