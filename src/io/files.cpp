#include "io/files.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "fmt/core.h"

namespace fracdem::io {

void replace_file(const std::string& path, const std::string& data) {
  replace_file_with(path, [&](std::FILE* f) { return std::fwrite(data.data(), 1, data.size(), f) == data.size(); });
}

void replace_file_with(const std::string& path, const std::function<bool(std::FILE*)>& write) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", tmp));
  const bool ok = write(f);
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(fmt::format("cannot write {} (disk full?)", tmp));
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot replace {}: {}", path, ec.message()));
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
    file_ = std::fopen(path.c_str(), "ab");
  } else if (keep > 0) {
    throw std::runtime_error(fmt::format("{} is missing; the checkpoint expects {} bytes of it", path, keep));
  } else {
    file_ = std::fopen(path.c_str(), "wb");
  }
  if (!file_) throw std::runtime_error(fmt::format("cannot open {} for writing", path));
  size_ = keep;
}

void AppendFile::append(const std::string& record) {
  if (record.empty()) return;
  if (std::fwrite(record.data(), 1, record.size(), file_) != record.size() || std::fflush(file_) != 0)
    throw std::runtime_error(fmt::format("cannot write {} (disk full?)", path_));
  size_ += record.size();
}

AppendFile::~AppendFile() {
  if (file_) std::fclose(file_);
}

}  // namespace fracdem::io
