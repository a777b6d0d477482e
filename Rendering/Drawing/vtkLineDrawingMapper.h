// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineDrawingMapper
 * @brief   draw a line drawing's strokes in a VTK render window, as the writer draws them
 *
 * vtkLineDrawingMapper is the 2D mapper of a vtkActor2D that shows the output of
 * vtkLineStyleFilter (strokes in image coordinates) in a renderer: each stroke becomes
 * screen-space triangles of its width in pixels (varying along it where its Width
 * does), with round joins, round or flat ends and its dashes, in its colour (Color
 * blended towards white by Saturation) and Opacity; the triangles of one stroke do not
 * overlap, so a translucent stroke is blended once, as the writer blends it,
 * hidden strokes before those seen through context objects and those before the visible
 * ones, object by object: the layers, pieces and outlines of vtkLineDrawingWriter itself,
 * so the window shows what an export of the same view writes.
 *
 * With SetLabelSettings (a vtkLineDrawingWriter) the window also shows the labels that
 * writer writes, placed as it places them (leaders, anchor dots and texts, the texts
 * rasterized by the writer's own Cairo text at the window's pixels); an unset label
 * colour follows the renderer's background. Anchors follow their objects from render to
 * render as they do from frame to frame in an animation. Give a vtkLineDrawingExporter's
 * writer (GetWriter()) to show what the exporter writes.
 *
 * With SetView (the vtkIllustrationView the pipeline upstream draws for) the mapper makes
 * that view follow the renderer before each render: its image size becomes the
 * renderer's size and its camera the renderer's active camera (copied only when it
 * changed), so moving the camera or resizing the window re-executes what depends on the
 * view (lines, visibility, effects of the view, styles) and nothing else. Without a view,
 * the strokes are drawn as they are, in the renderer's pixels (y down from the top, as in
 * the image).
 *
 * Input: vtkPolyData (strokes, field array ImageSpace = 1). GetTriangles() returns the
 * triangles of the last render (points in the renderer's pixels, y up; point array
 * Colors, RGBA); GetTextImage() the label texts' pixels (RGBA), drawn as textured quads.
 *
 * @sa vtkLineDrawingWriter vtkLineStyleFilter vtkIllustrationView
 */
#ifndef vtkLineDrawingMapper_h
#define vtkLineDrawingMapper_h

#include "vtkIllustrationDrawingModule.h" // for export macro
#include "vtkMapper2D.h"
#include "vtkNew.h"          // for vtkNew
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array> // for std::array
#include <map>   // for std::map

class vtkIllustrationView;
class vtkImageData;
class vtkLineDrawingWriter;
class vtkPolyData;
class vtkPolyDataMapper2D;
class vtkTexturedActor2D;

class VTKILLUSTRATIONDRAWING_EXPORT vtkLineDrawingMapper : public vtkMapper2D
{
public:
  static vtkLineDrawingMapper* New();
  vtkTypeMacro(vtkLineDrawingMapper, vtkMapper2D);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The view the strokes upstream are drawn for; made to follow the renderer when given.
  /// Default: none.
  virtual void SetView(vtkIllustrationView* view);
  vtkGetObjectMacro(View, vtkIllustrationView);
  ///@}

  ///@{
  /// The writer whose labels the window shows (its Labels switch, label objects and
  /// texts, font, size, side and colour). Default: none, no labels.
  virtual void SetLabelSettings(vtkLineDrawingWriter* writer);
  vtkGetObjectMacro(LabelSettings, vtkLineDrawingWriter);
  ///@}

  /// Labels drawn by the last render.
  vtkGetMacro(NumberOfLabels, int);

  /// The strokes, without a pipeline.
  void SetInputData(vtkPolyData* strokes);

  void RenderOverlay(vtkViewport* viewport, vtkActor2D* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// Includes the view's modification time.
  vtkMTimeType GetMTime() override;

  /// The triangles of the last render.
  vtkPolyData* GetTriangles();

  /// The label texts of the last render: their pixels (RGBA, one tile per text) and the
  /// quads that show them (points in the renderer's pixels, y up).
  vtkImageData* GetTextImage();
  vtkPolyData* GetTextQuads();

  /// Strokes drawn by the last render, visible (seen through context included) and hidden.
  vtkGetMacro(NumberOfVisibleStrokes, vtkIdType);
  vtkGetMacro(NumberOfHiddenStrokes, vtkIdType);

  /// How many times the triangles were made again (a render whose strokes and size did
  /// not change makes none).
  vtkGetMacro(NumberOfBuilds, vtkIdType);

protected:
  vtkLineDrawingMapper();
  ~vtkLineDrawingMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  // The view's size and camera made the renderer's; true when anything changed.
  bool FollowRenderer(vtkViewport* viewport);
  void Build(vtkPolyData* strokes, int width, int height, const double background[3]);

  vtkIllustrationView* View = nullptr;
  vtkLineDrawingWriter* LabelSettings = nullptr;
  vtkSmartPointer<vtkPolyDataMapper2D> Delegate; // made at the first render
  vtkSmartPointer<vtkTexturedActor2D> TextActor; // made at the first render with labels
  vtkNew<vtkPolyData> Triangles;
  vtkNew<vtkPolyData> TextQuads;
  vtkNew<vtkImageData> TextImage;
  std::map<int, std::array<double, 2>> LabelAnchors; // by ObjectId, from the last build
  vtkMTimeType BuiltFrom = 0;
  vtkMTimeType BuiltLabels = 0;
  int BuiltSize[2] = { 0, 0 };
  double BuiltBackground[3] = { -1, -1, -1 };
  int NumberOfLabels = 0;
  vtkIdType NumberOfVisibleStrokes = 0;
  vtkIdType NumberOfHiddenStrokes = 0;
  vtkIdType NumberOfBuilds = 0;

private:
  vtkLineDrawingMapper(const vtkLineDrawingMapper&) = delete;
  void operator=(const vtkLineDrawingMapper&) = delete;
};

#endif
