// mvip-archive verify and diff.
#include <map>

#include "mvip/archive/field_text.hpp"
#include "mvip/archive/inspect.hpp"
#include "mvip/archive/typed_topics.hpp"

namespace mvip::archive {

namespace {

// Decodes `cdr` as the type of topic `name`; "" when it decodes, else why not.
std::string decode_problem(const std::string& name, std::span<const std::uint8_t> cdr) {
  try {
    with_topic(name, [&](const auto& topic) { bus::cdr::deserialize<message_of<decltype(topic)>>(cdr); });
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void verify_topic(ArchiveReader& archive, const TopicRow& t, VerifyReport& report) {
  const auto build_hash = idl_hash_of(t.type_name);
  if (build_hash.empty()) report.problems.push_back(t.name + ": type " + t.type_name + " is unknown to this build");
  else if (build_hash != t.idl_hash) report.problems.push_back(t.name + ": recorded with another IDL (hash " + t.idl_hash + ")");
  std::int64_t previous = 0, gaps = 0;
  archive.for_each(SampleFilter::of_topic(t.id), [&](const StoredSample& s) {
    ++report.samples;
    if (s.seq <= previous) report.problems.push_back(t.name + ": seq " + std::to_string(s.seq) + " repeats or goes back");
    if (s.seq > previous + 1) gaps += s.seq - previous - 1;
    previous = s.seq;
    if (auto why = decode_problem(t.name, s.cdr); !why.empty()) report.problems.push_back(t.name + ": sample id " + std::to_string(s.id) + ": " + why);
    return report.problems.size() < 20;  // enough to act on
  });
  if (gaps > 0) report.notes.push_back(t.name + ": " + std::to_string(gaps) + " samples missing from the seq numbering (drops)");
}

}  // namespace

VerifyReport verify(ArchiveReader& archive) {
  VerifyReport report;
  if (const auto integrity = archive.integrity_check(); integrity != "ok") {
    report.problems.push_back("SQLite integrity check: " + integrity);
    return report;
  }
  std::int64_t listed = 0;
  for (const auto& t : archive.topics()) {
    listed += t.samples;
    verify_topic(archive, t, report);
  }
  std::int64_t all = 0;
  archive.for_each(SampleFilter{}, [&](const StoredSample&) { return ++all, true; });
  if (all != listed) report.problems.push_back(std::to_string(all - listed) + " samples refer to no topic");
  const auto clean = archive.meta().find("closed_cleanly");
  if (clean == archive.meta().end() || clean->second != "true") {
    report.notes.push_back("not closed cleanly: the recording was interrupted; it holds every sample up to its last commit");
  }
  return report;
}

namespace {

using Blobs = std::vector<std::pair<std::int64_t, std::vector<std::uint8_t>>>;  // (seq, cdr)

Blobs load(ArchiveReader& archive, const TopicRow& t) {
  Blobs blobs;
  archive.for_each(SampleFilter::of_topic(t.id), [&](const StoredSample& s) {
    blobs.emplace_back(s.seq, std::vector<std::uint8_t>(s.cdr.begin(), s.cdr.end()));
    return true;
  });
  return blobs;
}

std::string first_field_difference(const std::string& name, const std::vector<std::uint8_t>& a,
                                   const std::vector<std::uint8_t>& b) {
  return with_topic(name, [&](const auto& topic) -> std::string {
    using T = message_of<decltype(topic)>;
    const auto fa = flatten(bus::cdr::deserialize<T>(a));
    const auto fb = flatten(bus::cdr::deserialize<T>(b));
    for (std::size_t i = 0; i < fa.size() && i < fb.size(); ++i) {
      if (fa[i].second != fb[i].second) {
        return "field " + std::string(bus::cdr::kTypeName<T>) + "." + fa[i].first + ": A \"" + fa[i].second +
               "\", B \"" + fb[i].second + "\"";
      }
    }
    return "the CDR bytes differ but every field is equal (encoding differs)";
  });
}

void diff_topic(ArchiveReader& a, const TopicRow& ta, ArchiveReader& b, const TopicRow& tb, DiffReport& report) {
  if (ta.type_name != tb.type_name) {
    report.differences.push_back(ta.name + ": type " + ta.type_name + " in A, " + tb.type_name + " in B");
    return;
  }
  const auto sa = load(a, ta);
  const auto sb = load(b, tb);
  for (std::size_t i = 0; i < sa.size() && i < sb.size(); ++i) {
    if (sa[i].second == sb[i].second) continue;
    std::string why;
    try {
      why = first_field_difference(ta.name, sa[i].second, sb[i].second);
    } catch (const std::exception& e) {
      why = std::string("a sample does not decode: ") + e.what();
    }
    report.differences.push_back(ta.name + ": sample #" + std::to_string(i + 1) + " (seq " + std::to_string(sa[i].first) +
                                 " in A, " + std::to_string(sb[i].first) + " in B) differs: " + why);
    return;
  }
  if (sa.size() != sb.size()) {
    report.differences.push_back(ta.name + ": " + std::to_string(sa.size()) + " samples in A, " +
                                 std::to_string(sb.size()) + " in B (the common ones are identical)");
    return;
  }
  report.identical_topics.push_back(ta.name + ": " + std::to_string(sa.size()) + " samples");
}

}  // namespace

DiffReport diff(ArchiveReader& a, ArchiveReader& b) {
  DiffReport report;
  std::map<std::string, std::pair<const TopicRow*, const TopicRow*>> names;
  for (const auto& t : a.topics()) names[t.name].first = &t;
  for (const auto& t : b.topics()) names[t.name].second = &t;
  for (const auto& [name, rows] : names) {
    const auto [ta, tb] = rows;
    // A topic subscribed but empty on one side is the same as one never recorded.
    const auto count_a = ta ? ta->samples : 0, count_b = tb ? tb->samples : 0;
    if (!ta || !tb) {
      if (count_a + count_b > 0) {
        report.differences.push_back(name + ": " + std::to_string(count_a) + " samples in A, " + std::to_string(count_b) + " in B");
      }
      continue;
    }
    diff_topic(a, *ta, b, *tb, report);
  }
  return report;
}

}  // namespace mvip::archive
