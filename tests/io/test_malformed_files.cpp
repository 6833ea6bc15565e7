// The bad-input corpus: every file of tests/fixtures/malformed/ is a small model that is
// valid except for one defect, and reading it must give ONE ParseError naming the file
// and line of the defect, with a message saying what is wrong; never another exception,
// never a crash (this suite also runs under AddressSanitizer and UBSan). EXPECTED.txt in
// that folder lists the cases and how each is loaded.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ParseError.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string malformed_dir() {
  return test::fixture_dir() + "/malformed";
}

struct Case {
  std::string load;  // "x.jnt", "base.jnt+x.msl" or "bone:x.asc"
  std::string file;  // the file the error must name
  int line = 0;
  std::string message;  // a substring of the message
  int manifest_line = 0;
};

struct Manifest {
  std::vector<Case> cases;
  std::set<std::string> mentioned;  // every file name the manifest refers to
};

std::vector<std::string> split_tabs(const std::string& text) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t tab = text.find('\t', begin);
    fields.push_back(
        text.substr(begin, tab == std::string::npos ? std::string::npos : tab - begin));
    if (tab == std::string::npos) return fields;
    begin = tab + 1;
  }
}

// The file names in a LOAD column.
std::vector<std::string> load_files(const std::string& load) {
  std::string rest = load.rfind("bone:", 0) == 0 ? load.substr(5) : load;
  std::vector<std::string> files;
  const std::size_t plus = rest.find('+');
  if (plus != std::string::npos) {
    files.push_back(rest.substr(0, plus));
    rest = rest.substr(plus + 1);
  }
  files.push_back(rest);
  return files;
}

const Manifest& manifest() {
  static const Manifest m = [] {
    Manifest result;
    std::ifstream in(malformed_dir() + "/EXPECTED.txt", std::ios::binary);
    if (!in) {
      ADD_FAILURE() << "cannot read " << malformed_dir() << "/EXPECTED.txt";
      return result;
    }
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      const std::vector<std::string> fields = split_tabs(line);
      if (fields[0] == "uses") {
        EXPECT_EQ(fields.size(), 3u) << "EXPECTED.txt:" << number << ": " << line;
        if (fields.size() >= 2) result.mentioned.insert(fields[1]);
        continue;
      }
      if (fields.size() != 4) {
        ADD_FAILURE() << "EXPECTED.txt:" << number
                      << ": expected 4 tab-separated columns: " << line;
        continue;
      }
      Case c;
      c.load = fields[0];
      c.file = fields[1];
      c.message = fields[3];
      c.manifest_line = number;
      try {
        std::size_t used = 0;
        c.line = std::stoi(fields[2], &used);
        EXPECT_EQ(used, fields[2].size()) << "EXPECTED.txt:" << number;
      } catch (const std::exception&) {
        ADD_FAILURE() << "EXPECTED.txt:" << number << ": bad line number '" << fields[2] << "'";
        continue;
      }
      for (const std::string& f : load_files(c.load)) result.mentioned.insert(f);
      result.mentioned.insert(c.file);
      result.cases.push_back(std::move(c));
    }
    return result;
  }();
  return m;
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// Reads a case as the manifest says (paths relative to `folder`).
void load_case(const std::string& load, const std::string& folder) {
  if (load.rfind("bone:", 0) == 0) {
    read_bone_file(folder + "/" + load.substr(5));
    return;
  }
  const std::vector<std::string> files = load_files(load);
  if (files.size() == 2) {
    load_model(folder + "/" + files[0], folder + "/" + files[1]);
  } else {
    load_model(folder + "/" + files[0]);
  }
}

struct Outcome {
  bool parse_error = false;
  std::string other;  // what was thrown instead, or "nothing"
  SourceLocation where;
  std::string message;
  std::string what;
};

Outcome outcome_of(const std::function<void()>& action) {
  Outcome outcome;
  try {
    action();
    outcome.other = "nothing was thrown";
  } catch (const ParseError& error) {
    outcome.parse_error = true;
    outcome.where = error.where();
    outcome.message = error.message();
    outcome.what = error.what();
  } catch (const std::exception& error) {
    outcome.other = std::string("a std::exception that is not a ParseError: ") + error.what();
  } catch (...) {
    outcome.other = "something that is not a std::exception";
  }
  return outcome;
}

Outcome run(const std::string& load, const std::string& folder) {
  return outcome_of([&] { load_case(load, folder); });
}

TEST(MalformedFiles, ManifestListsEnoughCases) {
  EXPECT_GE(manifest().cases.size(), 40u);
}

TEST(MalformedFiles, EveryFileOfTheFolderIsInTheManifest) {
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(malformed_dir())) {
    const std::string name = entry.path().filename().string();
    if (name == "EXPECTED.txt") continue;
    on_disk.insert(name);
    EXPECT_TRUE(manifest().mentioned.count(name)) << name << " is not listed in EXPECTED.txt";
  }
  for (const std::string& name : manifest().mentioned) {
    // Files the cases name but that must not exist (a missing include, a missing muscle file)
    // are never in the LOAD or FILE columns.
    EXPECT_TRUE(on_disk.count(name)) << "EXPECTED.txt names " << name << ", which is not there";
  }
}

TEST(MalformedFiles, TheValidBaseModelsLoad) {
  // The cases are one defect away from these; they must load without an error.
  for (const char* jnt : {"base.jnt", "base_1990.jnt"}) {
    try {
      const LoadedModel loaded = load_model(malformed_dir() + "/" + jnt);
      EXPECT_FALSE(loaded.muscle_file.empty()) << jnt;
      EXPECT_GE(loaded.model.muscles.size(), 1u) << jnt;
    } catch (const std::exception& error) {
      ADD_FAILURE() << jnt << ": " << error.what();
    }
  }
}

TEST(MalformedFiles, EachCaseGivesOneParseErrorAtTheRightLine) {
  int run_count = 0;
  for (const Case& c : manifest().cases) {
    SCOPED_TRACE("EXPECTED.txt:" + std::to_string(c.manifest_line) + ": " + c.load);
    const Outcome outcome = run(c.load, malformed_dir());
    ++run_count;
    if (!outcome.parse_error) {
      ADD_FAILURE() << c.load << ": expected a ParseError, got " << outcome.other;
      continue;
    }
    EXPECT_TRUE(ends_with(outcome.where.file, c.file))
        << c.load << ": the error names " << outcome.where.file << ", expected " << c.file << "\n  "
        << outcome.what;
    EXPECT_EQ(outcome.where.line, c.line) << c.load << ": " << outcome.what;
    EXPECT_NE(outcome.message.find(c.message), std::string::npos)
        << c.load << ": the message lacks \"" << c.message << "\"\n  " << outcome.what;
    // One error, formatted as compilers print them.
    EXPECT_NE(outcome.what.find(": error: "), std::string::npos) << outcome.what;
    EXPECT_EQ(outcome.what.find('\n'), std::string::npos) << "a one-line error: " << outcome.what;
  }
  EXPECT_GE(run_count, 40);
}

// ---------------------------------------------------------------------------------------
// Cases made at test time: too large to commit.

class TempDir {
 public:
  TempDir() {
    std::random_device random;
    path_ = fs::temp_directory_path() /
            ("reconsim_malformed_" + std::to_string(random()) + "_" + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

TEST(MalformedFiles, AHundredMegabyteLineIsTooLong) {
  TempDir dir;
  const std::string file = dir.path() + "/long_line.jnt";
  {
    std::ofstream out(file, std::ios::binary);
    out << "/* a model whose third line is 100 MB long */\nname long line\nname ";
    const std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 100; ++i) out << chunk;
    out << "\nbeginsegment ground\nendsegment\n";
    ASSERT_TRUE(out.good());
  }
  const Outcome outcome = run("long_line.jnt", dir.path());
  ASSERT_TRUE(outcome.parse_error) << outcome.other;
  EXPECT_TRUE(ends_with(outcome.where.file, "long_line.jnt")) << outcome.what;
  EXPECT_EQ(outcome.where.line, 3) << outcome.what;
  EXPECT_NE(outcome.message.find("line too long"), std::string::npos) << outcome.what;
  EXPECT_LT(outcome.what.size(), 200u) << "the message must not quote the line";
  fs::remove(file);
  EXPECT_FALSE(fs::exists(file));
}

TEST(MalformedFiles, SixtyFourKilobytesOfRandomBytes) {
  TempDir dir;
  std::mt19937 random(19900820);
  std::string bytes(64 * 1024, '\0');
  for (char& b : bytes) b = static_cast<char>(random() & 0xFF);
  // The line of the first byte no text file holds.
  int expected_line = 1;
  for (const char ch : bytes) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      ++expected_line;
    } else if ((c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') || c == 0x7F) {
      break;
    }
  }
  for (const char* name : {"random.jnt", "random.msl"}) {
    SCOPED_TRACE(name);
    {
      std::ofstream out(dir.path() + "/" + name, std::ios::binary);
      out << bytes;
    }
    const std::string path = dir.path() + "/" + name;
    const Outcome outcome = outcome_of([&] {
      if (ends_with(path, ".msl")) {
        load_model(malformed_dir() + "/base.jnt", path);
      } else {
        load_model(path);
      }
    });
    ASSERT_TRUE(outcome.parse_error) << outcome.other;
    EXPECT_TRUE(ends_with(outcome.where.file, name)) << outcome.what;
    EXPECT_EQ(outcome.where.line, expected_line) << outcome.what;
    EXPECT_NE(outcome.message.find("binary data"), std::string::npos) << outcome.what;
  }
}

// ---------------------------------------------------------------------------------------
// Beyond the corpus: every file one cut or one line away from the valid base models either
// loads or gives a ParseError at a line of the file (no other exception, no crash).

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// The variants of `text`: every byte prefix, every line left out, every line doubled.
std::vector<std::string> variants_of(const std::string& text) {
  std::vector<std::string> variants;
  for (std::size_t n = 0; n < text.size(); ++n) variants.push_back(text.substr(0, n));
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::string> without = lines;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    variants.push_back(joined(without));
    std::vector<std::string> doubled = lines;
    doubled.insert(doubled.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
    variants.push_back(joined(doubled));
  }
  return variants;
}

void check_variants(const std::string& base_name, bool muscle_file) {
  TempDir dir;
  const std::string base = read_text(malformed_dir() + "/" + base_name);
  ASSERT_FALSE(base.empty()) << base_name;
  const std::string path = dir.path() + (muscle_file ? "/variant.msl" : "/variant.jnt");
  // The 1990 muscle file is read with the 1990 joint file.
  const std::string joint_file =
      malformed_dir() + (base_name == "base_1990.msl" ? "/base_1990.jnt" : "/base.jnt");
  int rejected = 0;
  const std::vector<std::string> variants = variants_of(base);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << variants[v];
    }
    const Outcome outcome = outcome_of([&] {
      if (muscle_file) {
        load_model(joint_file, path);
      } else {
        load_model(path);
      }
    });
    if (outcome.other == "nothing was thrown") continue;
    ++rejected;
    ASSERT_TRUE(outcome.parse_error)
        << base_name << " variant " << v << ": " << outcome.other << "\n"
        << variants[v];
    EXPECT_EQ(outcome.where.file, path) << outcome.what << "\n" << variants[v];
    const int line_count = static_cast<int>(lines_of(variants[v]).size());
    EXPECT_GE(outcome.where.line, 0) << outcome.what;
    EXPECT_LE(outcome.where.line, line_count) << outcome.what << "\n" << variants[v];
    EXPECT_FALSE(outcome.message.empty()) << outcome.what;
  }
  EXPECT_GT(rejected, 0) << base_name;
}

TEST(MalformedFiles, VariantsOfTheLaterDialectJointFile) {
  check_variants("base.jnt", false);
}
TEST(MalformedFiles, VariantsOfThe1990JointFile) {
  check_variants("base_1990.jnt", false);
}
TEST(MalformedFiles, VariantsOfTheLaterDialectMuscleFile) {
  check_variants("base.msl", true);
}
TEST(MalformedFiles, VariantsOfThe1990MuscleFile) {
  check_variants("base_1990.msl", true);
}

}  // namespace
}  // namespace reconsim
