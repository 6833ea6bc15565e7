#include "reconsim/io/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace reconsim {

namespace fs = std::filesystem;

namespace {

std::string system_message(int error_number) { return std::strerror(error_number); }

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path + ": " + reason);
}

// The process's umask, without changing it (umask(2) only reads by setting, which
// would race with other threads creating files): Linux reports it in /proc.
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      try {
        return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
      } catch (const std::exception&) {
        break;
      }
    }
  }
  return 022;
}

// mkstemp creates the file readable by its owner only; the new file gets the mode
// the file it replaces had, or the mode a plain new file would get.
mode_t mode_for(const std::string& path) {
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0) return existing.st_mode & 07777;
  return 0666 & ~current_umask();
}

// A temporary file that removes itself unless committed.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& target) : target_(target) {
    std::error_code error;
    if (target.empty()) throw std::runtime_error("cannot write a file: no file named");
    if (fs::is_directory(target, error)) fail(target, "it is a folder, not a file");
    fs::path folder = fs::path(target).parent_path();
    if (folder.empty()) folder = ".";
    if (!fs::is_directory(folder, error)) {
      fail(target, "the folder '" + folder.string() + "' does not exist");
    }
    // Hidden and named after the target, so a stray one (after a crash) says whose it
    // was; shortened so that a long target name still leaves room (NAME_MAX is 255).
    const std::string name_part = fs::path(target).filename().string().substr(0, 200);
    std::string pattern = (folder / ("." + name_part + ".tmp-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd_ = ::mkstemp(name.data());
    if (fd_ < 0) {
      fail(target, "cannot create a temporary file in '" + folder.string() +
                       "': " + system_message(errno));
    }
    path_ = name.data();
    ::fchmod(fd_, mode_for(target));
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    close_fd();  // an error here is not news: the write failed already
    if (!committed_) ::unlink(path_.c_str());
  }

  const std::string& path() const { return path_; }

  void write(const std::string& text) {
    const char* data = text.data();
    std::size_t left = text.size();
    while (left > 0) {
      const ssize_t written = ::write(fd_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        fail(target_, system_message(errno));
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }

  // Syncs the file (whoever wrote it: a writer given the name opens it again) and
  // renames it over the target; then syncs the folder so the rename lasts too.
  void commit() {
    if (const int error_number = close_fd()) fail(target_, system_message(error_number));
    const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(target_, "the temporary file vanished: " + system_message(errno));
    const int synced = ::fsync(fd);
    const int sync_error = errno;
    ::close(fd);
    if (synced != 0) fail(target_, system_message(sync_error));
    if (::rename(path_.c_str(), target_.c_str()) != 0) fail(target_, system_message(errno));
    committed_ = true;
    fs::path folder = fs::path(target_).parent_path();
    if (folder.empty()) folder = ".";
    const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);  // best effort: the file is in place either way
      ::close(dir);
    }
  }

 private:
  // Returns 0, or the errno of a failed close (a full disk can show up only here).
  int close_fd() noexcept {
    if (fd_ < 0) return 0;
    const int closed = ::close(fd_);
    fd_ = -1;
    return closed == 0 ? 0 : errno;
  }

  std::string target_;
  std::string path_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  TemporaryFile file(path);
  file.write(text);
  file.commit();
}

void write_file_atomically_with(const std::string& path,
                                const std::function<void(const std::string& temporary)>& fill) {
  TemporaryFile file(path);
  fill(file.path());
  file.commit();
}

}  // namespace reconsim
