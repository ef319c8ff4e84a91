#include "bench_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace mvip::latency {

namespace {

using nlohmann::json;

const json& field(const json& doc, const std::string& key, const std::string& what) {
  if (!doc.is_object() || !doc.contains(key)) throw std::invalid_argument("incomplete result (" + what + "): no '" + key + "'");
  return doc.at(key);
}

std::string tag(const json& doc, const std::string& key, const std::string& what) {
  return field(field(doc, "tags", what), key, what + " tags").get<std::string>();
}

double us(const json& summary, const char* key, const std::string& what) {
  return field(summary, key, what).get<double>() / 1000.0;
}

std::string cpu_cell(const json& loop, const std::string& what, double& total) {
  std::string cell;
  total = 0.0;
  for (const auto& p : field(loop, "cpu", what)) {
    const double percent = field(p, "percent", what + " cpu").get<double>();
    const std::string name = field(p, "name", what + " cpu").get<std::string>();
    cell += (cell.empty() ? "" : ", ") + (percent < 0 ? name + " gone" : fmt::format("{} {:.0f}", name, percent));
    if (percent > 0) total += percent;
  }
  if (cell.empty()) throw std::invalid_argument("incomplete result (" + what + "): no process in 'cpu'");
  return cell;
}

std::string loop_row(const json& r) {
  const std::string what = "loop result";
  const std::string config = tag(r, "stack", what) + " | " + tag(r, "placement", what) + " | " +
                             tag(r, "scheduling", what) + " | " + tag(r, "transport", what);
  if (r.contains("error")) {  // the configuration ran but measured nothing: say why, in the row
    std::string why = r.at("error").get<std::string>();
    std::replace(why.begin(), why.end(), '|', '/');
    return "| " + config + " | 0 | failed | failed | failed | failed | failed | " + why + " | n/a |";
  }
  const json& l = field(r, "latency", what);
  double total = 0.0;
  const std::string cpu = cpu_cell(r, what, total);
  return fmt::format("| {} | {} | {:.0f} | {:.0f} | {:.0f} | {:.0f} | {:.1e} | {} | {:.0f} |", config,
                     field(l, "count", what).get<std::uint64_t>(), us(l, "p50_ns", what), us(l, "p99_ns", what),
                     us(l, "p99_9_ns", what), us(l, "max_ns", what), field(r, "miss_ratio", what).get<double>(), cpu,
                     total);
}

std::string floor_row(const json& r) {
  const std::string kind = r.at("kind").get<std::string>();
  const std::string what = kind + " result";
  const std::string name = kind == "ddsperf" ? "`ddsperf ping`/`pong`"
                                             : "mvip-latency pingpong " + field(r, "layer", what).get<std::string>();
  if (r.contains("error")) {
    std::string why = r.at("error").get<std::string>();
    std::replace(why.begin(), why.end(), '|', '/');
    return "| " + name + " | " + tag(r, "stack", what) + " | " + tag(r, "transport", what) +
           " | failed | failed | failed | failed | " + why + " |";
  }
  const json& rtt = field(r, "round_trip", what);
  // ddsperf prints no p99.9 (only per-second p99s).
  const std::string p999 = rtt.contains("p99_9_ns") ? fmt::format("{:.1f}", us(rtt, "p99_9_ns", what)) : "n/a";
  return fmt::format("| {} | {} | {} | {:.1f} | {:.1f} | {} | {:.1f} | {:.1f} |", name, tag(r, "stack", what),
                     tag(r, "transport", what), us(rtt, "p50_ns", what), us(rtt, "p99_ns", what), p999,
                     us(rtt, "max_ns", what), us(rtt, "p50_ns", what) / 2.0);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::string markdown_tables(const std::vector<json>& results) {
  std::ostringstream loops, floors;
  int loop_rows = 0;
  for (const auto& r : results) {
    const std::string kind = field(r, "kind", "a result").get<std::string>();
    if (kind == "loop") {
      loops << loop_row(r) << "\n";
      ++loop_rows;
    } else if (kind == "ping" || kind == "ddsperf") {
      floors << floor_row(r) << "\n";
    } else {
      throw std::invalid_argument("unknown result kind '" + kind + "'");
    }
  }
  if (loop_rows == 0) throw std::invalid_argument("no loop result: nothing to tabulate");
  return "| stack | placement | scheduling | transport | samples | p50 us | p99 us | p99.9 us | max us | miss ratio "
         "| CPU % of one core per process | CPU total % |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
         loops.str() +
         "\nVendor floor and our seam, loop stopped (round trip of one sample; one hop = half of it):\n\n"
         "| measurement | stack | transport | rtt p50 us | rtt p99 us | rtt p99.9 us | rtt max us | one hop p50 us |\n"
         "|---|---|---|---|---|---|---|---|\n" +
         floors.str();
}

json ddsperf_summary(const std::string& text) {
  static const std::regex line(R"(50% ([0-9.]+)us 90% [0-9.]+us 99% ([0-9.]+)us max ([0-9.]+)us cnt ([0-9]+))");
  std::vector<double> p50, p99;
  double max_us = 0.0;
  std::uint64_t count = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), line), end; it != end; ++it) {
    p50.push_back(std::stod((*it)[1]));
    p99.push_back(std::stod((*it)[2]));
    max_us = std::max(max_us, std::stod((*it)[3]));
    count += std::stoull((*it)[4]);
  }
  if (p50.empty()) throw std::invalid_argument("no ddsperf statistics line (\"50% ...us 90% ... cnt N\") in the output");
  const auto ns = [](double v) { return static_cast<std::uint64_t>(v * 1000.0); };
  return {{"kind", "ddsperf"},
          {"seconds", p50.size()},
          {"round_trip", {{"count", count}, {"p50_ns", ns(median(p50))}, {"p99_ns", ns(median(p99))}, {"max_ns", ns(max_us)}}}};
}

}  // namespace mvip::latency
