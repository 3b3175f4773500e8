// PlanetViewer's overlays: the graticule (--graticule DEG, --labels) and GMT's GSHHG
// coastlines and national borders (--coastlines RES, --borders), lines just
// above the surface that turn with the planet (vtkPlanetOverlayMapper: unlit,
// or lit by the sun with --lit-lines; seen through the planet's air).
#ifndef ViewerOverlays_h
#define ViewerOverlays_h

#include "ViewerOptions.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkPlanetOverlayMapper.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <string>
#include <vector>

class vtkPlanetAtmosphere;
class vtkPolyData;
class vtkRenderer;

namespace planetviewer
{
class ViewerOverlays
{
public:
  /// Builds the asked overlays; throws naming what failed (GMT missing, say).
  explicit ViewerOverlays(const Options& o);

  /// Adds the overlays' actors to `renderer`.
  void AddTo(vtkRenderer* renderer);

  /// Draws the lines through the planet's air (none: without).
  void SetAtmosphere(vtkPlanetAtmosphere* air);

  /// Turns them with the planet (its actor's orientation about z, degrees).
  void SetRotation(double degrees);

  /// Shows or hides them all; whether there are any.
  void SetVisibility(bool visible);
  bool GetVisibility() const { return this->Visible; }
  bool Empty() const { return this->Actors.empty(); }

  /// "graticule 30, coastlines (l)".
  std::string Describe() const;

  /**
   * GMT's lines of the Debian GMT data packages as a multi-segment text file
   * (`gmt coast -M` with `flag`, e.g. "-W" for shorelines, "-N1" for borders)
   * at resolution `res` (c, l, i, h, f), written in a temporary folder (GMT
   * writes its history file where it runs); returns the file's text.
   */
  static std::string RunGMTCoast(const std::string& res, const std::string& flag);

private:
  void AddLines(vtkPolyData* lines, double r, double g, double b, double width, bool lit);
  /// The graticule's labels, turned with the planet, those behind it hidden.
  void AddLabels(vtkPolyData* labels);
  /// The labels on the camera's side of the planet (before each render).
  void SelectFrontLabels(vtkRenderer* renderer);

  std::vector<vtkSmartPointer<vtkActor>> Actors;
  std::vector<vtkSmartPointer<vtkPlanetOverlayMapper>> Mappers;
  vtkSmartPointer<vtkActor2D> Labels; // none without --labels
  vtkSmartPointer<vtkTransform> LabelTurn; // the planet's rotation
  vtkSmartPointer<vtkTransformPolyDataFilter> TurnedLabels;
  vtkSmartPointer<vtkPolyData> FrontLabels; // those the camera sees
  std::string Description;
  bool Visible = true;
};
} // namespace planetviewer

#endif
