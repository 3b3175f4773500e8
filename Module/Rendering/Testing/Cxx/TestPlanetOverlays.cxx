// Overlays over the planet: a graticule (vtkPlanetGraticuleSource, unlit red
// lines just above the surface, pulled towards the camera in depth) over the
// Earth. Every graticule point on the
// visible side, away from the limb, is drawn within 1 pixel of where it
// projects; moving the camera by a fraction of a pixel keeps them all drawn
// (no z-fighting with the surface), near and far.
#include "PlanetTestScene.h"

#include "vtkPlanetGraticuleSource.h"
#include "vtkPolyDataMapper.h"

namespace
{
bool RedNear(vtkImageData* image, int x, int y)
{
  int dims[3];
  image->GetDimensions(dims);
  for (int j = std::max(0, y - 1); j <= std::min(dims[1] - 1, y + 1); ++j)
  {
    for (int i = std::max(0, x - 1); i <= std::min(dims[0] - 1, x + 1); ++i)
    {
      const unsigned char* p = planet_test::Pixel(image, i, j);
      if (p[0] > 200 && p[1] < 80 && p[2] < 80)
      {
        return true;
      }
    }
  }
  return false;
}

/// The share of the graticule's visible points (facing the camera by more
/// than 0.3 of the way) drawn within 1 pixel of their projection.
double DrawnShare(planet_test::Scene& s, vtkPolyData* lines, vtkImageData* image, int& tested)
{
  double eye[3];
  s.Renderer->GetActiveCamera()->GetPosition(eye);
  int drawn = 0;
  tested = 0;
  for (vtkIdType k = 0; k < lines->GetNumberOfPoints(); ++k)
  {
    double p[3], d[3];
    lines->GetPoint(k, p);
    for (int c = 0; c < 3; ++c)
    {
      d[c] = eye[c] - p[c];
    }
    vtkMath::Normalize(d);
    if (vtkMath::Dot(p, d) / vtkMath::Norm(p) < 0.3)
    {
      continue;
    }
    s.Renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    s.Renderer->WorldToDisplay();
    const double* q = s.Renderer->GetDisplayPoint();
    int dims[3];
    image->GetDimensions(dims);
    if (q[0] < 1 || q[1] < 1 || q[0] >= dims[0] - 1 || q[1] >= dims[1] - 1)
    {
      continue; // outside the view
    }
    ++tested;
    drawn += RedNear(image, static_cast<int>(q[0]), static_cast<int>(q[1]));
  }
  return tested ? static_cast<double>(drawn) / tested : 0.0;
}
} // namespace

int TestPlanetOverlays(int argc, char* argv[])
{
  using planet_test::Expect;
  planet_test::Scene s(300, 300, 128);
  s.LoadEarth(argc, argv);
  s.SunFrom(-20, 10);
  vtkNew<vtkPlanetGraticuleSource> graticule;
  graticule->SetSpacing(15.0);
  graticule->SetStep(0.5);
  graticule->Update();
  vtkNew<vtkPolyDataMapper> lines;
  lines->SetInputConnection(graticule->GetOutputPort());
  lines->ScalarVisibilityOff();
  // VTK's coincident-topology offsets (ParaView's default) with the lines
  // pulled towards the camera: raised 0.05 % of the radius alone, they fight
  // the surface where they are steep in depth (VTK pushes lines back by their
  // depth slope otherwise).
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  lines->SetRelativeCoincidentTopologyLineOffsetParameters(-2, -4);
  vtkNew<vtkActor> overlay;
  overlay->SetMapper(lines);
  overlay->GetProperty()->SetColor(1, 0, 0);
  overlay->GetProperty()->LightingOff();
  s.Renderer->AddActor(overlay);

  for (double distance : { 4.4, 1.3 })
  {
    // Near, finer lines: the view holds a few degrees of the surface.
    graticule->SetSpacing(distance > 2 ? 15.0 : 2.0);
    graticule->SetStep(distance > 2 ? 0.5 : 0.05);
    graticule->Update();
    s.LookFrom(-30, 20, distance);
    int tested = 0;
    const double share = DrawnShare(s, graticule->GetOutput(), s.Capture(), tested);
    Expect(tested > 100 && share >= 0.97,
      "distance " + std::to_string(distance) + ": graticule points drawn where they project: " +
        std::to_string(share) + " of " + std::to_string(tested));
    // A fraction of a pixel's move of the camera, twice.
    double moved = share;
    for (double nudge : { 0.0007, 0.0013 })
    {
      vtkCamera* camera = s.Renderer->GetActiveCamera();
      camera->Azimuth(nudge);
      s.Renderer->ResetCameraClippingRange();
      moved = std::min(moved, DrawnShare(s, graticule->GetOutput(), s.Capture(), tested));
    }
    Expect(moved >= share - 0.005 && moved >= 0.97, "distance " + std::to_string(distance) +
        ": after sub-pixel camera moves, still drawn: " + std::to_string(moved));
  }
  return planet_test::Failures() == 0 ? 0 : 1;
}
