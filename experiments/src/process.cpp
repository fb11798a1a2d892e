#include "process.hpp"

#include <cerrno>
#include <cstring>

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace rtplan::experiments {

std::string runProgram(const std::vector<std::string>& argv) {
  if (argv.empty()) {
    return "no program given";
  }
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& arg : argv) {
    args.push_back(const_cast<char*>(arg.c_str()));  // posix_spawn does not modify them
  }
  args.push_back(nullptr);
  pid_t pid = 0;
  // posix_spawn, not posix_spawnp: the path is absolute, PATH plays no part.
  const int spawnError = posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), environ);
  if (spawnError != 0) {
    return fmt::format("cannot start: {}", std::strerror(spawnError));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      return fmt::format("cannot wait for it: {}", std::strerror(errno));
    }
  }
  if (WIFEXITED(status)) {
    return WEXITSTATUS(status) == 0 ? std::string()
                                    : fmt::format("exit code {}", WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) {
    return fmt::format("killed by signal {}", WTERMSIG(status));
  }
  return "ended abnormally";
}

}  // namespace rtplan::experiments
