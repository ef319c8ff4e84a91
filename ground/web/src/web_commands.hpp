// The command panel's commands: a page POSTs {"command": "LEVITATE"} (or
// ISOLATE, CALIBRATE, LOCK, ACK_FAULT); one command at a time runs on a
// worker thread through the CLI's CommandClient, whose acks every page then
// sees in the panel. Bad input is answered with a status and a reason and
// sends nothing.
#pragma once

#include <atomic>
#include <string>
#include <thread>

#include "mvip/ground/command_client.hpp"

namespace mvip::ground::web {

struct CommandStart {
  bool accepted = false;
  std::string name;  // as the panel shows it: "LEVITATE", "ACK_FAULT"
  int status = 202;  // HTTP status when refused: 400 bad input, 409 busy
  std::string message;
};

class WebCommands {
 public:
  WebCommands(bus::Participant& participant, std::string issuer) : client_(participant, std::move(issuer)) {}
  ~WebCommands() {
    if (worker_.joinable()) worker_.join();
  }
  CommandStart start(const std::string& body);
  bool busy() const { return busy_; }

 private:
  CommandClient client_;
  std::thread worker_;
  std::atomic<bool> busy_{false};
};

// {"command": NAME} -> (kind, mode), or a reason. DDS-free, for tests.
struct ParsedCommand {
  msg::CommandKind kind = msg::CommandKind::kModeChange;
  msg::Mode mode = msg::Mode::kLocked;
  std::string name;
  std::string error;  // non-empty: refused
};
ParsedCommand parse_web_command(const std::string& body);

}  // namespace mvip::ground::web
