// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSceneSurfaceFilter
 * @brief   the camera-free scene stage: objects welded, triangulated, with normals and
 *          per-object topology
 *
 * vtkSceneSurfaceFilter does, once, everything about a scene that does not depend on
 * the view: it reads one or more polygonal objects (several input connections on port
 * 0, each a vtkPolyData or a composite data set whose vtkPolyData leaves are the
 * objects), welds exactly coincident points within each object (so STL triangle soups
 * work), triangulates every polygon and strip (quads along the shorter diagonal,
 * larger polygons by ear cutting), drops faces of zero area, and finds each face's
 * neighbours. Its output is what vtkFeatureLineExtractor reads for every view and what
 * vtkLineVisibilityFilter traces rays against; the pipeline re-executes it only when the
 * meshes (or LabelArrayName) change, never for a camera, an effect or a transform.
 *
 * Output: one vtkPolyData of triangles (32-bit cells), in object order, with
 * - points: the welded points of every object (an object's points are its own, so each
 *   object can be moved by a transform of the object hierarchy); float when every input
 *   is float, double otherwise;
 * - cell data ObjectId, Normals (unit face normals, double; with ComputeCellNormals),
 *   Label (the part label from the input cell array LabelArrayName, when set),
 *   EdgeNeighbors (3 ints: the face across each edge, from corner k to corner k+1; -1
 *   for none) and EdgeClasses (3 bytes of EdgeClassBits);
 * - point data Normals (with ComputePointNormals: area-weighted vertex normals, double;
 *   where a connected part's faces are wound inconsistently, the minority by area counts
 *   turned, so that the normals of a partly flipped mesh are those of the consistently
 *   wound one; a part that no orientation fits, a Moebius band or a seam stitched the
 *   wrong way round, keeps its faces' own winding);
 * - field data ObjectNames.
 *
 * Topology is per object: an edge is a manifold pair, a boundary (one face), or
 * non-manifold (more than two faces of the object). A face that repeats another of its
 * object (the same three corners, either winding: a shell saved twice over) is left out
 * of its edges' classes: each of its sides is NON_MANIFOLD, not REPRESENTATIVE, with the
 * face it repeats as neighbour, so it emits no line. Where two objects meet along their
 * open edges (exactly one face of each at the same positions) the two faces are each
 * other's neighbours across a SEAM. Each edge has one REPRESENTATIVE face (its lowest
 * face id), which vtkFeatureLineExtractor emits it from. FLIP marks a neighbour wound
 * against the face (inconsistent winding is handled, not refused).
 *
 * Between executions the filter remembers which input objects it made each part of its
 * output from. When it re-executes because some objects changed (a skinned or morphing
 * glTF mesh, one object of several replaced), an object whose vtkPolyData is the same
 * and unmodified is copied from the previous output instead of being welded and
 * analysed again; seams are matched again over the whole scene. The output is the same
 * as a full execution's, array for array (ReuseUnchangedObjects,
 * GetNumberOfRebuiltObjects).
 *
 * Errors (one line, no output): a non-finite coordinate or one beyond +-1e18 (rays are
 * traced in single precision), a polygon or strip referring to
 * a point that does not exist, more than 2^29 points or triangles. The filter is
 * threaded with vtkSMPTools, reports progress and honours AbortExecute.
 *
 * @sa vtkFeatureLineExtractor vtkLineVisibilityFilter vtkEmbreeOccluderLocator
 */
#ifndef vtkSceneSurfaceFilter_h
#define vtkSceneSurfaceFilter_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;
class VTKILLUSTRATIONLINES_EXPORT vtkSceneSurfaceFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSceneSurfaceFilter* New();
  vtkTypeMacro(vtkSceneSurfaceFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Bits of the EdgeClasses cell array, one byte per edge of a face. Bits 1-3 are the
  /// same as the extractor's EdgeFlags for BOUNDARY, NON_MANIFOLD and BORDER.
  enum EdgeClassBits
  {
    REPRESENTATIVE = 0x01, ///< this face emits the edge
    BOUNDARY = 0x02,       ///< no other face of the object, no seam
    NON_MANIFOLD = 0x04,   ///< three or more faces of the object; neighbour: the second
                           ///< face for the first (lowest id), the first for the others
    SEAM = 0x08,           ///< the open edge of another object at the same positions
    FLIP = 0x80            ///< the neighbour is wound against this face
  };

  ///@{
  /// Name of a cell array of part labels (e.g. a part id or a material), copied to the
  /// output as Label: vtkFeatureLineExtractor draws borders between different labels.
  /// An object without the array gets label 0 (with a warning). Default: none.
  vtkSetStringMacro(LabelArrayName);
  vtkGetStringMacro(LabelArrayName);
  ///@}

  ///@{
  /// Copy the objects that did not change since the last execution from its output
  /// (see above) instead of analysing them again. The filter then holds its output's
  /// arrays between executions; off, it holds nothing. Default: on.
  vtkSetMacro(ReuseUnchangedObjects, bool);
  vtkGetMacro(ReuseUnchangedObjects, bool);
  vtkBooleanMacro(ReuseUnchangedObjects, bool);
  ///@}

  ///@{
  /// Whether the output holds the unit face normals (cell data Normals). They take 24 bytes
  /// a face, over a quarter of the output; without them vtkFeatureLineExtractor computes
  /// the same normals, bit for bit, from the points for each execution (a few
  /// milliseconds a million faces). Turn it off where memory counts more than the
  /// extractor's time for each view: `illustrate render` does for one drawing. Default: on.
  vtkSetMacro(ComputeCellNormals, bool);
  vtkGetMacro(ComputeCellNormals, bool);
  vtkBooleanMacro(ComputeCellNormals, bool);
  ///@}

  ///@{
  /// Whether the output holds the vertex normals (point data Normals). Only
  /// vtkFeatureLineExtractor's smooth and suggestive contours use them, and refuse to run
  /// without them; leaving them out saves 24 bytes a point and the time to orient them.
  /// Default: on.
  vtkSetMacro(ComputePointNormals, bool);
  vtkGetMacro(ComputePointNormals, bool);
  vtkBooleanMacro(ComputePointNormals, bool);
  ///@}

  /// Objects welded and analysed by the last execution (the others were copied).
  vtkGetMacro(NumberOfRebuiltObjects, vtkIdType);

  ///@{
  /// The controller of a distributed run (vtkIllustrationPieces.h): with more than one
  /// process, each reads its own piece of the inputs (ParaView's pvbatch under MPI). Default:
  /// the global controller (vtkMultiProcessController::GetGlobalController()); without
  /// one, or with one process, the filter reads the whole scene. A distributed output
  /// also has the point array SourcePointIds (the smallest of the input's point GlobalIds
  /// welded into each point) and the cell array SourceCellIds (each face's input cell's
  /// GlobalIds), -1 where the input has none: with ids numbered in the order of the whole
  /// input (ParaView's GenerateGlobalIds before the data is split), process 0 orders the
  /// gathered lines as one process orders them (vtkFeatureLineExtractor).
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkSceneSurfaceFilter();
  ~vtkSceneSurfaceFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* LabelArrayName = nullptr;
  bool ReuseUnchangedObjects = true;
  bool ComputeCellNormals = true;
  bool ComputePointNormals = true;
  vtkIdType NumberOfRebuiltObjects = 0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkSceneSurfaceFilter(const vtkSceneSurfaceFilter&) = delete;
  void operator=(const vtkSceneSurfaceFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
