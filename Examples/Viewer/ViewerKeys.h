// PlanetViewer's keys (a trackball camera plus the viewer's own) and the
// legend that lists them with the scene's state.
#ifndef ViewerKeys_h
#define ViewerKeys_h

#include "vtkInteractorStyleTrackballCamera.h"

namespace planetviewer
{
class Viewer;

/// Trackball camera plus the viewer's keys.
class ViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  Viewer* Target = nullptr;

  void OnKeyPress() override;
  void OnChar() override;
};
} // namespace planetviewer

#endif
