#include "ViewerKeys.h"

#include "ViewerScene.h"

#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"

#include <cmath>
#include <sstream>
#include <string>

namespace planetviewer
{
vtkStandardNewMacro(ViewerStyle);

//------------------------------------------------------------------------------
void ViewerStyle::OnKeyPress()
{
  const std::string key = this->Interactor->GetKeySym() ? this->Interactor->GetKeySym() : "";
  bool handled = true;
  if (key == "Left" || key == "Right")
  {
    Target->MoveSun(key == "Left" ? -10 : 10, 0);
  }
  else if (key == "Up" || key == "Down")
  {
    Target->MoveSun(0, key == "Up" ? 10 : -10);
  }
  else
  {
    handled = false;
  }
  if (handled)
  {
    this->Interactor->Render();
    return;
  }
  this->Superclass::OnKeyPress();
}

//------------------------------------------------------------------------------
void ViewerStyle::OnChar()
{
  const char c = this->Interactor->GetKeyCode();
  switch (c)
  {
    case '1':
    case '2':
    case '3':
    case '4':
    case '5':
      Target->Toggle(c - '1');
      break;
    case '[':
    case ']':
      Target->Rotate(c == '[' ? -10 : 10);
      break;
    case ',':
    case '.':
      Target->StepTime(c == ',' ? -1 : 1);
      break;
    case '<':
    case '>':
      Target->StepTime(c == '<' ? -24 : 24);
      break;
    case 'p':
      Target->CyclePhotometry();
      break;
    case 'a':
      Target->ToggleAtmosphere();
      break;
    case 'c':
      Target->ToggleCloudShadows();
      break;
    case 'g':
      Target->ToggleGlint();
      break;
    case 'd':
      Target->ToggleData();
      break;
    case 'l':
      Target->ToggleOverlays();
      break;
    case 'o':
      Target->Reset();
      break;
    case 'h':
      Target->Legend->SetVisibility(!Target->Legend->GetVisibility());
      break;
    case 'k':
      Target->WritePNG("planet-screenshot-" + std::to_string(++Target->Screenshots) + ".png");
      break;
    case 'q':
    case 'e':
      this->Superclass::OnChar(); // VTK's quit keys
      return;
    default:
      return; // VTK's other keys (wireframe, pick, stereo) would spoil the planet
  }
  this->Interactor->Render();
}

//------------------------------------------------------------------------------
// The legend: the layers, the keys and what they set now.
void Viewer::UpdateLegend()
{
  const char* names[] = { "day",        "night lights", "clouds",
                          "cloud mask", "normal map",   "water mask" };
  std::ostringstream s;
  s << kBodyNames[Opt.Body] << "\n";
  for (int l = 0; l < vtkPlanetMapper::NUMBER_OF_LAYERS; ++l)
  {
    if (Tiles[l])
    {
      s << (l + 1) << "  " << names[l] << (Enabled[l] ? "  on" : "  off") << "  (tiles: "
        << Mapper->GetNumberOfResidentTiles(l) << " resident, "
        << Mapper->GetNumberOfPendingTiles(l) << " pending";
      if (Mapper->GetNumberOfFailedTiles(l) > 0)
      {
        s << ", " << Mapper->GetNumberOfFailedTiles(l) << " failed";
      }
      s << ")\n";
    }
    else if (Layers[l])
    {
      s << (l + 1) << "  " << names[l] << (Enabled[l] ? "  on" : "  off") << "\n";
    }
  }
  const char* photometry[] = { "Lambert", "Lunar-Lambert", "Lommel-Seeliger" };
  s << "arrows  move the sun (lon " << std::lround(SunLon) << ", lat " << std::lround(SunLat)
    << ")\n, .  time -/+ 1 hour    < >  -/+ 1 day\n"
    << (UseUtc ? "   UTC " + Clock->GetUTCString() : std::string("   (no UTC instant)"))
    << "\np  photometry: " << photometry[Mapper->GetPhotometry()];
  if (HasAtmosphere)
  {
    s << "\na  atmosphere" << (Mapper->GetAtmosphere() ? "  on" : "  off");
    if (Mapper->GetAtmosphere())
    {
      s << (Mapper->GetAtmosphere()->GetScatteringModel() == vtkPlanetAtmosphere::PRECOMPUTED
              ? " (precomputed)"
              : " (single scattering)");
    }
  }
  if (Overlays && !Overlays->Empty())
  {
    s << "\nl  lines: " << Overlays->Describe() << (Overlays->GetVisibility() ? "  on" : "  off");
  }
  if (Data)
  {
    s << "\nd  data: " << Data->Describe() << (Mapper->GetScalarVisibility() ? "  on" : "  off");
  }
  if (Layers[vtkPlanetMapper::CLOUDS])
  {
    s << "\nc  cloud shadows" << (Mapper->GetCloudShadowStrength() > 0 ? "  on" : "  off");
    s << "\ng  ocean glint" << (Mapper->GetGlintFromDayAlpha() ? "  on" : "  off");
  }
  s << "\n[ ]  rotate the planet\no  reset    k  screenshot\nh  hide this legend    q  quit";
  Legend->SetText(vtkCornerAnnotation::UpperLeft, s.str().c_str());
}
} // namespace planetviewer
