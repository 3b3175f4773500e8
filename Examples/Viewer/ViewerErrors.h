// PlanetViewer's collector of VTK errors: a reader's or the ephemeris' complaint,
// turned into the message the viewer exits with.
#ifndef ViewerErrors_h
#define ViewerErrors_h

#include "vtkCommand.h"

#include <string>

namespace planetviewer
{
/// Collects VTK errors (a reader's complaint about a truncated file).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    Message += data ? static_cast<const char*>(data) : "error";
  }
  std::string Message;
};
} // namespace planetviewer

#endif
