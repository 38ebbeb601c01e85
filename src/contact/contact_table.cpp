#include "fracdem/contacts.hpp"

namespace fracdem {

std::int32_t ContactTable::add(const Contact& c) {
  const auto k = static_cast<std::int32_t>(contacts.size());
  contacts.push_back(c);
  index_[key(c.i, c.j)] = k;
  return k;
}

void ContactTable::remove(std::int32_t k) {
  Contact& c = contacts[k];
  index_.erase(key(c.i, c.j));
  if (c.history >= 0) free_histories.push_back(c.history);
  const auto last = static_cast<std::int32_t>(contacts.size()) - 1;
  if (k != last) {
    c = contacts[last];
    index_[key(c.i, c.j)] = k;
  }
  contacts.pop_back();
}

std::int32_t ContactTable::allocate_history() {
  if (!free_histories.empty()) {
    const std::int32_t h = free_histories.back();
    free_histories.pop_back();
    return h;  // its vectors keep their capacity: no allocation for a recycled slot
  }
  histories.emplace_back();
  return static_cast<std::int32_t>(histories.size()) - 1;
}

void ContactTable::reindex() {
  index_.clear();
  for (std::size_t k = 0; k < contacts.size(); ++k)
    index_[key(contacts[k].i, contacts[k].j)] = static_cast<std::int32_t>(k);
}

}  // namespace fracdem
