#pragma once

#include <string>
#include <vector>

namespace rtplan::experiments {

/// Runs `argv[0]` (an absolute path) with the arguments `argv[1..]` and waits for it. No shell
/// is involved, so an argument is passed as it is whatever characters it holds (quotes, `$(...)`,
/// spaces). Returns the exit status, or a string saying why the program could not run or how it
/// ended ("exit code 3", "killed by signal 9", "cannot start: No such file or directory");
/// an empty string means success.
std::string runProgram(const std::vector<std::string>& argv);

}  // namespace rtplan::experiments
