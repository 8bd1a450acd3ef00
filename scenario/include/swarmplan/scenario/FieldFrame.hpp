#pragma once
// The field's rotation in the rovers' GPS/compass frame (WorldParams::field): the angle the
// simulator turns every pose reading by, and the one the rovers are told when it is known.

#include <cstdint>
#include <optional>

#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan {

/// rad: field.rotation, or with field.rotation_random a rotation drawn from the run's seed,
/// uniform in [0, 2 pi) (its own random stream: nothing else a run draws changes).
[[nodiscard]] double fieldRotation(const FieldFrameParams& frame, std::uint64_t seed);

/// What the rovers are told: fieldRotation() when field.rotation_known, else nullopt.
[[nodiscard]] std::optional<double> toldFieldRotation(const FieldFrameParams& frame,
                                                      std::uint64_t seed);

}  // namespace swarmplan
