#include "ViewerOverlays.h"

#include "vtkPlanetGraticuleSource.h"
#include "vtkPlanetOverlayMapper.h"
#include "vtkPlanetShorelineReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkLabeledDataMapper.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTextProperty.h"
#include "vtkTransformPolyDataFilter.h"
#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace planetviewer
{
namespace
{
// Lit lines keep a fifth of their colour on the night side, where the ground
// is dark, so that they stay in sight.
constexpr double NightLevel = 0.2;
}

//------------------------------------------------------------------------------
ViewerOverlays::ViewerOverlays(const Options& o)
{
  std::vector<std::string> parts;
  if (o.Graticule > 0)
  {
    vtkNew<vtkPlanetGraticuleSource> graticule;
    graticule->SetSpacing(o.Graticule);
    graticule->SetStep(0.5);
    graticule->Update();
    this->AddLines(graticule->GetOutput(), 0.75, 0.75, 0.75, 1.0, o.LitLines);
    parts.push_back("graticule " + std::to_string(static_cast<int>(o.Graticule)) +
                    (o.GraticuleLabels ? " with labels" : ""));
    if (o.GraticuleLabels)
    {
      this->AddLabels(graticule->GetLabelOutput());
    }
  }
  const auto gmtLines = [this, &parts, &o](const std::string& res, const std::string& flag,
                          const std::string& what, double r, double g, double b)
  {
    const std::string file = RunGMTCoast(res, flag);
    vtkNew<vtkPlanetShorelineReader> lines;
    lines->SetFileName(file.c_str());
    lines->Update();
    vtksys::SystemTools::RemoveFile(file);
    this->AddLines(lines->GetOutput(), r, g, b, 1.5, o.LitLines);
    parts.push_back(what + " (" + res + ")");
  };
  if (!o.Coastlines.empty())
  {
    gmtLines(o.Coastlines, "-W", "coastlines", 1.0, 0.85, 0.35);
  }
  if (o.Borders)
  {
    gmtLines(o.Coastlines.empty() ? "l" : o.Coastlines, "-N1", "borders", 0.95, 0.95, 0.95);
  }
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    this->Description += (i ? ", " : "") + parts[i];
  }
  if (o.LitLines)
  {
    this->Description += ", lit";
  }
}

//------------------------------------------------------------------------------
std::string ViewerOverlays::RunGMTCoast(const std::string& res, const std::string& flag)
{
  const std::string temp = vtksys::SystemTools::GetEnv("TMPDIR") ? vtksys::SystemTools::GetEnv("TMPDIR") : "/tmp";
  const std::string folder = temp + "/planetviewer-gmt-" + std::to_string(std::rand());
  vtksys::SystemTools::MakeDirectory(folder);
  const std::string file = folder + "/lines.txt";
  // GMT writes a gmt.history where it runs: in the temporary folder.
  const std::string command = "cd '" + folder + "' && gmt coast -R-180/180/-90/90 -D" + res + " " +
    flag + " -M > lines.txt 2> gmt.err";
  const int status = std::system(command.c_str());
  std::ifstream in(file);
  std::string first;
  if (status != 0 || !std::getline(in, first))
  {
    std::ifstream err(folder + "/gmt.err");
    std::stringstream why;
    why << err.rdbuf();
    vtksys::SystemTools::RemoveADirectory(folder);
    throw std::runtime_error("cannot make the lines with GMT (`gmt coast -D" + res + " " + flag +
      "`; install Debian's gmt and gmt-gshhg-" + (res == "h" ? "high" : res == "f" ? "full" : "low") +
      "): " + (why.str().empty() ? std::string("no output") : why.str()));
  }
  const std::string kept = temp + "/planetviewer-lines-" + std::to_string(std::rand()) + ".txt";
  vtksys::SystemTools::CopyAFile(file, kept);
  vtksys::SystemTools::RemoveADirectory(folder);
  return kept;
}

//------------------------------------------------------------------------------
void ViewerOverlays::AddLines(vtkPolyData* lines, double r, double g, double b, double width,
                              bool lit)
{
  vtkNew<vtkPolyData> copy; // the source (a file read once) is gone after this
  copy->ShallowCopy(lines);
  // Its default line offset pulls the lines towards the camera in depth
  // (TestPlanetOverlays): raised just above the surface alone, lines fight it
  // where they are steep in depth.
  vtkNew<vtkPlanetOverlayMapper> mapper;
  mapper->SetInputData(copy);
  mapper->ScalarVisibilityOff();
  mapper->SetLit(lit);
  mapper->SetNightLevel(NightLevel);
  this->Mappers.push_back(mapper);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  this->Actors.push_back(actor);
}

//------------------------------------------------------------------------------
void ViewerOverlays::AddLabels(vtkPolyData* labels)
{
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(labels);
  this->LabelTurn = vtkSmartPointer<vtkTransform>::New();
  this->TurnedLabels = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  this->TurnedLabels->SetInputData(copy);
  this->TurnedLabels->SetTransform(this->LabelTurn);
  this->FrontLabels = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkLabeledDataMapper> mapper;
  mapper->SetInputData(this->FrontLabels);
  mapper->SetLabelModeToLabelFieldData();
  mapper->SetFieldDataName("Label");
  vtkTextProperty* text = mapper->GetLabelTextProperty();
  text->SetFontSize(13);
  text->SetColor(0.85, 0.85, 0.85);
  text->SetJustificationToCentered();
  text->SetVerticalJustificationToBottom();
  text->ShadowOn();
  this->Labels = vtkSmartPointer<vtkActor2D>::New();
  this->Labels->SetMapper(mapper);
  this->Labels->PickableOff();
}

// The labels on the camera's side of the sphere (a point p faces a camera at
// c when p . (c - p) > 0): exact for the planet, where a depth-buffer test
// (vtkSelectVisiblePoints) depends on its tolerance near the limb and on the
// lines' pull in depth at the labels' own points.
void ViewerOverlays::SelectFrontLabels(vtkRenderer* renderer)
{
  this->TurnedLabels->Update();
  vtkPolyData* all = this->TurnedLabels->GetOutput();
  double c[3];
  renderer->GetActiveCamera()->GetPosition(c);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkPointData> data;
  data->CopyAllocate(all->GetPointData());
  for (vtkIdType i = 0; i < all->GetNumberOfPoints(); ++i)
  {
    double p[3];
    all->GetPoint(i, p);
    if (p[0] * (c[0] - p[0]) + p[1] * (c[1] - p[1]) + p[2] * (c[2] - p[2]) > 0.0)
    {
      const vtkIdType kept = points->InsertNextPoint(p);
      vertices->InsertNextCell(1, &kept);
      data->CopyData(all->GetPointData(), i, kept);
    }
  }
  this->FrontLabels->SetPoints(points);
  this->FrontLabels->SetVerts(vertices);
  this->FrontLabels->GetPointData()->ShallowCopy(data);
}

//------------------------------------------------------------------------------
void ViewerOverlays::AddTo(vtkRenderer* renderer)
{
  if (!this->Actors.empty())
  {
    // VTK's coincident-topology offsets (ParaView's default), which the
    // lines' pull towards the camera needs; it moves no pixel of the planet.
    vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  }
  for (auto& actor : this->Actors)
  {
    renderer->AddActor(actor);
  }
  if (this->Labels)
  {
    renderer->AddActor2D(this->Labels);
    // Chosen again before each render, as the camera and the planet move.
    vtkNew<vtkCallbackCommand> select;
    select->SetClientData(this);
    select->SetCallback([](vtkObject* caller, unsigned long, void* self, void*)
                        {
                          static_cast<ViewerOverlays*>(self)->SelectFrontLabels(
                            static_cast<vtkRenderer*>(caller));
                        });
    renderer->AddObserver(vtkCommand::StartEvent, select);
  }
}

void ViewerOverlays::SetAtmosphere(vtkPlanetAtmosphere* air)
{
  for (auto& mapper : this->Mappers)
  {
    mapper->SetAtmosphere(air);
  }
}

void ViewerOverlays::SetRotation(double degrees)
{
  for (auto& actor : this->Actors)
  {
    actor->SetOrientation(0, 0, degrees);
  }
  if (this->LabelTurn)
  {
    this->LabelTurn->Identity();
    this->LabelTurn->RotateZ(degrees);
  }
}

void ViewerOverlays::SetVisibility(bool visible)
{
  this->Visible = visible;
  for (auto& actor : this->Actors)
  {
    actor->SetVisibility(visible);
  }
  if (this->Labels)
  {
    this->Labels->SetVisibility(visible);
  }
}

std::string ViewerOverlays::Describe() const
{
  return this->Description;
}
} // namespace planetviewer
