#pragma once

// Checked, durable file access for everything rtplan reads from users or writes as results.
// Every failure is a ConfigError "<path>: <problem>: <reason>", so that the CLI ends with one
// line and exit code 2 (docs/experiment-suites.md, "Durability").

#include <cstddef>
#include <string>
#include <string_view>

namespace rtplan {

/// The largest scenario or suite file read (64 MiB): far above any real one, small enough that
/// a mistaken path (a disk image, /dev/zero) fails at once instead of exhausting memory.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// The whole content of a regular file of at most `maxBytes` bytes. A directory, a FIFO, a
/// device or a larger file is an error (opened without blocking, so a FIFO never hangs).
/// `what` names the file's role in the message, e.g. "the suite file".
std::string readRegularFile(const std::string& path, std::string_view what,
                            std::size_t maxBytes = kMaxInputFileBytes);

/// Replaces `path` with `content` so that a crash leaves the old file or the new one, never a
/// mix: a temporary file next to it, written, fsynced, renamed over `path`, and the folder
/// fsynced. A path that exists and is not a regular file (/dev/stdout, /dev/full) is written in
/// place. Every step is checked.
void writeFileAtomically(const std::string& path, std::string_view content);

/// An append-only file of records (trials.jsonl): each record goes out in one write(), so that
/// a crash can tear only the last record, never interleave two. A failed write is undone
/// (truncated back) and thrown, so that the file holds whole records only.
class AppendFile {
 public:
  explicit AppendFile(const std::string& path);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void append(std::string_view record);
  /// fsync: the records appended so far survive a power cut.
  void sync();
  /// Syncs and closes; errors are thrown (the destructor closes silently).
  void close();

 private:
  std::string path_;
  int fd_ = -1;
};

/// Repairs the tail of an append-only record file after a crash: cuts everything after the
/// last newline (an unterminated record). One ftruncate, never a rewrite, so that a crash
/// during the repair loses nothing either. Returns the number of bytes removed; a missing file
/// is left alone.
std::size_t truncateAfterLastNewline(const std::string& path);

/// Removes the last line (its newline included) of a record file: for a terminated last line
/// that does not parse. One ftruncate. Returns the number of bytes removed.
std::size_t truncateLastLine(const std::string& path);

/// The last line of a file (without its newline), empty for an empty or missing file; reads
/// only the file's end.
std::string readLastLine(const std::string& path);

/// An exclusive advisory lock (flock) on `<dir>/.rtplan.lock`, held for the object's lifetime:
/// two rtplan processes never write one output folder at once. Fails at once, naming `what`,
/// when another process holds it.
class DirectoryLock {
 public:
  DirectoryLock(const std::string& dir, std::string_view what);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace rtplan
