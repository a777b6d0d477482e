// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFeatureLineExtractor
 * @brief   extract the feature lines of polygonal scenes as seen by a camera
 *
 * vtkFeatureLineExtractor reads one or more polygonal objects (several input
 * connections on port 0, each a vtkPolyData or a composite data set whose leaves are
 * vtkPolyData; every leaf is one object) and produces the edges an illustrator draws:
 *
 * - CONTOUR: mesh contours (silhouettes), edges between a front- and a back-facing face;
 * - SMOOTH_CONTOUR: the zero set of n.v interpolated over faces from vertex normals
 *   (off by default);
 * - BOUNDARY: edges used by one face;
 * - NON_MANIFOLD: edges used by more than two faces;
 * - BORDER: edges between faces of different labels (the cell array named by
 *   LabelArrayName), and seams where two objects meet along their open edges;
 * - CREASE: edges whose adjacent face normals differ by more than CreaseAngle.
 *
 * Polygons of any size are triangulated; exactly coincident points are welded first
 * (so STL triangle soups work); faces of zero area are dropped. Faces whose winding
 * disagrees across an edge are handled (the facing test then flips). Topology is per
 * object: objects that touch along coincident points make no non-manifold edges.
 *
 * Output port 0: the feature edges as two-point line cells with the cell arrays
 * EdgeType (the first of BOUNDARY, NON_MANIFOLD, BORDER, CONTOUR, SMOOTH_CONTOUR,
 * CREASE that applies), EdgeFlags (a bit 1 << type for each type that applies),
 * ObjectId, FaceIds (the two triangles of output 1 beside the edge, -1 for none) and
 * Normals (the mean normal of those faces; for contours its part perpendicular to the
 * view). Cells are sorted by their end points, so the output is deterministic.
 * Output port 1: the welded, triangulated scene surface (all objects), with cell array
 * ObjectId and point array Normals (area-weighted vertex normals). It is the occluder
 * input the visibility filter expects: FaceIds index its cells.
 * Both outputs carry the field array ObjectNames.
 *
 * Contours depend on the camera (SetCamera); boundaries, creases and borders do not.
 * The filter is threaded with vtkSMPTools, reports progress and honours AbortExecute.
 *
 * @sa vtkFeatureLineChainer vtkLineVisibilityFilter
 */
#ifndef vtkFeatureLineExtractor_h
#define vtkFeatureLineExtractor_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkCamera;

class VTKILLUSTRATIONLINES_EXPORT vtkFeatureLineExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureLineExtractor* New();
  vtkTypeMacro(vtkFeatureLineExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of the EdgeType array. Lower values win when an edge has several types.
  enum EdgeTypes
  {
    BOUNDARY = 1,
    NON_MANIFOLD = 2,
    BORDER = 3,
    CONTOUR = 4,
    SMOOTH_CONTOUR = 5,
    CREASE = 6
  };

  /// Name of an EdgeTypes value ("boundary", "crease", ...), "unknown" otherwise.
  static const char* GetEdgeTypeName(int type);

  ///@{
  /// The view camera; required when contours are extracted. Default: none.
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Extract mesh contours (silhouettes). Default: on.
  vtkSetMacro(ExtractContours, bool);
  vtkGetMacro(ExtractContours, bool);
  vtkBooleanMacro(ExtractContours, bool);
  ///@}

  ///@{
  /// Extract smooth contours (interpolated n.v = 0). Default: off.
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
  /// Angle in degrees between adjacent face normals above which an edge is a crease.
  /// Default: 60. Range: [0, 180].
  vtkSetClampMacro(CreaseAngle, double, 0.0, 180.0);
  vtkGetMacro(CreaseAngle, double);
  ///@}

  ///@{
  /// Name of a cell array of part labels (e.g. a part id or material). Edges between
  /// faces of different labels are BORDER edges. Default: none (only objects).
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// Keep the welded, triangulated scene between executions while the inputs and the
  /// label array do not change, so that a camera move only redoes what depends on the
  /// view (facing, contours). Costs memory of the order of the input. Default: on.
  vtkSetMacro(CacheScene, bool);
  vtkGetMacro(CacheScene, bool);
  vtkBooleanMacro(CacheScene, bool);
  ///@}

  /// Includes the camera's modification time.
  vtkMTimeType GetMTime() override;

  /// The scene surface (output port 1).
  vtkPolyData* GetSurfaceOutput();

protected:
  vtkFeatureLineExtractor();
  ~vtkFeatureLineExtractor() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera = nullptr;
  bool ExtractContours = true;
  bool ExtractSmoothContours = false;
  bool ExtractBoundaries = true;
  bool ExtractNonManifold = true;
  bool ExtractBorders = true;
  bool ExtractCreases = true;
  double CreaseAngle = 60.0;
  char* LabelArrayName = nullptr;
  bool CacheScene = true;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;

  vtkFeatureLineExtractor(const vtkFeatureLineExtractor&) = delete;
  void operator=(const vtkFeatureLineExtractor&) = delete;
};

#endif
