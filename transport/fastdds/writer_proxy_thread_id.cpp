// A cached gettid for Fast DDS's WriterProxy::get_thread_id.
//
// Debian builds Fast DDS 2.9.1 without NDEBUG, so WriterProxy's assertions (that the
// calling thread holds the reader's mutex: get_mutex_owner() == get_thread_id()) stay
// in: each received sample makes about eight gettid system calls, 1.1 us each on these
// machines, some 60 us of CPU in every step of the loop. The library calls the function
// through its PLT (13 call sites), so this definition, linked into every executable
// that links the backend, takes its place: the same thread id, asked of the kernel once
// per thread. With a Fast DDS built with NDEBUG the symbol does not exist there and
// this is never called.
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace {

thread_local long cached_thread_id = 0;

// A forked child's thread has a new id but the parent's thread-local copy.
const int forget_after_fork = pthread_atfork(nullptr, nullptr, [] { cached_thread_id = 0; });

}  // namespace

// WriterProxy::get_thread_id() const, by its mangled name ("this" is not used).
extern "C" __attribute__((visibility("default"))) int gs_fastdds_writer_proxy_thread_id(const void*) __asm__(
    "_ZNK8eprosima8fastrtps4rtps11WriterProxy13get_thread_idEv");

int gs_fastdds_writer_proxy_thread_id(const void*) {
  if (cached_thread_id == 0) cached_thread_id = syscall(SYS_gettid);
  return static_cast<int>(cached_thread_id);
}
