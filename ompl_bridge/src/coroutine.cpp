#include "coroutine.hpp"

#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

#include <ucontext.h>

#include "rtplan/framework/errors.hpp"

// AddressSanitizer must be told about stack switches, or it reports the other stack's frames
// as errors (https://github.com/google/sanitizers/wiki/AddressSanitizerUseAfterReturn).
#if defined(__SANITIZE_ADDRESS__)
#define RTPLAN_ASAN_FIBERS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTPLAN_ASAN_FIBERS 1
#endif
#endif
#ifdef RTPLAN_ASAN_FIBERS
#include <sanitizer/common_interface_defs.h>
#endif

namespace rtplan::ompl_bridge {

struct Coroutine::Impl {
  ucontext_t caller{};
  ucontext_t self{};
  std::vector<char> stack;
  std::thread::id owner;  ///< the thread of the first resume(); every resume is on it
  // ASan bookkeeping of the stack we came from.
  void* fakeStack = nullptr;
  const void* callerBottom = nullptr;
  std::size_t callerSize = 0;
};

Coroutine::Coroutine(std::function<void()> body, std::size_t stackBytes)
    : impl_(std::make_unique<Impl>()), body_(std::move(body)) {
  impl_->stack.resize(stackBytes);
  if (getcontext(&impl_->self) != 0) {
    throw ConfigError("ompl bridge: getcontext failed");
  }
  impl_->self.uc_stack.ss_sp = impl_->stack.data();
  impl_->self.uc_stack.ss_size = impl_->stack.size();
  impl_->self.uc_link = &impl_->caller;
  // makecontext passes int arguments only: the pointer goes in two halves.
  const auto address = reinterpret_cast<std::uintptr_t>(this);
  makecontext(&impl_->self, reinterpret_cast<void (*)()>(&Coroutine::trampoline), 2,
              static_cast<unsigned int>(address >> 32U),
              static_cast<unsigned int>(address & 0xFFFFFFFFU));
}

Coroutine::~Coroutine() = default;

bool Coroutine::inside() const {
  // The owner is set once, at the first resume(), before the body can start a thread of its
  // own: such a thread reads it race-free and, not being the owner, never reads running_.
  return std::this_thread::get_id() == impl_->owner && running_;
}

void Coroutine::trampoline(unsigned int high, unsigned int low) {
  // NOLINTNEXTLINE(performance-no-int-to-ptr): makecontext passes ints only (see the constructor)
  auto* self = reinterpret_cast<Coroutine*>((std::uintptr_t{high} << 32U) | std::uintptr_t{low});
#ifdef RTPLAN_ASAN_FIBERS
  __sanitizer_finish_switch_fiber(nullptr, &self->impl_->callerBottom, &self->impl_->callerSize);
#endif
  try {
    self->body_();
  } catch (...) {
    self->error_ = std::current_exception();
  }
  self->done_ = true;
  self->running_ = false;
#ifdef RTPLAN_ASAN_FIBERS
  // The coroutine's stack dies here: no fake stack to keep.
  __sanitizer_start_switch_fiber(nullptr, self->impl_->callerBottom, self->impl_->callerSize);
#endif
  // Returning switches to uc_link (the caller of the last resume()).
}

void Coroutine::resume() {
  RTPLAN_ASSERT(!done_ && !running_, "Coroutine::resume on a finished or running coroutine");
  if (impl_->owner == std::thread::id()) {
    impl_->owner = std::this_thread::get_id();
  }
  RTPLAN_ASSERT(impl_->owner == std::this_thread::get_id(),
                "Coroutine::resume from another thread than the first");
  running_ = true;
#ifdef RTPLAN_ASAN_FIBERS
  __sanitizer_start_switch_fiber(&impl_->fakeStack, impl_->stack.data(), impl_->stack.size());
#endif
  swapcontext(&impl_->caller, &impl_->self);
#ifdef RTPLAN_ASAN_FIBERS
  __sanitizer_finish_switch_fiber(impl_->fakeStack, nullptr, nullptr);
#endif
  if (done_ && error_) {
    std::exception_ptr error = std::exchange(error_, nullptr);
    std::rethrow_exception(error);
  }
}

void Coroutine::suspend() {
  RTPLAN_ASSERT(inside(), "Coroutine::suspend outside the coroutine");
  running_ = false;
#ifdef RTPLAN_ASAN_FIBERS
  void* fake = nullptr;
  __sanitizer_start_switch_fiber(&fake, impl_->callerBottom, impl_->callerSize);
#endif
  swapcontext(&impl_->self, &impl_->caller);
#ifdef RTPLAN_ASAN_FIBERS
  __sanitizer_finish_switch_fiber(fake, &impl_->callerBottom, &impl_->callerSize);
#endif
  running_ = true;
}

}  // namespace rtplan::ompl_bridge
