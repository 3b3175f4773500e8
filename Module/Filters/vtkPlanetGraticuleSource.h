/**
 * @class   vtkPlanetGraticuleSource
 * @brief   meridians and parallels as polylines on a sphere
 *
 * vtkPlanetGraticuleSource makes the graticule a planet viewer draws over the
 * surface: a meridian every Spacing degrees of longitude (pole to pole) and a
 * parallel every Spacing degrees of latitude (the poles left out), each a
 * polyline sampled every Step degrees, on a sphere of Radius about the origin.
 * The frame is the planet mapper's: north along +z, and LongitudeAtX the
 * longitude along +x (default -180, as vtkTexturedSphereSource puts the
 * bundled maps; 0 for meshes in geographic coordinates). Each line has a cell
 * array "Longitude" or "Latitude" (the other NaN) with its value, for labels
 * or colouring. Drawn just above the surface (the default Radius, for a unit
 * planet) and pulled towards the camera in depth (PlanetViewer's overlays:
 * vtkMapper::SetResolveCoincidentTopologyToPolygonOffset with a line offset),
 * it stays on top at every zoom.
 *
 * Output port 1 holds the labels: a point (and vertex) per line, with a
 * string array "Label" ("30°E", "60°S", "0°", in UTF-8) and the same
 * "Longitude" and "Latitude" arrays; meridians are labelled where they cross
 * LabelLatitude (default 0, the equator), parallels where they cross
 * LabelLongitude (default 0); the equator's label is the meridian's when the
 * two meet. Draw them with vtkLabeledDataMapper (through
 * vtkSelectVisiblePoints to hide those behind the planet) or ParaView's point
 * labels.
 *
 * @sa vtkPlanetShorelineReader
 */
#ifndef vtkPlanetGraticuleSource_h
#define vtkPlanetGraticuleSource_h

#include "PlanetShadingFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class PLANETSHADINGFILTERS_EXPORT vtkPlanetGraticuleSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPlanetGraticuleSource* New();
  vtkTypeMacro(vtkPlanetGraticuleSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Degrees between lines (default 30; 0.1 to 180), and between a line's points (default 1).
  vtkSetClampMacro(Spacing, double, 0.1, 180.0);
  vtkGetMacro(Spacing, double);
  vtkSetClampMacro(Step, double, 0.01, 30.0);
  vtkGetMacro(Step, double);
  ///@}

  ///@{
  /// The sphere's radius (default 1.0005: just above a unit planet).
  vtkSetClampMacro(Radius, double, 1e-30, 1e30);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /// Where the labels are: the latitude of the meridians', the longitude of the parallels' (degrees).
  vtkSetClampMacro(LabelLatitude, double, -90.0, 90.0);
  vtkGetMacro(LabelLatitude, double);
  vtkSetMacro(LabelLongitude, double);
  vtkGetMacro(LabelLongitude, double);
  ///@}

  /// The labels (output port 1).
  vtkPolyData* GetLabelOutput();

  ///@{
  /// The longitude along +x, degrees (default -180).
  vtkSetMacro(LongitudeAtX, double);
  vtkGetMacro(LongitudeAtX, double);
  ///@}

protected:
  vtkPlanetGraticuleSource();
  ~vtkPlanetGraticuleSource() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  double Spacing = 30.0;
  double Step = 1.0;
  double Radius = 1.0005;
  double LongitudeAtX = -180.0;
  double LabelLatitude = 0.0;
  double LabelLongitude = 0.0;

private:
  vtkPlanetGraticuleSource(const vtkPlanetGraticuleSource&) = delete;
  void operator=(const vtkPlanetGraticuleSource&) = delete;
};

#endif
