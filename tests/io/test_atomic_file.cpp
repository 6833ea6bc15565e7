// The one atomic writer (io/AtomicFile.h): a unique temporary file beside the
// target, renamed over it; nothing left behind and nothing lost when it fails.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/AtomicFile.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::set<std::string> names_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

TEST(AtomicFile, WritesTheTextAndLeavesOnlyTheTarget) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  write_file_atomically((dir / "a.csv").string(), "x,y\n1,2\n");
  EXPECT_EQ(read_text(dir / "a.csv"), "x,y\n1,2\n");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"a.csv"}));
  // Replacing it, and writing an empty file, work too.
  write_file_atomically((dir / "a.csv").string(), "");
  EXPECT_EQ(read_text(dir / "a.csv"), "");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"a.csv"}));
}

TEST(AtomicFile, NeverTouchesTheUsersPathDotTmp) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  write_text(dir / "model.jnt", "old");
  write_text(dir / "model.jnt.tmp", "the user's own notes");
  write_file_atomically((dir / "model.jnt").string(), "new");
  EXPECT_EQ(read_text(dir / "model.jnt"), "new");
  EXPECT_EQ(read_text(dir / "model.jnt.tmp"), "the user's own notes");
  // Not even a folder of that name is in the way.
  fs::remove(dir / "model.jnt.tmp");
  fs::create_directories(dir / "model.jnt.tmp" / "inside");
  write_file_atomically((dir / "model.jnt").string(), "newer");
  EXPECT_EQ(read_text(dir / "model.jnt"), "newer");
  EXPECT_TRUE(fs::is_directory(dir / "model.jnt.tmp" / "inside"));
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"model.jnt", "model.jnt.tmp"}));
}

TEST(AtomicFile, ATargetThatIsAFolderFailsAndLeavesNoTemporary) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  fs::create_directories(dir / "target");
  write_text(dir / "target" / "keep.txt", "keep");
  try {
    write_file_atomically((dir / "target").string(), "text");
    FAIL() << "writing over a folder succeeded";
  } catch (const std::runtime_error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find((dir / "target").string()), std::string::npos) << what;
    EXPECT_NE(what.find("folder"), std::string::npos) << what;
    EXPECT_EQ(what.find("error:"), std::string::npos) << "the printer adds the label: " << what;
  }
  EXPECT_EQ(read_text(dir / "target" / "keep.txt"), "keep");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"target"}));
}

TEST(AtomicFile, AMissingFolderFailsNamingIt) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  try {
    write_file_atomically((dir / "missing" / "a.txt").string(), "text");
    FAIL() << "writing into a missing folder succeeded";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(names_in(dir).empty());
  EXPECT_THROW(write_file_atomically("", "text"), std::runtime_error);
}

TEST(AtomicFile, AReadOnlyFolderFailsAndKeepsTheOriginal) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  const fs::path folder = dir / "locked";
  fs::create_directories(folder);
  write_text(folder / "a.txt", "original");
  fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(folder.c_str(), W_OK) == 0) {  // root writes anywhere
    fs::permissions(folder, fs::perms::owner_all);
    GTEST_SKIP() << "a read-only folder is writable for this user (root)";
  }
  EXPECT_THROW(write_file_atomically((folder / "a.txt").string(), "new"), std::runtime_error);
  fs::permissions(folder, fs::perms::owner_all);
  EXPECT_EQ(read_text(folder / "a.txt"), "original");
  EXPECT_EQ(names_in(folder), (std::set<std::string>{"a.txt"}));
}

TEST(AtomicFile, AFailingWriterKeepsTheOriginalAndItsOwnError) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  write_text(dir / "plot.png", "original");
  std::string temporary_seen;
  try {
    write_file_atomically_with((dir / "plot.png").string(), [&](const std::string& temporary) {
      temporary_seen = temporary;
      write_text(temporary, "half a pic");
      throw std::invalid_argument("the writer's own reason");
    });
    FAIL() << "a failing writer's error was swallowed";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "the writer's own reason");
  }
  EXPECT_EQ(read_text(dir / "plot.png"), "original");
  EXPECT_FALSE(fs::exists(temporary_seen));
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"plot.png"}));
  // The temporary was in the target's folder (a rename cannot cross file systems).
  EXPECT_EQ(fs::path(temporary_seen).parent_path(), dir);
}

TEST(AtomicFile, AWriterGivenTheNameFillsTheTarget) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  write_file_atomically_with((dir / "movie.ogv").string(), [&](const std::string& temporary) {
    write_text(temporary, "frames");  // opened again by name, as VTK's writers do
  });
  EXPECT_EQ(read_text(dir / "movie.ogv"), "frames");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"movie.ogv"}));
}

TEST(AtomicFile, ALongNameStillFits) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  const std::string name(250, 'n');  // the temporary's suffix would pass NAME_MAX
  write_file_atomically((dir / name).string(), "long");
  EXPECT_EQ(read_text(dir / name), "long");
  EXPECT_EQ(names_in(dir), (std::set<std::string>{name}));
}

TEST(AtomicFile, TheNewFileGetsTheReplacedFilesMode) {
  const fs::path dir = test::fresh_test_dir("atomic_file");
  write_text(dir / "script.lua", "old");
  fs::permissions(dir / "script.lua", fs::perms::owner_read | fs::perms::owner_write |
                                          fs::perms::owner_exec | fs::perms::group_read);
  write_file_atomically((dir / "script.lua").string(), "new");
  EXPECT_EQ(fs::status(dir / "script.lua").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::owner_exec |
                fs::perms::group_read);
  // A new file is readable by others as the umask allows (not mkstemp's 0600).
  const mode_t mask = ::umask(022);
  ::umask(mask);
  write_file_atomically((dir / "fresh.txt").string(), "x");
  struct stat info {};
  ASSERT_EQ(::stat((dir / "fresh.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0666 & ~mask);
}

}  // namespace
}  // namespace reconsim
