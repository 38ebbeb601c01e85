#pragma once
// ParaView output: VTK XML PolyData frames (.vtp, binary appended data) and the .pvd collection.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::io {

/// One frame: points at the particle centres, one vertex each; point data id, radius, velocity,
/// contact count (touching contacts, walls included).
std::string vtp_frame(const Model& m, const State& st);

/// Appended-data pieces of a PolyData file, shared by the frames and the force chains: a block
/// (a UInt64 byte count, then the little-endian data), the head up to the Piece (the time as
/// field data) and the tail after the appended data.
template <class T>
void append_block(std::string& out, const std::vector<T>& data) {
  const std::uint64_t bytes = data.size() * sizeof(T);
  out.append(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
  out.append(reinterpret_cast<const char*>(data.data()), bytes);
}
std::string polydata_head(double time);
inline constexpr const char* kPolydataTail = "\n  </AppendedData>\n</VTKFile>\n";

/// The collection of parts, each a list of (time, relative file name): part 0 the particles'
/// frames, the others beside them (the walls' surfaces at the frames' times).
std::string pvd_collection(const std::vector<std::vector<std::pair<double, std::string>>>& parts);
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& frames,
                           const std::vector<std::pair<double, std::string>>& second = {});

}  // namespace fracdem::io
