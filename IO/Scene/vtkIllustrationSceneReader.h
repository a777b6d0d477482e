// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationSceneReader
 * @brief   read a scene document (JSON, version 1) into the stages of a drawing
 *
 * A scene document describes everything about a drawing that is not a mesh: the effect
 * hierarchy and attribute ranges ("attributes", "effects"), line styles ("styles"),
 * per-object settings, parents and transforms ("objects"), the strokes' hidden-line
 * look ("strokes"), the camera ("camera") and the image ("view"). Like vtkImporter,
 * the reader puts what it reads where it belongs: into the effect filter, the style
 * filter, the object hierarchy and the view that it is given (each optional; a document
 * that has a section for a missing target is refused). The format is documented in the
 * user guide ("Scene documents") and written back by vtkIllustrationSceneWriter.
 *
 * Read() checks the whole document before it changes anything: on failure the targets
 * keep their settings and GetLastError() says what is wrong, starting with the key path
 * of the offending value ("effects.children[1].radius: out of range (must be greater
 * than 0)"). On success each section replaces what it describes and nothing else:
 * "effects" the effect hierarchy; "attributes" the attribute ranges and colours;
 * "styles" the default style (when it names one, or null for none) and the per-object
 * styles; "objects" the per-object settings (width, saturation, randomness, morphs) and
 * the parents and transforms; "strokes", "camera" and "view" the keys they give (the
 * other keys keep the target's values). A document with styles or per-object style
 * settings but no "default" style draws the other objects in the library's "clean" style.
 * Unknown keys, wrong types and values out of range are errors; every range is the one the
 * class itself accepts (its parameter table).
 *
 * ReadCamera() reads a camera document (the keys of a scene's "camera" section at the
 * top level), ReadStyle() a style document (a style object at the top level).
 *
 * Labels go to the drawing writer (SetDrawingWriter): a "labels" section ("side": auto,
 * left or right; "size"; "font"; "color"; "all": label every object, by default when no
 * object has a "label") turns them on, and an object's "label" (a text, or true for its
 * own name) labels that object. Either replaces the writer's label settings, objects
 * and texts.
 *
 * @sa vtkIllustrationSceneWriter
 */
#ifndef vtkIllustrationSceneReader_h
#define vtkIllustrationSceneReader_h

#include "vtkIllustrationSceneIOModule.h" // for export macro
#include "vtkObject.h"
#include "vtkWrappingHints.h" // for VTK_NEWINSTANCE

#include <string>  // for std::string
#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkCamera;
class vtkIllustrationAnimation;
class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkIllustrativeEffectFilter;
class vtkLineDrawingWriter;
class vtkLineStyle;
class vtkLineStyleFilter;
class vtkStringArray;

class VTKILLUSTRATIONSCENEIO_EXPORT vtkIllustrationSceneReader : public vtkObject
{
public:
  static vtkIllustrationSceneReader* New();
  vtkTypeMacro(vtkIllustrationSceneReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The document: a file, or (when ReadFromInputString is on) the text InputString.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  vtkSetStringMacro(InputString);
  vtkGetStringMacro(InputString);
  vtkSetMacro(ReadFromInputString, bool);
  vtkGetMacro(ReadFromInputString, bool);
  vtkBooleanMacro(ReadFromInputString, bool);
  ///@}

  ///@{
  /// Where the document's settings go. Default: none.
  virtual void SetEffectFilter(vtkIllustrativeEffectFilter* filter);
  vtkGetObjectMacro(EffectFilter, vtkIllustrativeEffectFilter);
  virtual void SetStyleFilter(vtkLineStyleFilter* filter);
  vtkGetObjectMacro(StyleFilter, vtkLineStyleFilter);
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  /// The "animation" section's tracks, frame rate and interval go to this animation (its
  /// tracks replaced); the tracks' targets are checked against the document and the
  /// other targets before anything changes.
  virtual void SetAnimation(vtkIllustrationAnimation* animation);
  vtkGetObjectMacro(Animation, vtkIllustrationAnimation);
  /// The "labels" section and the objects' "label" keys go to this writer.
  virtual void SetDrawingWriter(vtkLineDrawingWriter* writer);
  vtkGetObjectMacro(DrawingWriter, vtkLineDrawingWriter);
  ///@}

  /// Read a scene document into the targets. Returns 1 on success, 0 with
  /// GetLastError() set (and the targets unchanged) on failure.
  int Read();

  /// After Read(): whether every object the document gives settings for (in "objects",
  /// "styles" and the animation's "objects.NAME..." targets) is one of `objectNames` (the
  /// scene's objects, e.g. the ObjectNames field of vtkSceneSurfaceFilter's output) or,
  /// in the object hierarchy given with SetObjectHierarchy, has one of them below it.
  /// Returns 1, or 0 with GetLastError() naming the key path ("objects.NAME: no object of
  /// the scene is named ..."): a misspelt name would otherwise do nothing.
  int CheckObjectNames(vtkStringArray* objectNames);

  /// Read a camera document into `camera`. Returns 1 on success, 0 otherwise.
  int ReadCamera(vtkCamera* camera);

  /// Read a style document; the caller owns the result; nullptr on failure.
  VTK_NEWINSTANCE vtkLineStyle* ReadStyle();

  ///@{
  /// Read the "meshes" section of a scene document (an array of file names, relative
  /// ones to the document's folder): the files a scene document draws when no mesh is
  /// given (`illustrate animate scene.json`). Returns 1 (no names without the section),
  /// 0 with GetLastError() on failure.
  int ReadMeshFileNames();
  int GetNumberOfMeshFileNames() const { return static_cast<int>(this->MeshFileNames.size()); }
  const char* GetMeshFileName(int i) const;
  ///@}

  /// Why the last read failed; empty after a success.
  const char* GetLastError() const { return this->LastError.c_str(); }

  ///@{
  /// What the last document read had: effects or attribute ranges; styles or
  /// per-object style settings; a camera; view settings; an animation; labels.
  vtkGetMacro(HasEffects, bool);
  vtkGetMacro(HasStyles, bool);
  vtkGetMacro(HasCamera, bool);
  vtkGetMacro(HasView, bool);
  vtkGetMacro(HasAnimation, bool);
  vtkGetMacro(HasLabels, bool);
  ///@}

protected:
  vtkIllustrationSceneReader();
  ~vtkIllustrationSceneReader() override;

  char* FileName = nullptr;
  char* InputString = nullptr;
  bool ReadFromInputString = false;
  vtkIllustrativeEffectFilter* EffectFilter = nullptr;
  vtkLineStyleFilter* StyleFilter = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  vtkIllustrationView* View = nullptr;
  vtkIllustrationAnimation* Animation = nullptr;
  vtkLineDrawingWriter* DrawingWriter = nullptr;
  std::string LastError;
  std::vector<std::string> MeshFileNames;
  std::vector<std::pair<std::string, std::string>> ObjectKeys; // key path, object name
  bool HasEffects = false;
  bool HasStyles = false;
  bool HasCamera = false;
  bool HasView = false;
  bool HasAnimation = false;
  bool HasLabels = false;

private:
  vtkIllustrationSceneReader(const vtkIllustrationSceneReader&) = delete;
  void operator=(const vtkIllustrationSceneReader&) = delete;
};

#endif
