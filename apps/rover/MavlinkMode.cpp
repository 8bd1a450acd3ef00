#include "MavlinkMode.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/mavlink/MissionItems.hpp"
#include "swarmplan/mavlink/MissionUploader.hpp"
#include "swarmplan/mavlink/UdpLink.hpp"

namespace swarmplan::rover {

namespace {

std::chrono::milliseconds milliseconds(const std::string& option, double seconds) {
  if (!(std::isfinite(seconds) && seconds > 0.0 && seconds <= 3600.0))
    throw InputError(option + ": must be a number of seconds in (0, 3600]");
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

int roverIndex(const std::string& text) {
  std::size_t used = 0;
  int rover = -1;
  try {
    rover = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || rover < 0)
    throw InputError("--rover '" + text + "': --mavlink expects a rover index >= 0");
  return rover;
}

}  // namespace

void addMavlinkOptions(CLI::App& app, MavlinkArgs& args) {
  app.add_option("--mavlink", args.endpoint,
                 "MAVLink mode: upload the rover's route as a mission to the vehicle at "
                 "udp:HOST:PORT (needs --plan, --rover I, and --datum unless the plan has one)");
  args.speedOpt = app.add_option(
      "--speed", args.speed,
      "MAVLink: ground speed in m/s, sent as a DO_CHANGE_SPEED item (default: none)");
  app.add_option("--timeout", args.timeoutSeconds,
                 "MAVLink: seconds to wait for each request or the final ACK")
      ->capture_default_str();
  app.add_option("--retries", args.retries,
                 "MAVLink: MISSION_COUNT resends (and silent timeouts) before giving up")
      ->capture_default_str();
  app.add_option("--heartbeat-timeout", args.heartbeatSeconds,
                 "MAVLink: seconds to wait for the vehicle's HEARTBEAT per try")
      ->capture_default_str();
  app.add_option("--heartbeat-tries", args.heartbeatTries,
                 "MAVLink: HEARTBEATs sent while looking for the vehicle")
      ->capture_default_str();
}

int runMavlinkMode(const RoverArgs& common, const MavlinkArgs& args) {
  // Everything is checked before the first datagram.
  const mavlink::UdpEndpoint endpoint = mavlink::parseUdpEndpoint(args.endpoint);
  if (common.plan.empty()) throw InputError("--mavlink needs --plan plan.json");
  if (common.rover.empty()) throw InputError("--mavlink needs --rover I");
  const int rover = roverIndex(common.rover);
  std::optional<Datum> datum;
  if (!common.datum.empty()) datum = parseDatum(common.datum);
  if (args.retries < 0 || args.retries > 100) throw InputError("--retries: must be in 0..100");
  if (args.heartbeatTries < 1 || args.heartbeatTries > 100)
    throw InputError("--heartbeat-tries: must be in 1..100");
  mavlink::UploadOptions options;
  options.requestTimeout = milliseconds("--timeout", args.timeoutSeconds);
  options.heartbeatTimeout = milliseconds("--heartbeat-timeout", args.heartbeatSeconds);
  options.retries = args.retries;
  options.heartbeatTries = args.heartbeatTries;
  std::optional<double> speed;
  if (args.speedOpt != nullptr && args.speedOpt->count() > 0) speed = args.speed;

  const Plan plan = planFromJson(readTextFile(common.plan), common.plan);
  // A plan of a geographic field carries its datum (docs/EXPORT.md); --datum overrides it.
  if (!datum) datum = plan.datum;
  if (!datum)
    throw InputError(
        "--mavlink needs --datum LAT,LON[,ALT] (the WGS84 position of the field "
        "origin; plans of geographic fields carry their own)");
  const RoverRoute* route = nullptr;
  for (const RoverRoute& r : plan.routes)
    if (r.rover == rover) route = &r;
  if (route == nullptr)
    throw InputError("--rover " + common.rover + ": no such rover in " + common.plan + " (it has " +
                     std::to_string(plan.routes.size()) + ")");
  const std::vector<mavlink::MissionItemInt> items =
      mavlink::missionItems(route->waypoints, LocalTangentPlane(*datum), speed);

  mavlink::UdpLink link(endpoint);
  mavlink::MissionUploader uploader(link, options);
  const mavlink::UploadResult result = uploader.upload(items);
  if (!result.ok()) {
    std::cerr << "swarmplan-rover: upload failed: " << result.message << "\n";
    return 1;
  }
  std::cout << "uploaded rover " << rover << " (" << route->waypoints.size() << " waypoints, "
            << items.size() << " mission items) to " << args.endpoint << ": " << result.message
            << "; " << result.countsSent << " MISSION_COUNT, " << result.itemsSent
            << " MISSION_ITEM_INT sent\n";
  return 0;
}

}  // namespace swarmplan::rover
