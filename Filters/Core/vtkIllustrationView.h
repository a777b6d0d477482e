// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationView
 * @brief   the view of a line drawing: camera, image size and resolution, set once
 *
 * vtkIllustrationView is what every stage that depends on the view reads: the
 * extractor (facing and contours), the visibility filter (rays and lengths in pixels),
 * the effect filter (depth cues), the style filter (strokes in image space) and the
 * writer (page size). Give the same view to each (SetView); its modification time
 * includes the camera's, so moving the camera re-executes exactly those stages.
 *
 * Image coordinates have their origin at the top-left corner, x to the right and y
 * down, in pixels of an image of ImageSize; the physical size is ImageSize / DPI inches.
 *
 * SetNamedView() frames a scene from one of the named directions so that its points
 * fill the image with a 5 % margin (parallel or perspective).
 */
#ifndef vtkIllustrationView_h
#define vtkIllustrationView_h

#include "vtkIllustrationCoreModule.h" // for export macro
#include "vtkIllustrationParameters.h" // for vtkIllustration::ParameterTable
#include "vtkObject.h"

#include <string> // for std::string

class vtkCamera;
class vtkDataObject;

class VTKILLUSTRATIONCORE_EXPORT vtkIllustrationView : public vtkObject
{
public:
  static vtkIllustrationView* New();
  vtkTypeMacro(vtkIllustrationView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The camera. Default: a camera of its own (VTK's default camera), never null:
  /// SetCamera(nullptr) gives the view a new default camera.
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Size of the image in pixels; lengths in pixels refer to it. Default: 1024 x 1024.
  /// Range: 1 to 32768 (checked by Validate()).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Resolution in dots per inch: the drawing's physical size is ImageSize / DPI.
  /// Default: 96. Range: [1, 10000].
  /// A non-finite value is refused (an error; the DPI is kept).
  virtual void SetDPI(double dpi);
  vtkGetMacro(DPI, double);
  ///@}

  /// Width / height of the image.
  double GetAspect() const;

  /// Output pixels per world unit at the camera's focal distance: the frame's scale.
  double GetPixelsPerWorldUnit() const;

  /// An empty string when the view can be used, otherwise a one-line reason: a camera
  /// with finite position, focal point and view-up, distinct position and focal point,
  /// a view-up not parallel to the view direction, a view angle in (0, 180) or a
  /// positive parallel scale; an image size from 1 to 32768 pixels.
  std::string Validate() const;

  /// The same checks for a camera alone.
  static std::string ValidateCamera(vtkCamera* camera);

  /// The parameters of a camera in scene documents and camera files (on a vtkCamera
  /// target): position and focal_point (required), view_up (non-zero), view_angle in
  /// (0, 179] (what vtkCamera accepts), parallel, parallel_scale (> 0).
  VTK_WRAPEXCLUDE static void GetCameraParameters(vtkIllustration::ParameterTable& table);

  /// The parameters of the view itself (on a vtkIllustrationView target): image_size
  /// (1 to 32768), dpi ([1, 10000]).
  VTK_WRAPEXCLUDE static void GetParameters(vtkIllustration::ParameterTable& table);

  /// Names accepted by SetNamedView(), comma separated.
  static const char* GetNamedViews();

  /// Frame every point of `scene` (a vtkPolyData, a vtkDataSet or a composite data set
  /// of them) from a named direction: front (looking along -Z), back, left, right, top,
  /// bottom, iso; +Y is up. The points fill the image with a 5 % margin; perspective
  /// views use a 30 degree view angle. Returns false, changing nothing, for an unknown
  /// name or points too far apart or too close together to frame (FrameScene).
  bool SetNamedView(const char* name, vtkDataObject* scene, bool parallel);

  /// Frame every point of `scene` as SetNamedView does, looking from `towardsEye` (the
  /// direction from the scene towards the eye, any length) with `up` (not along it).
  /// Returns false, changing nothing, when CanLookAlong(towardsEye, up) is false, or when
  /// the camera that frames the points would lie beyond double precision (points some
  /// 1e307 apart) or closer to them than vtkCamera allows (1e-20: points some 1e-20
  /// apart).
  bool FrameScene(
    const double towardsEye[3], const double up[3], vtkDataObject* scene, bool parallel);

  /// Whether a view can look from `towardsEye` (towards the eye) with `up`: the
  /// direction finite and not zero, the up finite and not along it.
  static bool CanLookAlong(const double towardsEye[3], const double up[3]);

  /// The direction towards the eye (unit) and the up of a named view. With `orientation`
  /// null or empty: the views of SetNamedView in world axes. With "LPS" (DICOM's patient
  /// axes: +x left, +y posterior, +z superior) or "RAS": the anatomical views anterior,
  /// posterior, left, right (the patient's), superior and inferior; side views have
  /// superior up, the superior and inferior views anterior up. False for an unknown name
  /// or orientation.
  static bool GetNamedViewDirection(
    const char* name, const char* orientation, double towardsEye[3], double up[3]);

  /// Set the camera's near and far planes so that `bounds` lie between them.
  void ResetClippingRange(const double bounds[6]);

  /// Includes the camera's modification time.
  vtkMTimeType GetMTime() override;

  /// When the camera last changed (replaced or modified), leaving out the image size
  /// and DPI: what stages that depend on the camera alone (contours) compare.
  vtkMTimeType GetCameraMTime();

protected:
  vtkIllustrationView();
  ~vtkIllustrationView() override;

  vtkCamera* Camera = nullptr;
  vtkTimeStamp CameraTime; // when SetCamera last replaced the camera
  int ImageSize[2] = { 1024, 1024 };
  double DPI = 96.0;

private:
  vtkIllustrationView(const vtkIllustrationView&) = delete;
  void operator=(const vtkIllustrationView&) = delete;
};

#endif
