// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationGLTFReader
 * @brief   a glTF 2.0 scene (.gltf or .glb) as the objects, hierarchy, animation,
 *          cameras and lights of a drawing, evaluated at a time
 *
 * vtkIllustrationGLTFReader reads a glTF file with tinygltf. Its output is one
 * vtkMultiBlockDataSet with a block per node that has a mesh (the objects of the scene,
 * in depth-first order of the scene's node tree), named (block metadata NAME)
 * "STEM/NODE" after the file's stem and the node's name (the mesh's name for an
 * unnamed node, "node_I" for neither; repeated names get "#2", "#3", ...). Every
 * triangle primitive of the mesh (triangles, strips and fans) is one object's
 * triangles; points, lines and loops are skipped with a warning.
 *
 * Objects are in their node's own coordinates: FillObjectHierarchy() gives a
 * vtkIllustrationObjectHierarchy the node tree (parents, and each node's local
 * transform from its matrix or its translation, rotation and scale) so that the line
 * filters place the objects, and a rigid animation moves instances without touching
 * the geometry. With BakeTransforms on, the points are in world coordinates instead
 * (vtkIllustrationMeshReader reads glTF files so).
 *
 * Time: animations are evaluated as the glTF specification defines (STEP, LINEAR with
 * spherical interpolation of rotations, CUBICSPLINE as cubic Hermite with the file's
 * tangents scaled by the key interval; before the first key and after the last the end
 * values hold). FillAnimation() gives a vtkIllustrationAnimation the translation,
 * rotation and scale channels as vtkKeyframeTrack objects ("objects.NAME.translation",
 * ...), with the nodes' own values as bases, and makes this reader the animation's
 * mesh source: the animation's SetTime() sets Time here. Skinned meshes (linear blend
 * skinning with every JOINTS_n/WEIGHTS_n set, weights that do not sum to 1 normalized,
 * as vtkGLTFReader and most viewers do) and morph targets (POSITION
 * displacements, weights animated or from the node or mesh) are evaluated here at Time.
 * SetTime() marks the reader modified only when some object's deformation (its joint
 * matrices or morph weights) differs at the new time, and an execution rebuilds only
 * the objects whose deformation changed; the other blocks are the same vtkPolyData
 * objects as before, unchanged, so a frame in which nothing deforms re-reads nothing.
 *
 * Animations: ActiveAnimation selects one by index; the default, -1, plays the first
 * animation together with every later one that drives none of the channels (node and
 * property) already driven (files that split one motion over many animations play
 * whole; files with alternative clips play the first clip). -2 plays none (the rest
 * pose).
 *
 * Cameras (perspective and orthographic) and KHR_lights_punctual lights (directional,
 * point, spot) are placed by their nodes' world transforms at Time. Materials: an
 * object's colour is its first primitive's base colour factor (GetObjectColor).
 *
 * Bad files give an error (GetLastError(), one line) and an empty output, never a read
 * outside the file: accessors, buffer views and sparse indices are checked against
 * their buffers, indices against their vertices, the node graph for cycles and shared
 * children, animation inputs for finite increasing times; external buffers (.gltf)
 * must lie in the file's own folder (no absolute paths, no "..", no links out);
 * extensions the file requires and this reader does not know (e.g. Draco compression)
 * are refused by name. Images are not decoded.
 *
 * @sa vtkIllustrationMeshReader vtkIllustrationAnimation vtkIllustrationObjectHierarchy
 */
#ifndef vtkIllustrationGLTFReader_h
#define vtkIllustrationGLTFReader_h

#include "vtkIllustrationSceneIOModule.h" // for export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkCamera;
class vtkIllustrationAnimation;
class vtkIllustrationObjectHierarchy;
class vtkLight;

class VTKILLUSTRATIONSCENEIO_EXPORT vtkIllustrationGLTFReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkIllustrationGLTFReader* New();
  vtkTypeMacro(vtkIllustrationGLTFReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file (.gltf or .glb). Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The time (seconds) at which animations are evaluated. Default: 0. Setting it
  /// marks the reader modified only when the geometry differs at the new time.
  void SetTime(double time);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /// Which animation plays: an index, -1 (default: the first and every later one that
  /// drives different channels) or -2 (none, the rest pose).
  vtkSetClampMacro(ActiveAnimation, int, -2, VTK_INT_MAX);
  vtkGetMacro(ActiveAnimation, int);
  ///@}

  ///@{
  /// Points in world coordinates (on) or in each node's own (off). Default: off.
  vtkSetMacro(BakeTransforms, bool);
  vtkGetMacro(BakeTransforms, bool);
  vtkBooleanMacro(BakeTransforms, bool);
  ///@}

  /// Read the file now (also done by an update); 0 with GetLastError() on failure.
  int Load();

  /// Why the last read failed; empty after a success.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// The first warning of the last read (skipped primitives, ignored channels, ...).
  const char* GetLastWarning() const { return this->LastWarning.c_str(); }

  ///@{
  /// The file's animations (after Load): how many, a name ("" for none), the index of
  /// a name (-1 for none), whether it plays (ActiveAnimation), and the time of the last key of the
  /// animations that play.
  int GetNumberOfAnimations();
  const char* GetAnimationName(int i);
  int FindAnimation(const char* name);
  bool GetAnimationPlaying(int i);
  double GetDuration();
  ///@}

  /// Whether an object deforms (skin or animated morph weights) in the animations
  /// that play.
  bool GetHasDeformations();

  /// Give `hierarchy` the scene's node tree: parents and every node's transform at Time
  /// (what RemoveAllNodes leaves is replaced for these nodes only). 0 on failure.
  int FillObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);

  /// Add to `animation` a track per translation, rotation and scale channel of the
  /// animations that play, the nodes' own values as bases, and make this reader its
  /// mesh source. Returns the number of tracks added, -1 on failure.
  int FillAnimation(vtkIllustrationAnimation* animation);

  ///@{
  /// The cameras used by nodes (in node order), placed at Time: position, a focal
  /// point along the view direction (-Z of the node), view up (+Y), view angle from
  /// yfov (perspective) or parallel scale from ymag (orthographic). GetCamera returns
  /// false for an index out of range.
  int GetNumberOfCameras();
  bool GetCamera(int i, vtkCamera* camera);
  ///@}

  ///@{
  /// The KHR_lights_punctual lights used by nodes, placed at Time: directional (not
  /// positional, shining along -Z of the node), point (positional, cone 180) or spot
  /// (positional, cone the outer cone angle), with colour and intensity.
  int GetNumberOfLights();
  bool GetLight(int i, vtkLight* light);
  ///@}

  /// The base colour (RGB in [0, 1]) of an object's material; false for an object
  /// without a material (or not in the scene).
  bool GetObjectColor(const char* object, double rgb[3]);

protected:
  vtkIllustrationGLTFReader();
  ~vtkIllustrationGLTFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double Time = 0.0;
  int ActiveAnimation = -1;
  bool BakeTransforms = false;
  std::string LastError;
  std::string LastWarning;

private:
  vtkIllustrationGLTFReader(const vtkIllustrationGLTFReader&) = delete;
  void operator=(const vtkIllustrationGLTFReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
