// PlanetViewer: the Earth with four layers, or the Moon or Mars normal-mapped,
// in an interactive window or rendered to a PNG file.
//
//   PlanetViewer [0|1|2] [options]      0 Earth (default), 1 Moon, 2 Mars
//
// Options (batch mode for scripts and docs):
//   --offscreen            render without a window and exit (needs --output)
//   --output FILE.png      write the rendered image
//   --size WxH             image size (default 800x600)
//   --camera LON,LAT[,D]   camera above geographic LON,LAT degrees, D radii away
//   --look-at LON,LAT      look at the ground point LON,LAT instead of the centre
//   --view-angle DEG       the camera's view angle (default 30)
//   --sun LON,LAT          sun above LON,LAT (default: the seed's (15,15,15))
//   --rotation DEG         turn the planet about its axis (default -155: 20 E faces
//                          the seed's sun)
//   --utc YYYY-MM-DDTHH:MM:SSZ  the sun where it stood over the Earth at that
//                          UTC instant (a directional sun; replaces --sun)
//   --photometry MODEL     lambert, lunar-lambert or lommel-seeliger (default:
//                          lambert for the Earth, lunar-lambert for the Moon and Mars)
//   --cloud-shadows S      strength of the Earth's cloud shadows, 0 to 1 (default
//                          0.75, as Celestia; 0 turns them off)
//   --cloud-height KM      height of the cloud shell (default 7 km)
//   --atmosphere on|off    the air: sky shell and aerial perspective (default on
//                          for the Earth and Mars, which has no preset for the Moon)
//   --exposure E           the atmosphere's exposure (default 1)
//   --night-gain G         brightness of the city lights (default 3)
//   --textures DIR         folder with the texture files (see CREDITS.md)
//   --resolution N         sphere with 2N x N quads (default 256)
//   --day FILE, --night FILE, --clouds FILE, --cloud-mask FILE, --normal FILE,
//   --water FILE           a layer from any global plate carree map GDAL reads
//                          (GeoTIFF, COG, JPEG 2000, PDS, ISIS3, VRT, /vsicurl/URL),
//                          of any size: read as tiles, the view sharpening as they arrive
//   --tile-cache MIB       each tiled layer's GPU cache (default 256)
//   --mesh uv|sphere|ico   the planet's mesh: vtkTexturedSphereSource with its
//                          texture coordinates and vtkTangentSpaceFilter frames
//                          (default), or vtkSphereSource or vtkIcosphereSource
//                          without texture coordinates, drawn with spherical
//                          ones computed per fragment
//   --help
//
// Keys in the window are listed in its legend ('h' hides it).
//
// The program's parts are in Viewer/: ViewerOptions (the command line),
// ViewerTextures (reading the images), ViewerScene (the planet, its sun and
// air, the camera), ViewerKeys (the keys and the legend).
#include "Viewer/ViewerKeys.h"
#include "Viewer/ViewerOptions.h"
#include "Viewer/ViewerScene.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRenderWindowInteractor.h"

#include <exception>
#include <iostream>

using namespace planetviewer;

int main(int argc, char* argv[])
{
  Options options;
  try
  {
    options = Parse(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "PlanetViewer: " << e.what() << "\n";
    Usage(std::cerr);
    return 2;
  }
  try
  {
    Viewer viewer(options);
    if (options.Offscreen)
    {
      viewer.Legend->SetVisibility(false);
      viewer.Window->SetOffScreenRendering(1);
      return viewer.WritePNG(options.Output) ? 0 : 1;
    }
    vtkNew<vtkRenderWindowInteractor> interactor;
    vtkNew<ViewerStyle> style;
    style->Target = &viewer;
    interactor->SetInteractorStyle(style);
    interactor->SetRenderWindow(viewer.Window);
    viewer.Window->Render();
    if (!options.Output.empty() && !viewer.WritePNG(options.Output))
    {
      return 1;
    }
    // Tiled layers sharpen as their tiles arrive: render again while the
    // view still waits for some.
    vtkNew<vtkCallbackCommand> sharpen;
    sharpen->SetClientData(&viewer);
    sharpen->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*)
      {
        auto* v = static_cast<Viewer*>(data);
        if (v->HasTiles() && !v->Mapper->GetTilesComplete())
        {
          v->UpdateLegend();
          v->Window->Render();
        }
        else if (v->HasTiles())
        {
          v->UpdateLegend();
        }
      });
    if (viewer.HasTiles())
    {
      interactor->Initialize();
      interactor->AddObserver(vtkCommand::TimerEvent, sharpen);
      interactor->CreateRepeatingTimer(50);
    }
    interactor->Start();
  }
  catch (const std::exception& e)
  {
    std::cerr << "PlanetViewer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
