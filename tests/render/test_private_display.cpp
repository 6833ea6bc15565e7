// The private X display: rendering with DISPLAY unset starts an Xvfb for the call
// and stops it; no Xvfb process of ours outlives its owner.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "reconsim/render/PrivateDisplay.h"
#include "render/RenderTestSupport.h"

namespace reconsim::test {
namespace {

namespace fs = std::filesystem;

// Our children whose command is Xvfb (from /proc).
std::vector<pid_t> xvfb_children() {
  std::vector<pid_t> found;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string command = line.substr(open + 1, close - open - 1);
    std::istringstream rest(line.substr(close + 2));
    std::string state;
    pid_t parent = 0;
    rest >> state >> parent;
    if (command == "Xvfb" && parent == getpid()) found.push_back(std::stoi(name));
  }
  return found;
}

bool process_exists(pid_t pid) {
  return kill(pid, 0) == 0 || errno != ESRCH;
}

// Unsets DISPLAY for a test and puts it back afterwards.
class WithoutDisplay : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* d = std::getenv("DISPLAY")) saved_ = d;
    unsetenv("DISPLAY");
    dir_ = fresh_test_dir("reconsim_private_display");
  }
  void TearDown() override {
    if (!saved_.empty()) setenv("DISPLAY", saved_.c_str(), 1);
    fs::remove_all(dir_);
  }
  std::string saved_;
  fs::path dir_;
};

TEST_F(WithoutDisplay, StartsXvfbRendersAndStopsIt) {
  const std::vector<pid_t> before = xvfb_children();
  pid_t pid = 0;
  {
    render::PrivateDisplay display;
    ASSERT_TRUE(display.started());
    pid = display.pid();
    EXPECT_GT(pid, 0);
    EXPECT_TRUE(process_exists(pid));
    ASSERT_NE(std::getenv("DISPLAY"), nullptr);
    EXPECT_EQ(std::string(std::getenv("DISPLAY")), display.display());
    EXPECT_EQ(display.display().front(), ':');
    {
      render::PrivateDisplay nested;  // DISPLAY is set now: does nothing
      EXPECT_FALSE(nested.started());
    }
    const std::string png = (dir_ / "a.png").string();
    render::render_image(render_model(), pose(render_model()), test_bone_model_folder(),
                         small_options(), png);
    EXPECT_EQ(read_png(png).width, 320);
  }
  EXPECT_FALSE(process_exists(pid)) << "Xvfb " << pid << " still running (or a zombie)";
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  EXPECT_EQ(xvfb_children(), before);
}

TEST_F(WithoutDisplay, RenderImageStartsItsOwnServerWhenNeeded) {
  const std::vector<pid_t> before = xvfb_children();
  for (int i = 0; i < 2; ++i) {  // twice: a second server after the first one stopped
    const std::string png = (dir_ / ("b" + std::to_string(i) + ".png")).string();
    render::RenderOptions options = small_options();
    options.width = 200;
    options.height = 150;
    render::render_image(render_model(), pose(render_model()), test_bone_model_folder(), options,
                         png);
    const Image image = read_png(png);
    EXPECT_EQ(image.width, 200);
    EXPECT_EQ(image.height, 150);
    EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
    EXPECT_EQ(xvfb_children(), before);
  }
}

TEST_F(WithoutDisplay, TwoServersAtOnceEachKeepTheirDisplay) {
  render::PrivateDisplay first;
  ASSERT_TRUE(first.started());
  const std::string first_display = first.display();
  unsetenv("DISPLAY");
  {
    render::PrivateDisplay second;  // same process, so the same first candidate number
    ASSERT_TRUE(second.started());
    EXPECT_NE(second.display(), first_display);
    try {
      render::render_image(render_model(), pose(render_model()), test_bone_model_folder(),
                           small_options(), (dir_ / "second.png").string());
    } catch (const std::exception& error) {
      const std::string n = second.display().substr(1);
      ADD_FAILURE() << error.what() << "; server " << second.pid() << " alive "
                    << process_exists(second.pid()) << ", lock "
                    << fs::exists("/tmp/.X" + n + "-lock") << ", socket "
                    << fs::exists("/tmp/.X11-unix/X" + n);
    }
  }
  // The first server still takes connections after the second came and went.
  setenv("DISPLAY", first_display.c_str(), 1);
  EXPECT_NO_THROW(render::PrivateDisplay::require_reachable_display());
  render::render_image(render_model(), pose(render_model()), test_bone_model_folder(),
                       small_options(), (dir_ / "first.png").string());
  EXPECT_EQ(read_png((dir_ / "first.png").string()).width, 320);
}

TEST_F(WithoutDisplay, StopsTheServerWhenAnExceptionUnwinds) {
  pid_t pid = 0;
  try {
    render::PrivateDisplay display;
    pid = display.pid();
    throw std::runtime_error("something failed");
  } catch (const std::runtime_error&) {
  }
  ASSERT_GT(pid, 0);
  EXPECT_FALSE(process_exists(pid));
}

TEST_F(WithoutDisplay, MissingXvfbIsAClearError) {
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", dir_.c_str(), 1);  // an empty folder: no Xvfb on it
  try {
    render::PrivateDisplay display;
    setenv("PATH", path.c_str(), 1);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    setenv("PATH", path.c_str(), 1);
    EXPECT_NE(std::string(error.what()).find("Xvfb is not installed"), std::string::npos);
  }
}

// Gone, or a zombie waiting for init to reap it (it no longer runs).
bool stopped(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const std::size_t close = line.rfind(')');
  return close != std::string::npos && line.size() > close + 2 && line[close + 2] == 'Z';
}

TEST_F(WithoutDisplay, AKilledOwnerTakesItsServerAlong) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t owner = fork();
  ASSERT_GE(owner, 0);
  if (owner == 0) {
    // The owner: starts a server, reports its pid, and waits to be killed.
    close(fds[0]);
    try {
      render::PrivateDisplay display;
      const pid_t server = display.pid();
      if (write(fds[1], &server, sizeof server) != sizeof server) _exit(2);
      for (;;) pause();
    } catch (...) {
      _exit(1);
    }
  }
  close(fds[1]);
  pid_t server = 0;
  const ssize_t n = read(fds[0], &server, sizeof server);
  close(fds[0]);
  kill(owner, SIGKILL);  // no destructor runs
  int status = 0;
  waitpid(owner, &status, 0);
  ASSERT_EQ(n, static_cast<ssize_t>(sizeof server));
  ASSERT_GT(server, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!stopped(server) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(stopped(server)) << "Xvfb " << server << " outlived its killed owner";
}

TEST_F(WithoutDisplay, AStaleDisplayIsAClearErrorNotAnAbort) {
  setenv("DISPLAY", ":987", 1);  // no such server
  try {
    render::render_image(render_model(), pose(render_model()), test_bone_model_folder(),
                         small_options(), (dir_ / "x.png").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cannot open the X display ':987'"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  unsetenv("DISPLAY");
}

TEST(PrivateDisplay, DoesNothingWhenDisplayIsSet) {
  ASSERT_TRUE(render::PrivateDisplay::display_available());  // the test program's own
  render::PrivateDisplay display;
  EXPECT_FALSE(display.started());
  EXPECT_EQ(display.pid(), 0);
  EXPECT_EQ(display.display(), std::getenv("DISPLAY"));
}

}  // namespace
}  // namespace reconsim::test
