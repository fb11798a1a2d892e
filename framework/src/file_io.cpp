#include "rtplan/framework/file_io.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan {
namespace {

[[noreturn]] void failWith(const std::string& path, std::string_view problem, int error) {
  throw ConfigError(fmt::format("{}: {}: {}", path, problem, std::strerror(error)));
}

/// Closes on scope exit unless released.
class FdGuard {
 public:
  explicit FdGuard(int fd) : fd_(fd) {}
  ~FdGuard() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  FdGuard(const FdGuard&) = delete;
  FdGuard& operator=(const FdGuard&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

void writeAll(int fd, std::string_view data, const std::string& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      failWith(path, "cannot write", errno);
    }
    if (n == 0) {
      failWith(path, "cannot write", EIO);
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void syncFd(int fd, const std::string& path, bool regular) {
  // A device (/dev/stdout, a pipe) may not support fsync: nothing to make durable there.
  if (::fsync(fd) != 0 && (regular || (errno != EINVAL && errno != EROFS && errno != ENOTSUP))) {
    failWith(path, "cannot write (fsync)", errno);
  }
}

void closeFd(int fd, const std::string& path) {
  if (::close(fd) != 0 && errno != EINTR) {
    failWith(path, "cannot write (close)", errno);
  }
}

std::string folderOf(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

void syncFolder(const std::string& dir) {
  FdGuard fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) {
    failWith(dir, "cannot open the folder to sync it", errno);
  }
  syncFd(fd.get(), dir, true);
}

off_t fileSize(int fd, const std::string& path) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    failWith(path, "cannot stat", errno);
  }
  return st.st_size;
}

/// The offset just after the last '\n' before `end`, or 0 when there is none.
off_t afterLastNewline(int fd, off_t end, const std::string& path) {
  constexpr off_t kBlock = off_t{64} * 1024;
  char buffer[kBlock];
  while (end > 0) {
    const off_t start = end > kBlock ? end - kBlock : 0;
    const auto want = static_cast<std::size_t>(end - start);
    const ssize_t n = ::pread(fd, buffer, want, start);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      failWith(path, "cannot read", errno);
    }
    if (static_cast<std::size_t>(n) != want) {
      failWith(path, "cannot read", EIO);
    }
    for (off_t i = end - start; i > 0; --i) {
      if (buffer[i - 1] == '\n') {
        return start + i;
      }
    }
    end = start;
  }
  return 0;
}

void truncateTo(int fd, off_t size, const std::string& path) {
  if (::ftruncate(fd, size) != 0) {
    failWith(path, "cannot repair (ftruncate)", errno);
  }
  syncFd(fd, path, true);
}

}  // namespace

std::string readRegularFile(const std::string& path, std::string_view what, std::size_t maxBytes) {
  // O_NONBLOCK: opening a FIFO would otherwise wait for a writer, forever.
  FdGuard fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) {
    failWith(path, fmt::format("cannot read {}", what), errno);
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    failWith(path, fmt::format("cannot read {}", what), errno);
  }
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(fmt::format("{}: cannot read {}: not a regular file ({})", path, what,
                                  S_ISDIR(st.st_mode)    ? "a directory"
                                  : S_ISFIFO(st.st_mode) ? "a FIFO"
                                  : S_ISCHR(st.st_mode)  ? "a character device"
                                                         : "a special file"));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    throw ConfigError(fmt::format("{}: cannot read {}: {} bytes, more than the limit of {}", path,
                                  what, st.st_size, maxBytes));
  }
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t done = 0;
  while (true) {
    if (done == text.size()) {
      if (text.size() > maxBytes) {
        throw ConfigError(fmt::format("{}: cannot read {}: more than the limit of {} bytes", path,
                                      what, maxBytes));
      }
      text.resize(text.size() + 4096);  // the file may have grown since fstat
    }
    const ssize_t n = ::read(fd.get(), text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      failWith(path, fmt::format("cannot read {}", what), errno);
    }
    if (n == 0) {
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

void writeFileAtomically(const std::string& path, std::string_view content) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    FdGuard fd(::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC));
    if (fd.get() < 0) {
      failWith(path, "cannot write", errno);
    }
    writeAll(fd.get(), content, path);
    syncFd(fd.get(), path, false);
    closeFd(fd.release(), path);
    return;
  }
  const std::filesystem::path target(path);
  const std::string temporary =
      (target.parent_path() / fmt::format(".{}.tmp.{}", target.filename().string(), ::getpid()))
          .string();
  FdGuard fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (fd.get() < 0) {
    failWith(path, "cannot write", errno);
  }
  try {
    writeAll(fd.get(), content, path);
    syncFd(fd.get(), path, true);
    closeFd(fd.release(), path);
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
      failWith(path, "cannot write (rename)", errno);
    }
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
  syncFolder(folderOf(path));
}

AppendFile::AppendFile(const std::string& path) : path_(path) {
  std::error_code unreadable;  // too long a name: open() below reports it
  const bool existed = std::filesystem::exists(path, unreadable);
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    failWith(path, "cannot write", errno);
  }
  if (!existed) {
    syncFolder(folderOf(path));  // the new file's name survives a power cut too
  }
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

void AppendFile::append(std::string_view record) {
  const off_t before = fileSize(fd_, path_);
  try {
    writeAll(fd_, record, path_);
  } catch (...) {
    // A partial record (a full disk) would be a torn line in the middle of the file once
    // later records follow: take it back. Best effort: the error being thrown is the news.
    if (::ftruncate(fd_, before) != 0) {
      // nothing more to do; the repair on the next run cuts the tail
    }
    throw;
  }
}

void AppendFile::sync() { syncFd(fd_, path_, true); }

void AppendFile::close() {
  if (fd_ >= 0) {
    sync();
    closeFd(std::exchange(fd_, -1), path_);
  }
}

std::size_t truncateAfterLastNewline(const std::string& path) {
  FdGuard fd(::open(path.c_str(), O_RDWR | O_CLOEXEC));
  if (fd.get() < 0) {
    if (errno == ENOENT) {
      return 0;
    }
    failWith(path, "cannot open to repair", errno);
  }
  const off_t size = fileSize(fd.get(), path);
  const off_t keep = afterLastNewline(fd.get(), size, path);
  if (keep == size) {
    return 0;
  }
  truncateTo(fd.get(), keep, path);
  return static_cast<std::size_t>(size - keep);
}

std::size_t truncateLastLine(const std::string& path) {
  FdGuard fd(::open(path.c_str(), O_RDWR | O_CLOEXEC));
  if (fd.get() < 0) {
    failWith(path, "cannot open to repair", errno);
  }
  const off_t size = fileSize(fd.get(), path);
  if (size == 0) {
    return 0;
  }
  // The last line ends at the file's last byte (a newline, or a torn record).
  const off_t keep = afterLastNewline(fd.get(), size - 1, path);
  truncateTo(fd.get(), keep, path);
  return static_cast<std::size_t>(size - keep);
}

std::string readLastLine(const std::string& path) {
  FdGuard fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) {
    return {};
  }
  off_t end = fileSize(fd.get(), path);
  char last = 0;
  if (end > 0 && ::pread(fd.get(), &last, 1, end - 1) == 1 && last == '\n') {
    --end;
  }
  const off_t start = afterLastNewline(fd.get(), end, path);
  std::string line(static_cast<std::size_t>(end - start), '\0');
  if (!line.empty() &&
      ::pread(fd.get(), line.data(), line.size(), start) != static_cast<ssize_t>(line.size())) {
    failWith(path, "cannot read", EIO);
  }
  return line;
}

DirectoryLock::DirectoryLock(const std::string& dir, std::string_view what) {
  const std::string path = (std::filesystem::path(dir) / ".rtplan.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    failWith(path, fmt::format("{}: cannot create the lock file", what), errno);
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw ConfigError(fmt::format(
          "{}: '{}' is in use by another rtplan process (it holds {}); wait for it or use "
          "another folder",
          what, dir, path));
    }
    failWith(path, fmt::format("{}: cannot lock", what), error);
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) {
    ::close(fd_);  // releases the lock
  }
}

}  // namespace rtplan
