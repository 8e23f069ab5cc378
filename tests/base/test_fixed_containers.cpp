// FixedRing and FixedVector (base/include/burin/base/fixed_*.hpp) against std::deque and
// std::vector: random pushes and pops on small capacities so that full, empty and wrap-around
// happen often, compared operation by operation, with the high-water mark and the status table.
#include <gtest/gtest.h>

#include <cstring>
#include <deque>
#include <random>
#include <vector>

#include "burin/base/fixed_ring.hpp"
#include "burin/base/fixed_vector.hpp"

namespace burin::test {
namespace {

struct Item {
  int a;
  float b;
  bool operator==(const Item&) const = default;
};

TEST(FixedRing, MatchesDequeUnderRandomPushesAndPops) {
  std::mt19937 rng(11);
  for (std::size_t capacity : {0u, 1u, 2u, 3u, 7u, 64u}) {
    std::vector<Item> storage(capacity + 1);
    storage.back() = {-99, -99};  // a guard slot past the end: must never be written
    FixedRing<Item> ring(storage.data(), capacity);
    std::deque<Item> model;
    std::size_t high = 0;
    for (int op = 0; op < 20000; ++op) {
      const bool push = std::uniform_int_distribution<int>(0, 99)(rng) < 55;
      if (push) {
        const Item v{op, static_cast<float>(op) * 0.5f};
        const FixedStatus st = ring.push_back(v);
        if (model.size() == capacity) {
          ASSERT_EQ(st, FixedStatus::full);
        } else {
          ASSERT_EQ(st, FixedStatus::ok);
          model.push_back(v);
          high = std::max(high, model.size());
        }
      } else {
        Item out{-1, -1};
        const FixedStatus st = ring.pop_front(out);
        if (model.empty()) {
          ASSERT_EQ(st, FixedStatus::empty);
          ASSERT_EQ(out, (Item{-1, -1})) << "a refused pop leaves the output alone";
        } else {
          ASSERT_EQ(st, FixedStatus::ok);
          ASSERT_EQ(out, model.front());
          model.pop_front();
        }
      }
      ASSERT_EQ(ring.size(), model.size());
      ASSERT_EQ(ring.empty(), model.empty());
      ASSERT_EQ(ring.full(), model.size() == capacity);
      ASSERT_EQ(ring.high_water(), high);
      if (op % 97 == 0) {
        for (std::size_t i = 0; i < model.size(); ++i) ASSERT_EQ(ring[i], model[i]);
      }
    }
    EXPECT_EQ(storage.back(), (Item{-99, -99})) << "capacity " << capacity;
    ring.clear();
    EXPECT_TRUE(ring.empty());
    EXPECT_EQ(ring.high_water(), 0u);
  }
}

TEST(FixedRing, NullStorageHasNoRoom) {
  FixedRing<int> ring(nullptr, 100);
  EXPECT_EQ(ring.capacity(), 0u);
  EXPECT_EQ(ring.push_back(1), FixedStatus::full);
  StaticRing<int, 3> owned;
  EXPECT_EQ(owned.capacity(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(owned.push_back(i), FixedStatus::ok);
  EXPECT_EQ(owned.push_back(3), FixedStatus::full);
  int v = -1;
  EXPECT_EQ(owned.pop_front(v), FixedStatus::ok);
  EXPECT_EQ(v, 0);
}

TEST(FixedVector, MatchesVectorUnderRandomOperations) {
  std::mt19937 rng(5);
  for (std::size_t capacity : {0u, 1u, 5u, 40u}) {
    std::vector<int> storage(capacity + 1, -7);
    FixedVector<int> vec(storage.data(), capacity);
    std::vector<int> model;
    for (int op = 0; op < 10000; ++op) {
      const int what = std::uniform_int_distribution<int>(0, 9)(rng);
      if (what < 6) {
        const FixedStatus st = vec.push_back(op);
        ASSERT_EQ(st, model.size() == capacity ? FixedStatus::full : FixedStatus::ok);
        if (st == FixedStatus::ok) model.push_back(op);
      } else if (what < 9) {
        int out = -1;
        const FixedStatus st = vec.pop_back(out);
        ASSERT_EQ(st, model.empty() ? FixedStatus::empty : FixedStatus::ok);
        if (st == FixedStatus::ok) {
          ASSERT_EQ(out, model.back());
          model.pop_back();
        }
      } else {
        const std::size_t n = model.size() / 2;
        vec.truncate(n);
        model.resize(n);
      }
      ASSERT_EQ(vec.size(), model.size());
      ASSERT_TRUE(std::equal(vec.begin(), vec.end(), model.begin(), model.end()));
    }
    EXPECT_EQ(storage.back(), -7) << "capacity " << capacity;
  }
}

TEST(FixedStatus, EveryCodeHasItsOwnDescription) {
  EXPECT_STREQ(describe(FixedStatus::ok), "ok");
  EXPECT_STRNE(describe(FixedStatus::full), describe(FixedStatus::empty));
  EXPECT_STREQ(describe(static_cast<FixedStatus>(200)), "unknown status");
  EXPECT_EQ(static_cast<int>(FixedStatus::full), 1);  // stable numbers
  EXPECT_EQ(static_cast<int>(FixedStatus::empty), 2);
}

}  // namespace
}  // namespace burin::test
