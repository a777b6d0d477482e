// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIllustrationSceneWriter
 * @brief   write the settings of a drawing's stages as a scene document (JSON)
 *
 * The counterpart of vtkIllustrationSceneReader: it writes what the effect filter (effect
 * hierarchy, attribute ranges, colours), the style filter (default and per-object styles
 * and settings, hidden-line look), the object hierarchy (parents, transforms) and the
 * view (camera, image size, resolution) hold, each when given, as a version 1 scene
 * document that `illustrate render --effects` and the reader load again. Reading what it
 * writes gives equal settings. Styles are written with every parameter (a library
 * style's name is not kept); transfer functions by their nodes.
 *
 * Write() writes FileName under a temporary name and renames it when complete;
 * GetDocument() returns the text instead. Both fail (0, nullptr) with GetLastError(),
 * starting with the key path, for what the reader could not read back: an implicit
 * function other than plane, sphere, cylinder, box or their booleans, or one with a
 * transform; an implicit effect without a function, a boolean without functions; a
 * leaf effect that drives no attribute; values out of their parameter's range or not
 * finite; a degenerate camera; an object named "default" with a style of its own (in
 * "styles" the name stands for the default style). Transfer-function nodes keep their
 * midpoint and sharpness ([t, value, midpoint, sharpness] when not 0.5 and 0). A style
 * filter with per-object styles or settings but no default style is written with
 * "default": null, so that reading it back does not add one.
 *
 * @sa vtkIllustrationSceneReader
 */
#ifndef vtkIllustrationSceneWriter_h
#define vtkIllustrationSceneWriter_h

#include "vtkIllustrationSceneIOModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string

class vtkIllustrationAnimation;
class vtkIllustrationObjectHierarchy;
class vtkIllustrationView;
class vtkIllustrativeEffectFilter;
class vtkLineDrawingWriter;
class vtkLineStyleFilter;

class VTKILLUSTRATIONSCENEIO_EXPORT vtkIllustrationSceneWriter : public vtkObject
{
public:
  static vtkIllustrationSceneWriter* New();
  vtkTypeMacro(vtkIllustrationSceneWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// What to write. Default: none.
  virtual void SetEffectFilter(vtkIllustrativeEffectFilter* filter);
  vtkGetObjectMacro(EffectFilter, vtkIllustrativeEffectFilter);
  virtual void SetStyleFilter(vtkLineStyleFilter* filter);
  vtkGetObjectMacro(StyleFilter, vtkLineStyleFilter);
  virtual void SetObjectHierarchy(vtkIllustrationObjectHierarchy* hierarchy);
  vtkGetObjectMacro(ObjectHierarchy, vtkIllustrationObjectHierarchy);
  virtual void SetView(vtkIllustrationView* view);
  /// Written as the "animation" section when given.
  virtual void SetAnimation(vtkIllustrationAnimation* animation);
  vtkGetObjectMacro(Animation, vtkIllustrationAnimation);
  vtkGetObjectMacro(View, vtkIllustrationView);
  /// Its labels, when on, as the "labels" section and the objects' "label" keys.
  virtual void SetDrawingWriter(vtkLineDrawingWriter* writer);
  vtkGetObjectMacro(DrawingWriter, vtkLineDrawingWriter);
  ///@}

  /// Write the document to FileName. Returns 1 on success, 0 with GetLastError().
  int Write();

  /// The document as text (two-space indentation); nullptr with GetLastError() on failure.
  /// The string is owned by the writer.
  const char* GetDocument();

  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkIllustrationSceneWriter();
  ~vtkIllustrationSceneWriter() override;

  char* FileName = nullptr;
  vtkIllustrativeEffectFilter* EffectFilter = nullptr;
  vtkLineStyleFilter* StyleFilter = nullptr;
  vtkIllustrationObjectHierarchy* ObjectHierarchy = nullptr;
  vtkIllustrationView* View = nullptr;
  vtkIllustrationAnimation* Animation = nullptr;
  vtkLineDrawingWriter* DrawingWriter = nullptr;
  std::string LastError;
  std::string Document;

private:
  vtkIllustrationSceneWriter(const vtkIllustrationSceneWriter&) = delete;
  void operator=(const vtkIllustrationSceneWriter&) = delete;
};

#endif
