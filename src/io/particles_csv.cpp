#include "io/particles_csv.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>

#include "core/nearest.hpp"
#include "fmt/format.h"
#include "io/diagnostic.hpp"

namespace fracdem::io {
namespace {

std::vector<std::string> split(const std::string& line, std::vector<int>& columns) {
  std::vector<std::string> out;
  columns.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // trim
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    columns.push_back(static_cast<int>(start + (b == std::string::npos ? 0 : b)) + 1);
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

std::vector<ParticleSpec> read_particles_csv(const std::string& path, int dim) {
  std::ifstream in(path);
  if (!in) throw input_error({path, 0, 0}, "cannot read the particles file (does it exist?)");
  std::vector<std::string> wanted{"radius", "mass"};
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < dim; ++k) wanted.push_back(axes[k]);
  for (int k = 0; k < dim; ++k) wanted.push_back(std::string("v") + axes[k]);
  std::vector<std::string> allowed = wanted;
  allowed.push_back("material");

  std::vector<Diagnostic> errors;
  std::string line;
  std::vector<int> cols;
  if (!std::getline(in, line)) throw input_error({path, 1, 1}, "the particles file is empty (it needs a header line)");
  const auto header = split(line, cols);
  std::map<std::string, std::size_t> index;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (std::find(allowed.begin(), allowed.end(), header[c]) == allowed.end()) {
      const std::string near = core::nearest(header[c], allowed);
      errors.push_back({{path, 1, cols[c]},
                        near.empty()
                            ? fmt::format("unknown column '{}' (columns: {})", header[c], fmt::join(allowed, ", "))
                            : fmt::format("unknown column '{}' (did you mean '{}'?)", header[c], near)});
    }
    index[header[c]] = c;
  }
  for (const auto& w : wanted)
    if (!index.count(w))
      errors.push_back(
          {{path, 1, 1}, fmt::format("no column '{}' (a {}-D file needs {})", w, dim, fmt::join(wanted, ", "))});
  if (!errors.empty()) throw InputError{errors};

  std::vector<ParticleSpec> out;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line, cols);
    if (cells.size() != header.size()) {
      errors.push_back({{path, row, 1}, fmt::format("{} cells, the header has {}", cells.size(), header.size())});
      continue;
    }
    const auto number = [&](const std::string& name) {
      const std::size_t c = index[name];
      double v = 0.0;
      const auto* first = cells[c].data();
      const auto res = std::from_chars(first, first + cells[c].size(), v);
      if (res.ec != std::errc() || res.ptr != first + cells[c].size())
        errors.push_back({{path, row, cols[c]}, fmt::format("{} must be a number, got '{}'", name, cells[c])});
      return v;
    };
    ParticleSpec p;
    p.radius = number("radius");
    p.mass = number("mass");
    for (int k = 0; k < dim; ++k) {
      p.position[k] = number(axes[k]);
      p.velocity[k] = number(std::string("v") + axes[k]);
    }
    if (index.count("material")) p.material = cells[index["material"]];
    out.push_back(p);
  }
  if (!errors.empty()) throw InputError{errors};
  return out;
}

}  // namespace fracdem::io
