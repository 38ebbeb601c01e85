// Written by hand (no packaged library writes VTK XML without VTK itself); checked against VTK's
// own reader in tests/cli/test_cli.py (case_vtk: every frame matches trajectory.csv).
#include "output/vtk.hpp"

#include <bit>
#include <cstdint>
#include <cstring>

#include "fmt/format.h"

namespace fracdem::io {
std::string polydata_head(double time) {
  static_assert(std::endian::native == std::endian::little, "the VTK writer assumes a little-endian machine");
  return fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n"
      "    <FieldData>\n"
      "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{:.17g}</DataArray>\n"
      "    </FieldData>\n",
      time);
}

std::string vtp_frame(const Model& /*m*/, const State& st) {
  // points in id order (a frame lists the particles alive now; ids never change)
  const Particles& P = st.particles;
  const std::size_t n = P.size();
  std::vector<std::int32_t> contacts_of(n, 0);
  const Contacts& ct = st.contacts;
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k) || !ct.touching(k)) continue;
    ++contacts_of[ct.i[k]];
    if (ct.j[k] >= 0) ++contacts_of[ct.j[k]];
  }
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> contacts;
  std::vector<double> radius, velocity, points, spin;
  std::vector<std::int64_t> connectivity(n), offsets(n);
  id.reserve(n), contacts.reserve(n), radius.reserve(n), velocity.reserve(3 * n), points.reserve(3 * n);
  for (std::int32_t i : st.index_of_id) {
    if (i < 0) continue;
    id.push_back(P.id[i]);
    contacts.push_back(contacts_of[i]);
    radius.push_back(P.radius[i]);
    for (int k = 0; k < 3; ++k) velocity.push_back(P.v[i][k]), points.push_back(P.x[i][k]);
    if (P.rotating)
      for (int k = 0; k < 3; ++k) spin.push_back(P.w[i][k]);
  }
  for (std::size_t q = 0; q < n; ++q) {
    connectivity[q] = static_cast<std::int64_t>(q);
    offsets[q] = static_cast<std::int64_t>(q + 1);
  }
  std::string data;
  std::vector<std::size_t> offset;
  const auto add = [&](const auto& v) {
    offset.push_back(data.size());
    append_block(data, v);
  };
  add(id), add(radius), add(velocity), add(contacts), add(points), add(connectivity), add(offsets);
  if (P.rotating) add(spin);
  std::string xml =
      polydata_head(st.time) +
      fmt::format(
          "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
          "NumberOfPolys=\"0\">\n"
          "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
          "        <DataArray type=\"Int64\" Name=\"id\" format=\"appended\" offset=\"{}\"/>\n"
          "        <DataArray type=\"Float64\" Name=\"radius\" format=\"appended\" offset=\"{}\"/>\n"
          "        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"appended\" "
          "offset=\"{}\"/>\n"
          "        <DataArray type=\"Int32\" Name=\"contacts\" format=\"appended\" offset=\"{}\"/>\n"
          "{}"
          "      </PointData>\n"
          "      <Points>\n"
          "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{}\"/>\n"
          "      </Points>\n"
          "      <Verts>\n"
          "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n"
          "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n"
          "      </Verts>\n"
          "    </Piece>\n"
          "  </PolyData>\n"
          "  <AppendedData encoding=\"raw\">\n_",
          n, n, offset[0], offset[1], offset[2], offset[3],
          P.rotating
              ? fmt::format("        <DataArray type=\"Float64\" Name=\"angular_velocity\" NumberOfComponents=\"3\" "
                            "format=\"appended\" offset=\"{}\"/>\n",
                            offset[7])
              : std::string(),
          offset[4], offset[5], offset[6]);
  xml += data;
  xml += kPolydataTail;
  return xml;
}

std::string pvd_collection(const std::vector<std::vector<std::pair<double, std::string>>>& parts) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  "
      "<Collection>\n";
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (const auto& [t, file] : parts[p])
      xml += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"{}\" file=\"{}\"/>\n", t, p, file);
  xml += "  </Collection>\n</VTKFile>\n";
  return xml;
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& frames,
                           const std::vector<std::pair<double, std::string>>& second) {
  using Parts = std::vector<std::vector<std::pair<double, std::string>>>;
  return second.empty() ? pvd_collection(Parts{frames}) : pvd_collection(Parts{frames, second});
}

}  // namespace fracdem::io
