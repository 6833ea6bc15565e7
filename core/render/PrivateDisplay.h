// A private X server for rendering on a machine with no display.
//
// Debian's VTK renders only through X (vtkXOpenGLRenderWindow aborts without a
// display, even off-screen), so a headless run needs an X server of its own.
// When DISPLAY is unset or empty, a PrivateDisplay starts an Xvfb on a free
// display number from :100 up (`Xvfb :N -screen 0 1920x1200x24 -nolisten tcp
// -noreset`, ready once a client can connect; a number
// another server takes meanwhile is skipped, so parallel runs do not collide),
// points DISPLAY at it for this process, and on destruction stops it (SIGTERM,
// then waits for it, so no zombie or stray server is left), also when an
// exception unwinds. When DISPLAY is set it does nothing.
//
// A server whose owner dies without unwinding (SIGKILL, a crash) is stopped by the
// kernel (PR_SET_PDEATHSIG), which fires when the thread that made the
// PrivateDisplay ends: make it on a thread that outlives its use, such as main's.
#pragma once

#include <sys/types.h>

#include <string>

namespace reconsim::render {

class PrivateDisplay {
 public:
  // Throws std::runtime_error when Xvfb is missing or does not start.
  PrivateDisplay();
  ~PrivateDisplay();
  PrivateDisplay(const PrivateDisplay&) = delete;
  PrivateDisplay& operator=(const PrivateDisplay&) = delete;

  bool started() const { return pid_ > 0; }  // false when DISPLAY was already set
  pid_t pid() const { return pid_; }         // of the Xvfb process; 0 when not started
  const std::string& display() const { return display_; }  // ":N", or the inherited DISPLAY

  // Whether DISPLAY names a display (set and not empty).
  static bool display_available();

  // Throws std::runtime_error unless the X display DISPLAY names accepts a
  // connection. VTK aborts the whole process on a display it cannot open (a stale
  // DISPLAY after ssh, a stopped server), so renderers check first.
  static void require_reachable_display();

 private:
  void stop() noexcept;

  pid_t pid_ = 0;
  std::string display_;
};

}  // namespace reconsim::render
