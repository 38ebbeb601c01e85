// The workspace made to describe the State (contact/rebuild.hpp).
#include "contact/rebuild.hpp"

#include <stdexcept>

#include "contact/table.hpp"
#include "core/capacity.hpp"
#include "core/parallel.hpp"

namespace fracdem::contact {

void point_slots(const Contacts& ct, std::size_t walls, Workspace& c, std::int32_t k, std::int32_t value) {
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) {
    c.wall_contact[static_cast<std::size_t>(i) * walls + wall_of(j)] = value;
    return;
  }
  c.list.point(i, j, value);
}

void rebuild(const Model& m, State& st, Workspace& c, const std::vector<Vec3>& x, bool renumber_now) {
  Contacts& ct = st.contacts;
  c.list.build(c.box, x, st.particles.radius, m.skin, m.threads, st.particles.id, st.owned());
  c.list.attach(ct);
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  c.wall_contact.assign(n * nw, -1);
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (ct.is_live(k) && ct.j[k] < 0)
      c.wall_contact[static_cast<std::size_t>(ct.i[k]) * nw + wall_of(ct.j[k])] = static_cast<std::int32_t>(k);
  if (renumber_now)
    renumber(m, st, c);
  else
    c.renumber_due = true;
}

void renumber(const Model& m, State& st, Workspace& c) {
  Contacts& ct = st.contacts;
  Renumbering& r = c.pass.renumbering;
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  // the order the passes visit the contacts in: each row's pairs, then its walls
  r.order.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t s = c.list.row_upper(i); s < c.list.row_end(i); ++s)
      if (c.list.contact(s) >= 0) r.order.push_back(c.list.contact(s));
    for (std::size_t w = 0; w < nw; ++w)
      if (c.wall_contact[i * nw + w] >= 0) r.order.push_back(c.wall_contact[i * nw + w]);
  }
  if (r.order.size() != ct.size()) throw std::logic_error("neighbour list: a contact's pair is not listed");
  Table(ct).compact(r.order, r.renamed, r.compact);
  c.list.rename(r.renamed, m.threads);
  for (auto& k : c.wall_contact)
    if (k >= 0) k = r.renamed[k];
  c.renumber_due = false;
  core::trim(r.order);  // (and what a spike of contacts left it given back)
}

bool scattered(State& st) { return Table(st.contacts).displaced() > (st.contacts.size() + st.particles.size()) / 32; }

void prepare(const Model& m, State& st, Workspace& c) {
  if (c.ready) return;
  c.box = neighbor::Box::of(m).at(st.time);
  // positions in the box (the minimum image assumes it): a no-op for a State the engine wrote
  Particles& P = st.particles;
  for (std::size_t i = 0; i < P.size(); ++i) neighbor::wrap_particle(c.box, P.x[i], P.v[i], P.mass[i]);
  rebuild(m, st, c, st.particles.x);
  c.pass.in_event.assign(st.contacts.capacity(), 0);
  c.ready = true;
}

}  // namespace fracdem::contact
