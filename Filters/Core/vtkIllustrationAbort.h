// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationAbort.h
 * @brief  The one abort check of the illustration filters' threaded loops.
 *
 * A filter's loops run on several threads (vtkSMPTools); only the thread that started
 * the execution reads the algorithm's abort flag (as vtkElevationFilter does), every
 * call on it, and every thread then sees the answer through an atomic flag, so that all
 * of them stop. On VTK 9.3 and later the check is vtkAlgorithm::CheckAbort(), which
 * also honours an upstream abort. Not wrapped: an internal helper of the modules.
 */
#ifndef vtkIllustrationAbort_h
#define vtkIllustrationAbort_h

#include "vtkAlgorithm.h"
#include "vtkVersionMacros.h"

#include <atomic>
#include <thread>

namespace vtkIllustration
{
class AbortCheck
{
public:
  explicit AbortCheck(vtkAlgorithm* algorithm)
    : Algorithm(algorithm)
    , Main(std::this_thread::get_id())
  {
  }

  /// True once the execution was asked to stop. Cheap; call it in inner loops.
  bool operator()()
  {
    if (this->Stopped.load(std::memory_order_relaxed))
    {
      return true;
    }
    if (!this->Algorithm || std::this_thread::get_id() != this->Main)
    {
      return false; // (no algorithm: an execution that is not to be stopped midway)
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    const bool abort = this->Algorithm->CheckAbort();
#else
    const bool abort = this->Algorithm->GetAbortExecute() != 0;
#endif
    if (abort)
    {
      this->Stopped.store(true, std::memory_order_relaxed);
    }
    return abort;
  }

  /// Whether a check has seen the abort flag (without checking again).
  bool Aborted() const
  {
    return this->Stopped.load(std::memory_order_relaxed);
  }

private:
  vtkAlgorithm* Algorithm;
  std::thread::id Main;
  std::atomic<bool> Stopped{ false };
};
}

#endif
