#include "ViewerData.h"

#include "ViewerErrors.h"

#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkGeometryFilter.h"
#include "vtkLookupTable.h"
#include "vtkNetCDFCFReader.h"
#include "vtkPlanetMapper.h"
#include "vtkPointData.h"
#include "vtkPolyDataNormals.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace planetviewer
{
namespace
{
/// Moreland's cool-warm diverging map, the rainbow VTK uses by default, or
/// grey, over `range` (a transfer function's range is its nodes').
vtkSmartPointer<vtkScalarsToColors> ColourMap(const std::string& name, const double range[2])
{
  if (name == "cool-warm")
  {
    auto map = vtkSmartPointer<vtkColorTransferFunction>::New();
    map->SetColorSpaceToDiverging();
    map->AddRGBPoint(range[0], 0.230, 0.299, 0.754);
    map->AddRGBPoint(range[1], 0.706, 0.016, 0.150);
    return map;
  }
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(256);
  if (name == "grey")
  {
    table->SetHueRange(0.0, 0.0);
    table->SetSaturationRange(0.0, 0.0);
    table->SetValueRange(0.0, 1.0);
  }
  else
  {
    table->SetHueRange(0.667, 0.0);
  }
  table->Build();
  return table;
}

/// The names of the point and cell arrays of `data`, for a message.
std::string ArrayNames(vtkDataSet* data)
{
  std::string names;
  for (vtkFieldData* field : { static_cast<vtkFieldData*>(data->GetCellData()),
         static_cast<vtkFieldData*>(data->GetPointData()) })
  {
    for (int i = 0; i < field->GetNumberOfArrays(); ++i)
    {
      names += (names.empty() ? "" : ", ") + std::string(field->GetArrayName(i));
    }
  }
  return names.empty() ? "none" : names;
}
} // namespace

//------------------------------------------------------------------------------
ViewerData::ViewerData(const Options& o)
  : Array(o.DataArray)
  , Opacity(o.DataOpacity)
  , Mode(o.DataLayer)
{
  vtkNew<vtkNetCDFCFReader> reader;
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(o.DataFile.c_str());
  reader->SphericalCoordinatesOn();
  reader->SetReplaceFillValueWithNan(true);
  reader->UpdateInformation();
  for (int i = 0; i < reader->GetNumberOfVariableArrays(); ++i)
  {
    reader->SetVariableArrayStatus(reader->GetVariableArrayName(i), 1);
  }
  reader->Update();
  vtkDataSet* grid = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!errors->Message.empty() || !grid || grid->GetNumberOfCells() == 0)
  {
    throw std::runtime_error("cannot read the NetCDF file " + o.DataFile + ": " +
      (errors->Message.empty() ? std::string("no grid in it") : errors->Message));
  }
  vtkDataArray* values = grid->GetCellData()->GetArray(this->Array.c_str());
  if (!values)
  {
    values = grid->GetPointData()->GetArray(this->Array.c_str());
    this->CellData = false;
  }
  if (!values)
  {
    throw std::runtime_error("--array: no array '" + this->Array + "' in " + o.DataFile +
                             " (it has: " + ArrayNames(grid) + ")");
  }
  this->Values = values->GetNumberOfTuples();
  values->GetRange(this->Range); // NaN (fill values) left out
  if (o.HasDataRange)
  {
    this->Range[0] = o.DataRange[0];
    this->Range[1] = o.DataRange[1];
  }
  if (!(this->Range[0] < this->Range[1]))
  {
    this->Range[1] = this->Range[0] + 1.0; // a constant field still gets a colour
  }

  // The reader's sphere has longitude 0 along +x; the viewer's frame, as the
  // bundled maps on vtkTexturedSphereSource, has 180 W there. The mesh is
  // turned and scaled to radius 1, and lit smoothly.
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  surface->Update();
  double bounds[6];
  surface->GetOutput()->GetBounds(bounds);
  const double radius = 0.5 * (bounds[1] - bounds[0]);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(surface->GetOutputPort());
  normals->SplittingOff();
  vtkNew<vtkTransform> turn;
  turn->RotateZ(180.0);
  turn->Scale(1.0 / radius, 1.0 / radius, 1.0 / radius);
  this->Frame->SetTransform(turn);
  this->Frame->SetInputConnection(normals->GetOutputPort());
  this->Frame->Update();

  this->Colours = ColourMap(o.Colormap, this->Range);
  this->Colours->SetRange(this->Range);
  this->Bar->SetLookupTable(this->Colours);
  this->Bar->SetTitle(this->Array.c_str());
  this->Bar->SetNumberOfLabels(5);
  this->Bar->SetMaximumWidthInPixels(90);
  this->Bar->SetPosition(0.88, 0.1);
  this->Bar->SetWidth(0.1);
  this->Bar->SetHeight(0.8);
  this->Bar->GetTitleTextProperty()->SetFontSize(14);
  this->Bar->GetLabelTextProperty()->SetFontSize(12);
}

//------------------------------------------------------------------------------
void ViewerData::ApplyTo(vtkPlanetMapper* mapper) const
{
  mapper->SetInputConnection(this->Frame->GetOutputPort());
  mapper->SetSphericalTextureCoordinates(true); // the model grid has no uv
  mapper->SetLookupTable(this->Colours);
  mapper->UseLookupTableScalarRangeOff();
  mapper->SetScalarRange(this->Range[0], this->Range[1]);
  mapper->ScalarVisibilityOn();
  if (this->CellData)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SelectColorArray(this->Array.c_str());
  mapper->SetDataOpacity(this->Opacity);
  mapper->SetDataLayerMode(this->Mode);
}

//------------------------------------------------------------------------------
std::string ViewerData::Describe() const
{
  std::ostringstream s;
  s << this->Array << " (" << (this->CellData ? "cells" : "points") << ", " << this->Values
    << " values, " << this->Range[0] << " to " << this->Range[1] << ")";
  return s.str();
}
} // namespace planetviewer
