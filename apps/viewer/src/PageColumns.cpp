#include "PageColumns.hpp"

#include <zlib.h>

#include <cstring>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::viewer {

namespace {

constexpr char kMagic[4] = {'S', 'P', 'V', '1'};

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffU));
}

std::uint32_t getU32(const std::string& in, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |=
        static_cast<std::uint32_t>(static_cast<unsigned char>(in[at + static_cast<std::size_t>(i)]))
        << (8 * i);
  return v;
}

std::string inflateAll(const std::string& in, const std::string& source) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw InputError(source + ": cannot start zlib");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = static_cast<uInt>(in.size());
  std::string out;
  char buffer[1 << 16];
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - z.avail_out);
    if (rc == Z_BUF_ERROR && z.avail_in == 0) break;
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) throw InputError(source + ": truncated or corrupt (zlib)");
  return out;
}

}  // namespace

void PageColumns::add(const std::string& name, std::vector<std::int32_t> values, bool delta) {
  if (columns_.count(name) == 0) order_.push_back(name);
  columns_[name] = Column{std::move(values), delta};
}

const std::vector<std::int32_t>& PageColumns::column(const std::string& name) const {
  const auto it = columns_.find(name);
  if (it == columns_.end()) throw InputError(source_ + ": no column '" + name + "'");
  return it->second.values;
}

std::string PageColumns::bytes() const {
  nlohmann::json header = header_;
  header["columns"] = nlohmann::json::array();
  for (const std::string& name : order_)
    header["columns"].push_back({{"name", name},
                                 {"n", columns_.at(name).values.size()},
                                 {"delta", columns_.at(name).delta}});
  const std::string text = header.dump();
  std::string out(kMagic, 4);
  putU32(out, static_cast<std::uint32_t>(text.size()));
  out += text;
  while (out.size() % 4 != 0) out.push_back('\0');
  for (const std::string& name : order_) {
    const Column& c = columns_.at(name);
    std::int32_t previous = 0;
    for (const std::int32_t v : c.values) {
      const std::int32_t w = c.delta
                                 ? static_cast<std::int32_t>(static_cast<std::uint32_t>(v) -
                                                             static_cast<std::uint32_t>(previous))
                                 : v;
      previous = v;
      putU32(out, static_cast<std::uint32_t>(w));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(out.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size,
                reinterpret_cast<const Bytef*>(out.data()), static_cast<uLong>(out.size()),
                6) == Z_OK &&
      size < out.size()) {
    packed.resize(size);
    return packed;
  }
  return out;
}

PageColumns PageColumns::parse(const std::string& input, const std::string& source) {
  const std::string bytes = input.size() >= 4 && std::memcmp(input.data(), kMagic, 4) == 0
                                ? input
                                : inflateAll(input, source);
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 4) != 0)
    throw InputError(source + ": not a swarmplan replay container");
  const std::size_t length = getU32(bytes, 4);
  if (8 + length > bytes.size()) throw InputError(source + ": truncated header");
  PageColumns out;
  out.source_ = source;
  try {
    out.header_ = nlohmann::json::parse(bytes.substr(8, length));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": header: " + e.what());
  }
  std::size_t at = 8 + length;
  at += (4 - at % 4) % 4;
  if (!out.header_.is_object() || !out.header_.contains("columns") ||
      !out.header_["columns"].is_array())
    throw InputError(source + ": header has no columns");
  for (const auto& c : out.header_["columns"]) {
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || !c.contains("n") ||
        !c["n"].is_number_unsigned())
      throw InputError(source + ": malformed column entry");
    const std::size_t n = c["n"].get<std::size_t>();
    if (n > (bytes.size() - at) / 4)
      throw InputError(source + ": truncated column '" + c["name"].get<std::string>() + "'");
    Column column;
    column.delta = c.value("delta", false);
    column.values.resize(n);
    std::uint32_t running = 0;
    for (std::size_t i = 0; i < n; ++i, at += 4) {
      const std::uint32_t v = getU32(bytes, at);
      running = column.delta ? running + v : v;
      column.values[i] = static_cast<std::int32_t>(running);
    }
    const std::string name = c["name"].get<std::string>();
    out.order_.push_back(name);
    out.columns_[name] = std::move(column);
  }
  if (at != bytes.size())
    throw InputError(source + ": " + std::to_string(bytes.size() - at) +
                     " bytes after the last column");
  out.header_.erase("columns");
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                            (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                            static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace swarmplan::viewer
