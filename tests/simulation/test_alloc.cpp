// A step in steady state does not touch the heap: every array it works in grows to what the run
// needs and then stays (the cache is an arena). Global operator new is counted here (this test
// has its own executable for that).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fracdem/simulation.hpp"
#include "support/lattice.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  if (void* p = std::aligned_alloc(static_cast<std::size_t>(a),
                                   (n + static_cast<std::size_t>(a) - 1) & ~(static_cast<std::size_t>(a) - 1)))
    return p;
  throw std::bad_alloc();
}
// (the replaced pair is malloc/free on both sides; with inlining GCC sees only the free)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace fracdem {
namespace {

// A periodic gas of 1000 spheres in steady state: contacts begin and end every step, the list is
// rebuilt now and then, the particles are re-sorted every 500 steps.
Spec gas(laws::Kind law, bool friction = false) {
  Spec s = testing::lattice_gas(10, 1.2, 0.3, 9, law);
  // mild friction: a stronger one cools the gas into clusters whose growing neighbour lists reach
  // new sizes long after any warm-up (a gas that is not in a steady state)
  if (friction) s.contact.friction = 0.2, s.contact.rolling_friction = 0.01;
  if (law == laws::Kind::Fractional) s.contact.alpha = 0.05;
  s.sort_every = 500;
  return s;
}

TEST(Alloc, NoHeapAllocationInASteadyStep) {
  const std::pair<laws::Kind, bool> cases[] = {
      {laws::Kind::SpringDashpot, false}, {laws::Kind::Fractional, false}, {laws::Kind::SpringDashpot, true}};
  for (const auto& [law, friction] : cases) {
    for (int threads : {1, 2}) {
      Compiled c = compile(gas(law, friction));
      ASSERT_TRUE(c.ok()) << c.problems[0].what;
      c.model.threads = threads;
      State st = c.state;
      for (int n = 0; n < 9000; ++n) {  // warm-up: the arrays reach their sizes
        step(c.model, st);
        st.events.clear();
      }
      const std::int64_t begun = st.contacts_begun, builds_before = st.step;
      const long before = g_allocations.load();
      for (int n = 0; n < 3000; ++n) {
        step(c.model, st);
        st.events.clear();  // what an output sink does
      }
      const long allocations = g_allocations.load() - before;
      EXPECT_EQ(allocations, 0) << (law == laws::Kind::Fractional ? "fractional" : "spring-dashpot")
                                << (friction ? " with friction" : "") << ", " << threads << " threads";
      EXPECT_GT(st.contacts_begun - begun, 500);  // contacts came and went meanwhile
      (void)builds_before;
    }
  }
}

}  // namespace
}  // namespace fracdem
