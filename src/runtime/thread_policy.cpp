#include "pedi/runtime/thread_policy.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace pedi::runtime {

ThreadPolicyResult applyToCurrentThread(const ThreadPolicy& policy) {
  ThreadPolicyResult r;
  if (policy.fifo_priority > 0) {
    sched_param sp{};
    sp.sched_priority = policy.fifo_priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    r.fifo = err == 0;
    r.message += r.fifo ? "SCHED_FIFO priority " + std::to_string(policy.fifo_priority) + " set"
                        : "SCHED_FIFO priority " + std::to_string(policy.fifo_priority) +
                              " refused (" + std::strerror(err) +
                              "; needs root, CAP_SYS_NICE or an rtprio limit), running "
                              "SCHED_OTHER";
  }
  if (policy.cpu >= 0) {
    if (!r.message.empty()) r.message += "; ";
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(policy.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    r.pinned = err == 0;
    r.message += r.pinned ? "pinned to CPU " + std::to_string(policy.cpu)
                          : "pinning to CPU " + std::to_string(policy.cpu) + " refused (" +
                                std::strerror(err) + "), not pinned";
  }
  if (r.message.empty()) r.message = "default scheduling (no policy asked for)";
  return r;
}

#if defined(__SANITIZE_ADDRESS__)
#define PEDI_RUNTIME_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PEDI_RUNTIME_ASAN 1
#endif
#endif

bool lockMemory(std::string& message) {
#ifdef PEDI_RUNTIME_ASAN
  // AddressSanitizer reserves terabytes of shadow memory; MCL_FUTURE would try to lock them
  message = "mlockall skipped under AddressSanitizer";
  return false;
#endif
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    message = "memory locked (mlockall)";
    return true;
  }
  message = std::string("mlockall refused (") + std::strerror(errno) +
            "; needs CAP_IPC_LOCK or a memlock limit), pages may fault";
  return false;
}

}  // namespace pedi::runtime
