// A thin RAII layer over the SQLite C API: every failure becomes an
// ArchiveError naming the archive file and SQLite's own message.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace mvip::archive {

// Anything wrong with an archive file or its use; what() names the file.
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Statement;

class Database {
 public:
  enum class Mode { kReadOnly, kCreate };
  Database(std::string path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  Statement prepare(const std::string& sql);
  const std::string& path() const { return path_; }
  // Closing will not checkpoint the WAL into the file (after a write
  // failure: the file is left exactly as the last commit made it).
  void keep_wal_on_close() noexcept;
  [[noreturn]] void fail(const std::string& what) const;  // adds SQLite's message

 private:
  friend class Statement;
  std::string path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, std::string_view text);
  Statement& bind(int index, std::span<const std::uint8_t> blob);
  Statement& bind_null(int index);
  bool step();  // true: a row is ready; false: done
  void reset();

  std::int64_t int64(int column) const;
  std::string text(int column) const;
  std::span<const std::uint8_t> blob(int column) const;  // valid until the next step
  bool is_null(int column) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace mvip::archive
