#include "MasterWatch.hpp"

#include <ros/master.h>
#include <ros/network.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>

namespace swarmplan::ros1 {

namespace {

using XmlRpc::XmlRpcValue;

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

/// The integers (<i4> or <int>) of an XML-RPC answer, in order.
std::vector<long> integersOf(const std::string& xml) {
  std::vector<long> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t i4 = xml.find("<i4>", at), in = xml.find("<int>", at);
    const std::size_t open = std::min(i4, in);
    if (open == std::string::npos) break;
    const std::size_t start = open + (open == i4 ? 4 : 5);
    char* end = nullptr;
    const long v = std::strtol(xml.c_str() + start, &end, 10);
    if (end == xml.c_str() + start) break;
    out.push_back(v);
    at = static_cast<std::size_t>(end - xml.c_str());
  }
  return out;
}

/// The master's pid, or nullopt when it does not answer within `timeout` seconds of wall time.
/// The call is made here, on a socket with a deadline, not through ros::master::execute, which
/// waits for ever on a master that holds the connection without answering (a stopped process,
/// or a link to its machine that dropped without a reset), so that such a master is reported
/// gone and the watch's thread can always be joined.
std::optional<int> masterPid(double timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout));
  auto msLeft = [&] {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    return static_cast<int>(std::max<long long>(0, left.count()));
  };
  const std::string host = ros::master::getHost();
  const std::string port = std::to_string(ros::master::getPort());
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found) return std::nullopt;
  std::unique_ptr<addrinfo, decltype(&freeaddrinfo)> addresses(found, &freeaddrinfo);
  // The first of the host's addresses that takes the connection (a name can resolve to an
  // IPv6 address the master does not listen on before its IPv4 one).
  struct Socket {
    int fd = -1;
    ~Socket() {
      if (fd >= 0) ::close(fd);
    }
  } connection;
  pollfd p{};
  for (const addrinfo* a = found; a && connection.fd < 0; a = a->ai_next) {
    const int fd =
        ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    Socket attempt{fd};
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0 && errno != EINPROGRESS) continue;
    p = {fd, POLLOUT, 0};
    if (::poll(&p, 1, msLeft()) != 1) return std::nullopt;  // out of time
    int error = 0;
    socklen_t length = sizeof error;
    if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) != 0 || error != 0) continue;
    connection.fd = std::exchange(attempt.fd, -1);
  }
  if (connection.fd < 0) return std::nullopt;
  const int fd = connection.fd;
  const std::string body =
      "<?xml version=\"1.0\"?><methodCall><methodName>getPid</methodName><params><param><value>"
      "<string>" +
      xmlEscaped(ros::this_node::getName()) + "</string></value></param></params></methodCall>";
  const std::string request =
      "POST / HTTP/1.0\r\nUser-Agent: swarmplan-rover\r\nHost: " + host +
      "\r\nContent-Type: text/xml\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" +
      body;
  for (std::size_t sent = 0; sent < request.size();) {
    p = {fd, POLLOUT, 0};
    if (::poll(&p, 1, msLeft()) != 1) return std::nullopt;
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return std::nullopt;
    sent += static_cast<std::size_t>(n);
  }
  std::string answer;
  char buffer[4096];
  while (answer.find("</methodResponse>") == std::string::npos) {
    p = {fd, POLLIN, 0};
    if (::poll(&p, 1, msLeft()) != 1) return std::nullopt;
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return std::nullopt;
    answer.append(buffer, static_cast<std::size_t>(n));
    if (answer.size() > (1u << 16)) return std::nullopt;
  }
  // [code, status message, pid]: the first integer is the code, the last the pid.
  const std::vector<long> numbers = integersOf(answer);
  if (numbers.size() < 2 || numbers.front() != 1) return std::nullopt;
  return static_cast<int>(numbers.back());
}

/// Calls this node's own slave API (roscpp answers it on its XML-RPC thread); the payload of a
/// successful [code, message, payload] answer, or throws.
XmlRpcValue callSelf(const std::string& method, XmlRpcValue args) {
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port))
    throw std::runtime_error("this node's XML-RPC URI does not parse");
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpcValue result;
  const bool sent = client.execute(method.c_str(), args, result);
  client.close();
  if (!sent || result.getType() != XmlRpcValue::TypeArray || result.size() != 3 ||
      static_cast<int>(result[0]) != 1)
    throw std::runtime_error("this node's " + method + " did not answer");
  return result[2];
}

/// [[topic, type], ...] of a getPublications or getSubscriptions answer.
std::vector<std::pair<std::string, std::string>> topicsOf(XmlRpcValue list) {
  std::vector<std::pair<std::string, std::string>> out;
  for (int i = 0; i < list.size(); ++i)
    out.emplace_back(static_cast<std::string>(list[i][0]), static_cast<std::string>(list[i][1]));
  return out;
}

/// Registers every publisher and subscription of this node with the master; a line saying
/// what was registered, or throws with what failed.
std::string reregister() {
  const std::string me = ros::this_node::getName();
  const std::string api = ros::XMLRPCManager::instance()->getServerURI();
  XmlRpcValue self;
  self[0] = me;
  const auto publications = topicsOf(callSelf("getPublications", self));
  const auto subscriptions = topicsOf(callSelf("getSubscriptions", self));
  // The publishers each subscription is connected to now: [id, uri, direction, ...].
  std::map<std::string, std::set<std::string>> connected;
  XmlRpcValue bus = callSelf("getBusInfo", self);
  for (int i = 0; i < bus.size(); ++i)
    if (bus[i].size() >= 5 && static_cast<std::string>(bus[i][2]) == "i")
      connected[static_cast<std::string>(bus[i][4])].insert(static_cast<std::string>(bus[i][1]));

  for (const auto& [topic, type] : publications) {
    XmlRpcValue args, result, payload;
    args[0] = me;
    args[1] = topic;
    args[2] = type;
    args[3] = api;
    if (!ros::master::execute("registerPublisher", args, result, payload, false))
      throw std::runtime_error("registerPublisher " + topic + " failed");
  }
  for (const auto& [topic, type] : subscriptions) {
    XmlRpcValue args, result, payload;
    args[0] = me;
    args[1] = topic;
    args[2] = type;
    args[3] = api;
    if (!ros::master::execute("registerSubscriber", args, result, payload, false))
      throw std::runtime_error("registerSubscriber " + topic + " failed");
    std::set<std::string> publishers = connected[topic];
    for (int i = 0; i < payload.size(); ++i)
      publishers.insert(static_cast<std::string>(payload[i]));
    XmlRpcValue update;
    update[0] = std::string("/master");
    update[1] = topic;
    update[2].setSize(0);
    int k = 0;
    for (const std::string& uri : publishers) update[2][k++] = uri;
    (void)callSelf("publisherUpdate", update);
  }
  return std::to_string(publications.size()) + " publishers and " +
         std::to_string(subscriptions.size()) + " subscriptions registered again";
}

}  // namespace

MasterWatch::MasterWatch(double period, double timeout)
    : period_(period), timeout_(timeout), thread_([this] { run(); }) {}

MasterWatch::~MasterWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::vector<MasterEvent> MasterWatch::takeEvents() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<MasterEvent> out;
  out.swap(events_);
  return out;
}

void MasterWatch::push(MasterEvent e) {
  std::lock_guard<std::mutex> lock(mutex_);
  events_.push_back(std::move(e));
}

void MasterWatch::run() {
  std::optional<int> known = masterPid(timeout_);
  bool up = known.has_value();
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (wake_.wait_for(lock, std::chrono::duration<double>(period_), [this] { return stop_; }))
        return;
    }
    const std::optional<int> pid = masterPid(timeout_);
    if (!pid) {
      if (up) push({MasterEvent::Kind::Lost, ""});
      up = false;
      continue;
    }
    if (up && known == pid) continue;
    if (up) push({MasterEvent::Kind::Lost, "restarted between two checks"});
    up = true;
    known = pid;
    try {
      push({MasterEvent::Kind::Back, reregister()});
    } catch (const std::exception& e) {
      push({MasterEvent::Kind::ReregisterFailed, e.what()});
    } catch (const XmlRpc::XmlRpcException& e) {
      push({MasterEvent::Kind::ReregisterFailed, "XML-RPC: " + e.getMessage()});
    }
  }
}

}  // namespace swarmplan::ros1
