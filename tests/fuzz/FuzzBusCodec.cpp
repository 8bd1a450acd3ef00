// Fuzz harness: the ROS bus codec (apps/rover/ros/BusCodec.hpp): a BusMessage whose fields
// are the fuzzer's bytes. What decodes must encode to a record that decodes to the same
// message, and that record must be a fixed point (encode(decode(r)) == r).
#include <cstring>

#include "BusCodec.hpp"
#include "FuzzInput.hpp"

namespace {

using swarmplan::ros1::BusRecord;

template <class T>
T take(const std::uint8_t*& data, std::size_t& size) {
  T v{};
  const std::size_t n = std::min(sizeof v, size);
  std::memcpy(&v, data, n);
  data += n;
  size -= n;
  return v;
}

bool sameBits(const BusRecord& a, const BusRecord& b) {
  auto bits = [](double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  return a.sender == b.sender && bits(a.sent) == bits(b.sent) && a.kind == b.kind &&
         bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y) && bits(a.yaw) == bits(b.yaw) &&
         a.value == b.value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan::ros1;
  using swarmplan::fuzz::require;
  BusRecord r;
  r.sender = take<std::int32_t>(data, size);
  r.sent = take<double>(data, size);
  r.kind = take<std::uint8_t>(data, size);
  r.x = take<double>(data, size);
  r.y = take<double>(data, size);
  r.yaw = take<double>(data, size);
  r.value = take<std::int32_t>(data, size);
  const auto envelope = decodeEnvelope(r);
  if (!envelope) return 0;
  const BusRecord once = encodeEnvelope(*envelope);
  const auto again = decodeEnvelope(once);
  require(again.has_value(), "an encoded envelope decodes");
  require(sameBits(encodeEnvelope(*again), once), "encode(decode(r)) is a fixed point");
  return 0;
}
