// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLineDrawingExporter.h"

#include "vtkIllustrationArrayNames.h"
#include "vtkIllustrationView.h"
#include "vtkLineDrawingMapper.h"
#include "vtkLineDrawingWriter.h"

#include "vtkActor2D.h"
#include "vtkActor2DCollection.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <vector>

vtkStandardNewMacro(vtkLineDrawingExporter);

//------------------------------------------------------------------------------
vtkLineDrawingExporter::vtkLineDrawingExporter() = default;

//------------------------------------------------------------------------------
vtkLineDrawingExporter::~vtkLineDrawingExporter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
vtkLineDrawingWriter* vtkLineDrawingExporter::GetWriter()
{
  return this->Writer;
}

//------------------------------------------------------------------------------
void vtkLineDrawingExporter::WriteData()
{
  this->LastError.clear();
  this->NumberOfDrawings = 0;
  auto fail = [this](const std::string& why)
  {
    this->LastError = why;
    vtkErrorMacro(<< why);
  };
  if (!this->RenderWindow)
  {
    fail("No render window to export (SetRenderWindow).");
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    fail("No file name was given.");
    return;
  }
  // The page: the window, or the active renderer's viewport alone.
  int pageSize[2] = { this->RenderWindow->GetSize()[0], this->RenderWindow->GetSize()[1] };
  int corner[2] = { 0, 0 }; // the page's lower left corner in the window
  if (this->ActiveRenderer)
  {
    pageSize[0] = this->ActiveRenderer->GetSize()[0];
    pageSize[1] = this->ActiveRenderer->GetSize()[1];
    corner[0] = this->ActiveRenderer->GetOrigin()[0];
    corner[1] = this->ActiveRenderer->GetOrigin()[1];
  }
  struct Drawing
  {
    vtkPolyData* Strokes;
    double Offset[2];
    double DPI;
    double Background[3]; // its renderer's
  };
  std::vector<Drawing> drawings;
  vtkRendererCollection* renderers = this->RenderWindow->GetRenderers();
  vtkCollectionSimpleIterator rit;
  renderers->InitTraversal(rit);
  while (vtkRenderer* renderer = renderers->GetNextRenderer(rit))
  {
    if (this->ActiveRenderer && renderer != this->ActiveRenderer)
    {
      continue;
    }
    vtkActor2DCollection* actors = renderer->GetActors2D();
    vtkCollectionSimpleIterator ait;
    actors->InitTraversal(ait);
    while (vtkActor2D* actor = actors->GetNextActor2D(ait))
    {
      auto* mapper = vtkLineDrawingMapper::SafeDownCast(actor->GetMapper());
      auto* strokes =
        mapper ? vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0)) : nullptr;
      if (!actor->GetVisibility() || !strokes)
      {
        continue;
      }
      // The viewport's place in the window, as image coordinates (y down from the top).
      const int* origin = renderer->GetOrigin();
      const int* size = renderer->GetSize();
      drawings.push_back({ strokes,
        { static_cast<double>(origin[0] - corner[0]),
          static_cast<double>(pageSize[1] - (origin[1] - corner[1]) - size[1]) },
        mapper->GetView() ? mapper->GetView()->GetDPI() : 96.0,
        { renderer->GetBackground()[0], renderer->GetBackground()[1],
          renderer->GetBackground()[2] } });
    }
  }
  if (drawings.empty())
  {
    fail("The render window shows no line drawing (no vtkActor2D with a vtkLineDrawingMapper "
         "that has rendered).");
    return;
  }
  // One page: the strokes moved to their viewports, object ids and names made one list
  // (named after their view when there are several).
  vtkNew<vtkAppendPolyData> append;
  vtkNew<vtkStringArray> names;
  names->SetName(vtkIllustration::ObjectNamesArray);
  for (size_t d = 0; d < drawings.size(); ++d)
  {
    vtkPolyData* in = drawings[d].Strokes;
    auto moved = vtkSmartPointer<vtkPolyData>::New();
    moved->DeepCopy(in);
    if (vtkPoints* pts = moved->GetPoints())
    {
      for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
      {
        double x[3];
        pts->GetPoint(i, x);
        pts->SetPoint(i, x[0] + drawings[d].Offset[0], x[1] + drawings[d].Offset[1], x[2]);
      }
    }
    const vtkIdType first = names->GetNumberOfValues();
    auto* own = vtkStringArray::SafeDownCast(
      in->GetFieldData()->GetAbstractArray(vtkIllustration::ObjectNamesArray));
    for (vtkIdType i = 0; own && i < own->GetNumberOfValues(); ++i)
    {
      names->InsertNextValue(drawings.size() > 1
          ? "view " + std::to_string(d + 1) + "/" + own->GetValue(i)
          : own->GetValue(i));
    }
    for (vtkDataSetAttributes* attributes :
      { static_cast<vtkDataSetAttributes*>(moved->GetPointData()),
        static_cast<vtkDataSetAttributes*>(moved->GetCellData()) })
    {
      if (vtkDataArray* ids = attributes->GetArray(vtkIllustration::ObjectIdArray))
      {
        for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
        {
          ids->SetComponent(i, 0, ids->GetComponent(i, 0) + static_cast<double>(first));
        }
      }
    }
    append->AddInputData(moved);
  }
  append->Update();
  vtkNew<vtkPolyData> page;
  page->ShallowCopy(append->GetOutput());
  vtkNew<vtkIntArray> imageSpace;
  imageSpace->SetName(vtkIllustration::ImageSpaceArray);
  imageSpace->InsertNextValue(1);
  page->GetFieldData()->AddArray(imageSpace);
  page->GetFieldData()->AddArray(names);
  vtkNew<vtkIllustrationView> view;
  view->SetImageSize(pageSize[0], pageSize[1]);
  view->SetDPI(drawings[0].DPI);
  this->Writer->SetInputData(page);
  this->Writer->SetView(view);
  this->Writer->SetFileName(this->FileName);
  double background[3];
  this->Writer->GetBackgroundColor(background);
  if (this->BackgroundFromRenderer)
  {
    this->Writer->SetBackgroundColor(drawings[0].Background);
  }
  this->Writer->Write();
  this->Writer->SetBackgroundColor(background); // the writer's own again
  this->Writer->SetInputData(nullptr);
  this->Writer->SetView(nullptr);
  if (this->Writer->GetErrorCode() != 0 || *this->Writer->GetLastError())
  {
    fail(this->Writer->GetLastError());
    return;
  }
  this->NumberOfDrawings = static_cast<int>(drawings.size());
}

//------------------------------------------------------------------------------
void vtkLineDrawingExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "NumberOfDrawings: " << this->NumberOfDrawings << "\n";
  os << indent << "BackgroundFromRenderer: " << this->BackgroundFromRenderer << "\n";
}
