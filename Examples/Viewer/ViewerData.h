// PlanetViewer's data layer: a field of a NetCDF file (CF conventions, read
// by VTK's vtkNetCDFCFReader on its sphere, fill values as NaN) as the
// planet's mesh, coloured through a colour map, with its scalar bar.
#ifndef ViewerData_h
#define ViewerData_h

#include "ViewerOptions.h"

#include "vtkAlgorithmOutput.h"
#include "vtkNew.h"
#include "vtkScalarBarActor.h"
#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"
#include "vtkTransformFilter.h"

class vtkPlanetMapper;

namespace planetviewer
{
class ViewerData
{
public:
  /// Reads the field; throws naming the file, or the array and the file's arrays.
  explicit ViewerData(const Options& o);

  /// The field's sphere of radius 1, turned to the viewer's frame (180 W along +x).
  vtkAlgorithmOutput* GetOutputPort() { return this->Frame->GetOutputPort(); }

  /// Colours `mapper` by the field: its array, range, colour map and opacity.
  void ApplyTo(vtkPlanetMapper* mapper) const;

  /// The colour map's legend, titled with the array's name.
  vtkScalarBarActor* GetScalarBar() { return this->Bar; }

  /// "sst (cells, 648 values, 12.3 to 29.8)".
  std::string Describe() const;

private:
  std::string Array;
  bool CellData = true;
  double Range[2] = { 0, 1 };
  vtkIdType Values = 0;
  double Opacity = 1.0;
  int Mode = 0;
  vtkSmartPointer<vtkScalarsToColors> Colours;
  vtkNew<vtkTransformFilter> Frame;
  vtkNew<vtkScalarBarActor> Bar;
};
} // namespace planetviewer

#endif
