#pragma once
// MissionUploader: the MAVLink mission protocol's upload, as a ground station runs it
// (https://mavlink.io/en/services/mission.html):
//   GCS MISSION_COUNT -> vehicle MISSION_REQUEST_INT(seq) -> GCS MISSION_ITEM_INT(seq), for
//   each item in any order the vehicle asks -> vehicle MISSION_ACK.
// - The vehicle is found first: the uploader sends HEARTBEATs until the vehicle's HEARTBEAT
//   arrives (its system and component ids become the targets), unless the targets are given.
// - Timeouts and retries: MISSION_COUNT is sent again when no request follows it within
//   requestTimeout (at most `retries` times); a request seen again is answered again (the
//   vehicle lost the item); once requests began, the vehicle drives the pace and the uploader
//   waits up to (retries + 1) x requestTimeout for progress: a request for another item than
//   the last one, or the ACK (a vehicle re-requesting the same item for ever times out). When
//   every item was asked for and no ACK comes within requestTimeout, the last item is sent
//   again (the item or the ACK was lost; ArduPilot and PX4 ACK it again), up to `retries` times.
// - Bounded: an upload returns within heartbeatTries x heartbeatTimeout (finding the vehicle)
//   + (items + 2) x (retries + 1) x requestTimeout on its clock, whatever the vehicle sends.
//   Each datagram is parsed on its own (FrameParser::pushDatagram).
// - Outcomes are values (UploadResult): accepted, rejected by MISSION_ACK with the error
//   type named, timeout, or a protocol error (a request beyond the count, an early ACK).
// Time: UploadOptions::clock, steady_clock::now by default (the wall clock, which is why this
// lives in apps/); tests and the fuzz harness give a fake clock that their link advances
// whenever a receive gets nothing, so that no one waits real milliseconds. Not thread-safe.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/mavlink/MavlinkFrame.hpp"
#include "swarmplan/mavlink/MavlinkLink.hpp"
#include "swarmplan/mavlink/MavlinkMessages.hpp"

namespace swarmplan::mavlink {

struct UploadOptions {
  std::uint8_t systemId = 255;                  ///< ours: the usual ground-station id
  std::uint8_t componentId = 190;               ///< MAV_COMP_ID_MISSIONPLANNER
  std::optional<std::uint8_t> targetSystem;     ///< learnt from the vehicle's HEARTBEAT when unset
  std::optional<std::uint8_t> targetComponent;  ///< likewise
  std::chrono::milliseconds heartbeatTimeout{1000};  ///< per HEARTBEAT sent while looking
  int heartbeatTries = 5;
  std::chrono::milliseconds requestTimeout{1500};  ///< for a request, or the ACK
  int retries = 5;
  /// Where the timeouts' time comes from; the link's receive(timeout) is expected to return
  /// by then on this clock.
  std::function<std::chrono::steady_clock::time_point()> clock = std::chrono::steady_clock::now;
};

struct UploadResult {
  enum class Status { Accepted, Rejected, Timeout, ProtocolError };
  Status status = Status::Timeout;
  std::string message;       ///< one line for the user
  std::uint8_t ackType = 0;  ///< MAV_MISSION_RESULT of the ACK, when there was one
  int countsSent = 0;        ///< MISSION_COUNT messages sent (1 when none was lost)
  int itemsSent = 0;         ///< MISSION_ITEM_INT messages sent (> items when some were re-sent)
  std::uint8_t targetSystem = 0;
  std::uint8_t targetComponent = 0;
  [[nodiscard]] bool ok() const { return status == Status::Accepted; }
};

class MissionUploader {
 public:
  MissionUploader(MavlinkLink& link, UploadOptions options);
  /// Uploads `items` (seq 0 first: the home item; each item's seq is its index). The target
  /// fields of the items are filled in.
  [[nodiscard]] UploadResult upload(std::vector<MissionItemInt> items);

 private:
  void sendMessage(std::uint32_t id, const Payload& payload);
  /// The next whole frame received before `deadline`, or nullopt.
  std::optional<MavlinkFrame> next(std::chrono::steady_clock::time_point deadline);
  [[nodiscard]] std::chrono::steady_clock::time_point now() const { return options_.clock(); }

  MavlinkLink& link_;
  UploadOptions options_;
  FrameParser parser_;
  std::deque<MavlinkFrame> pending_;
  std::uint8_t sequence_ = 0;
};

}  // namespace swarmplan::mavlink
