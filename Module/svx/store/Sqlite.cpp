#include "Sqlite.h"

#include <cstring>

namespace svx
{

namespace
{
/// SQLite's message, with the system's reason when a file could not be opened, and what to do
/// when a write failed (a full disk, a file-size limit, ...).
std::string reasonOf(sqlite3* db, const char* message)
{
  std::string reason = message ? message : "unknown error";
  if (!db)
  {
    return reason;
  }
  const int code = sqlite3_extended_errcode(db);
  if ((code & 0xff) == SQLITE_CANTOPEN && sqlite3_system_errno(db) != 0)
  {
    reason += std::string(": ") + std::strerror(sqlite3_system_errno(db));
  }
  if (code == SQLITE_FULL || code == SQLITE_IOERR_WRITE || code == SQLITE_IOERR_FSYNC ||
    code == SQLITE_IOERR_TRUNCATE || code == SQLITE_IOERR_SHMSIZE)
  {
    reason += " while writing: the disk may be full or a file-size limit reached; the store keeps what was "
              "committed, and the same conversion resumes once there is room";
  }
  return reason;
}
} // namespace

SqliteDatabase::SqliteDatabase(const std::string& path, Mode mode)
  : Path(path)
{
  const int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &Db, flags, nullptr) != SQLITE_OK)
  {
    const std::string message = Db ? reasonOf(Db, sqlite3_errmsg(Db)) : "out of memory";
    sqlite3_close(Db);
    Db = nullptr;
    throw StoreError(path + ": cannot open (" + message + ")");
  }
  sqlite3_busy_timeout(Db, 10000);
}

SqliteDatabase::~SqliteDatabase()
{
  sqlite3_close(Db);
}

void SqliteDatabase::fail(const std::string& what) const
{
  throw StoreError(Path + ": " + what + " (" + reasonOf(Db, sqlite3_errmsg(Db)) + ")");
}

void SqliteDatabase::execute(const std::string& sql)
{
  char* error = nullptr;
  if (sqlite3_exec(Db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK)
  {
    const std::string message = reasonOf(Db, error);
    sqlite3_free(error);
    throw StoreError(Path + ": " + message);
  }
}

bool SqliteDatabase::tryExecute(const std::string& sql)
{
  return sqlite3_exec(Db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK;
}

SqliteTransaction::SqliteTransaction(SqliteDatabase& db)
  : Db(db)
{
  Db.execute("BEGIN IMMEDIATE");
}

SqliteTransaction::~SqliteTransaction()
{
  if (!Done)
  {
    Db.tryExecute("ROLLBACK");
  }
}

void SqliteTransaction::commit()
{
  Db.execute("COMMIT");
  Done = true;
}

SqliteStatement SqliteDatabase::prepare(const std::string& sql)
{
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(Db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
  {
    fail("cannot prepare a query");
  }
  return SqliteStatement(*this, statement);
}

bool SqliteDatabase::hasTable(const std::string& name)
{
  SqliteStatement query = prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  query.bind(1, name);
  return query.step();
}

bool SqliteDatabase::isEmpty()
{
  return !prepare("SELECT 1 FROM sqlite_master").step();
}

SqliteStatement::SqliteStatement(SqliteDatabase& db, sqlite3_stmt* statement)
  : Db(&db)
  , Statement(statement)
{
}

SqliteStatement::~SqliteStatement()
{
  sqlite3_finalize(Statement);
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
  : Db(other.Db)
  , Statement(other.Statement)
{
  other.Statement = nullptr;
}

SqliteStatement& SqliteStatement::bind(int index, int64_t value)
{
  if (sqlite3_bind_int64(Statement, index, value) != SQLITE_OK)
  {
    Db->fail("cannot bind a value");
  }
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, const std::string& value)
{
  if (sqlite3_bind_text(Statement, index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT) != SQLITE_OK)
  {
    Db->fail("cannot bind a value");
  }
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, const std::vector<uint8_t>& blob)
{
  if (sqlite3_bind_blob(Statement, index, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT) != SQLITE_OK)
  {
    Db->fail("cannot bind a value");
  }
  return *this;
}

SqliteStatement& SqliteStatement::bindNull(int index)
{
  if (sqlite3_bind_null(Statement, index) != SQLITE_OK)
  {
    Db->fail("cannot bind a value");
  }
  return *this;
}

bool SqliteStatement::step()
{
  const int rc = sqlite3_step(Statement);
  if (rc == SQLITE_ROW)
  {
    return true;
  }
  if (rc == SQLITE_DONE)
  {
    return false;
  }
  Db->fail("query failed");
}

void SqliteStatement::run()
{
  while (step())
  {
  }
  reset();
}

void SqliteStatement::reset()
{
  sqlite3_reset(Statement);
  sqlite3_clear_bindings(Statement);
}

bool SqliteStatement::isNull(int column) const
{
  return sqlite3_column_type(Statement, column) == SQLITE_NULL;
}

int64_t SqliteStatement::integer(int column) const
{
  return sqlite3_column_int64(Statement, column);
}

std::string SqliteStatement::text(int column) const
{
  const unsigned char* s = sqlite3_column_text(Statement, column);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

std::vector<uint8_t> SqliteStatement::blob(int column) const
{
  const auto* data = static_cast<const uint8_t*>(sqlite3_column_blob(Statement, column));
  const int size = sqlite3_column_bytes(Statement, column);
  return data ? std::vector<uint8_t>(data, data + size) : std::vector<uint8_t>();
}

} // namespace svx
