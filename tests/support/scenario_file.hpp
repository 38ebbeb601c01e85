#pragma once
// A scenario file's Spec, for tests that run the stored scenarios through the engine directly.
#include <fstream>
#include <sstream>
#include <string>

#include "fracdem/model.hpp"
#include "scenario/scenario.hpp"

namespace fracdem::testing {

inline Spec spec_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return io::parse_scenario(text.str(), path).spec;
}

}  // namespace fracdem::testing
