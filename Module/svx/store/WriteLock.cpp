#include "WriteLock.h"

#include "Sqlite.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace svx
{

WriteLock::WriteLock(const std::string& path)
  : Path(path)
{
  struct stat before = {};
  Created = ::stat(path.c_str(), &before) != 0;
  Fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (Fd < 0)
  {
    throw StoreError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  }
  if (::flock(Fd, LOCK_EX | LOCK_NB) != 0)
  {
    const int error = errno;
    ::close(Fd);
    Fd = -1;
    throw StoreError(path + (error == EWOULDBLOCK
                                ? ": another conversion is writing this store; wait for it to finish, or stop it"
                                : ": cannot lock for writing (" + std::string(std::strerror(error)) + ")"));
  }
}

WriteLock::~WriteLock()
{
  if (Fd < 0)
  {
    return;
  }
  struct stat now = {};
  if (Created && ::fstat(Fd, &now) == 0 && now.st_size == 0)
  {
    ::unlink(Path.c_str());
  }
  ::close(Fd);
}

void WriteLock::truncate()
{
  if (::ftruncate(Fd, 0) != 0)
  {
    throw StoreError(Path + ": cannot empty the file for a new store (" + std::strerror(errno) + ")");
  }
}

} // namespace svx
