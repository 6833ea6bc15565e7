// The dependency rule of docs/architecture.md, held by reading every source file's
// includes: a break names its file:line and the rule. The same check run on
// tests/fixtures/dependency_rule/, a tree of deliberately bad includes, must find
// each of them, so the check itself cannot silently pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "common/TestPaths.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

struct Include {
  std::string file;  // relative to the root, with '/'
  int line = 0;
  std::string target;  // what is included
  bool quoted = false;  // "..." (ours) rather than <...>
};

std::vector<Include> includes_below(const fs::path& root, const std::string& folder) {
  std::vector<Include> found;
  if (!fs::is_directory(root / folder)) return found;
  static const std::regex include_line(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file() ||
        (extension != ".h" && extension != ".cpp" && extension != ".hpp")) {
      continue;
    }
    std::ifstream in(entry.path());
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
      std::smatch match;
      if (!std::regex_search(text, match, include_line)) continue;
      found.push_back({fs::relative(entry.path(), root).generic_string(), number, match[2],
                       match[1] == "\""});
    }
  }
  return found;
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

// Our own folders an include can name, and the layers above core. Core headers are
// named as installed: "reconsim/<part>/Name.h".
const std::vector<std::string> kCoreFolders = {
    "reconsim/model/",  "reconsim/io/",     "reconsim/surgery/", "reconsim/plot/",
    "reconsim/script/", "reconsim/render/", "reconsim/geometry/"};
const std::vector<std::string> kAboveCore = {"app/", "cli/", "gui/", "common/", "sdk/",
                                             "reconsim/sdk/", "plugins/"};

bool names_core(const std::string& target) {
  return std::any_of(kCoreFolders.begin(), kCoreFolders.end(),
                     [&](const std::string& f) { return starts_with(target, f); });
}
bool is_qt(const Include& i) { return !i.quoted && (i.target[0] == 'Q' || starts_with(i.target, "qt")); }
bool is_vtk(const Include& i) {
  return starts_with(i.target, "vtk") || starts_with(i.target, "QVTK");
}
// The C++ and C standard headers (<vector>, <cmath>), and POSIX's <unistd.h> style.
bool is_standard(const Include& i) {
  return !i.quoted && i.target.find('/') == std::string::npos &&
         i.target.find('.') == std::string::npos;
}

std::vector<std::string> violations(const fs::path& root) {
  std::vector<std::string> found;
  const auto report = [&](const Include& i, const std::string& rule) {
    found.push_back(i.file + ":" + std::to_string(i.line) + ": includes " +
                    (i.quoted ? "\"" + i.target + "\"" : "<" + i.target + ">") + ": " + rule);
  };
  for (const Include& i : includes_below(root, "core")) {
    const bool in_model = starts_with(i.file, "core/model/");
    if (in_model && !(i.quoted ? starts_with(i.target, "reconsim/model/")
                               : starts_with(i.target, "Eigen/") || is_standard(i))) {
      report(i, "core/model includes only core/model, Eigen and the standard library");
      continue;
    }
    if (is_qt(i)) report(i, "core includes no Qt");
    if (is_vtk(i) && !starts_with(i.file, "core/render/") &&
        !starts_with(i.file, "core/geometry/")) {
      report(i, "only core/render and core/geometry include VTK");
    }
    if (i.quoted && std::any_of(kAboveCore.begin(), kAboveCore.end(), [&](const std::string& f) {
          return starts_with(i.target, f);
        })) {
      report(i, "core includes nothing from app/ or plugins/");
    }
  }
  for (const Include& i : includes_below(root, "plugins")) {
    if (!i.quoted) continue;  // Qt, VTK and the standard library are theirs to use
    const bool own = i.target.find('/') == std::string::npos;  // beside the file
    if (!own && !starts_with(i.target, "reconsim/sdk/") && !names_core(i.target)) {
      report(i, "plugins include only the installed SDK headers, core and their own files");
    }
  }
  // What both programs use lives in app/common, which includes neither of them.
  for (const auto& [from, others] :
       {std::pair<std::string, std::vector<std::string>>{"app/cli", {"gui/"}},
        {"app/gui", {"cli/"}},
        {"app/common", {"cli/", "gui/"}}}) {
    for (const Include& i : includes_below(root, from)) {
      if (!i.quoted) continue;
      for (const std::string& other : others) {
        if (!starts_with(i.target, other)) continue;
        report(i, from == "app/common"
                      ? "app/common includes neither app/cli nor app/gui"
                      : "app/cli and app/gui do not include each other");
      }
    }
  }
  return found;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

TEST(DependencyRule, TheSourcesKeepIt) {
  const fs::path root = test::source_dir();
  ASSERT_GT(includes_below(root, "core").size(), 500u) << "the sources were not found";
  const std::vector<std::string> found = violations(root);
  EXPECT_TRUE(found.empty()) << joined(found);
}

TEST(DependencyRule, FindsEachDeliberatelyBadIncludeWithItsLine) {
  const fs::path fixture = fs::path(test::fixture_dir()) / "dependency_rule";
  const std::string found = joined(violations(fixture));
  for (const char* expected :
       {"core/model/Bad.h:4: includes \"reconsim/io/BoneFile.h\": core/model includes only",
        "core/model/Bad.h:5: includes <vtkNew.h>: core/model includes only",
        "core/io/Bad.cpp:1: includes <QString>: core includes no Qt",
        "core/io/Bad.cpp:3: includes \"cli/Commands.h\": core includes nothing from app/",
        "plugins/tool/Bad.cpp:3: includes \"gui/logic/DocumentSession.h\": plugins include only",
        "plugins/tool/Bad.cpp:4: includes \"../other_tool/Widget.h\": plugins include only",
        "app/cli/Bad.cpp:2: includes \"gui/widgets/MainWindow.h\": app/cli and app/gui",
        "app/common/Bad.cpp:2: includes \"cli/Commands.h\": app/common includes neither"}) {
    EXPECT_NE(found.find(expected), std::string::npos) << expected << "\nfound:\n" << found;
  }
  // And nothing else: the good includes beside them pass.
  EXPECT_EQ(std::count(found.begin(), found.end(), '\n'), 8) << found;
}

}  // namespace
}  // namespace reconsim
