// Waits until the X display in $DISPLAY accepts a connection (xvfb-run may return before its
// server is ready under load), and keeps that connection open for the whole process: an X
// server resets when its last client disconnects, and a VTK window opened during that reset
// fails ("bad X server connection"). Its own file: Xlib's macros (None, Bool, Status) clash
// with GoogleTest's names.
#include <X11/Xlib.h>

#include <chrono>
#include <thread>

bool waitForXDisplay(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (true) {
    if (Display* display = XOpenDisplay(nullptr)) {
      static Display* const held = display; // never closed: the server never sees zero clients
      (void)held;
      return true;
    }
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}
