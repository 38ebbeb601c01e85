// The sums of contact forces per particle (contact/gather.hpp).
#include "contact/gather.hpp"

#include "core/parallel.hpp"

namespace fracdem::contact {

void gather(const Model& m, const State& st, const Workspace& c, const std::vector<Vec3>& external,
            std::vector<Vec3>& f, std::vector<Vec3>* torque) {
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  const neighbor::List& list = c.list;
  const Scratch& sc = c.pass;
  f.resize(n);
  const bool rot = torque != nullptr;
  if (rot) torque->resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    Vec3 sum = external[i], tq;
    // partners below i: i is the contact's j (+P e); above: its i (-P e); walls: -P e
    for (std::int32_t s = list.row_begin(i), left = list.lower_contacts(i); left > 0 && s < list.row_upper(i); ++s)
      if (const std::int32_t k = list.contact(s); k >= 0) {
        sum += sc.F[k];
        if (rot) sum += sc.tangent[k].F, tq += sc.tangent[k].Tj;
        --left;
      }
    const auto own = [&](std::int32_t k) {
      sum -= sc.F[k];
      if (rot) sum -= sc.tangent[k].F, tq += sc.tangent[k].Ti;
    };
    for (std::int32_t s = list.row_upper(i); s < list.row_end(i); ++s)
      if (const std::int32_t k = list.contact(s); k >= 0) own(k);
    for (std::size_t w = 0; w < nw; ++w)
      if (const std::int32_t k = c.wall_contact[i * nw + w]; k >= 0) own(k);
    f[i] = sum;
    if (rot) (*torque)[i] = tq;
  });
}

void resum_own(const Model& m, State& st, Workspace& c) {
  const Contacts& ct = st.contacts;
  const neighbor::List& list = c.list;
  Scratch& sc = c.pass;
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  sc.row_mark.resize(n, 0);
  sc.rows.clear();
  const auto mark = [&](std::int32_t i) {
    if (!sc.row_mark[i]) sc.row_mark[i] = 1, sc.rows.push_back(i);
  };
  for (const auto& e : sc.events) mark(ct.i[e.k]);
  core::parallel_for(sc.rows.size(), m.threads, [&](std::size_t q) {
    const std::int32_t i = sc.rows[q];
    Vec3 own, own_t;
    const auto add = [&](std::int32_t k) {
      own -= sc.F[k];
      if (m.rotation) own -= sc.tangent[k].F, own_t += sc.tangent[k].Ti;
    };
    for (std::int32_t s = list.row_upper(i); s < list.row_end(i); ++s)
      if (const std::int32_t k = list.contact(s); k >= 0) add(k);
    for (std::size_t w = 0; w < nw; ++w)
      if (const std::int32_t k = c.wall_contact[static_cast<std::size_t>(i) * nw + w]; k >= 0) add(k);
    sc.own[i] = own;
    if (m.rotation) sc.own_t[i] = own_t;
  });
  for (const auto i : sc.rows) sc.row_mark[i] = 0;
}

}  // namespace fracdem::contact
