#pragma once
// Files that survive a kill at any moment: appends of whole records, and replacements by rename.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace fracdem::io {

/// Write `data` to `path` through a temporary file renamed over it: readers see the old file or
/// the new one, never a part. Throws std::runtime_error naming the file on failure. While the
/// temporary file exists its name is known to remove_temporary_file().
void replace_file(const std::string& path, const std::string& data);
/// The same, the temporary file written by `write` (which returns false on a failed write).
void replace_file_with(const std::string& path, const std::function<bool(std::FILE*)>& write);

/// Remove the temporary file a replace_file in progress is writing, if any: for a signal handler
/// about to end the process at once (it calls only unlink, which is async-signal-safe).
void remove_temporary_file() noexcept;

/// An exclusive lock on an output directory (an advisory flock on DIR/.fracdem.lock, which holds
/// the holder's pid), held while the object lives: a second run into the same directory is
/// refused instead of interleaving its rows with the first's. The kernel drops it when the process
/// ends, however it ends.
class DirectoryLock {
 public:
  /// Throws InputError naming the directory and the pid of the run holding it.
  explicit DirectoryLock(const std::string& directory);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

/// An append-only text file written in whole records: each append goes straight to the file (no
/// buffer), so a killed run leaves only complete lines, and a failed write (a full disk) is cut
/// back to the last whole record before the error is thrown.
class AppendFile {
 public:
  AppendFile() = default;
  /// Open `path`; `keep` bytes of an existing file are kept (a resumed run), the rest dropped.
  void open(const std::string& path, std::uint64_t keep);
  void append(const std::string& record);
  std::uint64_t size() const { return size_; }
  bool is_open() const { return fd_ >= 0; }
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

 private:
  int fd_ = -1;
  std::string path_;
  std::uint64_t size_ = 0;
};

}  // namespace fracdem::io
