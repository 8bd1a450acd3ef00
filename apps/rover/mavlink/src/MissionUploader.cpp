#include "swarmplan/mavlink/MissionUploader.hpp"

#include <algorithm>
#include <set>

namespace swarmplan::mavlink {

namespace {
using Clock = std::chrono::steady_clock;
constexpr std::chrono::seconds kHeartbeatPeriod{
    1};  // a ground station's heartbeat, while uploading

UploadResult fail(UploadResult r, UploadResult::Status status, std::string message) {
  r.status = status;
  r.message = std::move(message);
  return r;
}
}  // namespace

MissionUploader::MissionUploader(MavlinkLink& link, UploadOptions options)
    : link_(link), options_(options) {}

void MissionUploader::sendMessage(std::uint32_t id, const Payload& payload) {
  MavlinkFrame f;
  f.version = 2;
  f.sequence = sequence_++;
  f.systemId = options_.systemId;
  f.componentId = options_.componentId;
  f.messageId = id;
  f.payload = payload;
  link_.send(encodeFrame(f));
}

std::optional<MavlinkFrame> MissionUploader::next(Clock::time_point deadline) {
  while (pending_.empty()) {
    const auto t = now();
    if (t >= deadline) return std::nullopt;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - t) +
                      std::chrono::milliseconds(1);
    const auto datagram = link_.receive(left);
    if (!datagram) continue;
    for (MavlinkFrame& f : parser_.pushDatagram(datagram->data(), datagram->size()))
      pending_.push_back(std::move(f));
  }
  MavlinkFrame f = std::move(pending_.front());
  pending_.pop_front();
  return f;
}

UploadResult MissionUploader::upload(std::vector<MissionItemInt> items) {
  UploadResult result;
  if (items.empty()) return fail(result, UploadResult::Status::ProtocolError, "no mission items");
  const Heartbeat gcs;  // MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID

  // 1. Find the vehicle (its ids), unless they were given.
  if (!options_.targetSystem || !options_.targetComponent) {
    bool found = false;
    for (int attempt = 0; attempt < options_.heartbeatTries && !found; ++attempt) {
      sendMessage(kHeartbeat, gcs.encode());
      const auto deadline = now() + options_.heartbeatTimeout;
      while (const auto f = next(deadline)) {
        if (f->messageId != kHeartbeat || f->systemId == options_.systemId) continue;
        if (Heartbeat::decode(f->payload).type == 6) continue;  // another ground station
        if (!options_.targetSystem) options_.targetSystem = f->systemId;
        if (!options_.targetComponent) options_.targetComponent = f->componentId;
        found = f->systemId == *options_.targetSystem;
        if (found) break;
      }
    }
    if (!found)
      return fail(result, UploadResult::Status::Timeout,
                  "no HEARTBEAT from the vehicle after " + std::to_string(options_.heartbeatTries) +
                      " tries of " + std::to_string(options_.heartbeatTimeout.count()) + " ms");
  }
  result.targetSystem = *options_.targetSystem;
  result.targetComponent = *options_.targetComponent;
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].seq = static_cast<std::uint16_t>(i);
    items[i].targetSystem = result.targetSystem;
    items[i].targetComponent = result.targetComponent;
    items[i].missionType = 0;
  }

  // 2. MISSION_COUNT, then answer requests until the ACK.
  MissionCount count;
  count.count = static_cast<std::uint16_t>(items.size());
  count.targetSystem = result.targetSystem;
  count.targetComponent = result.targetComponent;
  sendMessage(kMissionCount, count.encode());
  result.countsSent = 1;
  std::set<std::uint16_t> requested;
  // Progress is a request for another item than the last one answered (or the ACK): a vehicle
  // that asks for the same item again and again, because the items do not reach it, is given
  // the same (retries + 1) request timeouts as a silent one, and the whole exchange after the
  // first request is bounded too, whatever order the vehicle asks in.
  int silentPeriods = 0;  // request timeouts in a row since the last progress
  std::optional<std::uint16_t> lastSeq;
  int sameSeqRequests = 0;  // requests for lastSeq in a row
  const auto stall = (options_.retries + 1) * options_.requestTimeout;
  std::optional<Clock::time_point> giveUpAt;  // set by the first request
  auto deadline = now() + options_.requestTimeout;
  auto nextHeartbeat = now() + kHeartbeatPeriod;
  while (true) {
    const auto t = now();
    if (giveUpAt && t >= *giveUpAt)
      return fail(result, UploadResult::Status::Timeout,
                  "the upload did not complete within " +
                      std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                         static_cast<int>(items.size() + 1) * stall)
                                         .count()) +
                      " ms of the first request (" + std::to_string(requested.size()) + " of " +
                      std::to_string(items.size()) + " items requested)");
    if (t >= nextHeartbeat) {
      sendMessage(kHeartbeat, gcs.encode());
      nextHeartbeat = t + kHeartbeatPeriod;
    }
    auto wake = std::min(deadline, nextHeartbeat);
    if (giveUpAt) wake = std::min(wake, *giveUpAt);
    const auto f = next(wake);
    if (!f) {
      if (now() < deadline) continue;  // only the heartbeat was due
      if (requested.empty()) {
        if (result.countsSent > options_.retries)
          return fail(result, UploadResult::Status::Timeout,
                      "no MISSION_REQUEST_INT after " + std::to_string(result.countsSent) +
                          " MISSION_COUNT messages");
        sendMessage(kMissionCount, count.encode());
        ++result.countsSent;
      } else if (++silentPeriods > options_.retries) {
        const bool allAsked = requested.size() == items.size();
        if (sameSeqRequests > 1 && !allAsked)
          return fail(result, UploadResult::Status::Timeout,
                      "the vehicle kept requesting item " + std::to_string(*lastSeq) + " (" +
                          std::to_string(sameSeqRequests) + " times): the items do not reach it");
        return fail(result, UploadResult::Status::Timeout,
                    allAsked ? "no MISSION_ACK after the last item (sent again " +
                                   std::to_string(silentPeriods - 1) + " times)"
                             : "the vehicle stopped requesting items (" +
                                   std::to_string(requested.size()) + " of " +
                                   std::to_string(items.size()) + " requested)");
      } else if (requested.size() == items.size()) {
        // Every item was asked for and no ACK came: the last item or the ACK was lost. Send
        // the last item again; ArduPilot and PX4 answer it with the ACK again.
        sendMessage(kMissionItemInt, items.back().encode());
        ++result.itemsSent;
      }
      deadline = now() + options_.requestTimeout;
      continue;
    }
    if (f->systemId != result.targetSystem) continue;
    if (f->messageId == kMissionRequestInt || f->messageId == kMissionRequest) {
      const MissionRequestInt r = MissionRequestInt::decode(f->payload);
      if (r.targetSystem != options_.systemId || r.missionType != 0) continue;
      if (r.seq >= items.size())
        return fail(result, UploadResult::Status::ProtocolError,
                    "the vehicle requested item " + std::to_string(r.seq) + " of a mission of " +
                        std::to_string(items.size()));
      sendMessage(kMissionItemInt, items[r.seq].encode());  // a repeated request is answered again
      ++result.itemsSent;
      requested.insert(r.seq);
      if (!giveUpAt) giveUpAt = now() + static_cast<int>(items.size() + 1) * stall;
      if (lastSeq == r.seq) {
        ++sameSeqRequests;
      } else {
        lastSeq = r.seq;
        sameSeqRequests = 1;
        silentPeriods = 0;
        deadline = now() + options_.requestTimeout;
      }
    } else if (f->messageId == kMissionAck) {
      const MissionAck ack = MissionAck::decode(f->payload);
      if (ack.targetSystem != options_.systemId || ack.missionType != 0) continue;
      result.ackType = ack.type;
      if (ack.type != 0)
        return fail(result, UploadResult::Status::Rejected,
                    "the vehicle rejected the mission: MISSION_ACK " + missionResultName(ack.type));
      if (requested.size() != items.size())
        return fail(result, UploadResult::Status::ProtocolError,
                    "MISSION_ACK accepted after only " + std::to_string(requested.size()) + " of " +
                        std::to_string(items.size()) + " items were requested");
      result.status = UploadResult::Status::Accepted;
      result.message = "mission of " + std::to_string(items.size()) + " items accepted by system " +
                       std::to_string(result.targetSystem);
      return result;
    }
  }
}

}  // namespace swarmplan::mavlink
