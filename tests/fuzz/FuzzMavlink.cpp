// Fuzz harness: MAVLink from a vehicle (apps/rover/mavlink): the frame parser on the bytes in
// one piece and in two, every message decoder on every frame, and a mission upload whose
// replies are the bytes (the vehicle's datagrams). A parsed frame must encode and parse back
// to itself, and the split must not change what is parsed.
#include <algorithm>
#include <deque>
#include <vector>

#include "FuzzInput.hpp"
#include "swarmplan/mavlink/MavlinkFrame.hpp"
#include "swarmplan/mavlink/MavlinkMessages.hpp"
#include "swarmplan/mavlink/MissionUploader.hpp"

namespace {

using namespace swarmplan::mavlink;

bool sameFrame(const MavlinkFrame& a, const MavlinkFrame& b) {
  return a.version == b.version && a.sequence == b.sequence && a.systemId == b.systemId &&
         a.componentId == b.componentId && a.messageId == b.messageId && a.payload == b.payload;
}

/// A vehicle that answers every datagram we send with the next piece of the fuzzer's bytes.
/// Time is a fake clock: a receive that gets nothing moves it on by the whole timeout at once,
/// as a real one would have waited, so that no input waits real milliseconds.
class ReplayLink final : public MavlinkLink {
 public:
  ReplayLink(const std::uint8_t* data, std::size_t size) {
    // Datagrams of 1 to 64 bytes, the length taken from the data itself.
    std::size_t at = 0;
    while (at < size) {
      const std::size_t n = std::min<std::size_t>(size - at, 1 + data[at] % 64);
      replies_.emplace_back(data + at, data + at + n);
      at += n;
    }
  }
  void send(const std::vector<std::uint8_t>& bytes) override { sent_ += bytes.size(); }
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) override {
    ++receives_;
    if (replies_.empty()) {
      now_ += timeout;
      return std::nullopt;
    }
    std::vector<std::uint8_t> d = std::move(replies_.front());
    replies_.pop_front();
    return d;
  }

  [[nodiscard]] std::chrono::steady_clock::time_point now() const { return now_; }
  [[nodiscard]] std::size_t receives() const { return receives_; }

 private:
  std::deque<std::vector<std::uint8_t>> replies_;
  std::size_t sent_ = 0;
  std::size_t receives_ = 0;
  std::chrono::steady_clock::time_point now_{};
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using swarmplan::fuzz::require;
  FrameParser whole;
  const std::vector<MavlinkFrame> frames = whole.push(data, size);
  FrameParser split;
  const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  std::vector<MavlinkFrame> pieces = split.push(data, cut);
  for (MavlinkFrame& f : split.push(data + cut, size - cut)) pieces.push_back(std::move(f));
  require(pieces.size() == frames.size(), "a split stream gives as many frames");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const MavlinkFrame& f = frames[i];
    require(sameFrame(f, pieces[i]), "a split stream gives the same frames");
    FrameParser again;
    const std::vector<std::uint8_t> bytes = encodeFrame(f);
    const std::vector<MavlinkFrame> back = again.push(bytes.data(), bytes.size());
    require(back.size() == 1 && sameFrame(back[0], f), "a parsed frame encodes to itself");
    (void)Heartbeat::decode(f.payload);
    (void)MissionCount::decode(f.payload);
    (void)MissionRequestInt::decode(f.payload);
    (void)MissionAck::decode(f.payload);
    (void)MissionItemInt::decode(f.payload);
  }

  ReplayLink link(data, size);
  UploadOptions options;  // the driver's timeouts: on the fake clock they cost nothing
  options.heartbeatTries = 2;
  options.retries = 2;
  options.clock = [&link] { return link.now(); };
  MissionUploader uploader(link, options);
  std::vector<MissionItemInt> items(3);
  for (std::size_t i = 0; i < items.size(); ++i) items[i].x = static_cast<std::int32_t>(i);
  const UploadResult result = uploader.upload(items);
  require(!result.message.empty() || result.ok(), "a failed upload says why");
  require(result.itemsSent >= 0 && result.countsSent >= 0, "counts are not negative");
  // Each datagram is received once, and once they run out the timeouts end the upload within
  // a few empty receives, whatever the bytes said.
  require(link.receives() <= size + 64, "the upload ends once the replies run out");
  return 0;
}
