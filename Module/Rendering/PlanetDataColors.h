// The lookup table that vtkPlanetMapper's data layer maps scalars with: the
// mapper's own table, with NaN and (when asked) the values outside the scalar
// range transparent, so that the day colour shows where the data has no
// value (land in a sea-surface temperature field). A copy, remade when the
// mapper's table or the options change: the user's table is never modified.
// A private unit of the module, no OpenGL.
#ifndef PlanetDataColors_h
#define PlanetDataColors_h

#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <string>

namespace planetshading
{
class DataLookupTable
{
public:
  /**
   * The table to map with: a copy of `table` with NaN transparent
   * (`nanTransparent`) and the values below and above the range transparent
   * (`outsideTransparent`), or `table` itself when neither is asked. A table
   * that cannot carry such a transparency (outside the range: anything but a
   * vtkLookupTable; NaN: anything but a vtkLookupTable or a
   * vtkColorTransferFunction, which is copied discretized to 1024 values) is
   * used as it is, with `warning` saying what
   * is not transparent; `warning` is empty otherwise.
   */
  vtkScalarsToColors* For(vtkScalarsToColors* table, bool nanTransparent, bool outsideTransparent,
                          std::string& warning);

private:
  vtkSmartPointer<vtkScalarsToColors> Copy;
  vtkWeakPointer<vtkScalarsToColors> Source;
  vtkMTimeType SourceTime = 0;
  bool Nan = false, Outside = false;
  std::string Warning;
};
} // namespace planetshading

#endif
