// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationAnimation
 * @brief   the animation engine: keyframe tracks bound to the stages of a drawing,
 *          set to a time so that VTK's pipeline re-executes only what changed
 *
 * An animation holds vtkKeyframeTrack objects, each driving one parameter named by its
 * Target path, and the stages it drives (each optional): the effect filter, the style
 * filter, the object hierarchy and the view. SetTime(t) evaluates every track at t and
 * sets the parameters through the classes' own parameter tables (the same tables the
 * scene documents use), so a parameter that does not change is not touched and VTK's
 * modification times decide what a frame recomputes: effects or styles only, the effect
 * and style stages; the camera only, contours and rays (no BVH build); a rigid object
 * motion, the object's instance transform (no BVH build of that object).
 *
 * Target paths (keys as in scene documents):
 * - "camera.KEY": the view's camera (position, focal_point, view_up, view_angle,
 *   parallel_scale).
 * - "strokes.KEY": the style filter (line_width, line_color).
 * - "attributes.NAME.base", "attributes.NAME.max": an attribute range.
 * - "effects.NAME.KEY": a parameter of the effect called NAME anywhere in the effect
 *   hierarchy (its weight, center, radius, origin, direction, bounds, light.position,
 *   the camera of a camera effect, ...); "effects.NAME.fP[i]": node i of its transfer
 *   function as [t, value]. Keys are local to their effect: animating one never touches
 *   another.
 * - "styles.NAME.KEY": a parameter of the style of object NAME ("default": the default
 *   style): width, amplitude, randomness, color, ...
 * - "objects.NAME.KEY": a per-object setting (width, saturation, randomness,
 *   morph_weight), or the object's motion: translation (3), rotation (a unit quaternion
 *   x, y, z, w; a rotation track) and scale (3), composed as T R S into the object's
 *   transform in the hierarchy (a component without a track keeps the object's base
 *   value, SetObjectBase; children follow their parents).
 *
 * - Time itself: the mesh sources (AddMeshSource), e.g. glTF scenes whose skins and
 *   morph targets deform with their own animations.
 *
 * Bind() resolves every target (it is also called by SetTime when the tracks or the
 * targets changed) and reports the first that cannot be resolved, with its path, in
 * GetLastError(). Interpolated values outside a parameter's range (a spline's overshoot)
 * are clamped to it. Frames: frame k is time StartTime + k / FrameRate; SetFrame also
 * sets the style filter's Frame, so randomness (paper 001's induced unsteadiness) varies
 * from frame to frame.
 *
 * @sa vtkKeyframeTrack vtkIllustrationSceneReader
 */
#ifndef vtkIllustrationAnimation_h
#define vtkIllustrationAnimation_h

#include "vtkIllustrationSceneIOModule.h" // for export macro
#include "vtkIllustrationSetters.h"       // for SetClamped, SetFinite
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkIllustrationGLTFReader;
class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkIllustrativeEffectFilter;
class vtkKeyframeTrack;
class vtkLineStyleFilter;

class VTKILLUSTRATIONSCENEIO_EXPORT vtkIllustrationAnimation : public vtkObject
{
public:
  static vtkIllustrationAnimation* New();
  vtkTypeMacro(vtkIllustrationAnimation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The stages the tracks drive. Default: none.
  virtual void SetEffectFilter(vtkIllustrativeEffectFilter* filter);
  vtkGetObjectMacro(EffectFilter, vtkIllustrativeEffectFilter);
  virtual void SetStyleFilter(vtkLineStyleFilter* filter);
  vtkGetObjectMacro(StyleFilter, vtkLineStyleFilter);
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// Time-dependent mesh sources: SetTime() sets their Time, so skinned and morphing
  /// objects deform (vtkIllustrationGLTFReader::FillAnimation adds itself). Their
  /// animations count in the effective end time. Default: none. SetMeshSource makes
  /// `reader` the only one (none for null); GetMeshSource() is the first.
  void AddMeshSource(vtkIllustrationGLTFReader* reader);
  void RemoveAllMeshSources();
  int GetNumberOfMeshSources() const;
  vtkIllustrationGLTFReader* GetMeshSource(int i) const;
  void SetMeshSource(vtkIllustrationGLTFReader* reader);
  vtkIllustrationGLTFReader* GetMeshSource() const { return this->GetMeshSource(0); }
  ///@}

  ///@{
  /// The tracks. AddTrack returns the track's index.
  int AddTrack(vtkKeyframeTrack* track);
  int GetNumberOfTracks() const;
  vtkKeyframeTrack* GetTrack(int i) const;
  /// The track with this target, or nullptr.
  vtkKeyframeTrack* FindTrack(const char* target) const;
  void RemoveAllTracks();
  ///@}

  ///@{
  /// The base translation, rotation (x, y, z, w) and scale of an object that has motion
  /// tracks: what a component without a track keeps. Default: no translation, no
  /// rotation, scale 1.
  void SetObjectBase(const char* object, const double translation[3], const double rotation[4],
    const double scale[3]);
  ///@}

  ///@{
  /// Frames per second. Default: 24. Range: (0, 1000].
  virtual void SetFrameRate(double value)
  {
    vtkIllustration::SetClamped(this, "FrameRate", this->FrameRate, value, 1e-3, 1000.0);
  }
  vtkGetMacro(FrameRate, double);
  ///@}

  ///@{
  /// The animated interval in seconds. Default: StartTime 0 and, while EndTime is below
  /// StartTime (the default -1), the last key of any track.
  virtual void SetStartTime(double value)
  {
    vtkIllustration::SetFinite(this, "StartTime", &this->StartTime, &value, 1);
  }
  vtkGetMacro(StartTime, double);
  virtual void SetEndTime(double value)
  {
    vtkIllustration::SetFinite(this, "EndTime", &this->EndTime, &value, 1);
  }
  vtkGetMacro(EndTime, double);
  /// EndTime, or the last key when EndTime is not set.
  double GetEffectiveEndTime() const;
  ///@}

  /// Frames from StartTime to the end, both included: floor(duration * FrameRate) + 1.
  int GetNumberOfFrames() const;

  /// Resolve every track's target. Returns 1, or 0 with GetLastError() ("TARGET: why").
  int Bind();

  /// Set every driven parameter to its value at `time`. Returns 1, or 0 when a target
  /// cannot be resolved (nothing is changed then).
  int SetTime(double time);

  /// SetTime(StartTime + frame / FrameRate), and the style filter's Frame.
  int SetFrame(int frame);

  ///@{
  /// Whether SetFrame also sets the style filter's Frame. Default: on.
  vtkSetMacro(AdvanceStyleFrame, bool);
  vtkGetMacro(AdvanceStyleFrame, bool);
  vtkBooleanMacro(AdvanceStyleFrame, bool);
  ///@}

  /// Why the last Bind() failed; empty otherwise.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// Includes the tracks' modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkIllustrationAnimation();
  ~vtkIllustrationAnimation() override;

  vtkIllustrativeEffectFilter* EffectFilter = nullptr;
  vtkLineStyleFilter* StyleFilter = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  vtkIllustrationView* View = nullptr;
  double FrameRate = 24.0;
  double StartTime = 0.0;
  double EndTime = -1.0;
  bool AdvanceStyleFrame = true;
  std::string LastError;

private:
  vtkIllustrationAnimation(const vtkIllustrationAnimation&) = delete;
  void operator=(const vtkIllustrationAnimation&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
