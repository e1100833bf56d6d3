/**
 * @file Sqlite.h
 * @brief A thin RAII layer over the SQLite C API for the brick store; errors become StoreError.
 */
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace svx
{

/// Any failure to read or write a store, with a message that names the file and the problem.
class StoreError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class SqliteStatement;

class SqliteDatabase
{
public:
  enum class Mode
  {
    ReadOnly,
    Create
  };
  SqliteDatabase(const std::string& path, Mode mode);
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  void execute(const std::string& sql);
  /// Like execute, but reports failure instead of throwing.
  bool tryExecute(const std::string& sql);
  SqliteStatement prepare(const std::string& sql);
  bool hasTable(const std::string& name);
  /// True when the database has no tables at all (a new file, or one whose first transaction
  /// never committed).
  bool isEmpty();
  /// Throws StoreError with the path, what was being done and SQLite's message.
  [[noreturn]] void fail(const std::string& what) const;

  const std::string& path() const { return Path; }

private:
  sqlite3* Db = nullptr;
  std::string Path;
};

/// BEGIN IMMEDIATE on construction; ROLLBACK on destruction unless committed.
class SqliteTransaction
{
public:
  explicit SqliteTransaction(SqliteDatabase& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void commit();

private:
  SqliteDatabase& Db;
  bool Done = false;
};

class SqliteStatement
{
public:
  SqliteStatement(SqliteDatabase& db, sqlite3_stmt* statement);
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& bind(int index, int64_t value);
  SqliteStatement& bind(int index, const std::string& value);
  SqliteStatement& bind(int index, const std::vector<uint8_t>& blob);
  SqliteStatement& bindNull(int index);
  /// Steps once: true while a row is available.
  bool step();
  /// Steps to completion, then resets for the next bindings.
  void run();
  void reset();

  bool isNull(int column) const;
  int64_t integer(int column) const;
  std::string text(int column) const;
  std::vector<uint8_t> blob(int column) const;

private:
  SqliteDatabase* Db;
  sqlite3_stmt* Statement;
};

} // namespace svx
