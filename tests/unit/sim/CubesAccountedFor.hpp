#pragma once
// expectCubesAccountedFor: the cube conservation property of a finished run, shared by the
// strategy tests (tests/unit/sim) and the strategy matrix (tests/integration): every cube is
// on the field (inside the walls, outside the zone), carried (at most one per rover) or
// collected (inside the zone), they sum to the total, and the score is the number collected.

#include <gtest/gtest.h>

#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan::testing {

inline void expectCubesAccountedFor(const RunResult& r) {
  ASSERT_EQ(static_cast<int>(r.finalCubes.size()), r.cubesTotal);
  ASSERT_TRUE(r.field.has_value());
  int field = 0, carried = 0, collected = 0;
  for (const CubeTruth& c : r.finalCubes) {
    switch (c.state) {
      case CubeState::Field:
        ++field;
        EXPECT_TRUE(r.field->contains(c.position)) << c.position.transpose();
        EXPECT_FALSE(r.field->zone().contains(c.position)) << c.position.transpose();
        break;
      case CubeState::Carried:
        ++carried;
        break;
      case CubeState::Collected:
        ++collected;
        EXPECT_TRUE(r.field->zone().contains(c.position)) << c.position.transpose();
        break;
    }
  }
  EXPECT_EQ(field + carried + collected, r.cubesTotal);
  EXPECT_LE(carried, r.rovers);
  EXPECT_EQ(collected, r.collected);
}

}  // namespace swarmplan::testing
