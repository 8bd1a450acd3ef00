#pragma once
// The MAVLink common.xml messages of the mission upload, with their payload layouts (fields
// sorted by size, largest first, as the serialization spec orders them; MAVLink 2 extension
// fields follow in declaration order). Each struct's encode() gives the full-length payload;
// decode() accepts a payload of any length up to the full one (missing bytes read as zero,
// as for a truncated v2 payload).
//
// | message             | id | CRC_EXTRA | wire order (bytes) |
// |---------------------|----|-----------|----------------------------------------------------------|
// | HEARTBEAT           |  0 | 50        | custom_mode u32, type, autopilot, base_mode,
// system_status, mavlink_version (9) | | MISSION_REQUEST     | 40 | 230       | seq u16,
// target_system, target_component, [mission_type] (4+1) | | MISSION_COUNT       | 44 | 221       |
// count u16, target_system, target_component, [mission_type] (4+1) | | MISSION_ACK         | 47 |
// 153       | target_system, target_component, type, [mission_type] (3+1) | | MISSION_REQUEST_INT |
// 51 | 196       | seq u16, target_system, target_component, [mission_type] (4+1) | |
// MISSION_ITEM_INT    | 73 | 38        | param1..4 f32, x i32, y i32, z f32, seq u16, command u16,
// target_system, target_component, frame, current, autocontinue, [mission_type] (37+1) |

#include <cstdint>
#include <string>
#include <vector>

namespace swarmplan::mavlink {

using Payload = std::vector<std::uint8_t>;

enum MessageId : std::uint32_t {
  kHeartbeat = 0,
  kMissionRequest = 40,
  kMissionCount = 44,
  kMissionAck = 47,
  kMissionRequestInt = 51,
  kMissionItemInt = 73,
};

/// MAV_MISSION_RESULT names ("MAV_MISSION_ACCEPTED", "MAV_MISSION_INVALID_SEQUENCE", ...).
[[nodiscard]] std::string missionResultName(std::uint8_t type);

struct Heartbeat {
  std::uint32_t customMode = 0;
  std::uint8_t type = 6;       ///< MAV_TYPE_GCS; a ground rover is 10
  std::uint8_t autopilot = 8;  ///< MAV_AUTOPILOT_INVALID (not a flight controller); ArduPilot 3
  std::uint8_t baseMode = 0;
  std::uint8_t systemStatus = 4;  ///< MAV_STATE_ACTIVE
  std::uint8_t mavlinkVersion = 3;
  [[nodiscard]] Payload encode() const;
  [[nodiscard]] static Heartbeat decode(const Payload& p);
};

struct MissionCount {
  std::uint16_t count = 0;
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t missionType = 0;  ///< MAV_MISSION_TYPE_MISSION
  [[nodiscard]] Payload encode() const;
  [[nodiscard]] static MissionCount decode(const Payload& p);
};

/// MISSION_REQUEST_INT; MISSION_REQUEST (deprecated, still sent by some vehicles) has the same
/// layout and is decoded with this struct too.
struct MissionRequestInt {
  std::uint16_t seq = 0;
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t missionType = 0;
  [[nodiscard]] Payload encode() const;
  [[nodiscard]] static MissionRequestInt decode(const Payload& p);
};

struct MissionAck {
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t type = 0;  ///< MAV_MISSION_RESULT, 0 = accepted
  std::uint8_t missionType = 0;
  [[nodiscard]] Payload encode() const;
  [[nodiscard]] static MissionAck decode(const Payload& p);
};

struct MissionItemInt {
  float param1 = 0.0F;
  float param2 = 0.0F;
  float param3 = 0.0F;
  float param4 = 0.0F;
  std::int32_t x = 0;  ///< latitude, degrees * 1e7
  std::int32_t y = 0;  ///< longitude, degrees * 1e7
  float z = 0.0F;      ///< altitude, metres (relative to home in frame 6)
  std::uint16_t seq = 0;
  std::uint16_t command = 16;  ///< MAV_CMD_NAV_WAYPOINT
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  std::uint8_t frame = 6;  ///< MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
  std::uint8_t current = 0;
  std::uint8_t autocontinue = 1;
  std::uint8_t missionType = 0;
  [[nodiscard]] Payload encode() const;
  [[nodiscard]] static MissionItemInt decode(const Payload& p);
};

}  // namespace swarmplan::mavlink
