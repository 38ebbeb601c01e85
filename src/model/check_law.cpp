// A law as the user wrote it, checked and resolved into an Interaction (model/checker.hpp). The
// rule for keys, the same for every law: a law takes its own parameters (laws::params), and every
// law takes `law`, `no_tension` and the friction keys; a key a law does not take is refused, as is
// a key the run could not use (friction in 1-D, the soft laws' parameters under the event-driven
// integrator), so that nothing written is silently ignored.
#include <limits>

#include "model/calibrate.hpp"
#include "model/checker.hpp"

namespace fracdem::model {
namespace {

struct Key {
  const char* name;
  unsigned param;  // laws::Param, or 0 for the keys every law takes
  bool given;
  bool nonzero;  // given with a value other than 0 (for the keys where 0 means "off")
};

std::vector<Key> keys_of(const LawSpec& ls) {
  const auto num = [](const std::optional<double>& v) { return v.has_value(); };
  const auto on = [](const std::optional<double>& v) { return v && *v != 0.0; };
  return {{"alpha", laws::kAlpha, num(ls.alpha), on(ls.alpha)},
          {"stiffness", laws::kStiffness, num(ls.stiffness), on(ls.stiffness)},
          {"damping", laws::kDamping, num(ls.damping), on(ls.damping)},
          {"unloading_stiffness", laws::kUnloadingStiffness, num(ls.unloading_stiffness), on(ls.unloading_stiffness)},
          {"contact_time", laws::kContactTime, num(ls.contact_time), on(ls.contact_time)},
          {"restitution", laws::kRestitution, num(ls.restitution), on(ls.restitution)},
          {"history", laws::kHistory, ls.history.has_value(), ls.history.has_value()},
          {"history_tolerance", laws::kHistoryTolerance, num(ls.history_tolerance), on(ls.history_tolerance)},
          {"no_tension", 0, ls.no_tension.has_value(), ls.no_tension.value_or(false)},
          {"friction", 0, num(ls.friction), on(ls.friction)},
          {"tangential_stiffness", 0, num(ls.tangential_stiffness), num(ls.tangential_stiffness)},
          {"tangential_damping", 0, num(ls.tangential_damping), num(ls.tangential_damping)},
          {"rolling_friction", 0, num(ls.rolling_friction), on(ls.rolling_friction)}};
}

std::string own_parameters(laws::Kind kind) {
  std::vector<std::string> names;
  for (const Key& k : keys_of({}))
    if (k.param & laws::params(kind)) names.emplace_back(k.name);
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
    if (k.param != 0 && !(k.param & laws::params(kind))) {
      ck.bad(at, fmt::format("{} is not a parameter of the {} law (it takes {}; every law also takes no_tension "
                             "and the friction keys)",
                             name, laws::name(kind), own_parameters(kind)));
    } else if (spec.dimension == 1 && friction_key && k.nonzero) {
      ck.bad(at, fmt::format("in 1-D nothing slides or rolls: {} has nothing to act on (remove it; friction acts "
                             "in 2-D and 3-D)",
                             name));
    } else if (hard && (name == "alpha" || name == "history" || name == "history_tolerance" || name == "no_tension")) {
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
                         in.kind == laws::Kind::Hertz ? "N/m^1.5" : "N/m", in.tangential_stiffness));
  }
  if (in.friction == 0.0) {
    // a spring or a dashpot with nothing to limit them would be a glue, not friction
    if (ls.tangential_stiffness && *ls.tangential_stiffness > 0.0)
      ck.warn(where + ".tangential_stiffness", "friction is 0 here: the tangential spring does nothing");
    if (ls.tangential_damping && *ls.tangential_damping > 0.0)
      ck.warn(where + ".tangential_damping", "friction is 0 here: the tangential dashpot does nothing");
  }
}

// the fractional law's own keys: a, or its calibration from (t_c, e); the history's tolerance
void check_fractional(Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in, bool hard) {
  in.alpha = ls.alpha.value_or(std::numeric_limits<double>::quiet_NaN());
  const bool timed = in.by_contact_time && ls.contact_time && ls.restitution && in.contact_time > 0.0 &&
                     std::isfinite(in.contact_time) && in.restitution > 0.0 && in.restitution <= 1.0;
  if (!ls.alpha && timed && hard && in.restitution < kMinCalibratedRestitution) {
    in.alpha = 0.0;  // (hard spheres take the restitution as it is: no calibration, nor its range)
  } else if (!ls.alpha && timed) {
    // the restitution picks a (it depends on a alone), the contact time K
    if (in.restitution < kMinCalibratedRestitution) {
      ck.bad(where + ".restitution", calibration_range_message(in.restitution));
    } else {
      in.calibrated = true;
      in.alpha = calibrate_fractional(in.restitution, in.contact_time, 1.0).alpha;
    }
  } else if (!ls.alpha) {
    ck.bad(where + ".alpha", in.by_contact_time ? "the fractional law needs alpha in [0, 1] (or contact_time and "
                                                  "restitution alone, from which alpha and K are calibrated)"
                                                : "the fractional law needs alpha in [0, 1]");
  } else if (!(in.alpha >= 0.0 && in.alpha <= 1.0)) {
    ck.bad(where + ".alpha", fmt::format("alpha must be in [0, 1], got {}", in.alpha));
  } else if (in.alpha > 0.0 &&
             (in.by_contact_time ? ls.restitution && *ls.restitution == 1.0 : ls.damping && *ls.damping == 0.0)) {
    ck.bad(where,
           "with alpha > 0 the damping must be positive: K = c^alpha k^(1-alpha) would be 0"
           " (a restitution of 1 gives c = 0)");
  }
  const double tol = ls.history_tolerance.value_or(1e-9);
  if (!(tol >= 1e-13 && tol <= 1e-3))
    ck.bad(where + ".history_tolerance", fmt::format("history_tolerance must be in [1e-13, 1e-3], got {}", tol));
}

// (k, c) or (t_c, e), whichever the user gave
void check_parameters(Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in) {
  const bool direct = ls.stiffness || ls.damping || ls.unloading_stiffness;
  const bool by_time = ls.contact_time || ls.restitution;
  if (direct && by_time) {
    ck.bad(where, "give either stiffness and damping, or contact_time and restitution, not both");
    return;
  }
  if (by_time) {
    in.by_contact_time = true;
    if (!ls.contact_time || !ls.restitution) {
      ck.bad(where, "contact_time and restitution go together: give both");
      return;
    }
    in.contact_time = *ls.contact_time;
    in.restitution = *ls.restitution;
    if (!(in.contact_time > 0.0 && std::isfinite(in.contact_time)))
      ck.bad(where + ".contact_time", fmt::format("contact_time must be positive (s), got {}", in.contact_time));
    if (!(in.restitution > 0.0 && in.restitution <= 1.0))
      ck.bad(where + ".restitution", fmt::format("restitution must be in (0, 1], got {}", in.restitution));
    return;
  }
  in.stiffness = ls.stiffness.value_or(0.0);
  in.damping = ls.damping.value_or(0.0);
  in.unloading_stiffness = ls.unloading_stiffness.value_or(0.0);
  if (!ls.stiffness)
    ck.bad(where + ".stiffness", in.kind == laws::Kind::Hertz
                                     ? "no stiffness given (N/m^1.5)"
                                     : "no stiffness given (or give contact_time and restitution instead)");
  else if (!(in.stiffness > 0.0 && std::isfinite(in.stiffness)))
    ck.bad(where + ".stiffness", fmt::format("stiffness must be positive, got {}", in.stiffness));
  if (in.kind == laws::Kind::WaltonBraun) {
    if (!ls.unloading_stiffness)
      ck.bad(where + ".unloading_stiffness", "walton-braun needs unloading_stiffness (k2 >= stiffness)");
    else if (!(in.unloading_stiffness >= in.stiffness && std::isfinite(in.unloading_stiffness)))
      ck.bad(where + ".unloading_stiffness", fmt::format("unloading_stiffness must be at least stiffness ({}), got {}",
                                                         in.stiffness, in.unloading_stiffness));
  } else if (!ls.damping) {
    ck.bad(where + ".damping", in.kind == laws::Kind::Hertz
                                   ? "no damping given (N s/m^1.5; 0 for elastic contacts)"
                                   : "no damping given (or give contact_time and restitution instead)");
  } else if (!(in.damping >= 0.0 && std::isfinite(in.damping))) {
    ck.bad(where + ".damping", fmt::format("damping must be zero or positive, got {}", in.damping));
  }
}

}  // namespace

Interaction check_law(Checker& ck, const Spec& spec, const std::string& where, const LawSpec& ls, const LawSpec& own) {
  Interaction in;
  if (!ls.kind) {
    ck.bad(where + ".law", "no contact law given (fractional, spring-dashpot, hertz or walton-braun)");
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
  check_parameters(ck, where, mine, in);
  if (in.kind == laws::Kind::Fractional)
    check_fractional(ck, where, mine, in, spec.integrator == IntegratorKind::EventDriven);
  check_friction(ck, where, mine, in);
  return in;
}

}  // namespace fracdem::model
