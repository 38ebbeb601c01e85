#pragma once
// Files that survive a kill at any moment: appends of whole records, and replacements by rename.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace fracdem::io {

/// Write `data` to `path` through a temporary file renamed over it: readers see the old file or
/// the new one, never a part. Throws std::runtime_error naming the file on failure.
void replace_file(const std::string& path, const std::string& data);
/// The same, the temporary file written by `write` (which returns false on a failed write).
void replace_file_with(const std::string& path, const std::function<bool(std::FILE*)>& write);

/// An append-only text file written in whole records: each append is one write followed by a
/// flush, so a killed run leaves only complete lines.
class AppendFile {
 public:
  AppendFile() = default;
  /// Open `path`; `keep` bytes of an existing file are kept (a resumed run), the rest dropped.
  void open(const std::string& path, std::uint64_t keep);
  void append(const std::string& record);
  std::uint64_t size() const { return size_; }
  bool is_open() const { return file_ != nullptr; }
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::uint64_t size_ = 0;
};

}  // namespace fracdem::io
