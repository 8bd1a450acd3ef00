#pragma once
// The World's tolerances, shared by its components: time comparisons absorb the rounding of
// k * tick; geometric ones absorb the rounding of a push-out so that "touching" is not counted
// as a new contact.

namespace swarmplan::detail {

inline constexpr double kTimeEps = 1e-9;     ///< s
inline constexpr double kContactEps = 1e-9;  ///< m

}  // namespace swarmplan::detail
