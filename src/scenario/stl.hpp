#pragma once
// Triangle meshes from STL files, ASCII or binary (told apart by the binary header's count
// matching the file's length). The facets' own normals are ignored: a triangle's normal follows
// its vertex order (right-handed), as every STL writer keeps it.
#include <array>
#include <string>
#include <vector>

#include "fracdem/vec.hpp"

namespace fracdem::io {

struct StlMesh {
  std::vector<std::array<Vec3, 3>> triangles;
  std::vector<int> lines;  // per triangle: the line of its first vertex (ASCII), or 0 (binary)
  bool binary = false;
};

/// Throws InputError (FILE:LINE: what is wrong) for a file that is not a readable STL, or holds a
/// coordinate that is not a finite number.
StlMesh read_stl(const std::string& path);

}  // namespace fracdem::io
