#pragma once
// ParaView output: VTK XML PolyData frames (.vtp, binary appended data) and the .pvd collection.
#include <string>
#include <utility>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::io {

/// One frame: points at the particle centres, one vertex each; point data id, radius, velocity,
/// contact count (touching contacts, walls included).
std::string vtp_frame(const Model& m, const State& st);

/// The collection of frames (time, relative file name).
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& frames);

}  // namespace fracdem::io
