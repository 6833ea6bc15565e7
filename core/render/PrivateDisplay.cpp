#include "reconsim/render/PrivateDisplay.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace reconsim::render {

namespace {

// The first executable `name` on PATH; empty when there is none.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path && *path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) folder = ".";
    const std::string candidate = folder + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Waits for a child up to `timeout`; true when it was reaped.
bool wait_for_exit(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno == ECHILD)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

bool PrivateDisplay::display_available() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

namespace {

// Whether an X client can connect to `display` now. Xlib through dlopen: VTK
// already loads it, and this library needs no X headers. -1 when Xlib is missing.
int can_connect(const char* display) {
  using OpenDisplay = void* (*)(const char*);
  using CloseDisplay = int (*)(void*);
  static void* xlib = dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
  if (!xlib) return -1;
  static auto open_display = reinterpret_cast<OpenDisplay>(dlsym(xlib, "XOpenDisplay"));
  static auto close_display = reinterpret_cast<CloseDisplay>(dlsym(xlib, "XCloseDisplay"));
  if (!open_display || !close_display) return -1;
  void* connection = open_display(display);
  if (!connection) return 0;
  close_display(connection);
  return 1;
}

// One attempt at a server on display :number. Returns its pid once it accepts
// connections, or 0 when it exited (its messages are then in *log).
pid_t start_xvfb(const std::string& xvfb, int number, std::string* log) {
  // Xvfb's own messages go to a file, read only when it fails to start: a pipe
  // nobody reads could fill up and stall the server in a long run.
  char log_name[] = "/tmp/reconsim-xvfb-XXXXXX";
  const int log_fd = mkstemp(log_name);
  if (log_fd < 0) throw std::runtime_error("cannot start Xvfb: no temporary file for its log");

  // Everything the child needs is built before fork(): after it, only
  // async-signal-safe calls until exec. No -displayfd: it turns the server's
  // lock file off, and the lock file is what keeps two servers off one number.
  const std::string display = ":" + std::to_string(number);
  // -noreset: an X server resets when its last client leaves, and a client that
  // connects meanwhile (the next window, right after our readiness probe) can be
  // refused; a private server has nothing to reset for.
  std::vector<std::string> args{xvfb,        display, "-screen",  "0",        "1920x1200x24",
                                "-nolisten", "tcp",   "-noreset", "-nocursor"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();

  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    close(log_fd);
    unlink(log_name);
    throw std::runtime_error(std::string("cannot start Xvfb: fork: ") + std::strerror(error));
  }
  if (pid == 0) {
    // A server whose owner was killed (SIGKILL skips destructors) stops too.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    // Its own process group: a Ctrl-C in the terminal reaches the owner, whose
    // destructor then stops the server in order, instead of both at once.
    setpgid(0, 0);
    const int null_fd = open("/dev/null", O_RDWR);
    if (null_fd >= 0) {
      dup2(null_fd, 0);
      dup2(null_fd, 1);
    }
    dup2(log_fd, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(log_fd);

  // Ready when a client can connect; failed when the server exits first.
  bool ready = false, exited = false;
  const std::string socket = "/tmp/.X11-unix/X" + std::to_string(number);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    const int connected = can_connect(display.c_str());
    if (connected == 1 || (connected < 0 && access(socket.c_str(), F_OK) == 0)) {
      ready = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!ready) {
    if (!exited) {
      kill(pid, SIGTERM);
      if (!wait_for_exit(pid, std::chrono::seconds(5))) {
        kill(pid, SIGKILL);
        wait_for_exit(pid, std::chrono::seconds(5));
      }
    }
    *log = read_text(log_name);
    unlink(log_name);
    return 0;
  }
  unlink(log_name);
  return pid;
}

// Held while a server is chosen a number and started; released on destruction.
// Best effort: without the lock file (another user's, unwritable) starts go on.
class StartLock {
 public:
  StartLock() {
    fd_ = open("/tmp/.reconsim-xvfb-start.lock", O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    if (fd_ < 0) return;
    fchmod(fd_, 0666);  // any user's runs share it
    while (flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~StartLock() {
    if (fd_ >= 0) close(fd_);  // releases the lock
  }
  StartLock(const StartLock&) = delete;
  StartLock& operator=(const StartLock&) = delete;

 private:
  int fd_ = -1;
};

// Whether some server holds, or held and left behind, display :number.
bool display_taken(int number) {
  const std::string n = std::to_string(number);
  return access(("/tmp/.X" + n + "-lock").c_str(), F_OK) == 0 ||
         access(("/tmp/.X11-unix/X" + n).c_str(), F_OK) == 0;
}

}  // namespace

void PrivateDisplay::require_reachable_display() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    throw std::runtime_error("cannot render: DISPLAY is not set");
  }
  if (can_connect(display) == 0) {  // -1 (no Xlib): VTK will say what is wrong
    throw std::runtime_error(std::string("cannot render: cannot open the X display '") + display +
                             "' (DISPLAY); unset DISPLAY to render with a private Xvfb");
  }
}

PrivateDisplay::PrivateDisplay() {
  if (display_available()) {
    display_ = std::getenv("DISPLAY");
    return;
  }
  const std::string xvfb = find_on_path("Xvfb");
  if (xvfb.empty()) {
    throw std::runtime_error(
        "cannot render: DISPLAY is not set and Xvfb is not installed (Debian: apt-get install "
        "xvfb), or run under an X server");
  }
  // The display number is chosen here, not by `Xvfb -displayfd`, which turns
  // the server's lock file off: with a number and its lock file, a server just
  // fails when the display is taken, and the next number is tried. Numbers start
  // at 100, away from the displays people use, spread by process id so that
  // parallel runs rarely meet.
  const int first = 100 + static_cast<int>(getpid() % 400);
  // Our own programs also take turns (a lock file held from the choice of a
  // number until its server is up), so the check and the start never race.
  const StartLock turn;
  std::string log;
  for (int attempt = 0, number = first; attempt < 64; ++attempt, ++number) {
    if (number >= 1000) number = 100;
    if (display_taken(number)) continue;
    const pid_t pid = start_xvfb(xvfb, number, &log);
    if (pid > 0) {
      pid_ = pid;
      display_ = ":" + std::to_string(number);
      setenv("DISPLAY", display_.c_str(), 1);
      return;
    }
    // Another server took the number between the check and the start: go on.
    // Anything else will fail the same way on every number.
    if (log.find("already active") == std::string::npos &&
        log.find("server already running") == std::string::npos &&
        log.find("Cannot establish any listening sockets") == std::string::npos) {
      break;
    }
  }
  throw std::runtime_error("cannot start Xvfb (" + xvfb + ")" +
                           (log.empty() ? std::string() : ": " + log));
}

PrivateDisplay::~PrivateDisplay() {
  if (!started()) return;
  stop();
  unsetenv("DISPLAY");  // it was unset or empty before
}

void PrivateDisplay::stop() noexcept {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  if (!wait_for_exit(pid_, std::chrono::seconds(5))) {
    kill(pid_, SIGKILL);
    wait_for_exit(pid_, std::chrono::seconds(5));
  }
  pid_ = 0;
}

}  // namespace reconsim::render
