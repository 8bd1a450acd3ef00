#include "swarmplan/mavlink/UdpLink.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::mavlink {

UdpEndpoint parseUdpEndpoint(const std::string& text) {
  const std::string prefix = "udp:";
  const auto bad = [&](const std::string& what) {
    return InputError("--mavlink '" + text + "': " + what + " (expected udp:HOST:PORT)");
  };
  if (text.rfind(prefix, 0) != 0) throw bad("unknown transport");
  const std::string rest = text.substr(prefix.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) throw bad("no host");
  UdpEndpoint e;
  e.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  std::size_t used = 0;
  try {
    e.port = std::stoi(port, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (port.empty() || used != port.size() || e.port < 1 || e.port > 65535)
    throw bad("port '" + port + "' is not in 1..65535");
  return e;
}

UdpLink::UdpLink(const UdpEndpoint& endpoint)
    : name_("udp:" + endpoint.host + ":" + std::to_string(endpoint.port)) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint.port);
  const int rc = ::getaddrinfo(endpoint.host.c_str(), port.c_str(), &hints, &found);
  if (rc != 0 || found == nullptr)
    throw InputError("--mavlink '" + name_ + "': cannot resolve '" + endpoint.host +
                     "': " + ::gai_strerror(rc));
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  const int connected = fd_ < 0 ? -1 : ::connect(fd_, found->ai_addr, found->ai_addrlen);
  const int error = errno;
  ::freeaddrinfo(found);
  if (connected != 0) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw InputError("--mavlink '" + name_ +
                     "': " + std::error_code(error, std::generic_category()).message());
  }
}

UdpLink::~UdpLink() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpLink::send(const std::vector<std::uint8_t>& bytes) {
  // A datagram lost here is what the protocol's retries are for; errors such as "connection
  // refused" (nothing listening yet) are therefore not fatal.
  (void)::send(fd_, bytes.data(), bytes.size(), 0);
}

std::optional<std::vector<std::uint8_t>> UdpLink::receive(std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready <= 0) return std::nullopt;
  // Read even when only an error is flagged: recv() clears it (ECONNREFUSED after a datagram
  // to a port nobody listens on), so that poll() waits again instead of spinning.
  std::vector<std::uint8_t> buffer(65536);
  const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT);
  if (n <= 0) return std::nullopt;
  buffer.resize(static_cast<std::size_t>(n));
  return buffer;
}

}  // namespace swarmplan::mavlink
