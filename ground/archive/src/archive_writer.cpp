#include "mvip/archive/archive_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "mvip/archive/typed_topics.hpp"

namespace mvip::archive {

namespace {

// docs/archive.md documents every table and column.
constexpr const char* kSchema = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE topics (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type_name TEXT NOT NULL,
  idl_hash TEXT NOT NULL, qos_profile TEXT NOT NULL, stack TEXT NOT NULL);
CREATE TABLE samples (
  id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES topics(id),
  receive_ns INTEGER NOT NULL, source_ns INTEGER NOT NULL, seq INTEGER NOT NULL, cdr BLOB NOT NULL,
  stamp_ns INTEGER, mode TEXT, command_id INTEGER, stage TEXT, component TEXT, code INTEGER, severity TEXT);
CREATE INDEX samples_by_topic ON samples (topic_id, seq);
CREATE INDEX samples_by_time ON samples (receive_ns);
)sql";

// SQLite alone would say "unable to open database file"; the folder's own
// error (read-only file system, permission denied, missing) says why.
void require_writable_folder(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw ArchiveError("archive " + path + ": cannot create it: folder " + folder.string() + " is not writable (" +
                       std::strerror(errno) + ")");
  }
}

Database create_database(const std::string& path) {
  if (std::filesystem::exists(path)) {
    throw ArchiveError("archive " + path + ": already exists; refusing to overwrite it (choose another -o)");
  }
  require_writable_folder(path);
  return Database(path, Database::Mode::kCreate);
}

template <class V>
void bind_optional(Statement& s, int index, const std::optional<V>& v) {
  if (v) s.bind(index, *v);
  else s.bind_null(index);
}

}  // namespace

std::string utc_now_text() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

ArchiveWriter::ArchiveWriter(const std::string& path, WriterOptions options)
    : db_(create_database(path)),
      options_(std::move(options)),
      insert_([this]() -> Statement {
        // NORMAL is durable across a process crash in WAL mode (only an OS
        // crash may lose the last commits), at a fraction of FULL's cost.
        db_.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
        db_.exec(std::string("BEGIN;") + kSchema + "COMMIT;");
        return db_.prepare(
            "INSERT INTO samples (topic_id, receive_ns, source_ns, seq, cdr, stamp_ns, mode, command_id, stage,"
            " component, code, severity) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
      }()) {
  set_meta("schema_version", std::to_string(kSchemaVersion));
  set_meta("created_utc", utc_now_text());
  set_meta("writer_tool", options_.writer_tool);
  set_meta("stack", options_.stack);
  set_meta("domain", std::to_string(options_.domain));
  set_meta("closed_cleanly", "false");
}

ArchiveWriter::~ArchiveWriter() {
  try {
    if (!closed_) commit();
  } catch (...) {  // a destructor must not throw; the last batch is lost, the file stays valid
  }
}

void ArchiveWriter::set_meta(const std::string& key, const std::string& value) {
  db_.prepare("INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)").bind(1, key).bind(2, value).step();
}

std::int64_t ArchiveWriter::topic_id(const bus::TopicSpec& topic) {
  if (const auto it = topic_ids_.find(topic.name); it != topic_ids_.end()) return it->second;
  const auto id = static_cast<std::int64_t>(topic_ids_.size() + 1);
  db_.prepare("INSERT INTO topics (id, name, type_name, idl_hash, qos_profile, stack) VALUES (?,?,?,?,?,?)")
      .bind(1, id)
      .bind(2, topic.name)
      .bind(3, topic.type_name)
      .bind(4, idl_hash_of(topic.type_name))
      .bind(5, std::string_view(bus::to_string(topic.profile)))
      .bind(6, options_.stack)
      .step();
  topic_ids_.emplace(std::string(topic.name), id);
  return id;
}

void ArchiveWriter::begin_if_needed() {
  if (in_transaction_) return;
  db_.exec("BEGIN");
  in_transaction_ = true;
  batch_started_ = std::chrono::steady_clock::now();
}

void ArchiveWriter::append(const Record& r) {
  begin_if_needed();
  insert_.bind(1, r.topic_id).bind(2, r.receive_ns).bind(3, r.source_ns).bind(4, r.seq).bind(5, std::span(r.cdr));
  bind_optional(insert_, 6, r.columns.stamp_ns);
  bind_optional(insert_, 7, r.columns.mode);
  bind_optional(insert_, 8, r.columns.command_id);
  bind_optional(insert_, 9, r.columns.stage);
  bind_optional(insert_, 10, r.columns.component);
  bind_optional(insert_, 11, r.columns.code);
  bind_optional(insert_, 12, r.columns.severity);
  insert_.step();
  insert_.reset();
  ++pending_;
  if (pending_ >= options_.batch_size || std::chrono::steady_clock::now() - batch_started_ >= options_.commit_interval) {
    commit();
  }
}

void ArchiveWriter::commit() {
  if (!in_transaction_) return;
  db_.exec("COMMIT");
  in_transaction_ = false;
  committed_ += pending_;
  pending_ = 0;
}

void ArchiveWriter::abandon() noexcept {
  closed_ = true;
  db_.keep_wal_on_close();  // a checkpoint on a full disk would be cut short
  if (!in_transaction_) return;
  in_transaction_ = false;
  pending_ = 0;
  try {
    db_.exec("ROLLBACK");
  } catch (...) {  // SQLite may have rolled back already (a full disk does): nothing left to undo
  }
}

void ArchiveWriter::close(std::uint64_t dropped_samples) {
  commit();
  set_meta("closed_utc", utc_now_text());
  set_meta("dropped_samples", std::to_string(dropped_samples));
  set_meta("closed_cleanly", "true");
  db_.exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode=DELETE;");
  closed_ = true;
}

}  // namespace mvip::archive
