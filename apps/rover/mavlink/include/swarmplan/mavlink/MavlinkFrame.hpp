#pragma once
// MavlinkFrame: one MAVLink packet (v1 or v2) and its wire encoding, for the few messages the
// mission upload needs (MavlinkMessages.hpp). Written from the MAVLink serialization spec:
// - v2: 0xFD, len, incompat_flags, compat_flags, seq, sysid, compid, msgid (3 bytes, little
//   endian), payload (trailing zero bytes truncated, at least one byte kept), CRC-16/MCRF4XX
//   (X.25) over everything after the magic byte plus the message's CRC_EXTRA, little endian.
//   Signed frames (incompat flag 0x01) are not supported and are dropped by the parser.
// - v1: 0xFE, len, seq, sysid, compid, msgid (1 byte), payload, CRC as above.
// All multi-byte fields are little endian. No state shared between instances; not
// thread-safe per instance.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace swarmplan::mavlink {

/// CRC-16/MCRF4XX (X.25 as MAVLink uses it): init 0xFFFF, reflected polynomial 0x8408, no
/// final XOR. crcX25("123456789") == 0x6F91.
[[nodiscard]] std::uint16_t crcX25(const std::uint8_t* data, std::size_t size,
                                   std::uint16_t crc = 0xFFFF);
/// Adds one byte to a running CRC.
[[nodiscard]] std::uint16_t crcX25Accumulate(std::uint8_t byte, std::uint16_t crc);

/// CRC_EXTRA of the messages this code knows (HEARTBEAT, MISSION_REQUEST, MISSION_COUNT,
/// MISSION_ACK, MISSION_REQUEST_INT, MISSION_ITEM_INT); nullopt for any other id.
[[nodiscard]] std::optional<std::uint8_t> crcExtra(std::uint32_t messageId);

struct MavlinkFrame {
  int version = 2;  ///< 1 or 2
  std::uint8_t sequence = 0;
  std::uint8_t systemId = 0;
  std::uint8_t componentId = 0;
  std::uint32_t messageId = 0;  ///< < 256 for v1, < 2^24 for v2
  /// The payload as the message's full length (decoders pad truncated v2 payloads with zeros).
  std::vector<std::uint8_t> payload;
};

/// The frame's bytes on the wire. Throws std::invalid_argument for an unknown message id, a
/// v1 id >= 256 or a payload longer than 255 bytes.
[[nodiscard]] std::vector<std::uint8_t> encodeFrame(const MavlinkFrame& frame);

/// A stream parser: feed it received bytes (any split), get whole frames whose CRC checks.
/// Bytes before a magic byte, frames of unknown message ids (their CRC cannot be checked),
/// signed frames and frames with a bad CRC are skipped; parsing resumes at the next magic.
class FrameParser {
 public:
  /// Appends `size` bytes and returns the frames completed by them, in order.
  std::vector<MavlinkFrame> push(const std::uint8_t* data, std::size_t size);
  /// The frames of one UDP datagram, which holds whole frames (MAVLink over UDP never splits
  /// one): a frame cut short and garbage are dropped with the datagram instead of waiting for
  /// bytes that will not come, so that a garbage byte that looks like the start of a long
  /// frame cannot swallow the frames of the datagrams after it. Bytes kept by push() before
  /// are dropped too.
  std::vector<MavlinkFrame> pushDatagram(const std::uint8_t* data, std::size_t size);
  /// Frames skipped so far because of a bad CRC.
  [[nodiscard]] std::size_t crcErrors() const { return crcErrors_; }

 private:
  std::vector<MavlinkFrame> parse(bool wholeDatagram);
  std::vector<std::uint8_t> buffer_;
  std::size_t crcErrors_ = 0;
};

}  // namespace swarmplan::mavlink
