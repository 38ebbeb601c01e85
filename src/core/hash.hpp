#pragma once
// FNV-1a, 64 bit: checksums and digests of byte strings (checkpoints, model fingerprints).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace fracdem::core {

inline std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return h;
}

/// Bytes of trivially copyable values, appended (the writer behind checkpoints and digests).
struct ByteWriter {
  std::string out;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if constexpr (std::is_trivially_copyable_v<T>) {
      out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const auto& x : v) put(x);
    }
  }
  void str(const std::string& s) {
    put<std::uint64_t>(s.size());
    out += s;
  }
  std::uint64_t digest() const { return fnv1a(out.data(), out.size()); }
};

}  // namespace fracdem::core
