// RoverIndex: against a plain list searched by id, over random ids inside and outside the
// directly indexed range (negative, large), with positions recorded and recorded again.

#include "swarmplan/maps/RoverIndex.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace swarmplan {
namespace {

TEST(RoverIndex, UnseenIdsAreNotFound) {
  RoverIndex index;
  EXPECT_EQ(index.find(RoverId{0}), -1);
  EXPECT_EQ(index.find(RoverId{-3}), -1);
  EXPECT_EQ(index.find(RoverId{RoverIndex::kDirectIds}), -1);
  index.set(RoverId{5}, 0);
  EXPECT_EQ(index.find(RoverId{4}), -1);  // below a recorded id
  EXPECT_EQ(index.find(RoverId{6}), -1);  // past the table's end
  EXPECT_EQ(index.find(RoverId{5}), 0);
}

TEST(RoverIndex, AgreesWithASearchedListForAnyIds) {
  std::mt19937 gen(11);
  const std::vector<int> pool{0,
                              1,
                              2,
                              7,
                              63,
                              64,
                              1000,
                              RoverIndex::kDirectIds - 1,
                              -1,
                              -7,
                              RoverIndex::kDirectIds,
                              1 << 20,
                              2147483647,
                              -2147483647 - 1};
  std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
  std::uniform_int_distribution<int> position(0, 500);
  RoverIndex index;
  std::vector<std::pair<int, int>> reference;  // (id, position), searched
  for (int step = 0; step < 4000; ++step) {
    const int id = pool[pick(gen)];
    if (step % 3 == 0) {
      const int at = position(gen);
      index.set(RoverId{id}, at);
      bool found = false;
      for (auto& [rid, p] : reference)
        if (rid == id) {
          p = at;
          found = true;
        }
      if (!found) reference.emplace_back(id, at);
    }
    int expected = -1;
    for (const auto& [rid, p] : reference)
      if (rid == id) expected = p;
    ASSERT_EQ(index.find(RoverId{id}), expected) << "id " << id << " at step " << step;
  }
}

}  // namespace
}  // namespace swarmplan
