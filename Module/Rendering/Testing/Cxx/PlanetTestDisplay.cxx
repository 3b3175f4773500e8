// The X display of the test programs, set up before main():
// - with no DISPLAY set, the display of the CTest fixture's private Xvfb
//   (Testing/Display/xvfb-fixture.sh writes it into the file named by
//   PLANETSHADING_XVFB_STATE);
// - one connection held for the program's whole life, so that a default X
//   server (which resets when its last client leaves) never resets between one
//   test window closing and the next one opening ("bad X server connection").
#include <X11/Xlib.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
class TestDisplay
{
public:
  TestDisplay()
  {
    const char* display = std::getenv("DISPLAY");
    const char* state = std::getenv("PLANETSHADING_XVFB_STATE");
    if ((!display || !*display) && state)
    {
      std::ifstream in(state);
      std::string fixtureDisplay;
      if (in >> fixtureDisplay)
      {
        setenv("DISPLAY", fixtureDisplay.c_str(), 1);
      }
    }
    this->Connection = XOpenDisplay(nullptr); // null without an X server: tests say so
  }
  ~TestDisplay()
  {
    if (this->Connection)
    {
      XCloseDisplay(this->Connection);
    }
  }
  TestDisplay(const TestDisplay&) = delete;
  TestDisplay& operator=(const TestDisplay&) = delete;

private:
  Display* Connection = nullptr;
};

const TestDisplay kTestDisplay;
} // namespace
