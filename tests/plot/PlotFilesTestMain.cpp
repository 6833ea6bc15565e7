// The plot file tests' main: when DISPLAY is unset, one private Xvfb serves the
// whole run (started only when tests run, never for --gtest_list_tests).
#include <gtest/gtest.h>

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

// As in tests/render: Mesa's software driver leaks at exit from an unloaded module.
extern "C" const char* __asan_default_options() {
  return "detect_leaks=0";
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new DisplayEnvironment);
  return RUN_ALL_TESTS();
}
