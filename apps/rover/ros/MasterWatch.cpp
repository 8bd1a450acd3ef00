#include "MasterWatch.hpp"

#include <ros/master.h>
#include <ros/network.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <chrono>
#include <map>
#include <optional>
#include <set>

namespace swarmplan::ros1 {

namespace {

using XmlRpc::XmlRpcValue;

/// The master's pid, or nullopt when it does not answer.
std::optional<int> masterPid() {
  XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false)) return std::nullopt;
  if (payload.getType() != XmlRpcValue::TypeInt) return std::nullopt;
  return static_cast<int>(payload);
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

MasterWatch::MasterWatch(double period) : period_(period), thread_([this] { run(); }) {}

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
  std::optional<int> known = masterPid();
  bool up = known.has_value();
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (wake_.wait_for(lock, std::chrono::duration<double>(period_), [this] { return stop_; }))
        return;
    }
    const std::optional<int> pid = masterPid();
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
