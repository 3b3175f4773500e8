// TangentFrames: the smallest PlanetShading pipeline. A uv sphere through
// vtkTangentSpaceFilter, written as a .vtp file with its "Tangents",
// "Binormals" and "Normals" point arrays (open it in ParaView, or read it back).
//
//   TangentFrames OUTPUT.vtp [THETA PHI]     (default resolution 64 x 32)
#include "vtkTangentSpaceFilter.h"

#include "vtkNew.h"
#include "vtkTexturedSphereSource.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2 && argc != 4)
  {
    std::cerr << "Usage: TangentFrames OUTPUT.vtp [THETA PHI]\n";
    return 2;
  }
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(argc == 4 ? std::atoi(argv[2]) : 64);
  sphere->SetPhiResolution(argc == 4 ? std::atoi(argv[3]) : 32);
  vtkNew<vtkTangentSpaceFilter> frames;
  frames->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(frames->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->SetDataModeToBinary();
  return writer->Write() == 1 ? 0 : 1;
}
