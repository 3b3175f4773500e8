// The frames drawn on a uv sphere: tangents red (along +u, eastward),
// binormals green (along +v, northward), normals blue (outward). A reader of
// the baseline sees that the frames follow the texture directions.
#include "vtkTangentSpaceFilter.h"

#include "PlanetRegressionTest.h"
#include "vtkActor.h"
#include "vtkArrowSource.h"
#include "vtkCamera.h"
#include "vtkGlyph3D.h"
#include "vtkMaskPoints.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTexturedSphereSource.h"

namespace
{
void AddGlyphs(vtkRenderer* ren, vtkAlgorithmOutput* frames, const char* array, double r, double g,
               double b)
{
  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipResolution(8);
  arrow->SetShaftResolution(8);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputConnection(frames);
  glyphs->SetSourceConnection(arrow->GetOutputPort());
  glyphs->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  glyphs->SetVectorModeToUseVector();
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(0.12);
  glyphs->OrientOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  ren->AddActor(actor);
}
} // namespace

int TestTangentSpaceGlyphs(int argc, char* argv[])
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  vtkNew<vtkTangentSpaceFilter> frames;
  frames->SetInputConnection(sphere->GetOutputPort());

  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(frames->GetOutputPort());
  sphereMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(0.8, 0.8, 0.8);
  ren->AddActor(sphereActor);
  // Glyph every second point so the arrows do not overlap.
  vtkNew<vtkMaskPoints> mask;
  mask->SetInputConnection(frames->GetOutputPort());
  mask->SetOnRatio(2);
  mask->GenerateVerticesOff();
  AddGlyphs(ren, mask->GetOutputPort(), "Tangents", 0.85, 0.1, 0.1);
  AddGlyphs(ren, mask->GetOutputPort(), "Binormals", 0.1, 0.65, 0.1);
  AddGlyphs(ren, mask->GetOutputPort(), "Normals", 0.15, 0.25, 0.9);

  // Look at the sphere from above the equator, north (+z) up.
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(1.75, -1.1, 0.95);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> renWin;
  renWin->SetMultiSamples(0);
  renWin->SetSize(400, 400);
  renWin->AddRenderer(ren);
  vtkNew<vtkRenderWindowInteractor> iren;
  iren->SetRenderWindow(renWin);
  renWin->Render();

  return planet_test::CompareWithBaseline(argc, argv, renWin);
}
