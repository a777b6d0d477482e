// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationObjectHierarchy
 * @brief   the object hierarchy of a scene: which object (or group) is whose child,
 *          and where each one is
 *
 * Objects are named as in the lines' ObjectNames field array; a parent may be another
 * object or just a group name that no mesh carries (e.g. "car" above "wheel" and
 * "body"). Effects scoped to a node apply to its whole sub-tree (paper 000, figure 3),
 * and objects take the line style and per-object settings of their nearest ancestor
 * that has some (paper 001, figure 3). A cycle is refused.
 *
 * Every node may carry a transform (a 4x4 matrix, identity by default) from its own
 * coordinates to its parent's; an object's world transform is the product of the
 * transforms from the root down to it (paper 001, section 7: children move with their
 * parents). The line filters apply world transforms after the camera-free scene stage,
 * so moving an object rigidly re-extracts contours and re-traces rays but welds nothing
 * and rebuilds no object's BVH (vtkEmbreeOccluderLocator moves its instance).
 *
 * @sa vtkIllustrativeEffectFilter vtkLineStyleFilter
 */
#ifndef vtkIllustrationObjectHierarchy_h
#define vtkIllustrationObjectHierarchy_h

#include "vtkIllustrationCoreModule.h" // for export macro
#include "vtkIllustrationParameters.h" // for vtkIllustration::ParameterTable
#include "vtkObject.h"

#include <array>  // for std::array
#include <map>    // for std::map
#include <string> // for std::string
#include <vector> // for std::vector

class vtkMatrix4x4;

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

  ///@{
  /// The transform of `node` from its own coordinates to its parent's (row-major 4x4).
  /// Setting the identity removes it. A matrix whose linear part is zero (a scale of 0, as
  /// glTF animations use to make an object vanish) hides the node and its sub-tree: no
  /// lines are drawn for it and it hides nothing. A matrix with a non-finite element, or
  /// an affine part that is otherwise singular, is refused (returns 0, changing nothing).
  int SetTransform(const char* node, const double elements[16]);
  int SetTransform(const char* node, vtkMatrix4x4* matrix);
  /// False (and the identity) for a node without a transform.
  bool GetTransform(const char* node, double elements[16]) const;
  void RemoveAllTransforms();
  ///@}

  /// The product of the transforms from the root down to `node` (row-major 4x4). Returns
  /// false, with the identity, when no node on the way has a transform.
  bool GetWorldTransform(const char* node, double elements[16]) const;

  ///@{
  /// Whether a node's objects hide the lines of other objects (default: yes). A context
  /// object (a faint skin around the bones it contains, say) is drawn but occludes only
  /// its own lines. Inherited: a node without a setting takes its nearest ancestor's.
  /// GetOccludesSetting: the node's own setting, 1 or 0, or -1 for none.
  void SetOccludes(const char* node, bool occludes)
  {
    this->SetFlag(this->OccludeSettings, node, occludes);
  }
  void RemoveOccludes(const char* node) { this->RemoveFlag(this->OccludeSettings, node); }
  bool GetOccludes(const char* node) const
  {
    return this->InheritedFlag(this->OccludeSettings, node);
  }
  int GetOccludesSetting(const char* node) const { return OwnFlag(this->OccludeSettings, node); }
  ///@}

  ///@{
  /// Whether a node's objects are in the drawing at all (default: yes; inherited). An
  /// object that is not visible draws no lines and hides nothing, like one scaled to
  /// nothing (illustrate --only and --exclude). GetVisibilitySetting: the node's own
  /// setting, 1 or 0, or -1 for none.
  void SetVisibility(const char* node, bool visible)
  {
    this->SetFlag(this->VisibilitySettings, node, visible);
  }
  void RemoveVisibility(const char* node) { this->RemoveFlag(this->VisibilitySettings, node); }
  bool GetVisibility(const char* node) const
  {
    return this->InheritedFlag(this->VisibilitySettings, node);
  }
  int GetVisibilitySetting(const char* node) const
  {
    return OwnFlag(this->VisibilitySettings, node);
  }
  ///@}

  /// Whether `node` is not drawn: it or one of its ancestors is not visible, or scaled to
  /// nothing (see SetTransform).
  bool IsHidden(const char* node) const;
  /// Whether any node has a transform.
  bool HasTransforms() const { return !this->Transforms.empty(); }

  void RemoveAllNodes();
  int GetNumberOfParentLinks() const { return static_cast<int>(this->Parents.size()); }

  ///@{
  /// Every node named as a child, a parent, with a transform or an occludes setting, in
  /// name order.
  int GetNumberOfNodes() const;
  const char* GetNodeName(int i) const;
  ///@}

  /// Copy the parents and transforms of another hierarchy.
  void DeepCopy(vtkIllustrationObjectHierarchy* other);

  /// An empty string when `elements` (row-major 4x4) can be a node's transform: finite,
  /// affine (last row 0 0 0 1), and invertible or with a zero linear part; otherwise the
  /// reason.
  static std::string CheckTransform(const double elements[16]);

  /// The parameters of a node in scene documents ("objects" section; the node is its
  /// name): transform (16 numbers, row-major; stored when the node has one), occludes and
  /// visible (true or false; stored when the node has its own setting).
  VTK_WRAPEXCLUDE static void GetParameters(vtkIllustration::ParameterTable& table);

protected:
  vtkIllustrationObjectHierarchy() = default;
  ~vtkIllustrationObjectHierarchy() override = default;

  std::map<std::string, std::string> Parents;
  std::map<std::string, std::array<double, 16>> Transforms;
  std::map<std::string, bool> OccludeSettings, VisibilitySettings;
  mutable std::vector<std::string> NodeList; // sorted node names, see Nodes()
  mutable vtkMTimeType NodesTime = 0;

private:
  const std::vector<std::string>& Nodes() const;
  void SetFlag(std::map<std::string, bool>& flags, const char* node, bool value);
  void RemoveFlag(std::map<std::string, bool>& flags, const char* node);
  static int OwnFlag(const std::map<std::string, bool>& flags, const char* node);
  bool InheritedFlag(const std::map<std::string, bool>& flags, const char* node) const;
  // Calls fn(name) for `node`, its parent, ... up to its root, until fn returns true;
  // whether it did.
  template <typename Fn>
  bool WalkUp(const char* node, Fn&& fn) const;

  vtkIllustrationObjectHierarchy(const vtkIllustrationObjectHierarchy&) = delete;
  void operator=(const vtkIllustrationObjectHierarchy&) = delete;
};

#endif
