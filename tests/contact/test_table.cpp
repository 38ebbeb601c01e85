// The contact slab's slots: a renumbering lays the contacts out in the order given, with room
// after every few of them, and a new contact takes a free slot next to the contact the passes
// visit before it, so that the slab stays in the passes' order between renumberings.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "contact/table.hpp"

namespace fracdem::contact {
namespace {

// n contacts (particle pairs (q, q + 1)) in a slab of `cap` slots
Contacts slab(std::size_t n, std::size_t cap) {
  Contacts ct;
  Table t(ct);
  t.reserve(cap);
  for (std::size_t q = 0; q < n; ++q) t.allocate(static_cast<std::int32_t>(q), static_cast<std::int32_t>(q + 1), 0);
  return ct;
}

std::set<std::int32_t> free_slots(const Contacts& ct) {
  std::set<std::int32_t> out;
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (!ct.is_live(k)) out.insert(static_cast<std::int32_t>(k));
  return out;
}

TEST(Table, RenumberingLaysTheContactsOutInOrderWithRoomBetween) {
  for (const std::size_t cap : {1000, 1030, 1200}) {  // fewer free slots than gaps, and more
    const std::size_t n = 960;
    Contacts ct = slab(n, cap);
    // an order that is not the slots': each contact is named by its particle i
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(7);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::int32_t> who(n);
    for (std::size_t q = 0; q < n; ++q) who[q] = ct.i[order[q]];
    std::vector<std::int32_t> renamed;
    CompactScratch scratch;
    Table(ct).compact(order, renamed, scratch);
    const std::size_t gaps = std::min(n / Table::kGapEvery, cap - n);
    for (std::size_t q = 0; q < n; ++q) {
      const std::size_t at = q + std::min(q / Table::kGapEvery, gaps);
      ASSERT_TRUE(ct.is_live(at)) << q;
      EXPECT_EQ(ct.i[at], who[q]);
      EXPECT_EQ(ct.j[at], who[q] + 1);
      EXPECT_EQ(renamed[order[q]], static_cast<std::int32_t>(at));
    }
    EXPECT_EQ(ct.size(), n);
    EXPECT_EQ(free_slots(ct).size(), cap - n);
    EXPECT_EQ(Table(ct).displaced(), 0u);
  }
}

TEST(Table, ANewContactTakesTheFreeSlotNearestBeforeItsHintElseAfterElseAny) {
  Contacts ct = slab(2000, 2400);
  std::vector<std::int32_t> order(2000), renamed;
  std::iota(order.begin(), order.end(), 0);
  CompactScratch scratch;
  Table(ct).compact(order, renamed, scratch);
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::int32_t> slot(0, static_cast<std::int32_t>(ct.capacity()) - 1);
  std::size_t displaced = 0;
  int checked = 0;
  for (int round = 0; round < 40; ++round) {
    // some contacts end, some begin, as in a step
    for (int q = 0; q < 30; ++q)
      if (const std::int32_t k = slot(rng); ct.is_live(k)) Table(ct).release(k);
    std::vector<std::int32_t> hints(25);
    for (auto& h : hints) h = round % 7 == 0 ? -1 : slot(rng);
    auto free = free_slots(ct);
    // the slots a brute-force search over the free ones gives, in the order asked
    std::vector<std::int32_t> expected;
    std::size_t far = 0;
    for (const std::int32_t h : hints) {
      std::int32_t want = -1;
      if (h >= 0) {
        const auto k = static_cast<std::int32_t>(Table::kNear);
        auto it = free.lower_bound(h);  // the last before h, within kNear
        if (it != free.begin() && *std::prev(it) >= h - k) want = *std::prev(it);
        if (want < 0) {
          it = free.upper_bound(h);  // else the first after it
          if (it != free.end() && *it <= h + k) want = *it;
        }
      }
      if (want < 0) ++far;
      expected.push_back(want);
      if (want >= 0) free.erase(want);
    }
    if (far > 0) continue;  // (the rest of this round's slots depend on which free slot a far one took)
    std::vector<std::int32_t> slots = hints;
    Table(ct).take(slots);
    EXPECT_EQ(slots, expected) << "round " << round;
    ++checked;
    for (const auto k : slots) Table(ct).init(k, 0, 1, 0);
    EXPECT_EQ(Table(ct).displaced(), displaced);
  }
  EXPECT_GE(checked, 30);
  // hints without room near them: any free slot, each counted as displaced
  std::vector<std::int32_t> slots(8, -1);
  const auto before = free_slots(ct);
  Table(ct).take(slots);
  for (const auto k : slots) EXPECT_TRUE(before.count(k)) << k;
  EXPECT_EQ(std::set<std::int32_t>(slots.begin(), slots.end()).size(), slots.size());
  EXPECT_EQ(Table(ct).displaced(), displaced + 8);
}

TEST(Table, TakeGrowsTheSlabWhenTooFewSlotsAreFree) {
  Contacts ct = slab(100, 100);
  std::vector<std::int32_t> slots(50, 10);  // all near slot 10, which has no free slot near it
  Table(ct).take(slots);
  EXPECT_GE(ct.capacity(), 150u);
  EXPECT_EQ(ct.size(), 150u);
  EXPECT_EQ(std::set<std::int32_t>(slots.begin(), slots.end()).size(), slots.size());
  for (const auto k : slots) EXPECT_GE(k, 100);  // the new ones
  EXPECT_EQ(Table(ct).displaced(), 50u);
}

}  // namespace
}  // namespace fracdem::contact
