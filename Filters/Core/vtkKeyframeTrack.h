// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkKeyframeTrack
 * @brief   keyframes of one animated parameter, interpolated step, linear,
 *          Kochanek-Bartels (tension, continuity, bias) or Hermite, rotations on the sphere
 *
 * A track holds the keys of one parameter that an animation drives: its Target (a path
 * such as "effects.lens.radius", which vtkIllustrationAnimation binds to an object), a
 * value of NumberOfComponents numbers per key, and per key the interpolation of the
 * segment that follows it:
 * - STEP: the key's value until the next key.
 * - LINEAR: straight from key to key (rotations: slerp on the shorter arc).
 * - TCB: a Kochanek-Bartels spline (paper 001, section 7) with the key's tension,
 *   continuity and bias, each in [-1, 1] (all 0: Catmull-Rom; tension 1: zero tangents,
 *   easing into and out of the key). Tangents are adjusted for unevenly spaced keys as
 *   vtkKochanekSpline does; the first and last key take their missing neighbour to be
 *   themselves. Rotations are interpolated on the unit-quaternion sphere: the same
 *   tangents in the logarithm of the relative rotations, and a spherical Bezier segment.
 * - HERMITE: cubic Hermite with the key's own in and out tangents (per unit of time),
 *   as glTF's CUBICSPLINE samplers define it (rotations normalized after).
 *
 * Rotation tracks (Rotation on) have 4 components, the unit quaternion (x, y, z, w) of
 * glTF; keys are normalized when added. Before the first key and after the last the
 * track holds the end value. Keys are kept in order of time; a key added at the time of
 * an existing one replaces it.
 *
 * @sa vtkKochanekSpline
 */
#ifndef vtkKeyframeTrack_h
#define vtkKeyframeTrack_h

#include "vtkIllustrationCoreModule.h" // for export macro
#include "vtkObject.h"

#include <vector> // for std::vector

class VTKILLUSTRATIONCORE_EXPORT vtkKeyframeTrack : public vtkObject
{
public:
  static vtkKeyframeTrack* New();
  vtkTypeMacro(vtkKeyframeTrack, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Interpolation of the segment after a key.
  enum Interpolations
  {
    STEP = 0,
    LINEAR = 1,
    TCB = 2,
    HERMITE = 3
  };

  /// Name of an interpolation ("step", "linear", "tcb", "hermite"), "unknown" otherwise;
  /// and the value of a name, -1 for none.
  static const char* GetInterpolationName(int interpolation);
  static int GetInterpolationFromName(const char* name);

  ///@{
  /// What the track drives: a path that vtkIllustrationAnimation resolves. Default: none.
  vtkSetStringMacro(Target);
  vtkGetStringMacro(Target);
  ///@}

  ///@{
  /// Numbers per value, 1 to 64 (a glTF mesh may have 64 morph weights). Default: 1. Changing it
  /// removes every key.
  void SetNumberOfComponents(int n);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// Values are rotations, unit quaternions (x, y, z, w): interpolated on the sphere.
  /// Turning it on sets 4 components (and removes every key). Default: off.
  void SetRotation(bool rotation);
  vtkGetMacro(Rotation, bool);
  ///@}

  /// Add a key at `time` with NumberOfComponents values and the interpolation of the
  /// segment after it (tension, continuity and bias 0; Hermite tangents 0). Returns the
  /// key's index, -1 when a value or the time is not finite, or a rotation is zero.
  int AddKey(double time, const double* value, int interpolation = TCB);
  /// The same for one-component tracks.
  int AddKey(double time, double value, int interpolation = TCB);

  ///@{
  /// Per key: interpolation; tension, continuity, bias (each clamped to [-1, 1]);
  /// Hermite in and out tangents (NumberOfComponents values, per unit of time).
  void SetKeyInterpolation(int key, int interpolation);
  void SetKeyTCB(int key, double tension, double continuity, double bias);
  void SetKeyTangents(int key, const double* in, const double* out);
  ///@}

  ///@{
  /// The keys.
  int GetNumberOfKeys() const { return static_cast<int>(this->Keys.size()); }
  double GetKeyTime(int key) const;
  void GetKeyValue(int key, double* value) const;
  int GetKeyInterpolation(int key) const;
  void GetKeyTCB(int key, double tcb[3]) const;
  void GetKeyTangents(int key, double* in, double* out) const;
  void RemoveAllKeys();
  ///@}

  /// Times of the first and last key; false without keys.
  bool GetTimeRange(double range[2]) const;

  /// The value at `time` (NumberOfComponents numbers); false without keys.
  bool Evaluate(double time, double* value) const;

  /// The value at `time` of a one-component track (0 without keys).
  double Evaluate(double time) const;

protected:
  vtkKeyframeTrack();
  ~vtkKeyframeTrack() override;

  struct Key
  {
    double Time;
    std::vector<double> Value, In, Out;
    int Interpolation;
    double Tension = 0, Continuity = 0, Bias = 0;
  };

  char* Target = nullptr;
  int NumberOfComponents = 1;
  bool Rotation = false;
  std::vector<Key> Keys;

private:
  vtkKeyframeTrack(const vtkKeyframeTrack&) = delete;
  void operator=(const vtkKeyframeTrack&) = delete;

  // Kochanek-Bartels tangents of key i (per segment parameter): the outgoing one, for
  // the segment after it, and the incoming one, for the segment before it.
  void Tangents(size_t i, std::vector<double>& out, std::vector<double>& in) const;
  void EvaluateRotation(size_t k, double u, double* value) const;
};

#endif
