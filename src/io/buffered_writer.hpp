#pragma once
// Bytes to a file through a buffer, in exactly the order given, with their FNV-1a checksum and
// count on the way: the checkpoint's body, streamed from the State so that a large run is never
// held twice in memory.
#include <cstdint>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

namespace fracdem::io {

class BufferedWriter {
 public:
  /// What a checkpoint is written through: 64 KiB, each a single write call. A mebibyte added 1 MB
  /// to a run's peak of memory, which comes when its last checkpoint is written.
  static constexpr std::size_t kCapacity = std::size_t{1} << 16;
  /// `capacity`: bytes held before they go to the file; a piece at least that long goes to the
  /// file at once, after what is held (never before it).
  explicit BufferedWriter(std::FILE* file, std::size_t capacity = kCapacity);

  void raw(const char* data, std::size_t n);
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  /// The length as a u64, then the elements.
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    raw(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  /// Everything held goes to the file; false if any write so far failed.
  bool flush();

  std::uint64_t checksum() const { return hash_; }  // FNV-1a of every byte given
  std::uint64_t size() const { return size_; }      // bytes given
  bool ok() const { return ok_; }

 private:
  void write(const char* data, std::size_t n);
  std::FILE* file_;
  std::size_t capacity_;
  std::string buffer_;
  std::uint64_t hash_, size_ = 0;
  bool ok_ = true;
};

}  // namespace fracdem::io
