#include "BusCodec.hpp"

#include <type_traits>

namespace swarmplan::ros1 {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void setPoint(BusRecord& r, const Vec2& p) {
  r.x = p.x();
  r.y = p.y();
}

}  // namespace

BusRecord encodeEnvelope(const Envelope& envelope) {
  BusRecord r;
  r.sender = envelope.from.value;
  r.sent = envelope.sent.seconds;
  r.kind = static_cast<std::uint8_t>(envelope.message.index());
  std::visit(Overloaded{
                 [&](const PoseMessage& m) {
                   setPoint(r, m.pose.position);
                   r.yaw = m.pose.yaw;
                 },
                 [&](const VisitedMessage& m) { setPoint(r, m.point); },
                 [&](const ObstacleMessage& m) { setPoint(r, m.point); },
                 [&](const PickupMessage& m) { setPoint(r, m.point); },
                 [&](const CubeSightingMessage& m) {
                   setPoint(r, m.point);
                   r.value = m.count;
                 },
                 [&](const CubeLeftMessage& m) { setPoint(r, m.point); },
                 [&](const ClaimMessage& m) {
                   setPoint(r, m.point);
                   r.value = m.task;
                 },
                 [&](const RoleChangeMessage& m) { r.value = m.role; },
                 [&](const PartDoneMessage& m) { r.value = m.part; },
                 [&](const CalibrationMessage& m) { r.yaw = m.compassOffset; },
             },
             envelope.message);
  return r;
}

std::optional<Envelope> decodeEnvelope(const BusRecord& r) {
  const Vec2 p(r.x, r.y);
  Message m;
  switch (r.kind) {
    case 0:
      m = PoseMessage{Pose2{p, r.yaw}};
      break;
    case 1:
      m = VisitedMessage{p};
      break;
    case 2:
      m = ObstacleMessage{p};
      break;
    case 3:
      m = PickupMessage{p};
      break;
    case 4:
      m = CubeSightingMessage{p, r.value};
      break;
    case 5:
      m = CubeLeftMessage{p};
      break;
    case 6:
      m = ClaimMessage{r.value, p};
      break;
    case 7:
      m = RoleChangeMessage{r.value};
      break;
    case 8:
      m = PartDoneMessage{r.value};
      break;
    case 9:
      m = CalibrationMessage{r.yaw};
      break;
    default:
      return std::nullopt;
  }
  static_assert(std::variant_size_v<Message> == 10,
                "a new Message kind needs a BusMessage.msg constant and a case here");
  return Envelope{RoverId{r.sender}, SimTime{r.sent}, m};
}

}  // namespace swarmplan::ros1
