#pragma once

// A stackful coroutine on the caller's thread (glibc ucontext), so that a blocking OMPL
// solve(ptc) can be cut into the tick loop's iterations: the planner runs on its own stack,
// and every evaluation of its termination condition hands control back to the tick loop
// (suspend()) until the next iterate() resumes it. Everything runs on one thread, so the
// scheduler's thread-CPU clock counts the planner's work, and the order of events is fixed.

#include <cstddef>
#include <exception>
#include <functional>
#include <memory>

namespace rtplan::ompl_bridge {

class Coroutine {
 public:
  /// `body` runs on a fresh stack of `stackBytes` at the first resume().
  Coroutine(std::function<void()> body, std::size_t stackBytes);
  ~Coroutine();
  Coroutine(const Coroutine&) = delete;
  Coroutine& operator=(const Coroutine&) = delete;

  /// Runs the body until it suspends or returns. Rethrows what the body threw. Not to be
  /// called from inside the body, nor after done().
  void resume();
  /// From inside the body: back to resume()'s caller.
  void suspend();
  bool done() const { return done_; }
  /// The calling code runs inside this coroutine (on this thread).
  bool inside() const;

  /// A body that has not finished is abandoned at destruction: its stack is freed without
  /// unwinding, so the body must own nothing that needs a destructor beyond what the caller
  /// frees (the OMPL objects are owned by the bridge, outside the coroutine).
 private:
  struct Impl;
  static void trampoline(unsigned int high, unsigned int low);
  std::unique_ptr<Impl> impl_;
  std::function<void()> body_;
  std::exception_ptr error_;
  bool done_ = false;
  bool running_ = false;
};

}  // namespace rtplan::ompl_bridge
