#include "io/files.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "fmt/core.h"
#include "io/diagnostic.hpp"

namespace fracdem::io {

void replace_file(const std::string& path, const std::string& data) {
  replace_file_with(path, [&](std::FILE* f) { return std::fwrite(data.data(), 1, data.size(), f) == data.size(); });
}

namespace {
// The temporary file being written, for remove_temporary_file(): the one thing a signal handler
// must reach, so process-wide by necessity. The name is copied into one of two static buffers
// (alternately: a handler still reading the last name finds it whole) and published before the
// file is created; cleared after it is renamed or removed (an unlink of a name that is gone does
// nothing). A name too long for the buffers is not published.
char g_names[2][4096];
std::atomic<const char*> g_temporary{nullptr};
std::atomic<int> g_next{0};

struct TemporaryName {
  explicit TemporaryName(const std::string& name) {
    if (name.size() >= sizeof g_names[0]) return;
    char* slot = g_names[g_next.fetch_xor(1) & 1];
    std::memcpy(slot, name.c_str(), name.size() + 1);
    g_temporary.store(slot);
  }
  ~TemporaryName() { g_temporary.store(nullptr); }
  TemporaryName(const TemporaryName&) = delete;
  TemporaryName& operator=(const TemporaryName&) = delete;
};
}  // namespace

void remove_temporary_file() noexcept {
  if (const char* name = g_temporary.load()) ::unlink(name);
}

void replace_file_with(const std::string& path, const std::function<bool(std::FILE*)>& write) {
  const std::string tmp = path + ".tmp";
  const TemporaryName named(tmp);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}: {}", tmp, std::strerror(errno)));
  errno = 0;
  bool ok = write(f) && std::fflush(f) == 0;
  const int why = errno;
  ok = std::fclose(f) == 0 && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::remove(tmp.c_str());  // no temporary left behind; the old file, if any, is untouched
    throw std::runtime_error(ok ? fmt::format("cannot replace {}: {}", path, ec.message())
                                : fmt::format("cannot write {}: {}", path, why ? std::strerror(why) : "write failed"));
  }
}

DirectoryLock::DirectoryLock(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / ".fracdem.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw input_error({directory, 0, 0}, fmt::format("cannot write into the output directory: {} (choose another "
                                                     "with -o or output.directory)",
                                                     std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string who = n > 0 ? fmt::format(" (pid {})", std::string(pid, static_cast<std::size_t>(n))) : "";
    throw input_error({directory, 0, 0}, fmt::format("another fracdem run{} is writing into this output directory; "
                                                     "wait for it to end, or choose another with -o",
                                                     who));
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // the pid is only for the message another run prints
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void AppendFile::open(const std::string& path, std::uint64_t keep) {
  path_ = path;
  std::error_code ec;
  if (keep > 0 && std::filesystem::exists(path, ec)) {
    const auto have = std::filesystem::file_size(path, ec);
    if (ec || have < keep)
      throw std::runtime_error(
          fmt::format("{} is shorter ({} bytes) than the checkpoint recorded ({} bytes)", path, ec ? 0 : have, keep));
    std::filesystem::resize_file(path, keep, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot truncate {}: {}", path, ec.message()));
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  } else if (keep > 0) {
    throw std::runtime_error(fmt::format("{} is missing; the checkpoint expects {} bytes of it", path, keep));
  } else {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {} for writing: {}", path, std::strerror(errno)));
  size_ = keep;
}

void AppendFile::append(const std::string& record) {
  std::size_t done = 0;
  while (done < record.size()) {
    const ssize_t n = ::write(fd_, record.data() + done, record.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int why = n < 0 ? errno : ENOSPC;
      // a part of the record may have reached the file: cut it back to the last whole one
      if (::ftruncate(fd_, static_cast<off_t>(size_)) != 0) {
        // nothing more to do: the error below names the file
      }
      throw std::runtime_error(fmt::format("cannot write {}: {}", path_, std::strerror(why)));
    }
    done += static_cast<std::size_t>(n);
  }
  size_ += record.size();
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace fracdem::io
