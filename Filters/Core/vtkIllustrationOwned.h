// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationOwned.h
 * @brief  Setters of members that are never null: the view's camera, an effect's camera
 *         or light.
 *
 * SetOwnedOrDefault(owner, member, value) makes `member` refer to `value` (registered by
 * `owner`), or, for a null value, to a new default object of its own; it calls
 * owner->Modified() on a change and returns whether there was one. Not wrapped: an
 * internal helper of the modules.
 */
#ifndef vtkIllustrationOwned_h
#define vtkIllustrationOwned_h

#include "vtkObject.h"

namespace vtkIllustration
{
template <typename T>
bool SetOwnedOrDefault(vtkObject* owner, T*& member, T* value)
{
  if (value && value == member)
  {
    return false;
  }
  T* old = member;
  if (value)
  {
    value->Register(owner);
    member = value;
  }
  else
  {
    member = T::New(); // never null: a default one of its own
  }
  if (old)
  {
    old->UnRegister(owner);
  }
  owner->Modified();
  return true;
}
}

#endif
