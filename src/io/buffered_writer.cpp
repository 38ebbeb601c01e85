#include "io/buffered_writer.hpp"

#include "core/hash.hpp"

namespace fracdem::io {

BufferedWriter::BufferedWriter(std::FILE* file, std::size_t capacity)
    : file_(file), capacity_(capacity > 0 ? capacity : 1), hash_(core::fnv1a(nullptr, 0)) {
  buffer_.reserve(capacity_);
}

void BufferedWriter::raw(const char* data, std::size_t n) {
  hash_ = core::fnv1a(data, n, hash_);
  size_ += n;
  // what is held goes first whenever the piece would not fit beside it: the file sees the bytes
  // in the order given
  if (buffer_.size() + n > capacity_) flush();
  if (n >= capacity_) {
    write(data, n);  // the buffer is empty now: a large piece need not be copied through it
    return;
  }
  buffer_.append(data, n);
}

bool BufferedWriter::flush() {
  write(buffer_.data(), buffer_.size());
  buffer_.clear();
  return ok_;
}

void BufferedWriter::write(const char* data, std::size_t n) {
  if (n > 0) ok_ = ok_ && std::fwrite(data, 1, n, file_) == n;
}

}  // namespace fracdem::io
