// vtkPlanetMapper on the ordinary VTK inputs a user tries first, each with
// planet layers on the actor: never a crash, and either the layers drawn or
// one message that says why not.
// - no texture coordinates (vtkSphereSource): layers ignored, one warning;
// - 3-component texture coordinates: drawn with (u, v), the 2-component image;
// - 1-component texture coordinates: layers ignored, one warning;
// - point scalars with ScalarVisibility on, DATA_MULTIPLIES_DAY: they multiply the day colour;
// - cell normals only: lit with the facet normals;
// - triangle strips only (day and normal map): the triangles' image;
// - a vtkMultiBlockDataSet: one error, nothing drawn.
#include "PlanetTestScene.h"

#include "vtkFloatArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"

using namespace planet_test;

namespace
{
int Occurrences(const std::string& text, const std::string& needle)
{
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
  {
    ++n;
  }
  return n;
}

/// A day texture that changes along u and v, so that wrong coordinates show.
vtkSmartPointer<vtkImageData> Gradient()
{
  return MakeImage(64, 32, 3,
                   [](double u, double v, unsigned char* p)
                   {
                     p[0] = static_cast<unsigned char>(40 + 200 * u);
                     p[1] = static_cast<unsigned char>(40 + 200 * v);
                     p[2] = 90;
                   });
}

vtkSmartPointer<vtkImageData> Grey(int value)
{
  return MakeImage(8, 4, 3, [=](double, double, unsigned char* p) { p[0] = p[1] = p[2] = value; });
}

/// The scene's mesh (uv sphere with frames) as data, to be altered.
vtkSmartPointer<vtkPolyData> SceneMesh(Scene& s)
{
  s.Frames->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(s.Frames->GetOutput());
  return mesh;
}

/// Draws `mesh` with the scene's actor through a new planet mapper.
vtkSmartPointer<vtkImageData> Draw(Scene& s, vtkDataObject* mesh, vtkTest::ErrorObserver* observer,
                                   int dataMode = vtkPlanetMapper::DATA_BELOW_CLOUDS)
{
  vtkNew<vtkPlanetMapper> mapper;
  mapper->SetDataLayerMode(dataMode);
  mapper->AddObserver(vtkCommand::WarningEvent, observer);
  mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  mapper->SetInputDataObject(mesh);
  s.Actor->SetMapper(mapper);
  auto image = s.Capture();
  s.Render(); // a second frame: messages are not repeated
  s.Actor->SetMapper(s.Mapper);
  return image;
}

void NoTextureCoordinates()
{
  Scene s(120, 120, 32);
  s.SunFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Gradient());
  s.SetLayer(vtkPlanetMapper::NIGHT, Grey(200));
  vtkNew<vtkSphereSource> sphere; // no texture coordinates
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->Update();
  vtkNew<vtkTest::ErrorObserver> messages;
  auto image = Draw(s, sphere->GetOutput(), messages);
  const std::string w = messages->GetWarningMessage();
  Expect(w.find("(\"planetDay\", \"planetNight\") are ignored because the mesh has no point "
                "texture coordinates") != std::string::npos,
         "no texture coordinates: a warning naming the layers and why");
  Expect(Occurrences(w, "are ignored") == 1, "... once, not every frame");
  Expect(Pixel(image, 60, 60)[0] > 50 && Pixel(image, 60, 60)[0] == Pixel(image, 60, 60)[2],
         "... and the sphere drawn lit in the property's (white) colour");
}

void ThreeComponentTextureCoordinates()
{
  Scene s(120, 120, 32);
  s.LookFrom(30, 20);
  s.SetLayer(vtkPlanetMapper::DAY, Gradient());
  auto mesh = SceneMesh(s);
  vtkNew<vtkTest::ErrorObserver> messages;
  auto two = Draw(s, mesh, messages);
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  vtkNew<vtkFloatArray> uvw; // as readers and vtkTransformTextureCoords make them
  uvw->SetName("UVW");
  uvw->SetNumberOfComponents(3);
  uvw->SetNumberOfTuples(uv->GetNumberOfTuples());
  for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
  {
    uvw->SetTuple3(i, uv->GetComponent(i, 0), uv->GetComponent(i, 1), 0.75);
  }
  mesh->GetPointData()->SetTCoords(uvw);
  auto three = Draw(s, mesh, messages);
  const int d = MaxDifference(two, three, 0);
  std::cout << "  3- vs 2-component texture coordinates: max difference " << d << "\n";
  Expect(d == 0 && messages->GetWarningMessage().empty() && messages->GetErrorMessage().empty(),
         "3-component texture coordinates draw with their (u, v), silently");
}

void OneComponentTextureCoordinates()
{
  Scene s(96, 96, 16);
  s.SunFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Gradient());
  auto mesh = SceneMesh(s);
  vtkNew<vtkFloatArray> u;
  u->SetNumberOfComponents(1);
  u->SetNumberOfTuples(mesh->GetNumberOfPoints());
  u->Fill(0.5);
  mesh->GetPointData()->SetTCoords(u);
  vtkNew<vtkTest::ErrorObserver> messages;
  auto image = Draw(s, mesh, messages);
  Expect(messages->GetWarningMessage().find("have 1 component(s), not 2 or 3") !=
             std::string::npos &&
           Pixel(image, 48, 48)[0] > 0,
         "1-component texture coordinates: a warning, drawn without the layers");
}

// In the DATA_MULTIPLIES_DAY mode scalar colours take the place of the
// property's diffuse colour, as in VTK, and multiply the day layer, as VTK's
// textures modulate the colour (TestPlanetDataLayer has the other modes).
void ScalarColours()
{
  Scene s(120, 120, 32);
  s.LookFrom(0, 0);
  s.SunFrom(0, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(180));
  auto mesh = SceneMesh(s);
  vtkNew<vtkTest::ErrorObserver> messages;
  auto plain = Draw(s, mesh, messages);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    colours->SetTuple3(i, 255, 128, 0);
  }
  mesh->GetPointData()->SetScalars(colours);
  auto tinted = Draw(s, mesh, messages, vtkPlanetMapper::DATA_MULTIPLIES_DAY);
  const unsigned char* p = Pixel(plain, 60, 60);
  const unsigned char* t = Pixel(tinted, 60, 60);
  std::cout << "  centre without scalars " << int(p[0]) << " " << int(p[1]) << " " << int(p[2])
            << ", with (255, 128, 0) " << int(t[0]) << " " << int(t[1]) << " " << int(t[2]) << "\n";
  Expect(std::abs(t[0] - p[0]) <= 1 && t[1] < p[1] && t[1] > 0 && t[2] == 0,
         "point scalars multiply the day colour (red kept, green reduced, blue gone)");
}

void CellNormalsOnly()
{
  Scene s(120, 120, 32);
  s.LookFrom(0, 0);
  s.SunFrom(30, 0);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(180));
  auto mesh = SceneMesh(s);
  vtkNew<vtkTest::ErrorObserver> messages;
  auto pointNormals = Draw(s, mesh, messages);
  vtkNew<vtkPolyDataNormals> facets;
  mesh->GetPointData()->SetNormals(nullptr);
  facets->SetInputData(mesh);
  facets->ComputePointNormalsOff();
  facets->ComputeCellNormalsOn();
  facets->SplittingOff();
  facets->Update();
  auto cellNormals = Draw(s, facets->GetOutput(), messages);
  const int a = Pixel(pointNormals, 60, 60)[0], b = Pixel(cellNormals, 60, 60)[0];
  std::cout << "  centre with point normals " << a << ", cell normals only " << b << "\n";
  Expect(messages->GetErrorMessage().empty() && std::abs(a - b) <= 6,
         "cell normals only: lit with the facet normals");
}

void StripsOnly()
{
  Scene s(120, 120, 32);
  s.LookFrom(20, 10);
  s.SunFrom(60, 20);
  s.SetLayer(vtkPlanetMapper::DAY, Gradient());
  s.SetLayer(vtkPlanetMapper::NORMAL_MAP,
             MakeImage(16, 8, 3,
                       [](double u, double, unsigned char* p)
                       {
                         p[0] = static_cast<unsigned char>(128 + 100 * std::sin(12 * M_PI * u));
                         p[1] = 128;
                         p[2] = 230;
                       }));
  auto mesh = SceneMesh(s);
  vtkNew<vtkTest::ErrorObserver> messages;
  auto triangles = Draw(s, mesh, messages);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(mesh);
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  std::cout << "  " << strips->GetNumberOfStrips() << " strips, " << strips->GetNumberOfPolys()
            << " polygons\n";
  auto stripped = Draw(s, strips, messages);
  const int d = MaxDifference(triangles, stripped, 0);
  std::cout << "  strips vs triangles: max difference " << d << "\n";
  Expect(strips->GetNumberOfPolys() == 0 && strips->GetNumberOfStrips() > 0 && d <= 1 &&
           messages->GetWarningMessage().empty(),
         "triangle strips only: the triangles' image, with the normal map");
}

void MultiBlock()
{
  Scene s(96, 96, 16);
  s.SetLayer(vtkPlanetMapper::DAY, Grey(180));
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, SceneMesh(s));
  vtkNew<vtkTest::ErrorObserver> messages;
  auto image = Draw(s, blocks, messages);
  Expect(messages->GetErrorMessage().find("its input is a vtkMultiBlockDataSet") !=
             std::string::npos &&
           Occurrences(messages->GetErrorMessage(), "its input is") == 1,
         "a multiblock input: one error that says what to do");
  Expect(Pixel(image, 48, 48)[0] == 0, "... and nothing drawn, no crash");
}
} // namespace

int TestPlanetMapperInputs(int, char*[])
{
  NoTextureCoordinates();
  ThreeComponentTextureCoordinates();
  OneComponentTextureCoordinates();
  ScalarColours();
  CellNormalsOnly();
  StripsOnly();
  MultiBlock();
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
