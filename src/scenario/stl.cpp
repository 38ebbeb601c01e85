#include "scenario/stl.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "fmt/format.h"
#include "io/diagnostic.hpp"

namespace fracdem::io {
namespace {

StlMesh binary_stl(const std::string& path, const std::string& bytes, std::uint32_t count) {
  StlMesh m;
  m.binary = true;
  m.triangles.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* p = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // (past the facet normal)
    std::array<Vec3, 3> tri;
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) {
        float f;
        std::memcpy(&f, p + 12 * v + 4 * k, 4);
        if (!std::isfinite(f))
          throw input_error({path, 0, 0}, fmt::format("triangle {} (binary STL) has a coordinate that is not a finite "
                                                      "number",
                                                      t));
        tri[v][k] = f;
      }
    m.triangles.push_back(tri);
    m.lines.push_back(0);
  }
  return m;
}

StlMesh ascii_stl(const std::string& path, const std::string& text) {
  StlMesh m;
  std::istringstream in(text);
  std::string line;
  int number = 0, in_facet = 0, first = 0;
  std::array<Vec3, 3> tri;
  bool solid = false;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string w;
    if (!(words >> w)) continue;
    if (w == "solid") {
      solid = true;
    } else if (w == "vertex") {
      if (in_facet >= 3)
        throw input_error({path, number, 0}, "a facet has more than three vertices (STL takes triangles only)");
      if (in_facet == 0) first = number;
      for (int k = 0; k < 3; ++k) {
        std::string c;
        double v = 0.0;
        if (!(words >> c)) throw input_error({path, number, 0}, "a vertex needs three coordinates");
        std::size_t used = 0;
        try {
          v = std::stod(c, &used);
        } catch (...) {
          used = 0;
        }
        if (used != c.size() || !std::isfinite(v))
          throw input_error({path, number, 0}, fmt::format("vertex coordinate '{}' is not a finite number", c));
        tri[in_facet][k] = v;
      }
      ++in_facet;
    } else if (w == "endloop") {
      if (in_facet != 3) throw input_error({path, number, 0}, fmt::format("a facet has {} vertices, not 3", in_facet));
    } else if (w == "endfacet") {
      if (in_facet != 3) throw input_error({path, number, 0}, "a facet ends before its three vertices");
      m.triangles.push_back(tri);
      m.lines.push_back(first);
      in_facet = 0;
    } else if (w != "facet" && w != "outer" && w != "endsolid") {
      throw input_error({path, number, 0}, fmt::format("'{}' is not an STL keyword (facet, outer loop, vertex, "
                                                       "endloop, endfacet)",
                                                       w));
    }
  }
  if (!solid) throw input_error({path, 1, 0}, "not an STL file: neither binary nor ASCII ('solid' ...)");
  return m;
}

}  // namespace

StlMesh read_stl(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw input_error({path, 0, 0}, "cannot read the mesh file");
  std::ostringstream s;
  s << f.rdbuf();
  const std::string bytes = s.str();
  // binary: an 80-byte header, a count, 50 bytes a triangle (an ASCII file may begin with
  // "solid" and still be binary: the length decides)
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (84 + 50 * static_cast<std::uint64_t>(count) == bytes.size()) {
      if (count == 0) throw input_error({path, 0, 0}, "the mesh has no triangles");
      return binary_stl(path, bytes, count);
    }
  }
  StlMesh m = ascii_stl(path, bytes);
  if (m.triangles.empty()) throw input_error({path, 0, 0}, "the mesh has no triangles");
  return m;
}

}  // namespace fracdem::io
