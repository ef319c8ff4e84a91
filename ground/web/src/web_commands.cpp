#include "web_commands.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "mvip/ground/mode_command.hpp"

namespace mvip::ground::web {

ParsedCommand parse_web_command(const std::string& body) {
  ParsedCommand c;
  const auto j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("command") || !j["command"].is_string()) {
    c.error = "the body must be JSON {\"command\": \"LEVITATE\" | \"ISOLATE\" | \"CALIBRATE\" | \"LOCK\" | \"ACK_FAULT\"}";
    return c;
  }
  c.name = j["command"].get<std::string>();
  if (c.name == "ACK_FAULT") {
    c.kind = msg::CommandKind::kAckFault;
    return c;
  }
  try {
    c.mode = parse_mode_name(c.name);
  } catch (const std::invalid_argument&) {
    c.error = "unknown command '" + c.name + "': valid commands are LEVITATE, ISOLATE, CALIBRATE, LOCK, ACK_FAULT";
  }
  return c;
}

CommandStart WebCommands::start(const std::string& body) {
  const auto parsed = parse_web_command(body);
  if (!parsed.error.empty()) return {false, parsed.name, 400, parsed.error};
  if (busy_.exchange(true)) return {false, parsed.name, 409, "a command is still running; wait for its final stage"};
  if (worker_.joinable()) worker_.join();
  // As `mvip-ground mode`: the mode's default goal timeout plus a margin.
  const auto wait = default_ack_wait(parsed.kind == msg::CommandKind::kAckFault ? msg::Mode::kLocked : parsed.mode, 0.0);
  worker_ = std::thread([this, parsed, wait] {
    try {
      const auto out = client_.command(parsed.kind, parsed.mode, 0.0, wait);
      spdlog::info("web console: {} {}{}", parsed.name, msg::to_string(out.final_stage), out.reason.empty() ? "" : ": " + out.reason);
    } catch (const std::exception& e) {
      spdlog::error("web console: {}: {}", parsed.name, e.what());
    }
    busy_ = false;
  });
  return {true, parsed.name, 202, ""};
}

}  // namespace mvip::ground::web
