// interop_peer: one side of a cross-vendor interoperability check. A writer
// writes the deterministic samples of fixtures.cpp; a reader checks that it
// received exactly those, bit for bit, and exits 0 only then. Run a reader
// and a writer (any stacks) on the same --domain; see run_pair.sh.
//
//   interop_peer --dds fast|cyclone --role writer|reader --type <IdlTypeName|all>
//                --case values|keyed|dispose|late-join|demo --domain N --timeout-s S
//
// Exit codes: 0 success, 1 check failed, 2 usage or set-up error, 3 the
// watchdog ended a run that overran --timeout-s.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <thread>

#include "peer_roles.hpp"

namespace mvip::interop {
namespace {

using RunFn = int (*)(bus::Participant&, const PeerOptions&, PeerContext&);

template <class T>
int run_role(bus::Participant& p, const bus::Topic<T>& topic, const PeerOptions& o, PeerContext& ctx) {
  return o.writer ? run_writer(p, topic, o, ctx) : run_reader(p, topic, o, ctx);
}

struct TypeEntry {
  const char* name;
  RunFn run;
  bool keyed;
  bus::QosProfile profile;
};

#define MVIP_TYPE_ENTRY(T, FIELDS)                                                                    \
  TypeEntry{#T, [](bus::Participant& p, const PeerOptions& o, PeerContext& c) {                       \
              return run_role(p, bus::topics::k##T, o, c);                                             \
            },                                                                                         \
            keyed<msg::T>(), bus::topics::k##T.spec.profile},
const std::vector<TypeEntry>& all_types() {
  static const std::vector<TypeEntry> entries = {MVIP_MESSAGE_TYPES(MVIP_TYPE_ENTRY)};
  return entries;
}
#undef MVIP_TYPE_ENTRY

// Why `t` cannot run case `c` ("" when it can).
std::string unfit(const TypeEntry& t, Case c) {
  if ((c == Case::kKeyed || c == Case::kDispose) && !t.keyed) return std::string(t.name) + " has no key";
  if (c == Case::kLateJoin && bus::qos_for(t.profile).durability != bus::Durability::kTransientLocal)
    return std::string(t.name) + " is on the volatile profile " + bus::to_string(t.profile);
  return "";
}

std::string type_names() {
  std::string s = "all";
  for (const auto& t : all_types()) s += std::string(", ") + t.name;
  return s;
}

std::string check_type(const std::string& text) {
  const std::string name = text.starts_with("mvip::") ? text.substr(6) : text;
  if (name == "all") return "";
  for (const auto& t : all_types())
    if (name == t.name) return "";
  return "unknown type '" + text + "': valid values are " + type_names();
}

// Ends the process if a run (or a middleware teardown) overruns the bound.
void start_watchdog(Clock::time_point deadline) {
  std::thread([deadline] {
    std::this_thread::sleep_until(deadline);
    std::fputs("interop_peer: TIMEOUT: the run overran --timeout-s\n", stderr);
    std::_Exit(3);
  }).detach();
}

int run(const PeerOptions& o, const std::string& type, std::uint32_t domain) {
  std::vector<const TypeEntry*> chosen;
  const std::string name = type.starts_with("mvip::") ? type.substr(6) : type;
  for (const auto& t : all_types()) {
    if (name != "all" && name != t.name) continue;
    if (const auto why = unfit(t, o.kase); !why.empty()) {
      if (name != "all") throw std::invalid_argument("case '" + std::string(to_string(o.kase)) + "': " + why);
      continue;  // `all` runs the types the case fits
    }
    chosen.push_back(&t);
  }
  auto config = bus::default_participant_config(o.writer ? "interop_writer" : "interop_reader", bus::to_string(o.stack));
  config.domain_id = domain;
  auto participant = bus::create_participant(config);
  PeerContext ctx;
  std::vector<int> codes(chosen.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < chosen.size(); ++i)
    threads.emplace_back([&, i] { codes[i] = chosen[i]->run(*participant, o, ctx); });
  for (auto& t : threads) t.join();
  return codes.empty() ? 0 : *std::max_element(codes.begin(), codes.end());
}

}  // namespace
}  // namespace mvip::interop

int main(int argc, char** argv) {
  using namespace mvip;
  using namespace mvip::interop;
  CLI::App app{"One side of a Fast DDS / Cyclone DDS interoperability check"};
  std::string dds, role, type, kase = "values", dispose_check = "strict";
  std::uint32_t domain = 0;
  double timeout_s = 10.0;
  PeerOptions o;
  bool list = false;
  app.add_flag("--list-types", list, "print the message types, one per line, and exit");
  app.add_option("--dds", dds, "DDS stack: fast or cyclone")->check([](const std::string& s) {
    try {
      bus::parse_stack(s);
      return std::string();
    } catch (const bus::BusError& e) {
      return std::string(e.what());
    }
  });
  app.add_option("--role", role, "writer or reader")->check(CLI::IsMember({"writer", "reader"}));
  app.add_option("--type", type, "IDL type name (e.g. SensorFrame) or all")->check(check_type);
  app.add_option("--case", kase, "values, keyed, dispose, late-join or demo")->check([](const std::string& s) {
    return parse_case(s) ? std::string() : "unknown case '" + s + "': valid values are values, keyed, dispose, late-join, demo";
  });
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--timeout-s", timeout_s, "hard bound on the whole run")->check(CLI::Range(0.5, 600.0));
  app.add_option("--dispose-check", dispose_check,
                 "reader: strict (disposals must arrive for the right instance) or tolerant (reported only)")
      ->check(CLI::IsMember({"strict", "tolerant"}));
  app.add_flag("--demo", o.demo, "reader: print every sample received");
  app.add_option("--linger-s", o.linger_s, "reader: keep the participant this long after success")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--sync-dir", o.sync_dir,
                 "directory shared by a reader and a writer: the reader reports its matches there, the writer "
                 "waits for them before writing")
      ->check(CLI::ExistingDirectory);
  CLI11_PARSE(app, argc, argv);
  if (list) {
    for (const auto& t : all_types()) std::puts(t.name);
    return 0;
  }
  if (dds.empty() || role.empty() || type.empty()) {
    std::fputs("interop_peer: --dds, --role and --type are required (see --help)\n", stderr);
    return 2;
  }
  o.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  start_watchdog(o.deadline);
  try {
    o.stack = bus::parse_stack(dds);
    o.writer = role == "writer";
    o.kase = *parse_case(kase);
    o.dispose_check = dispose_check == "strict" ? DisposeCheck::kStrict : DisposeCheck::kTolerant;
    return run(o, type, domain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "interop_peer: %s\n", e.what());
    return 2;
  }
}
