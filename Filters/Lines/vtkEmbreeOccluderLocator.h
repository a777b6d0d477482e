// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkEmbreeOccluderLocator
 * @brief   the occluders of a scene as Embree BVHs, one per object, placed by instances
 *
 * vtkEmbreeOccluderLocator answers "does a surface lie between this point and the
 * viewer, and how many?" for vtkLineVisibilityFilter. Like VTK's cell locators it is
 * built from a data set (SetDataSet: a vtkPolyData, typically the triangles of
 * vtkSceneSurfaceFilter; other polygons and strips are triangulated) and Update()
 * rebuilds it only when the data set or the locator changed since the last build (its
 * BuildTime).
 *
 * Each object (a run of faces with the same ObjectId) gets its own Embree BVH in its
 * own coordinates, placed in a top-level scene by an instance whose transform is the
 * object's world transform in the object hierarchy (SetObjectHierarchy). When only
 * transforms change, Update() moves the instances and re-commits the top-level scene:
 * no object's BVH is rebuilt (GetNumberOfObjectBuilds() counts BVH builds). When the
 * data set changes, an object whose triangles have the same corners (in single
 * precision, in the same order) as in the last build keeps its BVH: only the objects
 * that deform or are replaced by other geometry are built again.
 *
 * For one drawing, a ray region (SetRayRegion, set by vtkLineVisibilityFilter's
 * CullOccluders) lets a build put into each BVH only the triangles that can stop a ray
 * of that region; such BVHs answer only those rays, and Update() replaces them by whole
 * ones when the region or an object's placement changes.
 *
 * The data set's 32-bit triangle connectivity, and its float points when their array has
 * room for one spare point (vtkSceneSurfaceFilter allocates it so), are traced in place,
 * without a copy: the locator holds them. Changed in place (their arrays' or owners'
 * modification times, buffers or sizes), they make every BVH built from them be built
 * again, as does any change of a data set whose arrays are the ones already in use.
 *
 * Embree traces in single precision: the vertices are stored relative to an origin near
 * the scene, and a scene less than 1e-6 or more than 1e6 units across is divided by the
 * power of two nearest its size (exactly), so that a model of 1e-20 or 1e17 units is
 * traced as one of 1 (Embree's products of three coordinates would vanish or overflow).
 * Error (GetLastError, no occluders): a coordinate that is not a finite number.
 *
 * Every hit Embree finds in single precision is confirmed in double precision against
 * the triangle (rays that graze a silhouette otherwise report hits that are not there).
 * Queries are thread-safe.
 *
 * @sa vtkLineVisibilityFilter vtkSceneSurfaceFilter vtkIllustrationObjectHierarchy
 */
#ifndef vtkEmbreeOccluderLocator_h
#define vtkEmbreeOccluderLocator_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkLocator.h"
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr, std::shared_ptr

class vtkIllustrationObjectHierarchy;
class vtkPolyData;
namespace vtkIllustration
{
class RayRegion;
}

class VTKILLUSTRATIONLINES_EXPORT vtkEmbreeOccluderLocator : public vtkLocator
{
public:
  static vtkEmbreeOccluderLocator* New();
  vtkTypeMacro(vtkEmbreeOccluderLocator, vtkLocator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Embree BVH build quality.
  enum BuildQualities
  {
    LOW_QUALITY = 0,
    MEDIUM_QUALITY = 1,
    HIGH_QUALITY = 2
  };

  ///@{
  /// Embree build quality (LOW_QUALITY, MEDIUM_QUALITY, HIGH_QUALITY). Default:
  /// LOW_QUALITY (fastest build; tracing a line drawing needs few rays).
  vtkSetClampMacro(BuildQuality, int, LOW_QUALITY, HIGH_QUALITY);
  vtkGetMacro(BuildQuality, int);
  ///@}

  ///@{
  /// The object hierarchy whose world transforms place the objects (matched by the
  /// data set's ObjectNames). Default: none (the objects stay where they are).
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  ///@}

  /// Rebuild when the data set or the locator changed; build whole BVHs when the current
  /// ones are culled for another ray region (or none) or a culled object moved; otherwise
  /// move the instances when the object hierarchy changed. Errors are reported with
  /// vtkErrorMacro and leave the locator empty (GetLastError()).
  void Update() override;

  /// Build the BVHs from the data set (always; culled when a ray region is set).
  void BuildLocator() override;

  void FreeSearchStructure() override;

  /// Level 0: the world bounding box of every object (of its placed triangles), as lines.
  void GenerateRepresentation(int level, vtkPolyData* pd) override;

  /// Why the last build failed; empty otherwise.
  const char* GetLastError() const;

  ///@{
  /// Statistics: BVH builds (one per object per build) and top-level commits since the
  /// locator was made, and the seconds the last Update() spent building.
  vtkGetMacro(NumberOfObjectBuilds, vtkIdType);
  vtkGetMacro(NumberOfSceneCommits, vtkIdType);
  vtkGetMacro(LastBuildSeconds, double);
  ///@}

  /// Number of triangles in the locator; 0 before a build.
  vtkIdType GetNumberOfTriangles() const;

  /// Length of the diagonal of the occluders' world bounding box (1 when empty).
  double GetDiagonal() const;

  /// The occluders' world bounding box (xmin, xmax, ...); min above max when empty.
  void GetWorldBounds(double bounds[6]) const;

  /// Surfaces between `p` and the viewer along the unit direction `dir`, hits in
  /// (tnear, tfar) only, ignoring the faces (cells of the data set) `ignore` (numIgnore
  /// of them, at most 4; negative ids are skipped). count false: 1 at the first hit, else 0. count
  /// true: the number of distinct surfaces, at most 64: the hits are taken nearest first (the
  /// nearest 256), and one within mergeDistance of the nearest hit of the surface before it is
  /// that surface (a ray through a shared edge meets both faces), whichever order the BVH
  /// finds them in. `object` is the ObjectId of the line the ray starts from: objects
  /// that do not occlude (vtkIllustrationObjectHierarchy::SetOccludes) hide only their own
  /// lines (-1: none of them hides anything). When `throughContext` is given, it is set
  /// to whether the ray, hidden by nothing, crosses a context surface of another object
  /// (the line is seen through it). Thread-safe after Update(). After a culled build
  /// (SetRayRegion) only rays that start in that region and run towards the viewer are
  /// answered as a whole build would. (With HIGH_QUALITY, Embree may report a hit twice:
  /// the same distance, counted once, but a ray of more than 256 hits may then count
  /// its far ones differently.)
  VTK_WRAPEXCLUDE int Occluders(const double p[3], const double dir[3], double tnear, double tfar,
    const vtkIdType* ignore, int numIgnore, bool count, double mergeDistance, int object = -1,
    bool* throughContext = nullptr) const;

  /// Whether an object of the last build does not occlude (a context object).
  bool HasContextObjects() const;

  /// Culling (C++ only; vtkLineVisibilityFilter::SetCullOccluders): where in the image
  /// the rays of the next traces start (vtkIllustrationRayRegion.h, internal to the
  /// module). Null (the default): anywhere. A build while a region is set puts into each
  /// object's BVH only the triangles that can stop a ray of that region (the same hits,
  /// in a fraction of the time for one drawing). Those BVHs serve that region alone, and
  /// their objects placed as they were: when Update() finds another region (or none) or
  /// an object moved, and nothing else changed, it builds every object whole (as without
  /// a region) and keeps those BVHs for any later region; an object's visibility or
  /// occluding flag changes no BVH. When the data set changes, an unchanged object keeps
  /// its BVH if it is whole, or culled for the same region and placement. Setting it does
  /// not modify the locator.
  VTK_WRAPEXCLUDE void SetRayRegion(std::shared_ptr<const vtkIllustration::RayRegion> region);

  /// Whether the next Update() reads the ray region: it builds (the data set or the
  /// locator changed), or the current BVHs are culled (and the region says whether they
  /// still serve). Otherwise the region is not looked at, and a caller need not make one.
  bool WouldUseRayRegion();

  /// Triangles in the BVHs of the last build: GetNumberOfTriangles(), or fewer when they
  /// were culled to a ray region.
  vtkIdType GetNumberOfTracedTriangles() const;

  /// Includes the object hierarchy's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkEmbreeOccluderLocator();
  ~vtkEmbreeOccluderLocator() override;

  int BuildQuality = LOW_QUALITY;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  vtkIdType NumberOfObjectBuilds = 0;
  vtkIdType NumberOfSceneCommits = 0;
  double LastBuildSeconds = 0.0;

private:
  vtkEmbreeOccluderLocator(const vtkEmbreeOccluderLocator&) = delete;
  void operator=(const vtkEmbreeOccluderLocator&) = delete;

  bool UpdateTransforms();
  void Build(bool cull);
  bool OccludersChanged();  // whether Update() builds: the data set or the locator changed
  bool CulledMoved() const; // whether an object of culled BVHs has another transform now
  bool Triangulate(vtkPolyData* pd);

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
