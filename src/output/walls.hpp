#pragma once
// The walls out: walls.csv (each wall's reference point, velocity, and the force and torque the
// particles exert on it, per frame) and their surfaces for ParaView (a .vtp of every wall: a
// polygon mesh in 3-D, lines in 2-D), listed beside the particles' frames in frames.pvd.
#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::io {

inline constexpr const char* kWallsHeader = "t,wall,x,y,z,vx,vy,vz,fx,fy,fz,tx,ty,tz\n";
/// walls.csv rows of one frame, in the scenario's order of walls.
std::string walls_rows(const Model& m, const State& st);

/// Whether the walls' surfaces can be drawn (a 2-D or 3-D model with walls).
bool walls_drawn(const Model& m);
/// The scenario's walls (Wall::group) that move, in its order: each has a surface file per frame.
std::vector<std::int32_t> moving_walls(const Model& m);
/// Whether some wall stands still: their surfaces go in one file for the run.
bool still_walls(const Model& m);
/// The surfaces at the State's time of the scenario's wall `group`, or of every still wall for
/// group -1: cell data `wall` (its index in the scenario's order), point data `velocity` (the
/// surface's own). An infinite plane or cylinder is cut to the domain, or where there is none to
/// the box around the particles and the walls' reference points.
std::string walls_vtp(const Model& m, const State& st, std::int32_t group);

}  // namespace fracdem::io
