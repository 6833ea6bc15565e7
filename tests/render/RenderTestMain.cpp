// The rendering tests' main: when DISPLAY is unset, one private Xvfb serves the
// whole run (started only when tests run, never for --gtest_list_tests, which
// gtest_discover_tests calls at build time).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "reconsim/render/PrivateDisplay.h"

namespace {

class DisplayEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { display_ = std::make_unique<reconsim::render::PrivateDisplay>(); }
  void TearDown() override { display_.reset(); }

 private:
  std::unique_ptr<reconsim::render::PrivateDisplay> display_;
};

}  // namespace

// Under AddressSanitizer (RECONSIM_SANITIZE), Mesa's software driver leaves a few
// small allocations at exit from a module it has already unloaded, so LeakSanitizer
// can neither name nor suppress them and would fail every rendering test. Leak
// checking stays on for every other test program; addressing and undefined-behavior
// checks stay on here. (Unused without the sanitizer.)
extern "C" const char* __asan_default_options() {
  return "detect_leaks=0";
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // A user's geometry folders come before the models' own bones and would change
  // every image: the tests that want one name it themselves.
  unsetenv("RECONSIM_GEOMETRY_PATH");
  ::testing::AddGlobalTestEnvironment(new DisplayEnvironment);
  return RUN_ALL_TESTS();
}
