#include "swarmplan/mavlink/MavlinkMessages.hpp"

#include <bit>
#include <cstring>

namespace swarmplan::mavlink {

namespace {

// Little-endian writer and reader over a payload; reads past the end give zero (truncation).
class Writer {
 public:
  template <typename T>
  Writer& put(T v) {
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    out_.insert(out_.end(), bytes, bytes + sizeof(T));
    return *this;
  }
  Payload done() { return std::move(out_); }

 private:
  Payload out_;
};

class Reader {
 public:
  explicit Reader(const Payload& p) : p_(p) {}
  template <typename T>
  T get() {
    std::uint8_t bytes[sizeof(T)] = {};
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes[i] = at_ + i < p_.size() ? p_[at_ + i] : 0;
    at_ += sizeof(T);
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    return v;
  }

 private:
  const Payload& p_;
  std::size_t at_ = 0;
};

static_assert(std::endian::native == std::endian::little,
              "the MAVLink payload code copies little-endian bytes directly");

}  // namespace

std::string missionResultName(std::uint8_t type) {
  static const char* const names[] = {"MAV_MISSION_ACCEPTED",
                                      "MAV_MISSION_ERROR",
                                      "MAV_MISSION_UNSUPPORTED_FRAME",
                                      "MAV_MISSION_UNSUPPORTED",
                                      "MAV_MISSION_NO_SPACE",
                                      "MAV_MISSION_INVALID",
                                      "MAV_MISSION_INVALID_PARAM1",
                                      "MAV_MISSION_INVALID_PARAM2",
                                      "MAV_MISSION_INVALID_PARAM3",
                                      "MAV_MISSION_INVALID_PARAM4",
                                      "MAV_MISSION_INVALID_PARAM5_X",
                                      "MAV_MISSION_INVALID_PARAM6_Y",
                                      "MAV_MISSION_INVALID_PARAM7",
                                      "MAV_MISSION_INVALID_SEQUENCE",
                                      "MAV_MISSION_DENIED",
                                      "MAV_MISSION_OPERATION_CANCELLED"};
  if (type < sizeof(names) / sizeof(names[0])) return names[type];
  return "MAV_MISSION_RESULT " + std::to_string(type);
}

Payload Heartbeat::encode() const {
  return Writer()
      .put(customMode)
      .put(type)
      .put(autopilot)
      .put(baseMode)
      .put(systemStatus)
      .put(mavlinkVersion)
      .done();
}

Heartbeat Heartbeat::decode(const Payload& p) {
  Reader r(p);
  Heartbeat h;
  h.customMode = r.get<std::uint32_t>();
  h.type = r.get<std::uint8_t>();
  h.autopilot = r.get<std::uint8_t>();
  h.baseMode = r.get<std::uint8_t>();
  h.systemStatus = r.get<std::uint8_t>();
  h.mavlinkVersion = r.get<std::uint8_t>();
  return h;
}

Payload MissionCount::encode() const {
  return Writer().put(count).put(targetSystem).put(targetComponent).put(missionType).done();
}

MissionCount MissionCount::decode(const Payload& p) {
  Reader r(p);
  MissionCount m;
  m.count = r.get<std::uint16_t>();
  m.targetSystem = r.get<std::uint8_t>();
  m.targetComponent = r.get<std::uint8_t>();
  m.missionType = r.get<std::uint8_t>();
  return m;
}

Payload MissionRequestInt::encode() const {
  return Writer().put(seq).put(targetSystem).put(targetComponent).put(missionType).done();
}

MissionRequestInt MissionRequestInt::decode(const Payload& p) {
  Reader r(p);
  MissionRequestInt m;
  m.seq = r.get<std::uint16_t>();
  m.targetSystem = r.get<std::uint8_t>();
  m.targetComponent = r.get<std::uint8_t>();
  m.missionType = r.get<std::uint8_t>();
  return m;
}

Payload MissionAck::encode() const {
  return Writer().put(targetSystem).put(targetComponent).put(type).put(missionType).done();
}

MissionAck MissionAck::decode(const Payload& p) {
  Reader r(p);
  MissionAck m;
  m.targetSystem = r.get<std::uint8_t>();
  m.targetComponent = r.get<std::uint8_t>();
  m.type = r.get<std::uint8_t>();
  m.missionType = r.get<std::uint8_t>();
  return m;
}

Payload MissionItemInt::encode() const {
  return Writer()
      .put(param1)
      .put(param2)
      .put(param3)
      .put(param4)
      .put(x)
      .put(y)
      .put(z)
      .put(seq)
      .put(command)
      .put(targetSystem)
      .put(targetComponent)
      .put(frame)
      .put(current)
      .put(autocontinue)
      .put(missionType)
      .done();
}

MissionItemInt MissionItemInt::decode(const Payload& p) {
  Reader r(p);
  MissionItemInt m;
  m.param1 = r.get<float>();
  m.param2 = r.get<float>();
  m.param3 = r.get<float>();
  m.param4 = r.get<float>();
  m.x = r.get<std::int32_t>();
  m.y = r.get<std::int32_t>();
  m.z = r.get<float>();
  m.seq = r.get<std::uint16_t>();
  m.command = r.get<std::uint16_t>();
  m.targetSystem = r.get<std::uint8_t>();
  m.targetComponent = r.get<std::uint8_t>();
  m.frame = r.get<std::uint8_t>();
  m.current = r.get<std::uint8_t>();
  m.autocontinue = r.get<std::uint8_t>();
  m.missionType = r.get<std::uint8_t>();
  return m;
}

}  // namespace swarmplan::mavlink
