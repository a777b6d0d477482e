// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLineDrawingExporter
 * @brief   export the line drawings a render window shows, as SVG, PDF, EPS, PNG or TIFF
 *
 * vtkLineDrawingExporter is the vtkExporter of the line drawings in a render window:
 * every vtkActor2D of every renderer whose mapper is a vtkLineDrawingMapper adds its
 * strokes, placed where its viewport lies in the window, to one page of the window's size
 * (or, when an active renderer is set, those of that renderer alone on a page of its
 * viewport's size), written by a vtkLineDrawingWriter in
 * the format FileName's extension names. The strokes are those of the last render, so the
 * file is what the window shows, in vector form; SVG keeps a layer per object (objects
 * of different viewports apart). Other props (shaded geometry, text) are not exported:
 * VTK's own exporters write those.
 *
 * GetWriter() gives the writer, for its labels and other settings; the page's
 * background is the first drawing's renderer's (BackgroundFromRenderer; off: the
 * writer's BackgroundColor), its resolution the first drawing's view's DPI (96 without
 * one). The window shows the labels the writer writes when its mappers are given this
 * writer (vtkLineDrawingMapper::SetLabelSettings(exporter->GetWriter())). Write() reports
 * a failure with an error event and GetLastError().
 *
 * @sa vtkLineDrawingMapper vtkLineDrawingWriter vtkExporter
 */
#ifndef vtkLineDrawingExporter_h
#define vtkLineDrawingExporter_h

#include "vtkExporter.h"
#include "vtkIllustrationDrawingModule.h" // for export macro
#include "vtkNew.h"                       // for vtkNew

#include <string> // for std::string

class vtkLineDrawingWriter;

class VTKILLUSTRATIONDRAWING_EXPORT vtkLineDrawingExporter : public vtkExporter
{
public:
  static vtkLineDrawingExporter* New();
  vtkTypeMacro(vtkLineDrawingExporter, vtkExporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write; its extension names the format. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// The writer that writes the page (labels, transparency, ...).
  vtkLineDrawingWriter* GetWriter();

  ///@{
  /// The page's background is the renderer's, as the window shows it; off: the writer's
  /// BackgroundColor. Default: on.
  vtkSetMacro(BackgroundFromRenderer, bool);
  vtkGetMacro(BackgroundFromRenderer, bool);
  vtkBooleanMacro(BackgroundFromRenderer, bool);
  ///@}

  /// The drawings (line-drawing actors) the last Write() exported.
  vtkGetMacro(NumberOfDrawings, int);

  /// Why the last Write() failed; empty after a success.
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkLineDrawingExporter();
  ~vtkLineDrawingExporter() override;

  void WriteData() override;

  char* FileName = nullptr;
  vtkNew<vtkLineDrawingWriter> Writer;
  int NumberOfDrawings = 0;
  bool BackgroundFromRenderer = true;
  std::string LastError;

private:
  vtkLineDrawingExporter(const vtkLineDrawingExporter&) = delete;
  void operator=(const vtkLineDrawingExporter&) = delete;
};

#endif
