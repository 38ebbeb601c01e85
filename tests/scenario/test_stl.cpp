// STL files read back: the same triangles from an ASCII file and from a binary one (written here
// with the binary layout of the format: an 80-byte header, a count, 50 bytes a triangle), and
// broken files refused at their line.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/diagnostic.hpp"
#include "scenario/stl.hpp"

namespace fracdem::io {
namespace {

const std::vector<std::array<Vec3, 3>> kTriangles{{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}},
                                                  {Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}},
                                                  {Vec3{0.25, 0.5, -1.5}, Vec3{2, 0.125, 3}, Vec3{-1, 4, 0.5}}};

std::string temp(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

TEST(Stl, AsciiAndBinaryGiveTheSameTriangles) {
  const std::string ascii = temp("fracdem-test.stl"), binary = temp("fracdem-test-binary.stl");
  {
    std::ofstream f(ascii);
    f << "solid test\n";
    for (const auto& t : kTriangles) {
      f << "  facet normal 0 0 1\n    outer loop\n";
      for (const auto& v : t) f << "      vertex " << v.x << " " << v.y << " " << v.z << "\n";
      f << "    endloop\n  endfacet\n";
    }
    f << "endsolid test\n";
  }
  {
    std::ofstream f(binary, std::ios::binary);
    char header[80] = "solid but binary all the same";
    f.write(header, 80);
    const auto n = static_cast<std::uint32_t>(kTriangles.size());
    f.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : kTriangles) {
      float rec[12] = {0, 0, 1};
      for (int v = 0; v < 3; ++v)
        for (int k = 0; k < 3; ++k) rec[3 + 3 * v + k] = static_cast<float>(t[v][k]);
      f.write(reinterpret_cast<const char*>(rec), 48);
      const std::uint16_t attr = 0;
      f.write(reinterpret_cast<const char*>(&attr), 2);
    }
  }
  const StlMesh a = read_stl(ascii), b = read_stl(binary);
  ASSERT_EQ(a.triangles.size(), 3u);
  ASSERT_EQ(b.triangles.size(), 3u);
  EXPECT_FALSE(a.binary);
  EXPECT_TRUE(b.binary);
  for (std::size_t t = 0; t < 3; ++t)
    for (int v = 0; v < 3; ++v) {
      EXPECT_EQ(a.triangles[t][v], kTriangles[t][v]);
      EXPECT_EQ(b.triangles[t][v], kTriangles[t][v]);  // (the values are exact in single precision)
    }
  EXPECT_EQ(a.lines[1], 11);  // the first vertex of the second triangle (lines 9-16)
}

TEST(Stl, BrokenFilesAreRefusedAtTheirLine) {
  const auto message = [](const std::string& text) {
    const std::string p = temp("fracdem-broken.stl");
    std::ofstream(p) << text;
    try {
      read_stl(p);
    } catch (const InputError& e) {
      return std::to_string(e.diagnostics[0].where.line) + ": " + e.diagnostics[0].message;
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 zero\n"),
            "5: vertex coordinate 'zero' is not a finite number");
  EXPECT_EQ(message("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"),
            "6: a facet has 2 vertices, not 3");
  EXPECT_EQ(message("solid x\nendsolid x\n"), "0: the mesh has no triangles");
  EXPECT_EQ(message("hello\n"), "1: 'hello' is not an STL keyword (facet, outer loop, vertex, endloop, endfacet)");
}

}  // namespace
}  // namespace fracdem::io
