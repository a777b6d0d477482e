// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationScratch.h
 * @brief  vtkIllustration::Scratch<T>: a std::vector whose resize leaves new numbers
 *         uninitialised, for arrays that a parallel loop fills next.
 *
 * A std::vector<double> of a million triangles' normals is first zeroed by one thread,
 * which also takes every page fault of fresh memory, before the threads of vtkSMPTools
 * overwrite it. Scratch<T> skips that pass (its allocator default-initialises, which for
 * numbers is nothing), so the pages are first touched by the loop that fills them. Only
 * for arrays whose every element is written before it is read. Not wrapped: an internal
 * helper of the modules.
 */
#ifndef vtkIllustrationScratch_h
#define vtkIllustrationScratch_h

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
}

#endif
