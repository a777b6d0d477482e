// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineVisibilityFilter
 * @brief   exact hidden-line removal of 3D lines against scene surfaces (Embree)
 *
 * vtkLineVisibilityFilter decides, for every point of every input polyline, whether a
 * surface of the occluder scene lies between it and the camera. Each polyline is split
 * at the points where its visibility changes; those points are found by sampling every
 * segment every SampleSpacing pixels of the output image and refining each change by
 * bisection until it is located to Tolerance pixels. Hidden parts are kept and
 * labelled, not dropped, so a drawing can show them dashed or faint.
 *
 * Input port 0: polylines, typically from vtkFeatureLineChainer. All point data is
 * interpolated onto the new points (PathParameter therefore stays that of the whole,
 * unbroken path), except vtkIdType arrays such as SegmentFaceIds, which VTK does not
 * interpolate; cell data is copied to every piece.
 * Input port 1: the occluders, a vtkPolyData of triangles, typically the output of
 * vtkSceneSurfaceFilter (the surface the lines were extracted from). When the lines
 * carry SegmentFaceIds (indices of the triangles beside each segment in that surface),
 * rays ignore those triangles, which makes lines that lie on their own surface robust
 * at grazing angles; a ray also ignores hits closer than RelativeOffset times the
 * occluders' bounding-box diagonal.
 * Output: the pieces as polylines with point and cell array Visible and, when
 * ComputeQuantitativeInvisibility is on, QuantitativeInvisibility (number of surfaces
 * in front; pieces are then also split where that number changes). Visible classifies
 * each piece by what lies in front of it (vtkIllustration::VisibilityClasses): 1
 * nothing, 0 an occluding surface, 2 only context surfaces of other objects
 * (vtkIllustrationObjectHierarchy::SetOccludes false: a line of a bone inside a context
 * skin is seen through the skin); pieces are split where the class changes. Points
 * behind the eye of a perspective camera are hidden.
 *
 * The view (SetView) gives the camera and the image size in which lengths are measured.
 * Rays are traced in parallel (vtkSMPTools) against a vtkEmbreeOccluderLocator, which
 * rebuilds its BVHs only when the occluders change: a camera move re-traces, and an
 * object moved by the object hierarchy (SetObjectHierarchy) moves its instance.
 *
 * @sa vtkFeatureLineExtractor vtkFeatureLineChainer vtkEmbreeOccluderLocator
 */
#ifndef vtkLineVisibilityFilter_h
#define vtkLineVisibilityFilter_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkIllustrationSetters.h"     // for SetClamped, SetFinite
#include "vtkPolyDataAlgorithm.h"

class vtkEmbreeOccluderLocator;
class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;

class vtkMultiProcessController;
class VTKILLUSTRATIONLINES_EXPORT vtkLineVisibilityFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkLineVisibilityFilter* New();
  vtkTypeMacro(vtkLineVisibilityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The view (required): camera and image size.
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// The locator that holds the occluders' BVHs. Default: a vtkEmbreeOccluderLocator
  /// of the filter's own (never null; SetLocator(nullptr) gives the filter a new one on
  /// its next execution). The filter sets the locator's data set (its occluder input)
  /// and object hierarchy, so give each filter a locator of its own: two filters that
  /// share one rebuild it in turn.
  virtual void SetLocator(vtkEmbreeOccluderLocator* locator);
  vtkGetObjectMacro(Locator, vtkEmbreeOccluderLocator);
  ///@}

  ///@{
  /// The object hierarchy whose world transforms place the occluding objects (given to
  /// the locator). Default: none.
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  ///@}

  ///@{
  /// Set the occluder input (port 1).
  void SetOccluderConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetOccluderData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /// Distance between visibility samples along a segment, in pixels. Default: 2.
  /// Range: [0.05, 1000]. Smaller finds smaller occluders, costs more rays.
  virtual void SetSampleSpacing(double value)
  {
    vtkIllustration::SetClamped(this, "SampleSpacing", this->SampleSpacing, value, 0.05, 1000.0);
  }
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// Accuracy of a visibility change point, in pixels. Default: 0.01.
  /// Range: [1e-6, 10].
  virtual void SetTolerance(double value)
  {
    vtkIllustration::SetClamped(this, "Tolerance", this->Tolerance, value, 1e-6, 10.0);
  }
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Pieces shorter than this many pixels take the visibility of a neighbouring piece
  /// (slivers where a line ends exactly on an occluding contour). Default: 0.5.
  /// Range: [0, 100]; 0 keeps every piece.
  virtual void SetMinimumPieceLength(double value)
  {
    vtkIllustration::SetClamped(
      this, "MinimumPieceLength", this->MinimumPieceLength, value, 0.0, 100.0);
  }
  vtkGetMacro(MinimumPieceLength, double);
  ///@}

  ///@{
  /// Hits closer to the line than this fraction of the occluder's bounding-box
  /// diagonal are ignored. Default: 1e-5. Range: [0, 0.1].
  virtual void SetRelativeOffset(double value)
  {
    vtkIllustration::SetClamped(this, "RelativeOffset", this->RelativeOffset, value, 0.0, 0.1);
  }
  vtkGetMacro(RelativeOffset, double);
  ///@}

  ///@{
  /// Smooth contours (EdgeType SMOOTH_CONTOUR) lie on the smooth surface that the mesh
  /// approximates, which passes inside the faceted one around them: a ray from a smooth-
  /// contour point ignores hits closer than this many times the longest edge of the face
  /// the point lies on (its SegmentFaceIds), so the faces around it do not hide it.
  /// Default: 1.5. Range: [0, 100]; 0 treats smooth contours like other lines.
  virtual void SetSmoothContourClearance(double value)
  {
    vtkIllustration::SetClamped(
      this, "SmoothContourClearance", this->SmoothContourClearance, value, 0.0, 100.0);
  }
  vtkGetMacro(SmoothContourClearance, double);
  ///@}

  ///@{
  /// Count the surfaces in front of each point (QuantitativeInvisibility). Default: off.
  vtkSetMacro(ComputeQuantitativeInvisibility, bool);
  vtkGetMacro(ComputeQuantitativeInvisibility, bool);
  vtkBooleanMacro(ComputeQuantitativeInvisibility, bool);
  ///@}

  ///@{
  /// Let rays ignore the triangles named by the SegmentFaceIds point array. Default: on.
  vtkSetMacro(UseFaceIds, bool);
  vtkGetMacro(UseFaceIds, bool);
  vtkBooleanMacro(UseFaceIds, bool);
  ///@}

  ///@{
  /// Build the occluders' BVHs from only the triangles that can hide a point of these
  /// lines in this view: those whose image meets one of the cells (of a pixel, larger when
  /// the lines span more than 1,024 pixels) that the lines' images pass through. Every ray runs
  /// from a line point straight towards the eye, so it stays on that point's image: the drawing is
  /// the same, and the BVH build, most of the visibility stage of one drawing of a large mesh,
  /// takes a fraction of its time. Those BVHs serve only these rays: when the filter executes again
  /// for other lines, another view or objects moved otherwise, and the occluders are the same, the
  /// locator builds whole BVHs once and keeps them for every later view, as with this off. A view
  /// whose rays cannot be told this way (a line point at or behind the eye, a projection that does
  /// not meet at the camera's position) gets whole BVHs, as do occluders of fewer than 65,536 faces
  /// (their whole BVHs take a few milliseconds, less than culling). Default: off (an interactive
  /// view or an animation keeps one BVH for every view); `illustrate render` turns it on.
  vtkSetMacro(CullOccluders, bool);
  vtkGetMacro(CullOccluders, bool);
  vtkBooleanMacro(CullOccluders, bool);
  ///@}

  ///@{
  /// Statistics of the last execution: rays traced, seconds spent building BVHs (0 when
  /// the locator was up to date) and tracing, and the rounds of a distributed trace (the
  /// values summed over the processes in each; 0 in one process).
  vtkGetMacro(NumberOfRays, vtkIdType);
  vtkGetMacro(NumberOfRounds, int);
  vtkGetMacro(BuildSeconds, double);
  vtkGetMacro(TraceSeconds, double);
  ///@}

  /// Includes the view's, the locator's and the object hierarchy's modification times.
  vtkMTimeType GetMTime() override;

  ///@{
  /// The controller of a distributed run (vtkIllustrationPieces.h): with more than one
  /// process, process 0's lines (all of them) are traced by every process in step: each
  /// point the trace asks about is evaluated by every process against its own piece of
  /// the occluders and the answers are summed (the surfaces in front add up), so the
  /// samples, bisections and pieces are those of one process holding every occluder.
  /// Process 0 outputs the pieces; the others output nothing. Default: the global
  /// controller (vtkMultiProcessController::GetGlobalController()).
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkLineVisibilityFilter();
  ~vtkLineVisibilityFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIllustrationView* View = nullptr;
  vtkEmbreeOccluderLocator* Locator = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  double SampleSpacing = 2.0;
  double Tolerance = 0.01;
  double MinimumPieceLength = 0.5;
  double RelativeOffset = 1e-5;
  double SmoothContourClearance = 1.5;
  bool ComputeQuantitativeInvisibility = false;
  bool UseFaceIds = true;
  bool CullOccluders = false;
  vtkIdType NumberOfRays = 0;
  int NumberOfRounds = 0;
  double BuildSeconds = 0.0;
  double TraceSeconds = 0.0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkLineVisibilityFilter(const vtkLineVisibilityFilter&) = delete;
  void operator=(const vtkLineVisibilityFilter&) = delete;
};

#endif
