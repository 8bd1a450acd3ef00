#include "swarmplan/mavlink/MavlinkFrame.hpp"

#include <stdexcept>
#include <string>

namespace swarmplan::mavlink {

namespace {
constexpr std::uint8_t kMagicV1 = 0xFE;
constexpr std::uint8_t kMagicV2 = 0xFD;
constexpr std::size_t kHeaderV1 = 6;   // magic, len, seq, sysid, compid, msgid
constexpr std::size_t kHeaderV2 = 10;  // magic, len, incompat, compat, seq, sysid, compid, msgid x3
constexpr std::uint8_t kIncompatSigned = 0x01;
constexpr std::size_t kSignatureLength = 13;

// Full payload lengths (base fields plus the mission_type extension) of the known messages.
std::size_t fullLength(std::uint32_t id) {
  switch (id) {
    case 0:
      return 9;
    case 40:
      return 5;
    case 44:
      return 5;
    case 47:
      return 4;
    case 51:
      return 5;
    case 73:
      return 38;
    default:
      return 0;
  }
}
}  // namespace

std::uint16_t crcX25Accumulate(std::uint8_t byte, std::uint16_t crc) {
  std::uint8_t tmp = byte ^ static_cast<std::uint8_t>(crc & 0xFF);
  tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
}

std::uint16_t crcX25(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) crc = crcX25Accumulate(data[i], crc);
  return crc;
}

std::optional<std::uint8_t> crcExtra(std::uint32_t id) {
  switch (id) {
    case 0:
      return 50;  // HEARTBEAT
    case 40:
      return 230;  // MISSION_REQUEST
    case 44:
      return 221;  // MISSION_COUNT
    case 47:
      return 153;  // MISSION_ACK
    case 51:
      return 196;  // MISSION_REQUEST_INT
    case 73:
      return 38;  // MISSION_ITEM_INT
    default:
      return std::nullopt;
  }
}

std::vector<std::uint8_t> encodeFrame(const MavlinkFrame& f) {
  const auto extra = crcExtra(f.messageId);
  if (!extra)
    throw std::invalid_argument("MAVLink: no CRC_EXTRA for message " + std::to_string(f.messageId));
  if (f.payload.size() > 255) throw std::invalid_argument("MAVLink: payload longer than 255 bytes");
  std::vector<std::uint8_t> out;
  std::size_t length = f.payload.size();
  if (f.version == 1) {
    if (f.messageId > 255) throw std::invalid_argument("MAVLink 1: message id above 255");
    out = {kMagicV1,      static_cast<std::uint8_t>(length),     f.sequence, f.systemId,
           f.componentId, static_cast<std::uint8_t>(f.messageId)};
  } else {
    if (f.messageId > 0xFFFFFF) throw std::invalid_argument("MAVLink 2: message id above 2^24");
    // Trailing zero bytes are not sent; at least one payload byte stays.
    while (length > 1 && f.payload[length - 1] == 0) --length;
    out = {kMagicV2,
           static_cast<std::uint8_t>(length),
           0,
           0,
           f.sequence,
           f.systemId,
           f.componentId,
           static_cast<std::uint8_t>(f.messageId & 0xFF),
           static_cast<std::uint8_t>((f.messageId >> 8) & 0xFF),
           static_cast<std::uint8_t>((f.messageId >> 16) & 0xFF)};
  }
  out.insert(out.end(), f.payload.begin(), f.payload.begin() + static_cast<long>(length));
  std::uint16_t crc = crcX25(out.data() + 1, out.size() - 1);
  crc = crcX25Accumulate(*extra, crc);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

std::vector<MavlinkFrame> FrameParser::push(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  return parse(false);
}

std::vector<MavlinkFrame> FrameParser::pushDatagram(const std::uint8_t* data, std::size_t size) {
  buffer_.assign(data, data + size);
  std::vector<MavlinkFrame> frames = parse(true);
  buffer_.clear();
  return frames;
}

std::vector<MavlinkFrame> FrameParser::parse(bool wholeDatagram) {
  std::vector<MavlinkFrame> frames;
  std::size_t at = 0;
  while (at < buffer_.size()) {
    const std::uint8_t magic = buffer_[at];
    if (magic != kMagicV1 && magic != kMagicV2) {
      ++at;
      continue;
    }
    const bool v2 = magic == kMagicV2;
    const std::size_t header = v2 ? kHeaderV2 : kHeaderV1;
    if (buffer_.size() - at < 2) {  // need the length byte
      if (!wholeDatagram) break;
      ++at;
      continue;
    }
    const std::size_t length = buffer_[at + 1];
    const bool isSigned =
        v2 && buffer_.size() - at >= 3 && (buffer_[at + 2] & kIncompatSigned) != 0;
    const std::size_t total = header + length + 2 + (isSigned ? kSignatureLength : 0);
    if (buffer_.size() - at < total) {
      if (!wholeDatagram) break;  // wait for the rest
      ++at;                       // the rest will not come: resynchronise at the next magic byte
      continue;
    }
    const std::uint8_t* p = buffer_.data() + at;
    MavlinkFrame f;
    f.version = v2 ? 2 : 1;
    if (v2) {
      f.sequence = p[4];
      f.systemId = p[5];
      f.componentId = p[6];
      f.messageId = static_cast<std::uint32_t>(p[7]) | (static_cast<std::uint32_t>(p[8]) << 8) |
                    (static_cast<std::uint32_t>(p[9]) << 16);
    } else {
      f.sequence = p[2];
      f.systemId = p[3];
      f.componentId = p[4];
      f.messageId = p[5];
    }
    const auto extra = crcExtra(f.messageId);
    bool good = extra.has_value() && !isSigned;
    if (good) {
      std::uint16_t crc = crcX25(p + 1, header - 1 + length);
      crc = crcX25Accumulate(*extra, crc);
      const std::uint16_t sent =
          static_cast<std::uint16_t>(p[header + length] | (p[header + length + 1] << 8));
      if (crc != sent) {
        good = false;
        ++crcErrors_;
      }
    }
    if (!good) {
      // Not a frame we can trust: resynchronise at the next magic byte after this one.
      ++at;
      continue;
    }
    f.payload.assign(p + header, p + header + length);
    if (f.payload.size() < fullLength(f.messageId)) f.payload.resize(fullLength(f.messageId), 0);
    frames.push_back(std::move(f));
    at += total;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(at));
  return frames;
}

}  // namespace swarmplan::mavlink
