#pragma once
// Contact begin and end events: a plain log the output sinks drain (Box2D's habit). Particles are
// named by their stable ids, so the log means the same whatever the particles' order in memory.
#include <cstdint>

namespace fracdem {

struct ContactEvent {
  enum class Type : std::uint8_t { Begin, End };
  Type type;
  std::int64_t i;      // particle id
  std::int64_t j;      // particle id (>= 0) or wall (-1 - wall index)
  double time;         // located begin t* or end, s
  double max_overlap;  // largest overlap of the contact (End only), m
  double begin;        // the contact's begin t* (End; for a Begin, its own time), s
};

/// j as a wall index, or -1 when j is a particle.
constexpr std::int32_t wall_of(std::int64_t j) { return j < 0 ? static_cast<std::int32_t>(-1 - j) : -1; }
constexpr std::int32_t wall_partner(std::int32_t w) { return -1 - w; }

}  // namespace fracdem
