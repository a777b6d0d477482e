// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrativeEffect
 * @brief   abstract spatial illustrative effect: a function of 3D position (paper 000)
 *
 * An illustrative effect alters a line attribute by where a point lies in space, not by
 * which object it belongs to. Each effect computes t = f'_E(x, y, z) in [0, 1] (ComputeT,
 * implemented by the subclasses: plane sweep, sphere, box, implicit function, camera,
 * lit volume, depth cue); the user's transfer function f_P maps t to the influence, and
 * the effect's Weight scales it: influence = Weight * f_P(t).
 *
 * Attribute names the line attribute the effect drives ("Width", "Saturation",
 * "Opacity", "Color", or any named scalar a later stage reads, e.g. "Randomness").
 * The scope restricts the effect to some objects (by name, matched against the lines'
 * ObjectNames, or by ObjectId); an empty scope means every object. Points outside the
 * scope are not influenced at all (they are left out of the blend, not set to 0).
 * Effects form a hierarchy through vtkIllustrativeEffectGroup and are applied by
 * vtkIllustrativeEffectFilter. All parameters are plain properties, so an animation
 * can key each of them on its own.
 *
 * @sa vtkIllustrativeEffectGroup vtkIllustrativeEffectFilter
 */
#ifndef vtkIllustrativeEffect_h
#define vtkIllustrativeEffect_h

#include "vtkIllustrationParameters.h"        // for vtkIllustration::ParameterTable
#include "vtkIllustrationSetters.h"           // for SetClamped, SetFinite
#include "vtkIllustrationStylizationModule.h" // for export macro
#include "vtkObject.h"
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE, VTK_NEWINSTANCE

#include <set>    // for std::set
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataObject;
class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkMultiProcessController;
class vtkPiecewiseFunction;
class vtkPolyData;

class VTKILLUSTRATIONSTYLIZATION_EXPORT vtkIllustrativeEffect : public vtkObject
{
public:
  vtkTypeMacro(vtkIllustrativeEffect, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A name, used in error messages. Default: none.
  vtkSetStringMacro(Name);
  vtkGetStringMacro(Name);
  ///@}

  ///@{
  /// The parametric function f_P mapping t in [0,1] to the influence. Default: none,
  /// which is the identity f_P(t) = t.
  virtual void SetTransferFunction(vtkPiecewiseFunction* f);
  vtkGetObjectMacro(TransferFunction, vtkPiecewiseFunction);
  ///@}

  ///@{
  /// Factor on the influence. Default: 1. Range: >= 0.
  virtual void SetWeight(double value)
  {
    vtkIllustration::SetClamped(this, "Weight", this->Weight, value, 0.0, VTK_DOUBLE_MAX);
  }
  vtkGetMacro(Weight, double);
  ///@}

  ///@{
  /// The attribute(s) this effect drives. SetAttribute makes `name` the only one,
  /// AddAttribute adds another (the same influence drives each). Default: "Width".
  /// Ignored by groups, which pass on each attribute their children drive.
  void SetAttribute(const char* name);
  void AddAttribute(const char* name);
  const char* GetAttribute() const;
  int GetNumberOfAttributes() const { return static_cast<int>(this->Attributes.size()); }
  const char* GetAttributeName(int i) const;
  ///@}

  ///@{
  /// Restrict the effect to objects, by name (as in the ObjectNames field array, or a
  /// node of the object hierarchy: then its whole sub-tree) or by ObjectId. Default:
  /// empty, every object.
  void AddScopeObject(const char* name);
  void AddScopeObjectId(int objectId);
  void RemoveAllScopeObjects();
  int GetNumberOfScopeObjects() const;
  int GetNumberOfScopeNames() const { return static_cast<int>(this->ScopeNames.size()); }
  const char* GetScopeName(int i) const;
  int GetNumberOfScopeIds() const { return static_cast<int>(this->ScopeIds.size()); }
  int GetScopeId(int i) const;
  ///@}

  /// The effect's type in scene documents: "group", "plane_sweep", "sphere", "box",
  /// "implicit", "camera", "lit_volume" or "depth_cue".
  virtual const char* GetEffectTypeName() const = 0;

  /// A new effect of a type named as GetEffectTypeName() gives it; nullptr for an unknown
  /// name. The caller owns the result.
  VTK_NEWINSTANCE static vtkIllustrativeEffect* NewEffect(const char* typeName);

  /// The effect types, comma separated.
  static const char* GetEffectTypeNames();

  /// The effect's numeric parameters: their keys in scene documents and animation paths,
  /// valid ranges, getters and setters (vtkIllustrationParameters.h). Subclasses append
  /// theirs to the base class's (weight).
  VTK_WRAPEXCLUDE virtual void GetParameters(vtkIllustration::ParameterTable& table);

  /// The first parameter out of its range, as "key: reason"; empty when all are valid.
  std::string CheckParameters();

  /// An empty string when a node of f_P at `t` may follow one at `previous` (-inf for the
  /// first): t in [0, 1], increasing; otherwise the reason.
  static std::string CheckTransferNode(double t, double previous);

  /// t = f'_E at point x with surface normal n (unit or zero), in [0, 1]. Valid after
  /// Prepare(). Thread-safe.
  virtual double ComputeT(const double x[3], const double n[3]) const = 0;

  /// Whether ComputeT may run on several threads at once. Default: true.
  virtual bool IsThreadSafe() const { return true; }

  /// f_P(t), thread-safe after Prepare().
  double MapT(double t) const;

  /// Get ready to evaluate on a set of lines (with ObjectId, ObjectNames) and, when
  /// given, the scene surfaces (placed by the hierarchy's world transforms) and the
  /// view: resolves the scope and computes what depends on the scene (such as a plane
  /// sweep's active segment) or on the view (a depth cue's camera). Returns 0 with
  /// GetLastError() set when the effect cannot be evaluated, or when one effect appears
  /// twice in the hierarchy (it keeps what Prepare resolves, so it has one place only).
  /// With the controller of a distributed run (vtkIllustrationPieces.h), each process
  /// passes its own piece of the surfaces and what depends on the scene is computed for
  /// the whole of it: a collective call, which every process makes.
  int Prepare(vtkPolyData* lines, vtkDataObject* surfaces,
    vtkIllustrationObjectHierarchy* hierarchy = nullptr, vtkIllustrationView* view = nullptr,
    vtkMultiProcessController* controller = nullptr);

  /// Why the last Prepare() failed.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// Names of the attributes driven by this effect (and its children).
  VTK_WRAPEXCLUDE virtual void GetDrivenAttributes(std::set<std::string>& attributes) const;

  /// The influence of this effect (or group) on `attribute` at a point of object
  /// `objectId`: returns false when the effect does not drive the attribute there.
  VTK_WRAPEXCLUDE virtual bool Evaluate(const std::string& attribute, int objectId,
    const double x[3], const double n[3], double& value) const;

  /// Includes the transfer function's modification time.
  vtkMTimeType GetMTime() override;

protected:
  friend class vtkIllustrativeEffectGroup;

  /// Context handed down the hierarchy by Prepare().
  struct PrepareContext
  {
    vtkPolyData* Lines;
    vtkDataObject* Surfaces;
    const std::set<int>* Scope; // effective scope (nullptr: every object)
    vtkIllustrationObjectHierarchy* Hierarchy;
    vtkIllustrationView* View;
    int Depth; // of this effect in the hierarchy, 0 at the root
    std::set<const vtkIllustrativeEffect*>* Prepared; // effects prepared so far (or null)
    vtkMultiProcessController* Controller;            // of a distributed run, or null
  };

  vtkIllustrativeEffect();
  ~vtkIllustrativeEffect() override;

  /// Subclass hook of Prepare(); the scope of this effect is already resolved into
  /// `context.Scope`. Default: nothing to do.
  virtual int PrepareEffect(const PrepareContext& context);
  int PrepareInScope(const PrepareContext& parent);
  bool InScope(int objectId) const;

  /// For subclasses: min and max of dot(x - origin, dir) over the points of the objects
  /// in scope (surfaces if given, in world coordinates, else the lines). Returns false
  /// when there are none.
  bool ProjectedRange(const PrepareContext& context, const double origin[3], const double dir[3],
    double& lo, double& hi) const;

  char* Name = nullptr;
  vtkPiecewiseFunction* TransferFunction = nullptr;
  double Weight = 1.0;
  std::vector<std::string> Attributes;
  std::vector<std::string> ScopeNames;
  std::vector<int> ScopeIds;
  std::string LastError;

  // Resolved at Prepare().
  std::set<int> ResolvedScope;
  bool HasScope = false;
  std::vector<double> Nodes; // x, y pairs of a piecewise-linear f_P
  std::vector<double> Table; // sampled f_P on [0, 1] for non-linear nodes

private:
  vtkIllustrativeEffect(const vtkIllustrativeEffect&) = delete;
  void operator=(const vtkIllustrativeEffect&) = delete;
};

#endif
