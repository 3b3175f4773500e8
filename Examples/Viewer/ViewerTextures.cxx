#include "ViewerTextures.h"

#include "ViewerErrors.h"

#include "vtkExecutive.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkImageResize.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace planetviewer
{
/// libjpeg reads a truncated JPEG without an error (it pads the image grey),
/// so look for the end-of-image marker near the end of a JPEG file ourselves.
/// Files that are not JPEG (by their first bytes) pass.
bool JPEGLooksComplete(const std::string& file)
{
  FILE* f = std::fopen(file.c_str(), "rb");
  if (!f)
  {
    return false;
  }
  unsigned char magic[2] = { 0, 0 };
  if (std::fread(magic, 1, 2, f) != 2 || magic[0] != 0xFF || magic[1] != 0xD8)
  {
    std::fclose(f);
    return true;
  }
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  const long tail = std::min<long>(size, 4096);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(tail));
  std::fseek(f, size - tail, SEEK_SET);
  const std::size_t got = std::fread(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  for (std::size_t i = 0; i + 1 < got; ++i)
  {
    if (bytes[i] == 0xFF && bytes[i + 1] == 0xD9)
    {
      return true;
    }
  }
  return false;
}

/// Reads an image or throws with the file name and what was expected.
vtkSmartPointer<vtkImageData> ReadTexture(const std::string& dir, const std::string& name,
                                          const std::string& what)
{
  const std::string file = dir + "/" + name;
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    throw std::runtime_error("missing texture " + file + " (" + what + ")");
  }
  vtkSmartPointer<vtkImageReader2> reader = vtkSmartPointer<vtkImageReader2>::Take(
    vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    throw std::runtime_error("cannot read texture " + file + ": not a PNG or JPEG image (" + what +
                             ")");
  }
  if (!JPEGLooksComplete(file))
  {
    throw std::runtime_error("cannot read texture " + file + " (" + what +
                             "): truncated JPEG, no end-of-image marker");
  }
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (!errors->Message.empty() || dims[0] < 2 || dims[1] < 2 ||
      !image->GetPointData()->GetScalars())
  {
    throw std::runtime_error(
      "cannot read texture " + file + " (" + what +
      "): " + (errors->Message.empty() ? std::string("no image data") : errors->Message));
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(image);
  return copy;
}

/// An RGB image with a grey image as its alpha (scaled to its size).
vtkSmartPointer<vtkImageData> WithAlpha(vtkImageData* rgb, vtkImageData* grey)
{
  vtkNew<vtkImageResize> fit;
  fit->SetInputData(grey);
  fit->SetOutputDimensions(rgb->GetDimensions());
  vtkNew<vtkImageExtractComponents> first; // the mask's first channel
  first->SetInputConnection(fit->GetOutputPort());
  first->SetComponents(0);
  vtkNew<vtkImageExtractComponents> colour; // RGB of the colour image
  colour->SetInputData(rgb);
  colour->SetComponents(0, 1, 2);
  vtkNew<vtkImageAppendComponents> rgba;
  rgba->AddInputConnection(colour->GetOutputPort());
  rgba->AddInputConnection(first->GetOutputPort());
  rgba->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(rgba->GetOutput());
  return image;
}

vtkSmartPointer<vtkTexture> MakeTexture(vtkImageData* image)
{
  auto t = vtkSmartPointer<vtkTexture>::New();
  t->SetInputData(image);
  return t;
}
} // namespace planetviewer
