// A law as the user wrote it, checked and resolved into an Interaction (model/checker.hpp). The
// rule for keys, the same for every law: a law takes its own parameters (its kKeys), and every
// law takes `law`, `no_tension` and the friction keys; a key a law does not take is refused, as is
// a key the run could not use (friction in 1-D, the soft laws' parameters under the event-driven
// integrator), so that nothing written is silently ignored.
#include "laws/list.hpp"
#include "model/checker.hpp"

namespace fracdem::model {
namespace {

struct Key {
  const char* name;
  unsigned param;  // laws::key, or 0 for the keys every law takes
  bool given;
  bool nonzero;  // given with a value other than 0 (for the keys where 0 means "off")
};

std::vector<Key> keys_of(const LawSpec& ls) {
  namespace key = laws::key;
  const auto num = [](const std::optional<double>& v) { return v.has_value(); };
  const auto on = [](const std::optional<double>& v) { return v && *v != 0.0; };
  return {{"alpha", key::kAlpha, num(ls.alpha), on(ls.alpha)},
          {"stiffness", key::kStiffness, num(ls.stiffness), on(ls.stiffness)},
          {"damping", key::kDamping, num(ls.damping), on(ls.damping)},
          {"unloading_stiffness", key::kUnloadingStiffness, num(ls.unloading_stiffness), on(ls.unloading_stiffness)},
          {"contact_time", key::kContactTime, num(ls.contact_time), on(ls.contact_time)},
          {"restitution", key::kRestitution, num(ls.restitution), on(ls.restitution)},
          {"history", key::kHistory, ls.history.has_value(), ls.history.has_value()},
          {"history_tolerance", key::kHistoryTolerance, num(ls.history_tolerance), on(ls.history_tolerance)},
          {"overlap", key::kOverlap, ls.overlap.has_value(), ls.overlap.has_value()},
          {"no_tension", 0, ls.no_tension.has_value(), ls.no_tension.value_or(false)},
          {"friction", 0, num(ls.friction), on(ls.friction)},
          {"tangential_stiffness", 0, num(ls.tangential_stiffness), num(ls.tangential_stiffness)},
          {"tangential_damping", 0, num(ls.tangential_damping), num(ls.tangential_damping)},
          {"rolling_friction", 0, num(ls.rolling_friction), on(ls.rolling_friction)}};
}

std::string own_parameters(laws::Kind kind) {
  std::vector<std::string> names;
  for (const Key& k : keys_of({}))
    if (k.param & laws::keys(kind)) names.emplace_back(k.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

// the keys written at `where` that the law or the run cannot use
void check_keys(Checker& ck, const Spec& spec, const std::string& where, const LawSpec& own, laws::Kind kind) {
  const bool hard = spec.integrator == IntegratorKind::EventDriven;
  for (const Key& k : keys_of(own)) {
    if (!k.given) continue;
    const std::string at = where + "." + k.name;
    const std::string name = k.name;
    const bool friction_key = k.param == 0 && name != "no_tension";
    if (k.param != 0 && !(k.param & laws::keys(kind))) {
      ck.bad(at, fmt::format("{} is not a parameter of the {} law (it takes {}; every law also takes no_tension "
                             "and the friction keys)",
                             name, laws::name(kind), own_parameters(kind)));
    } else if (spec.dimension == 1 && friction_key && k.nonzero) {
      ck.bad(at, fmt::format("in 1-D nothing slides or rolls: {} has nothing to act on (remove it; friction acts "
                             "in 2-D and 3-D)",
                             name));
    } else if (hard && (name == "alpha" || name == "history" || name == "history_tolerance" || name == "overlap" ||
                        name == "no_tension")) {
      // (stiffness, damping and friction are named by check_hard_spheres, with what to give instead)
      ck.bad(at, fmt::format("the event-driven integrator's collisions take restitution and contact_time alone: "
                             "remove {}",
                             name));
    }
  }
}

// the friction keys of a law
void check_friction(Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in) {
  const auto nonneg = [&](const std::optional<double>& v, const char* key, const char* unit) {
    if (v && !(*v >= 0.0 && std::isfinite(*v)))
      ck.bad(where + "." + key, fmt::format("{} must be zero or positive{}, got {}", key, unit, *v));
    return v && *v >= 0.0 && std::isfinite(*v) ? *v : 0.0;
  };
  in.friction = nonneg(ls.friction, "friction", "");
  in.rolling_friction = nonneg(ls.rolling_friction, "rolling_friction", "");
  in.tangential_damping = nonneg(ls.tangential_damping, "tangential_damping", " (N s/m)");
  if (ls.tangential_stiffness) {
    in.tangential_stiffness = *ls.tangential_stiffness;
    if (!(in.tangential_stiffness > 0.0 && std::isfinite(in.tangential_stiffness)))
      ck.bad(where + ".tangential_stiffness",
             fmt::format("tangential_stiffness must be positive ({}), got {}",
                         laws::traits(in.kind).stiffening ? "N/m^1.5" : "N/m", in.tangential_stiffness));
  }
  if (in.friction == 0.0) {
    // a spring or a dashpot with nothing to limit them would be a glue, not friction
    if (ls.tangential_stiffness && *ls.tangential_stiffness > 0.0)
      ck.warn(where + ".tangential_stiffness", "friction is 0 here: the tangential spring does nothing");
    if (ls.tangential_damping && *ls.tangential_damping > 0.0)
      ck.warn(where + ".tangential_damping", "friction is 0 here: the tangential dashpot does nothing");
  }
}

}  // namespace

Interaction check_law(Checker& ck, const Spec& spec, const std::string& where, const LawSpec& ls, const LawSpec& own) {
  Interaction in;
  if (!ls.kind) {
    ck.bad(where + ".law", "no contact law given (" + laws::names_or() + ")");
    return in;
  }
  in.kind = *ls.kind;
  in.no_tension = ls.no_tension.value_or(false);
  check_keys(ck, spec, where, own, in.kind);
  // the rest is judged on the law's own parameters (a key it does not take is refused above)
  LawSpec mine = ls.only_params_of(in.kind);
  if (spec.dimension == 1)  // (refused above where not 0)
    mine.friction.reset(), mine.rolling_friction.reset(), mine.tangential_stiffness.reset(),
        mine.tangential_damping.reset();
  laws::check(ck, where, mine, in, spec.integrator == IntegratorKind::EventDriven);
  check_friction(ck, where, mine, in);
  return in;
}

}  // namespace fracdem::model
