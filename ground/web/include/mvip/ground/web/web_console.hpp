// mvip-ground serve: the web ground console. An HTTP + WebSocket server
// (127.0.0.1 unless told otherwise) serving the Open MCT application of
// ground/web/app with the MVIP plugins: the telemetry dictionary, live points
// over /ws, historical queries, limits, and the command panel, whose commands
// go through the same CommandClient as `mvip-ground mode`. A command needs
// the per-run token printed at start; reads need none.
#pragma once

#include <ostream>
#include <string>

#include "mvip/bus/participant.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::ground::web {

struct WebConsoleOptions {
  std::string address = "127.0.0.1";
  int port = 8090;             // 0: any free port (printed)
  std::string web_root;        // ground/web of the source tree unless set
  std::string archive;         // show this recording instead of the bus (commands off)
  double history_s = 600.0;    // live points kept per key for historical queries
  double duration_s = 0.0;     // 0: until SIGINT / SIGTERM
  std::string token;           // empty: a random one
  std::string issuer = "web-console";
};

// Runs until SIGINT/SIGTERM or the duration; `participant` may be null with
// an archive. Prints the URL (with the token) on `out` once listening.
int run_web_console(bus::Participant* participant, const core::PlatformConfig& platform,
                    const WebConsoleOptions& options, std::ostream& out, std::ostream& err);

}  // namespace mvip::ground::web
