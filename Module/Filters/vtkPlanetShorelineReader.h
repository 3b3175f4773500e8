/**
 * @class   vtkPlanetShorelineReader
 * @brief   reads coastlines, borders or rivers as polylines on a sphere
 *
 * vtkPlanetShorelineReader reads lines of longitude and latitude in degrees
 * from a GMT multi-segment text file, the form `gmt coast -M -W` (GSHHG
 * shorelines, from Debian's `gmt-gshhg-*` packages), `gmt coast -M -N1`
 * (national borders) and `gmt coast -M -I1` (rivers) write: one "lon lat" pair
 * per line, a line starting with '>' between segments, '#' comments. Each
 * segment becomes a polyline on a sphere of Radius about the origin, north
 * along +z and LongitudeAtX along +x (default -180, the planet mapper's frame
 * for the bundled maps). A planet of another body takes its own files.
 *
 * Lines that are not two numbers (or whose latitude is outside -90..90) are
 * skipped, counted, and reported in one warning with the first one's number;
 * a file without any point is an error naming it.
 *
 * @sa vtkPlanetGraticuleSource
 */
#ifndef vtkPlanetShorelineReader_h
#define vtkPlanetShorelineReader_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkPlanetShorelineReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPlanetShorelineReader* New();
  vtkTypeMacro(vtkPlanetShorelineReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The GMT multi-segment text file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The sphere's radius (default 1.0005: just above a unit planet).
  vtkSetClampMacro(Radius, double, 1e-30, 1e30);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// The longitude along +x, degrees (default -180).
  vtkSetMacro(LongitudeAtX, double);
  vtkGetMacro(LongitudeAtX, double);
  ///@}

  /// Lines the last read skipped (not two numbers, or a latitude beyond the poles).
  vtkGetMacro(SkippedLines, vtkIdType);

protected:
  vtkPlanetShorelineReader();
  ~vtkPlanetShorelineReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  double Radius = 1.0005;
  double LongitudeAtX = -180.0;
  vtkIdType SkippedLines = 0;

private:
  vtkPlanetShorelineReader(const vtkPlanetShorelineReader&) = delete;
  void operator=(const vtkPlanetShorelineReader&) = delete;
};

#endif
