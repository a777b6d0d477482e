// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationObjectHierarchy
 * @brief   the object hierarchy of a scene: which object (or group) is whose child
 *
 * Objects are named as in the lines' ObjectNames field array; a parent may be another
 * object or just a group name that no mesh carries (e.g. "car" above "wheel" and
 * "body"). Effects scoped to a node apply to its whole sub-tree (paper 000, figure 3),
 * and objects take the line style and per-object settings of their nearest ancestor
 * that has some (paper 001, figure 3). A cycle is refused.
 *
 * @sa vtkIllustrativeEffectFilter vtkLineStyleFilter
 */
#ifndef vtkIllustrationObjectHierarchy_h
#define vtkIllustrationObjectHierarchy_h

#include "vtkIllustrationCoreModule.h" // for export macro
#include "vtkObject.h"

#include <map>    // for std::map
#include <string> // for std::string

class VTKILLUSTRATIONCORE_EXPORT vtkIllustrationObjectHierarchy : public vtkObject
{
public:
  static vtkIllustrationObjectHierarchy* New();
  vtkTypeMacro(vtkIllustrationObjectHierarchy, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Make `parent` the parent of `child` (an empty or null parent makes it a root).
  /// Returns 0, changing nothing, when that would make a cycle.
  int SetParent(const char* child, const char* parent);

  /// The parent of `node`, or nullptr for a root.
  const char* GetParent(const char* node) const;

  /// Whether `node` is `ancestor` or lies below it.
  bool IsWithin(const char* node, const char* ancestor) const;

  /// Whether `name` is a node of the hierarchy (as a child or as a parent).
  bool HasNode(const char* name) const;

  void RemoveAllNodes();
  int GetNumberOfParentLinks() const { return static_cast<int>(this->Parents.size()); }

protected:
  vtkIllustrationObjectHierarchy() = default;
  ~vtkIllustrationObjectHierarchy() override = default;

  std::map<std::string, std::string> Parents;

private:
  vtkIllustrationObjectHierarchy(const vtkIllustrationObjectHierarchy&) = delete;
  void operator=(const vtkIllustrationObjectHierarchy&) = delete;
};

#endif
