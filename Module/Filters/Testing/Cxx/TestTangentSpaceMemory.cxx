// vtkTangentSpaceFilter when memory runs out: in a child process whose
// address space is capped (setrlimit RLIMIT_AS) just above what the input
// already uses, a 1024x512 uv sphere must give one error naming the size that
// could not be allocated, an empty output and a failed request: no abort, no
// partial output. With the cap lifted, the same filter then succeeds.
// (Skipped under AddressSanitizer, which reserves terabytes of address space.)
#include "TangentTestUtilities.h"
#include "vtkTangentSpaceFilter.h"

#include "vtkExecutive.h"
#include "vtkTestErrorObserver.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

using namespace tangent_test;

namespace
{
/// This process's virtual memory size in bytes (VmSize), 0 if unknown.
std::size_t VirtualMemoryBytes()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
  {
    unsigned long kib = 0;
    if (std::sscanf(line.c_str(), "VmSize: %lu kB", &kib) == 1)
    {
      return std::size_t(kib) * 1024;
    }
  }
  return 0;
}

/// The child: returns the number of failed checks.
int ExhaustMemory()
{
  auto big = TexturedSphere(1024, 512);
  vtkNew<vtkTangentSpaceFilter> filter;
  vtkNew<vtkTest::ErrorObserver> errors, executiveErrors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  // Warm up (SMP worker threads and their stacks exist before the cap).
  filter->SetInputData(TexturedSphere(64, 32));
  filter->Update();

  const std::size_t used = VirtualMemoryBytes();
  rlimit limit{};
  getrlimit(RLIMIT_AS, &limit);
  const rlim_t hard = limit.rlim_max;
  limit.rlim_cur = used + (std::size_t(16) << 20);
  Check(used > 0 && setrlimit(RLIMIT_AS, &limit) == 0, "address space capped 16 MiB above use");
  filter->SetInputData(big);
  const int ok = filter->GetExecutive()->Update();
  limit.rlim_cur = hard;
  setrlimit(RLIMIT_AS, &limit);

  const std::string message = errors->GetErrorMessage();
  std::cout << "  " << message.substr(message.find("Out of memory")) << "\n";
  Check(ok == 0, "the request fails");
  Check(message.find("Out of memory: could not allocate ") != std::string::npos &&
          message.find(" bytes for the tangent frames of " +
                       std::to_string(big->GetNumberOfPoints()) + " points") != std::string::npos,
        "one error naming the size that could not be allocated and the mesh");
  Check(filter->GetOutput()->GetNumberOfPoints() == 0 &&
          filter->GetOutput()->GetPointData()->GetNumberOfArrays() == 0,
        "the output is empty, not partial");

  errors->Clear();
  filter->Modified();
  const int again = filter->GetExecutive()->Update();
  Check(again == 1 && errors->GetErrorMessage().empty() &&
          AllFiniteUnit(filter->GetOutput()->GetPointData()->GetTangents()),
        "with the cap lifted the same filter succeeds");
  return Failures();
}
} // namespace

int TestTangentSpaceMemory(int, char*[])
{
#ifdef PLANET_ASAN
  std::cout << "Skipped: AddressSanitizer cannot run under an address-space limit.\n";
  return 125;
#else
  std::cout.flush();
  // A fresh child, forked before any SMP thread exists in this process.
  const pid_t child = fork();
  if (child == 0)
  {
    const int failures = ExhaustMemory();
    std::cout.flush();
    _exit(failures == 0 ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status))
  {
    std::cout << "FAILED: the child died with signal " << WTERMSIG(status) << "\n";
    return EXIT_FAILURE;
  }
  Check(WIFEXITED(status) && WEXITSTATUS(status) == 0, "out of memory: all checks in the child");
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
#endif
}
