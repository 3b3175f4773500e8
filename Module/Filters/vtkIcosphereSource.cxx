#include "vtkIcosphereSource.h"

#include "vtkFloatArray.h"
#include "vtkInformationVector.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlatonicSolidSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"

vtkStandardNewMacro(vtkIcosphereSource);

//------------------------------------------------------------------------------
vtkIcosphereSource::vtkIcosphereSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkIcosphereSource::RequestData(vtkInformation*, vtkInformationVector**,
                                    vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkNew<vtkPlatonicSolidSource> icosahedron;
  icosahedron->SetSolidTypeToIcosahedron();
  vtkNew<vtkLinearSubdivisionFilter> cut;
  cut->SetInputConnection(icosahedron->GetOutputPort());
  cut->SetNumberOfSubdivisions(this->Subdivisions);
  // vtkPlatonicSolidSource winds its icosahedron inwards: turn it outwards,
  // so that VTK's two-sided lighting sees the outside as the front.
  vtkNew<vtkReverseSense> outwards;
  outwards->SetInputConnection(cut->GetOutputPort());
  outwards->ReverseCellsOn();
  outwards->Update();
  this->UpdateProgress(0.8);

  vtkPolyData* mesh = outwards->GetOutput();
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    vtkMath::Normalize(p);
    normals->SetTuple(i, p);
    points->SetPoint(i, this->Radius * p[0], this->Radius * p[1], this->Radius * p[2]);
  }
  output->SetPoints(points);
  output->SetPolys(mesh->GetPolys());
  output->GetPointData()->SetNormals(normals);
  return 1;
}

//------------------------------------------------------------------------------
void vtkIcosphereSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
}
