#include "vtkPlanetRepresentation.h"

#include "vtkCompositePlanetMapper.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVRenderView.h"
#include "vtkPlanetAtmosphere.h"
#include "vtkPlanetMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSunEphemeris.h"
#include "vtkPlanetTileSource.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPlanetRepresentation);

namespace
{
/// `data` with its point tangents as a plain array: a dataset's own
/// attribute table unmarked, a composite's blocks replaced by shallow copies
/// so unmarked (the blocks may be shared with the pipeline's output).
void WithPlainTangents(vtkDataObject* data)
{
  if (auto* dataset = vtkDataSet::SafeDownCast(data))
  {
    dataset->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::TANGENTS);
    return;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  if (!composite)
  {
    return;
  }
  auto it = vtkSmartPointer<vtkCompositeDataIterator>::Take(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* block = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (block && block->GetPointData()->GetTangents())
    {
      auto copy = vtkSmartPointer<vtkDataSet>::Take(block->NewInstance());
      copy->ShallowCopy(block);
      copy->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::TANGENTS);
      composite->SetDataSet(it, copy);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkPlanetRepresentation::vtkPlanetRepresentation()
{
  // Replace the superclass's mappers (as ParaView's own representation
  // plugins do), then set the pipeline up again around them.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  vtkCompositePlanetMapper* mapper = vtkCompositePlanetMapper::New();
  vtkCompositePlanetMapper* lod = vtkCompositePlanetMapper::New();
  lod->SetPlanetMapper(mapper->GetPlanetMapper()); // one set of settings
  this->Mapper = mapper;
  this->LODMapper = lod;
  this->SetupDefaults();
  this->SkyMapper->SetAtmosphere(this->Air);
  this->SkyActor->SetMapper(this->SkyMapper);
  this->SkyActor->PickableOff();
  this->SkyActor->VisibilityOff();
  this->SunLight->SetLightTypeToSceneLight();
  this->SunLight->PositionalOff();
  this->SunLight->SwitchOff();
}

vtkPlanetRepresentation::~vtkPlanetRepresentation() = default;

//------------------------------------------------------------------------------
vtkPlanetMapper* vtkPlanetRepresentation::GetPlanetMapper()
{
  return static_cast<vtkCompositePlanetMapper*>(this->Mapper)->GetPlanetMapper();
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::SetLayer(int layer, vtkTexture* texture)
{
  vtkPlanetMapper::SetLayerTexture(this->Property, layer, texture);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::SetLayerFile(int layer, const char* file)
{
  const std::string path = file ? file : "";
  vtkSmartPointer<vtkPlanetTileSource>& tiles = this->Tiles[layer];
  if (path.empty())
  {
    tiles = nullptr;
  }
  else if (!tiles || path != tiles->GetFileName())
  {
    tiles = vtkSmartPointer<vtkPlanetTileSource>::New();
    tiles->SetFileName(path.c_str());
  }
  // A map that does not open is reported once by the mapper (and its
  // texture, if any, drawn).
  this->GetPlanetMapper()->SetLayerTiles(layer, tiles);
  this->Modified();
}

int vtkPlanetRepresentation::GetNumberOfTilesRead()
{
  long long read = 0;
  for (int layer = 0; layer < vtkPlanetMapper::NUMBER_OF_LAYERS; ++layer)
  {
    read += this->GetPlanetMapper()->GetNumberOfTilesRead(layer);
  }
  return static_cast<int>(read);
}

int vtkPlanetRepresentation::GetNumberOfResidentTiles()
{
  int resident = 0;
  for (int layer = 0; layer < vtkPlanetMapper::NUMBER_OF_LAYERS; ++layer)
  {
    resident += this->GetPlanetMapper()->GetNumberOfResidentTiles(layer);
  }
  return resident;
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::SetAtmosphere(int preset)
{
  this->AtmospherePreset = preset;
  // The presets set the physics only: the model radius and exposure stay.
  if (preset == MARS_ATMOSPHERE)
  {
    this->Air->SetMarsPreset();
  }
  else
  {
    this->Air->SetEarthPreset();
  }
  this->GetPlanetMapper()->SetAtmosphere(preset == NO_ATMOSPHERE ? nullptr : this->Air.Get());
  this->Modified(); // the sky shell follows at the next render

}

void vtkPlanetRepresentation::SetSkyShell(int on)
{
  this->SkyShell = on != 0;
  this->Modified(); // the sky shell follows at the next render
}

//------------------------------------------------------------------------------
bool vtkPlanetRepresentation::AddToView(vtkView* view)
{
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    rview->GetRenderer()->AddActor(this->SkyActor);
    rview->AddLight(this->SunLight);
  }
  return this->Superclass::AddToView(view);
}

bool vtkPlanetRepresentation::RemoveFromView(vtkView* view)
{
  if (auto* rview = vtkPVRenderView::SafeDownCast(view))
  {
    rview->GetRenderer()->RemoveActor(this->SkyActor);
    rview->RemoveLight(this->SunLight);
  }
  return this->Superclass::RemoveFromView(view);
}

void vtkPlanetRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->UpdateSky(false);
  this->UpdateSun();
}

int vtkPlanetRepresentation::ProcessViewRequest(vtkInformationRequestKey* request,
                                                vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request == vtkPVView::REQUEST_RENDER())
  {
    // Where the surface is (ParaView's Position, Scale, Orientation, Transform).
    this->SkyActor->SetUserMatrix(this->Actor->GetMatrix());
    this->UpdateSky(true);
    this->UpdateSun();
  }
  const int result = this->Superclass::ProcessViewRequest(request, inInfo, outInfo);
  if (result && request == vtkPVView::REQUEST_UPDATE())
  {
    // The piece the view keeps for delivery (its own shallow copy): VTK's
    // legacy writer, through which ParaView moves it to the client or to one
    // rank, and the gathering of pieces drop the TANGENTS attribute's array,
    // so the tangents go as a plain array, which is how the mapper finds them.
    WithPlainTangents(vtkPVView::GetPiece(inInfo, this));
  }
  return result;
}

void vtkPlanetRepresentation::UpdateSky(bool rendering)
{
  const bool wanted =
    this->SkyShell && this->AtmospherePreset != NO_ATMOSPHERE && this->GetVisibility();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (rendering && wanted && ranks > 1 && !this->ReportedSkyLeftOut)
  {
    this->ReportedSkyLeftOut = true;
    if (controller->GetLocalProcessId() == 0) // said once, by the first rank
    {
      vtkWarningMacro("The sky shell (the glow around the limb) is drawn only when one process "
                      "renders the view; this one has "
                      << ranks << ". The aerial perspective over the surface is drawn.");
    }
  }
  this->SkyActor->SetVisibility(wanted && ranks == 1);
}

void vtkPlanetRepresentation::SetAtmosphereModelRadius(double radius)
{
  // 0 (the default): the data's radius, as the mapper measures it.
  this->Air->SetModelRadiusFromData(radius <= 0.0);
  if (radius > 0.0)
  {
    this->Air->SetModelRadius(radius);
  }
  this->Modified();
}

void vtkPlanetRepresentation::SetAtmosphereExposure(double exposure)
{
  this->Air->SetExposure(exposure);
  this->Modified();
}

void vtkPlanetRepresentation::SetAtmosphereScatteringModel(int model)
{
  this->Air->SetScatteringModel(model);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::SetSun(int mode)
{
  this->Sun = std::min<int>(SUN_UTC, std::max<int>(SUN_OFF, mode));
  this->UpdateSun();
  this->Modified();
}

void vtkPlanetRepresentation::SetSunLongitude(double degrees)
{
  this->SunAbove[0] = degrees;
  this->UpdateSun();
  this->Modified();
}

void vtkPlanetRepresentation::SetSunLatitude(double degrees)
{
  this->SunAbove[1] = std::min(90.0, std::max(-90.0, degrees));
  this->UpdateSun();
  this->Modified();
}

void vtkPlanetRepresentation::SetSunUTC(const char* iso8601)
{
  const std::string instant = iso8601 ? iso8601 : "";
  vtkNew<vtkSunEphemeris> ephemeris;
  if (!ephemeris->SetUTC(instant))
  {
    vtkErrorMacro("SunUTC \"" << instant
                              << "\" is not an ISO 8601 UTC instant (such as "
                                 "2024-03-20T12:00:00Z): the sun stays where it was, "
                              << (this->SunUTC.empty() ? "above (0, 0)" : this->SunUTC.c_str())
                              << ".");
    return;
  }
  this->SunUTC = instant;
  this->SunSubsolar[0] = ephemeris->GetSubsolarLongitude();
  this->SunSubsolar[1] = ephemeris->GetSubsolarLatitude();
  this->UpdateSun();
  this->Modified();
}

void vtkPlanetRepresentation::UpdateSun()
{
  // Above a geographic point in the planet's frame: longitude L lies at
  // L - SphericalLongitudeAtX from +x about +z (vtkSunEphemeris's convention).
  const double* above = this->Sun == SUN_UTC ? this->SunSubsolar : this->SunAbove;
  const double lon =
    vtkMath::RadiansFromDegrees(above[0] - this->GetPlanetMapper()->GetSphericalLongitudeAtX());
  const double lat = vtkMath::RadiansFromDegrees(above[1]);
  double towards[4] = { std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                        std::sin(lat), 0.0 };
  // The planet's frame turned with the actor (ParaView's Orientation, Transform).
  double turned[4];
  this->Actor->GetMatrix()->MultiplyPoint(towards, turned);
  this->SunLight->SetFocalPoint(0, 0, 0);
  this->SunLight->SetPosition(turned);
  const bool on = this->Sun != SUN_OFF && this->GetVisibility();
  this->SunLight->SetSwitch(on);
  this->GetPlanetMapper()->SetSunLight(on ? this->SunLight.Get() : nullptr);
  this->SkyMapper->SetSunLight(on ? this->SunLight.Get() : nullptr);
}

//------------------------------------------------------------------------------
void vtkPlanetRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* presets[] = { "none", "Earth", "Mars" };
  os << indent << "Atmosphere: " << presets[this->AtmospherePreset] << "\n";
  os << indent << "SkyShell: " << (this->SkyShell ? "On" : "Off") << "\n";
  const char* suns[] = { "off", "direction", "UTC" };
  os << indent << "Sun: " << suns[this->Sun] << " (above " << this->SunAbove[0] << ", "
     << this->SunAbove[1] << "; UTC \"" << this->SunUTC << "\", above " << this->SunSubsolar[0]
     << ", " << this->SunSubsolar[1] << ")\n";
  os << indent << "PlanetMapper (settings):\n";
  this->GetPlanetMapper()->PrintSelf(os, indent.GetNextIndent());
}
