#include "swarmplan/planners/strategies/DdsaStrategy.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace swarmplan {

void DdsaParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "gap", &gap, "m", "spacing between neighbouring rings of the joint spiral", 1e-3, 1e2);
  t.add(p + "zone_clearance", &zoneClearance, "m",
        "distance from the collection zone's edge to the first ring", 0, 1e2);
  t.add(p + "max_leg", &maxLeg, "m", "spiral legs are split into steps no longer than this", 1e-2,
        1e4);
  t.add(p + "wall_margin", &wallMargin, "m", "spiral legs stay this far inside the walls", 0, 1e3);
}

DdsaStrategy::DdsaStrategy(const StrategySetup& setup, const DdsaParams& params)
    : params_(params),
      field_(setup.field),
      index_(std::clamp(setup.id.value, 0, std::max(setup.swarmSize, 1) - 1)),
      swarmSize_(std::max(setup.swarmSize, 1)),
      firstRing_(0.5 * (setup.field != nullptr ? setup.field->zone().side : CollectionZone{}.side) +
                 params.zoneClearance) {}

double DdsaStrategy::lineDistance(std::int64_t j) const {
  // The ring steps out by N * gap once per turn, at the start of the right-hand leg, so that
  // every side's lines lie on the same gap grid (no uncovered pockets at the corners).
  const auto ring = static_cast<double>((j + 3) / 4);  // j >= -1
  return firstRing_ + (index_ + ring * swarmSize_) * params_.gap;
}

DdsaStrategy::Leg DdsaStrategy::leg(std::int64_t j) const {
  const double before = lineDistance(j - 1);
  const double d = lineDistance(j);
  const double after = lineDistance(j + 1);
  switch (j % 4) {
    case 0:
      return {{-before, -d}, {after, -d}};
    case 1:
      return {{d, -before}, {d, after}};
    case 2:
      return {{before, d}, {-after, d}};
    default:
      return {{-d, before}, {-d, -after}};
  }
}

bool DdsaStrategy::allowed(const Vec2& p) const {
  return field_ == nullptr || (field_->contains(p) && field_->clearance(p) >= params_.wallMargin);
}

bool DdsaStrategy::legBeyondField(std::int64_t j) const {
  if (field_ == nullptr || !centre_) return false;
  const Box2& b = field_->bounds();
  const double m = params_.wallMargin;
  const double d = lineDistance(j);
  const Vec2& c = *centre_;
  switch (j % 4) {
    case 0:
      return c.y() - d < b.min.y() + m;
    case 1:
      return c.x() + d > b.max.x() - m;
    case 2:
      return c.y() + d > b.max.y() - m;
    default:
      return c.x() - d < b.min.x() + m;
  }
}

void DdsaStrategy::queueLeg(std::int64_t j) {
  const Leg l = leg(j);
  const Vec2 a = *centre_ + l.from;
  const Vec2 b = *centre_ + l.to;
  const double length = (b - a).norm();

  // The allowed parts of the leg, as parameter intervals [t0, t1] in metres from a. Sampled
  // finely, each transition refined by bisection to the allowed side.
  std::vector<std::pair<double, double>> pieces;
  if (field_ == nullptr) {
    pieces.emplace_back(0.0, length);
  } else {
    const Vec2 dir = (b - a) / length;
    const double step = std::min(0.05, 0.25 * params_.gap);
    const int samples = std::max(2, static_cast<int>(std::ceil(length / step)) + 1);
    auto at = [&](int i) { return std::min(length, i * length / (samples - 1)); };
    auto refine = [&](double in, double out) {
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (in + out);
        (allowed(a + mid * dir) ? in : out) = mid;
      }
      return in;
    };
    std::optional<double> start;
    bool previous = false;
    for (int i = 0; i < samples; ++i) {
      const bool now = allowed(a + at(i) * dir);
      if (now && !previous) start = i == 0 ? 0.0 : refine(at(i), at(i - 1));
      if (!now && previous) pieces.emplace_back(*start, refine(at(i - 1), at(i)));
      previous = now;
    }
    if (previous) pieces.emplace_back(*start, length);
  }

  // A corner outside the allowed area becomes a detour point on the walls' inside, so the
  // rover follows the walls from one clipped piece to the next instead of cutting across.
  if (!allowed(a)) detour_.push_back(clampInside(a));
  const Vec2 dir = (b - a) / length;
  for (const auto& [t0, t1] : pieces) {
    for (const Vec2& v : detour_)
      if (allowed(v)) push(v);
    detour_.clear();
    push(a + t0 * dir);
    push(a + t1 * dir);
  }
}

Vec2 DdsaStrategy::clampInside(const Vec2& p) const {
  const Box2& box = field_->bounds();
  const double m = params_.wallMargin + 1e-9;
  return {std::clamp(p.x(), std::min(box.min.x() + m, box.max.x() - m), box.max.x() - m),
          std::clamp(p.y(), std::min(box.min.y() + m, box.max.y() - m), box.max.y() - m)};
}

void DdsaStrategy::push(const Vec2& p) {
  const std::optional<Vec2> last =
      pending_.empty() ? target_ : std::optional<Vec2>(pending_.back());
  if (!last) {
    pending_.push_back(p);
    return;
  }
  const double length = (p - *last).norm();
  if (length <= 1e-9) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / params_.maxLeg - 1e-9)));
  for (int i = 1; i <= steps; ++i) pending_.push_back(*last + (p - *last) * i / steps);
}

SearchProposal DdsaStrategy::nextWaypoint(const SearchContext& ctx) {
  if (!centre_) centre_ = ctx.home;
  while (pending_.empty() && !finished_) {
    if (legBeyondField(nextLeg_) && legBeyondField(nextLeg_ + 1) && legBeyondField(nextLeg_ + 2) &&
        legBeyondField(nextLeg_ + 3)) {
      finished_ = true;
      break;
    }
    queueLeg(nextLeg_++);
  }
  if (finished_) return {target_.value_or(ctx.pose.position), true};
  target_ = pending_.front();
  pending_.pop_front();
  return {*target_, false};
}

std::optional<Vec2> DdsaStrategy::resumeTarget(const SearchContext& /*ctx*/) {
  if (finished_) return std::nullopt;
  return target_;
}

}  // namespace swarmplan
