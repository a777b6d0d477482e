// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFeatureLineChainer
 * @brief   join feature edges into long paths and parameterize them by arc length
 *
 * vtkFeatureLineChainer reads line cells (typically the two-point edges of
 * vtkFeatureLineExtractor) and joins them into polylines ("paths"): a path continues
 * through a point when exactly two segments of the same EdgeType and ObjectId meet
 * there; it stops at every other point. Closed loops become closed polylines whose
 * last point repeats the first.
 *
 * Every output point records PathId and PathParameter, the arc length (world units)
 * from the start of its whole, unbroken path. This parameterization is computed
 * before visibility cuts anything, so a style indexed by it stays put on the model
 * when an occluder later breaks the path (paper 001, section 5.2).
 *
 * Input: vtkPolyData with line cells; the cell arrays EdgeType and ObjectId are used
 * when present (all 0 otherwise), FaceIds and Normals are carried along.
 * Output: one polyline per path. Point data: PathId, PathParameter, EdgeType,
 * ObjectId, Normals (mean of the adjacent segments' normals) and SegmentFaceIds (the
 * FaceIds of the segment starting at that point). Cell data: PathId, EdgeType,
 * ObjectId, PathLength, Closed. Field data is passed. The output is deterministic:
 * the paths anchored on the model (every type but CONTOUR, SMOOTH_CONTOUR and
 * SUGGESTIVE_CONTOUR) come
 * first, then the contours, each in the order of their first input segment; a path
 * runs in the direction of its first segment. With the extractor's output (whose
 * anchored edges, their types and their order do not depend on the view) an anchored
 * path therefore keeps its PathId, its start and its PathParameter in every view and
 * under rigid motion (paper 001, section 5: styles stay on the model from frame to
 * frame), unless MergeEdgeTypes joins it to a contour.
 *
 * Contours are the view's own. With FollowPreviousContours (for animations: frames in
 * order), the chainer remembers each execution's contour points and their PathParameter,
 * and turns every contour path of the next execution to follow them (paper 001, section
 * 5: a style that stays put from frame to frame): a closed loop starts at the vertex
 * where the nearest previous contour point of its object (within 2 % of the lines'
 * extent) had parameter 0, and runs the same way round; an open path runs from the end
 * whose parameters agree best with the previous ones. Its output then depends on the
 * executions before it: a frame rendered alone differs from the same frame in a
 * sequence, and a resumed sequence must run the frames before it (the chaining alone)
 * first. ResetContourHistory() forgets them.
 *
 * Pieces: the chainer reads the whole input and, asked for piece p of n, keeps the paths
 * with PathId % n == p (PathId and PathParameter stay those of the whole drawing).
 *
 * @sa vtkFeatureLineExtractor vtkLineVisibilityFilter
 */
#ifndef vtkFeatureLineChainer_h
#define vtkFeatureLineChainer_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;
class VTKILLUSTRATIONLINES_EXPORT vtkFeatureLineChainer : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureLineChainer* New();
  vtkTypeMacro(vtkFeatureLineChainer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Join segments of different EdgeType into one path when they meet end to end at a
  /// point where no other segment of the object ends. Default: off (a path has one type).
  vtkSetMacro(MergeEdgeTypes, bool);
  vtkGetMacro(MergeEdgeTypes, bool);
  vtkBooleanMacro(MergeEdgeTypes, bool);
  ///@}

  ///@{
  /// Turn contour paths to follow the previous execution's (see above). Default: off.
  vtkSetMacro(FollowPreviousContours, bool);
  vtkGetMacro(FollowPreviousContours, bool);
  vtkBooleanMacro(FollowPreviousContours, bool);
  ///@}

  /// Forget the previous executions' contours (the next one is chained as if first).
  void ResetContourHistory();

  ///@{
  /// The controller of a distributed run (vtkIllustrationPieces.h): with more than one
  /// process, process 0 holds every line (vtkFeatureLineExtractor gathers them) and keeps
  /// every path, whatever piece it is asked for. Default: the global controller
  /// (vtkMultiProcessController::GetGlobalController()).
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkFeatureLineChainer();
  ~vtkFeatureLineChainer() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool MergeEdgeTypes = false;
  bool FollowPreviousContours = false;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkFeatureLineChainer(const vtkFeatureLineChainer&) = delete;
  void operator=(const vtkFeatureLineChainer&) = delete;

  struct HistoryData;
  std::unique_ptr<HistoryData> History;
};

#endif
