// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFeatureLineExtractor
 * @brief   the feature lines of a scene as seen from a view
 *
 * vtkFeatureLineExtractor reads the scene surface of vtkSceneSurfaceFilter (welded
 * triangles with normals and per-object topology) and produces the edges an
 * illustrator draws:
 *
 * - CONTOUR: mesh contours (silhouettes), edges between a front- and a back-facing face;
 * - SMOOTH_CONTOUR: the zero set of n.v interpolated over faces from vertex normals
 *   (off by default);
 * - BOUNDARY: edges used by one face;
 * - NON_MANIFOLD: edges used by more than two faces of an object;
 * - BORDER: edges between faces of different labels (the scene's Label array), and
 *   seams where two objects meet along their open edges;
 * - CREASE: edges whose adjacent face normals differ by more than CreaseAngle;
 * - SUGGESTIVE_CONTOUR: suggestive contours (DeCarlo et al. 2003; off by default): on
 *   faces that face the viewer, the zero set of the radial curvature (the normal
 *   curvature in the direction of the view vector projected onto the tangent plane)
 *   where its derivative in that direction is positive, above
 *   SuggestiveContourDerivative, and where the view is at least SuggestiveContourAngle
 *   from the normal; from per-vertex curvature tensors (vtkSurfaceCurvature), which are
 *   kept while the scene and its transforms stay;
 * - INTERSECTION: where the surfaces of two objects pass through each other (off by
 *   default; IntersectionsWithinObjects adds those of two parts of one object), the
 *   curves computed exactly from the crossing triangles (vtkSurfaceIntersections), in
 *   world positions, so they follow objects that move; not recomputed when only the
 *   camera changes.
 *
 * Only what depends on the view or on the objects' transforms is computed here (which
 * faces face the viewer, contours, smooth contours; world positions when the object
 * hierarchy moves objects); welding, triangulation, normals and adjacency come from the
 * scene stage, which the pipeline does not re-execute for a new camera. Boundaries,
 * borders and creases do not depend on the view and keep their place on the model: their
 * classification is kept between executions while the input, the hierarchy and the
 * settings stay the same (GetNumberOfEdgeClassifications), so that a camera move only
 * compares the faces' facing.
 *
 * Input: the output of vtkSceneSurfaceFilter (cell arrays ObjectId, EdgeNeighbors,
 * EdgeClasses, optionally Normals, computed here, bit for bit the same, when absent, and
 * Label; point array Normals, needed only for smooth and suggestive contours; field
 * array ObjectNames).
 * Output: the feature edges as two-point line cells in world coordinates with the cell
 * arrays EdgeType (the first of BOUNDARY, NON_MANIFOLD, BORDER, CREASE, CONTOUR,
 * SMOOTH_CONTOUR that applies: the types anchored on the model come first, so an edge
 * has the same type in every view; INTERSECTION segments are their own cells),
 * EdgeFlags (a bit 1 << type for each type that applies), ObjectId (for an intersection,
 * the lower of the two objects'), FaceIds (the two scene triangles beside the edge, or
 * the two that cross; -1 for none) and Normals (the mean normal of those faces; for
 * contours its part perpendicular to the view); field array ObjectNames. Cells are
 * sorted by their end points (intersections by their faces, after the other edges), so
 * the output is deterministic.
 *
 * Contours need a view (SetView). Objects move by the world transforms of the object
 * hierarchy (SetObjectHierarchy), matched by name. The filter is threaded with
 * vtkSMPTools, reports progress and honours AbortExecute.
 *
 * @sa vtkSceneSurfaceFilter vtkFeatureLineChainer vtkLineVisibilityFilter
 */
#ifndef vtkFeatureLineExtractor_h
#define vtkFeatureLineExtractor_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkIllustrationSetters.h"     // for SetClamped, SetFinite
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkMultiProcessController;

class VTKILLUSTRATIONLINES_EXPORT vtkFeatureLineExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureLineExtractor* New();
  vtkTypeMacro(vtkFeatureLineExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of the EdgeType array. When an edge has several types, BOUNDARY, NON_MANIFOLD,
  /// BORDER and CREASE win over CONTOUR (see EdgeType above).
  enum EdgeTypes
  {
    BOUNDARY = 1,
    NON_MANIFOLD = 2,
    BORDER = 3,
    CONTOUR = 4,
    SMOOTH_CONTOUR = 5,
    CREASE = 6,
    INTERSECTION = 7,
    SUGGESTIVE_CONTOUR = 8
  };

  /// Name of an EdgeTypes value ("boundary", "crease", ...), "unknown" otherwise.
  static const char* GetEdgeTypeName(int type);

  ///@{
  /// The view; required when contours are extracted. Default: none.
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// The object hierarchy whose world transforms move the objects. Default: none (the
  /// objects stay where the scene has them).
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  ///@}

  ///@{
  /// Extract mesh contours (silhouettes). Default: on.
  vtkSetMacro(ExtractContours, bool);
  vtkGetMacro(ExtractContours, bool);
  vtkBooleanMacro(ExtractContours, bool);
  ///@}

  ///@{
  /// Extract smooth contours (interpolated n.v = 0). They need the scene surface's
  /// vertex normals (vtkSceneSurfaceFilter::ComputePointNormals, on by default): without
  /// them the filter fails with a message. Default: off.
  vtkSetMacro(ExtractSmoothContours, bool);
  vtkGetMacro(ExtractSmoothContours, bool);
  vtkBooleanMacro(ExtractSmoothContours, bool);
  ///@}

  ///@{
  /// Extract boundary edges. Default: on.
  vtkSetMacro(ExtractBoundaries, bool);
  vtkGetMacro(ExtractBoundaries, bool);
  vtkBooleanMacro(ExtractBoundaries, bool);
  ///@}

  ///@{
  /// Extract non-manifold edges. Default: on.
  vtkSetMacro(ExtractNonManifold, bool);
  vtkGetMacro(ExtractNonManifold, bool);
  vtkBooleanMacro(ExtractNonManifold, bool);
  ///@}

  ///@{
  /// Extract borders between labelled parts and between touching objects. Default: on.
  vtkSetMacro(ExtractBorders, bool);
  vtkGetMacro(ExtractBorders, bool);
  vtkBooleanMacro(ExtractBorders, bool);
  ///@}

  ///@{
  /// Extract creases. Default: on.
  vtkSetMacro(ExtractCreases, bool);
  vtkGetMacro(ExtractCreases, bool);
  vtkBooleanMacro(ExtractCreases, bool);
  ///@}

  ///@{
  /// Extract suggestive contours. Like smooth contours, they need the scene surface's
  /// vertex normals. Default: off.
  vtkSetMacro(ExtractSuggestiveContours, bool);
  vtkGetMacro(ExtractSuggestiveContours, bool);
  vtkBooleanMacro(ExtractSuggestiveContours, bool);
  ///@}

  ///@{
  /// The least derivative of the radial curvature along the projected view direction for
  /// a suggestive contour, in units of 1 / (object size)^2 (the object's bounding-box
  /// diagonal): larger keeps only the strongest. Default: 300. Range: [0, 1e6].
  virtual void SetSuggestiveContourDerivative(double value)
  {
    vtkIllustration::SetClamped(
      this, "SuggestiveContourDerivative", this->SuggestiveContourDerivative, value, 0.0, 1e6);
  }
  vtkGetMacro(SuggestiveContourDerivative, double);
  ///@}

  ///@{
  /// The least angle in degrees between the view direction and the surface normal for a
  /// suggestive contour: where the surface faces the viewer almost squarely the radial
  /// direction, and with it the radial curvature, is not defined. Default: 30.
  /// Range: [0, 89].
  virtual void SetSuggestiveContourAngle(double value)
  {
    vtkIllustration::SetClamped(
      this, "SuggestiveContourAngle", this->SuggestiveContourAngle, value, 0.0, 89.0);
  }
  vtkGetMacro(SuggestiveContourAngle, double);
  ///@}

  ///@{
  /// Passes of smoothing of the curvature tensors that suggestive contours come from
  /// (each averages a vertex's tensor over one more ring of faces): scanned surfaces need
  /// a few, or their noise draws lines everywhere. Default: 6. Range: [0, 100].
  vtkSetClampMacro(CurvatureSmoothing, int, 0, 100);
  vtkGetMacro(CurvatureSmoothing, int);
  ///@}

  ///@{
  /// Extract intersection curves between objects. Default: off.
  vtkSetMacro(ExtractIntersections, bool);
  vtkGetMacro(ExtractIntersections, bool);
  vtkBooleanMacro(ExtractIntersections, bool);
  ///@}

  ///@{
  /// With ExtractIntersections, also where two parts of one object pass through each
  /// other (triangles of the object that share no corner). Default: off.
  vtkSetMacro(IntersectionsWithinObjects, bool);
  vtkGetMacro(IntersectionsWithinObjects, bool);
  vtkBooleanMacro(IntersectionsWithinObjects, bool);
  ///@}

  /// How many times the intersection curves were computed (they are kept while the
  /// scene and the objects' transforms stay the same).
  vtkGetMacro(NumberOfIntersectionUpdates, vtkIdType);

  /// How many times the view-independent classification of the edges (creases, borders,
  /// boundaries, seams) has been made: once per input, hierarchy state and settings; a
  /// camera move makes none.
  vtkGetMacro(NumberOfEdgeClassifications, vtkIdType);

  /// The candidate pairs of triangles the last computation of the intersection curves
  /// looked at: near linear in the triangles, however unevenly sized and crowded.
  vtkGetMacro(NumberOfIntersectionPairs, long long);

  ///@{
  /// Angle in degrees between adjacent face normals above which an edge is a crease.
  /// Default: 60. Range: [0, 180].
  virtual void SetCreaseAngle(double value)
  {
    vtkIllustration::SetClamped(this, "CreaseAngle", this->CreaseAngle, value, 0.0, 180.0);
  }
  vtkGetMacro(CreaseAngle, double);
  ///@}

  ///@{
  /// The controller of a distributed run (vtkIllustrationPieces.h): with more than one
  /// process, each extracts the lines of its own piece of the scene surface and process
  /// 0 gathers them, joining the edges along the seams between pieces (two faces of one
  /// object held by different processes: a crease, contour or border, or nothing, as in
  /// the whole surface; no false boundary); process 0's output is then every line, the
  /// others' are empty. Where the scene surface has SourcePointIds for every end point
  /// (the input pieces' point GlobalIds, vtkSceneSurfaceFilter), the feature edges are
  /// in the order and direction one process gives them from the whole input numbered
  /// that way; otherwise in the order of their end points' coordinates (whatever the
  /// pieces). Smooth and suggestive contours come after them, by position; near a seam
  /// they use the vertex normals of one piece; intersections are found within each piece
  /// only. Default: the global controller (vtkMultiProcessController::GetGlobalController()).
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Includes the object hierarchy's modification time and, when contours are
  /// extracted, the view's camera's (GetCameraMTime(): an image size change does not
  /// re-extract).
  vtkMTimeType GetMTime() override;

protected:
  vtkFeatureLineExtractor();
  ~vtkFeatureLineExtractor() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIllustrationView* View = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  vtkMultiProcessController* Controller = nullptr;
  bool ExtractContours = true;
  bool ExtractSmoothContours = false;
  bool ExtractBoundaries = true;
  bool ExtractNonManifold = true;
  bool ExtractBorders = true;
  bool ExtractCreases = true;
  bool ExtractIntersections = false;
  bool ExtractSuggestiveContours = false;
  double SuggestiveContourDerivative = 300.0;
  double SuggestiveContourAngle = 30.0;
  int CurvatureSmoothing = 6;
  bool IntersectionsWithinObjects = false;
  vtkIdType NumberOfIntersectionUpdates = 0;
  vtkIdType NumberOfEdgeClassifications = 0;
  long long NumberOfIntersectionPairs = 0;
  double CreaseAngle = 60.0;
  // The input whose ids were last checked, and its modification time: a frame that
  // changes only the camera does not check them again.
  const void* CheckedInput = nullptr;
  vtkMTimeType CheckedInputTime = 0;

private:
  // The intersection curves of the last computation, and what they were computed for.
  struct IntersectionCache;
  std::unique_ptr<IntersectionCache> Intersections;
  struct CurvatureCache;
  std::unique_ptr<CurvatureCache> Curvatures;
  // The view-independent classification of every edge (creases, borders, boundaries),
  // and what it was made for: a camera move classifies only the contours.
  struct StaticEdgeCache;
  std::unique_ptr<StaticEdgeCache> StaticEdges;

  // The lines of `input` into `output`; with `open`, in a distributed run, the edges
  // with one face in this piece go there instead, to be matched across the pieces.
  struct OpenEdges;
  int Extract(vtkPolyData* input, vtkPolyData* output, OpenEdges* open);

  vtkFeatureLineExtractor(const vtkFeatureLineExtractor&) = delete;
  void operator=(const vtkFeatureLineExtractor&) = delete;
};

#endif
