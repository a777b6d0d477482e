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
 * Input port 1: the occluders, a vtkPolyData or composite data set of polygons
 * (triangulated on the fly), typically output 1 of vtkFeatureLineExtractor. When the
 * lines carry SegmentFaceIds (indices of the triangles beside each segment in that
 * surface), rays ignore those triangles, which makes lines that lie on their own
 * surface robust at grazing angles; a ray also ignores hits closer than
 * RelativeOffset times the occluder's bounding-box diagonal.
 * Output: the pieces as polylines with point and cell array Visible (1/0) and, when
 * ComputeQuantitativeInvisibility is on, QuantitativeInvisibility (number of surfaces
 * in front; pieces are then also split where that number changes). Points behind the
 * eye of a perspective camera are hidden.
 *
 * Rays are traced in parallel (vtkSMPTools); the Embree scene is kept between
 * executions while the occluders do not change (a camera move re-traces, it does not
 * rebuild the BVH).
 *
 * @sa vtkFeatureLineExtractor vtkFeatureLineChainer
 */
#ifndef vtkLineVisibilityFilter_h
#define vtkLineVisibilityFilter_h

#include "vtkIllustrationLinesModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for unique_ptr

class vtkCamera;

class VTKILLUSTRATIONLINES_EXPORT vtkLineVisibilityFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkLineVisibilityFilter* New();
  vtkTypeMacro(vtkLineVisibilityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Embree BVH build quality.
  enum BuildQualities
  {
    LOW_QUALITY = 0,
    MEDIUM_QUALITY = 1,
    HIGH_QUALITY = 2
  };

  ///@{
  /// The view camera (required).
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Set the occluder input (port 1).
  void SetOccluderConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetOccluderData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /// Size of the output image in pixels; lengths in pixels refer to it.
  /// Default: 1024 x 1024. Range: >= 1.
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Distance between visibility samples along a segment, in pixels. Default: 2.
  /// Range: [0.05, 1000]. Smaller finds smaller occluders, costs more rays.
  vtkSetClampMacro(SampleSpacing, double, 0.05, 1000.0);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /// Accuracy of a visibility change point, in pixels. Default: 0.01.
  /// Range: [1e-6, 10].
  vtkSetClampMacro(Tolerance, double, 1e-6, 10.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Pieces shorter than this many pixels take the visibility of a neighbouring piece
  /// (slivers where a line ends exactly on an occluding contour). Default: 0.5.
  /// Range: [0, 100]; 0 keeps every piece.
  vtkSetClampMacro(MinimumPieceLength, double, 0.0, 100.0);
  vtkGetMacro(MinimumPieceLength, double);
  ///@}

  ///@{
  /// Hits closer to the line than this fraction of the occluder's bounding-box
  /// diagonal are ignored. Default: 1e-5. Range: [0, 0.1].
  vtkSetClampMacro(RelativeOffset, double, 0.0, 0.1);
  vtkGetMacro(RelativeOffset, double);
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
  /// Embree build quality (LOW_QUALITY, MEDIUM_QUALITY, HIGH_QUALITY). Default: LOW_QUALITY
  /// (fastest build; tracing a line drawing needs few rays).
  vtkSetClampMacro(BuildQuality, int, LOW_QUALITY, HIGH_QUALITY);
  vtkGetMacro(BuildQuality, int);
  ///@}

  ///@{
  /// Statistics of the last execution.
  vtkGetMacro(NumberOfRays, vtkIdType);
  vtkGetMacro(BuildTime, double);
  vtkGetMacro(TraceTime, double);
  ///@}

  /// Includes the camera's modification time.
  vtkMTimeType GetMTime() override;

protected:
  vtkLineVisibilityFilter();
  ~vtkLineVisibilityFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera = nullptr;
  int ImageSize[2] = { 1024, 1024 };
  double SampleSpacing = 2.0;
  double Tolerance = 0.01;
  double MinimumPieceLength = 0.5;
  double RelativeOffset = 1e-5;
  bool ComputeQuantitativeInvisibility = false;
  bool UseFaceIds = true;
  int BuildQuality = LOW_QUALITY;
  vtkIdType NumberOfRays = 0;
  double BuildTime = 0.0;
  double TraceTime = 0.0;

private:
  vtkLineVisibilityFilter(const vtkLineVisibilityFilter&) = delete;
  void operator=(const vtkLineVisibilityFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
