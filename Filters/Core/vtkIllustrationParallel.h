// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationParallel.h
 * @brief  Helpers of the modules' parallel loops: vtkIllustration::Scratch<T>, a
 *         std::vector whose resize leaves new numbers uninitialised; ThreadedFrom, the
 *         size below which a loop runs on one thread; Prefetch, a cache hint; FirstWhere,
 *         a parallel search for the first element that fails a check.
 *
 * A std::vector<double> of a million triangles' normals is first zeroed by one thread,
 * which also takes every page fault of fresh memory, before the threads of vtkSMPTools
 * overwrite it. Scratch<T> skips that pass (its allocator default-initialises, which for
 * numbers is nothing), so the pages are first touched by the loop that fills them. Only
 * for arrays whose every element is written before it is read.
 *
 * Starting vtkSMPTools' threads costs more than a loop over fewer than ThreadedFrom
 * elements saves: a scene of many small objects goes object by object on one thread.
 *
 * Prefetch(p) asks the processor to fetch `p` into its cache, for loops whose reads go
 * all over an array (a face's neighbours, a vertex's faces): issued a few elements
 * ahead, the reads overlap. Nothing where the compiler has no such builtin.
 *
 * FirstWhere(n, pred) is the least i in [0, n) for which pred(i) holds, or n: the one a
 * serial loop would stop at (so that a message names the same element), found by the
 * threads of vtkSMPTools for large n, each stopping once an earlier one is found. pred
 * must be safe to call from several threads. Not wrapped: internal helpers of the modules.
 */
#ifndef vtkIllustrationParallel_h
#define vtkIllustrationParallel_h

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <atomic>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace vtkIllustration
{
template <typename T>
struct DefaultInitAllocator : std::allocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept
  {
  }
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U; // default-initialised: numbers are left as they are
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <typename T>
using Scratch = std::vector<T, DefaultInitAllocator<T>>;

constexpr vtkIdType ThreadedFrom = 65536;

template <typename Pred>
vtkIdType FirstWhere(vtkIdType n, const Pred& pred)
{
  std::atomic<vtkIdType> first(n);
  auto search = [&](vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType i = begin; i < end && i < first.load(std::memory_order_relaxed); ++i)
    {
      if (pred(i))
      {
        vtkIdType seen = first.load();
        while (i < seen && !first.compare_exchange_weak(seen, i))
        {
        }
        return;
      }
    }
  };
  if (n < ThreadedFrom)
  {
    search(0, n);
  }
  else
  {
    vtkSMPTools::For(0, n, search);
  }
  return first.load();
}

inline void Prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}
}

#endif
