// The scenario's walls: a shape (a plane by point and normal, or one of the kinds by its own key)
// and at most one motion (docs/scenario.md, "Walls").
#include <filesystem>

#include "scenario/parser.hpp"
#include "scenario/stl.hpp"

namespace fracdem::io::detail {
namespace {

const Keys kWallKeys{"name", "point",     "normal",   "rectangle", "disc",  "cylinder", "cone",
                     "mesh", "vibration", "velocity", "rotation",  "servo", "material"};
const Keys kShapes{"rectangle", "disc", "cylinder", "cone", "mesh"};

}  // namespace

// a shape's own mapping (rectangle, disc, cylinder, cone) into ws
void Parser::read_wall_shape(const YAML::Node& n, const std::string& path, const std::string& kind, WallSpec& ws) {
  note(path, n);
  const auto need = [&](const char* key, const char* what) {
    if (!n[key]) error(n, fmt::format("{} has no '{}' ({})", path, key, what), path + "." + key);
    return static_cast<bool>(n[key]);
  };
  const auto vec = [&](const char* key, Vec3& out, const char* what) {
    if (need(key, what)) out = vector(n[key], path + "." + key).value_or(Vec3{});
  };
  const auto num = [&](const char* key, double& out, const char* what) {
    if (need(key, what)) out = number(n[key], path + "." + key).value_or(0.0);
  };
  const auto side = [&] {
    if (n["side"])
      ws.side = choice<WallSide>(n["side"], path + ".side", {{"inner", WallSide::Inner}, {"outer", WallSide::Outer}})
                    .value_or(WallSide::Inner);
  };
  if (kind == "rectangle") {
    if (!mapping(n, path, {"center", "normal", "u", "size"})) return;
    ws.kind = WallKind::Rectangle;
    vec("center", ws.point, "the rectangle's centre, m");
    vec("normal", ws.normal, "its normal");
    vec("u", ws.u, "the direction of its first side");
    if (need("size", "its two side lengths [a, b], m")) {
      const YAML::Node sz = n["size"];
      note(path + ".size", sz);
      if (!sz.IsSequence() || sz.size() != 2)
        error(sz, fmt::format("{}.size must be two side lengths [a, b] (m)", path), path + ".size");
      else
        for (int k = 0; k < 2; ++k) ws.size[k] = number(sz[k], fmt::format("{}.size[{}]", path, k)).value_or(0.0);
    }
  } else if (kind == "disc") {
    if (!mapping(n, path, {"center", "normal", "radius", "inner_radius"})) return;
    ws.kind = WallKind::Disc;
    vec("center", ws.point, "the disc's centre, m");
    vec("normal", ws.normal, "its normal");
    num("radius", ws.radius, "m");
    if (n["inner_radius"]) ws.inner_radius = number(n["inner_radius"], path + ".inner_radius").value_or(0.0);
  } else if (kind == "cylinder") {
    if (!mapping(n, path, {"axis_point", "axis", "radius", "side", "length"})) return;
    ws.kind = WallKind::Cylinder;
    vec("axis_point", ws.point, "a point of the axis, where a finite cylinder starts, m");
    if (dim == 3)
      vec("axis", ws.axis, "the axis' direction");
    else if (n["axis"])
      error(n["axis"], fmt::format("{}.axis: in {}-D a cylinder is a circle about the z axis: give no axis", path, dim),
            path + ".axis");
    num("radius", ws.radius, "m");
    side();
    if (n["length"]) ws.length = number(n["length"], path + ".length");
  } else if (kind == "mesh") {
    read_mesh(n, path, ws);
  } else {
    if (!mapping(n, path, {"apex", "axis", "half_angle", "side", "from", "to"})) return;
    ws.kind = WallKind::Cone;
    vec("apex", ws.point, "the apex, m");
    vec("axis", ws.axis, "the axis' direction, from the apex into the cone");
    num("half_angle", ws.half_angle, "rad, between the axis and the surface");
    side();
    if (n["from"]) ws.from = number(n["from"], path + ".from").value_or(0.0);
    num("to", ws.to, "where the cone ends, m from the apex along the axis");
  }
}

// a mesh from its STL file, scaled, turned and moved where the scenario puts it
void Parser::read_mesh(const YAML::Node& n, const std::string& path, WallSpec& ws) {
  if (!mapping(n, path, {"file", "scale", "translate", "rotate", "crease_angle", "closed", "flip"})) return;
  ws.kind = WallKind::Mesh;
  if (dim != 3) return;  // (refused with the dimension's walls)
  const double scale = number(n, "scale", path + ".scale").value_or(1.0);
  if (!(scale > 0.0)) error(n["scale"], fmt::format("{}.scale must be positive, got {}", path, scale), path + ".scale");
  if (n["translate"]) ws.point = vector(n["translate"], path + ".translate").value_or(Vec3{});
  if (n["crease_angle"]) ws.crease_angle = number(n["crease_angle"], path + ".crease_angle").value_or(0.0);
  if (n["closed"]) ws.closed = boolean(n["closed"], path + ".closed").value_or(false);
  const bool flip = n["flip"] ? boolean(n["flip"], path + ".flip").value_or(false) : false;
  // the rotation: about a unit axis by an angle (rad), before the translation
  Vec3 axis{0.0, 0.0, 1.0};
  double angle = 0.0;
  if (const YAML::Node r = n["rotate"]) {
    note(path + ".rotate", r);
    if (mapping(r, path + ".rotate", {"axis", "angle"})) {
      if (r["axis"]) axis = vector(r["axis"], path + ".rotate.axis").value_or(axis);
      angle = number(r, "angle", path + ".rotate.angle").value_or(0.0);
      if (!r["axis"] || !r["angle"])
        error(r, fmt::format("{}.rotate needs axis: [x, y, z] and angle (rad)", path), path + ".rotate");
      if (!(norm(axis) > 0.0)) error(r, fmt::format("{}.rotate.axis must not be zero", path), path + ".rotate.axis");
    }
  }
  const auto name = n["file"] ? text(n["file"], path + ".file") : std::nullopt;
  if (!name) {
    error(n, fmt::format("{} has no 'file' (an STL file, ASCII or binary)", path), path);
    return;
  }
  const std::string stl = (std::filesystem::path(file).parent_path() / *name).string();
  if (!std::filesystem::is_regular_file(stl)) {
    error(n["file"], fmt::format("{}.file: cannot read the mesh file '{}' (looked for {})", path, *name, stl), path);
    return;
  }
  StlMesh mesh;
  try {
    mesh = read_stl(stl);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics) errors.push_back(d);
    flagged.push_back(path);
    return;
  }
  const double an = norm(axis) > 0.0 ? norm(axis) : 1.0;
  const Vec3 k = axis * (1.0 / an);
  const double c = std::cos(angle), sn = std::sin(angle);
  const auto place = [&](const Vec3& v) {  // Rodrigues' rotation of the scaled vertex, then the translation
    const Vec3 x = v * scale;
    return x * c + cross(k, x) * sn + k * (dot(k, x) * (1.0 - c)) + ws.point;
  };
  ws.mesh_file = *name;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    auto tri = mesh.triangles[t];
    if (flip) std::swap(tri[1], tri[2]);
    ws.triangles.push_back({place(tri[0]), place(tri[1]), place(tri[2])});
    ws.triangle_lines.push_back(mesh.lines[t]);
  }
}

// the wall's motion keys into ws
void Parser::read_wall_motion(const YAML::Node& w, const std::string& path, WallSpec& ws) {
  if (const YAML::Node v = w["vibration"]) {
    note(path + ".vibration", v);
    if (mapping(v, path + ".vibration", {"amplitude", "frequency", "phase", "direction"})) {
      VibrationSpec vs;
      vs.amplitude = number(v, "amplitude", path + ".vibration.amplitude").value_or(0.0);
      vs.frequency = number(v, "frequency", path + ".vibration.frequency").value_or(0.0);
      vs.phase = number(v, "phase", path + ".vibration.phase").value_or(0.0);
      if (v["direction"]) vs.direction = vector(v["direction"], path + ".vibration.direction");
      if (!v["amplitude"] || !v["frequency"])
        error(v, fmt::format("{}.vibration needs amplitude (m) and frequency (Hz)", path));
      ws.vibration = vs;
    }
  }
  if (const YAML::Node v = w["velocity"]) {
    const std::string at = path + ".velocity";
    note(at, v);
    VelocitySpec vs;
    if (v.IsSequence()) {
      if (const auto c = vector(v, at)) vs.values.push_back(*c);
    } else if (mapping(v, at, {"times", "values"})) {
      const YAML::Node t = v["times"], x = v["values"];
      if (!t || !x || !t.IsSequence() || !x.IsSequence() || t.size() == 0)
        error(v,
              fmt::format("{} as a table needs times: [t0, t1, ...] (s) and values: [[vx, ...], ...] (m/s), one "
                          "per time",
                          at),
              at);
      else {
        for (std::size_t k = 0; k < t.size(); ++k)
          vs.times.push_back(number(t[k], fmt::format("{}.times[{}]", at, k)).value_or(0.0));
        for (std::size_t k = 0; k < x.size(); ++k)
          vs.values.push_back(vector(x[k], fmt::format("{}.values[{}]", at, k)).value_or(Vec3{}));
      }
    }
    ws.velocity = vs;
  }
  if (const YAML::Node r = w["rotation"]) {
    const std::string at = path + ".rotation";
    note(at, r);
    if (mapping(r, at, {"axis_point", "axis", "rate"})) {
      RotationSpec rs;
      if (r["axis_point"])
        rs.axis_point = vector(r["axis_point"], at + ".axis_point").value_or(Vec3{});
      else
        error(r, fmt::format("{} has no 'axis_point' (a point of the rotation axis, m)", at), at + ".axis_point");
      if (r["axis"]) {
        if (dim == 3)
          rs.axis = vector(r["axis"], at + ".axis");
        else
          error(r["axis"], fmt::format("{}.axis: in {}-D a wall rotates about the z axis: give no axis", at, dim),
                at + ".axis");
      }
      if (r["rate"])
        rs.rate = number(r["rate"], at + ".rate").value_or(0.0);
      else
        error(r, fmt::format("{} has no 'rate' (rad/s)", at), at + ".rate");
      ws.rotation = rs;
    }
  }
  if (const YAML::Node v = w["servo"]) {
    const std::string at = path + ".servo";
    note(at, v);
    if (mapping(v, at, {"stress", "force", "area", "gain", "max_speed"})) {
      ServoSpec sv;
      sv.stress = number(v, "stress", at + ".stress");
      sv.force = number(v, "force", at + ".force");
      sv.area = number(v, "area", at + ".area");
      for (const char* key : {"gain", "max_speed"})
        if (!v[key]) error(v, fmt::format("{} has no '{}'", at, key), at + "." + key);
      sv.gain = number(v, "gain", at + ".gain").value_or(0.0);
      sv.max_speed = number(v, "max_speed", at + ".max_speed").value_or(0.0);
      ws.servo = sv;
    }
  }
}

void Parser::read_walls(const YAML::Node& root) {
  Spec& s = sc.spec;
  const YAML::Node list = root["walls"];
  if (!list) return;
  note("walls", list);
  if (!list.IsSequence()) {
    error(list, "walls must be a list of walls: {name, point, normal}, or a rectangle, disc, cylinder or cone");
    return;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string path = fmt::format("walls[{}]", k);
    const YAML::Node w = list[k];
    note(path, w);
    if (!mapping(w, path, kWallKeys)) continue;
    WallSpec ws;
    if (w["name"]) ws.name = text(w["name"], path + ".name").value_or("");
    if (w["material"]) ws.material = text(w["material"], path + ".material").value_or("");
    std::vector<std::string> shapes;
    for (const auto& key : kShapes)
      if (w[key]) shapes.push_back(key);
    if (shapes.size() > 1) {
      error(w, fmt::format("{} has {} shapes ({}): give one", path, shapes.size(), fmt::join(shapes, ", ")), path);
    } else if (shapes.size() == 1) {
      if (w["point"] || w["normal"])
        error(w[w["point"] ? "point" : "normal"],
              fmt::format("{}: point and normal give a plane; a {} gives its own (remove them)", path, shapes[0]),
              path);
      read_wall_shape(w[shapes[0]], path + "." + shapes[0], shapes[0], ws);
    } else {
      if (w["point"])
        ws.point = vector(w["point"], path + ".point").value_or(Vec3{});
      else
        error(w, fmt::format("{} has no 'point' (a point of the plane), nor a rectangle, disc, cylinder, cone or mesh",
                             path));
      if (w["normal"])
        ws.normal = vector(w["normal"], path + ".normal").value_or(Vec3{});
      else
        error(w, fmt::format("{} has no 'normal' (pointing into the domain)", path));
    }
    read_wall_motion(w, path, ws);
    s.walls.push_back(ws);
  }
}

}  // namespace fracdem::io::detail
