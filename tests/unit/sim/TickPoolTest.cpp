// TickPool: run() calls every part once, each on a thread of its own, and returns after all of
// them; the lowest part's exception comes back; the pieces cover a range in order.
#include "swarmplan/sim/TickPool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

TEST(TickPool, EveryPartRunsOnceOnItsOwnThreadAndRunWaitsForAll) {
  for (const int threads : {1, 2, 3, 5}) {
    TickPool pool(threads);
    ASSERT_EQ(pool.threads(), threads);
    for (int round = 0; round < 200; ++round) {
      std::vector<int> calls(static_cast<std::size_t>(threads), 0);
      std::vector<std::thread::id> ids(static_cast<std::size_t>(threads));
      pool.run([&](int k) {
        ++calls[static_cast<std::size_t>(k)];
        ids[static_cast<std::size_t>(k)] = std::this_thread::get_id();
        if (k == threads - 1) std::this_thread::yield();  // a late part is still waited for
      });
      for (int k = 0; k < threads; ++k) ASSERT_EQ(calls[static_cast<std::size_t>(k)], 1) << k;
      EXPECT_EQ(ids[0], std::this_thread::get_id());  // part 0 is the caller's
      EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(),
                static_cast<std::size_t>(threads));
    }
    EXPECT_EQ(pool.runs(), 200u);
  }
}

TEST(TickPool, TheLowestThrowingPartsExceptionComesBackAfterAllParts) {
  TickPool pool(4);
  std::atomic<int> finished{0};
  try {
    pool.run([&](int k) {
      finished.fetch_add(1);
      if (k == 2) throw std::runtime_error("part 2");
      if (k == 3) throw std::runtime_error("part 3");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "part 2");
  }
  EXPECT_EQ(finished.load(), 4);
  // The pool still works, and the old exceptions are gone.
  std::atomic<int> sum{0};
  pool.run([&](int k) { sum.fetch_add(k); });
  EXPECT_EQ(sum.load(), 0 + 1 + 2 + 3);
}

TEST(TickPool, PiecesCoverTheRangeInOrderAndDifferByAtMostOne) {
  for (const int n : {0, 1, 7, 100, 1001})
    for (const int parts : {1, 2, 3, 8}) {
      int next = 0;
      for (int k = 0; k < parts; ++k) {
        const auto [begin, end] = TickPool::piece(n, parts, k);
        EXPECT_EQ(begin, next);
        EXPECT_GE(end, begin);
        EXPECT_LE(end - begin, n / parts + 1);
        EXPECT_GE(end - begin, n / parts);
        next = end;
      }
      EXPECT_EQ(next, n);
    }
}

TEST(TickPool, RefusesAThreadCountOutsideOneTo256) {
  EXPECT_THROW(TickPool(0), InputError);
  EXPECT_THROW(TickPool(-2), InputError);
  EXPECT_THROW(TickPool(257), InputError);
}

}  // namespace
}  // namespace swarmplan
