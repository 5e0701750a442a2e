// transport/fastdds/writer_proxy_thread_id.cpp: in an executable that runs Fast DDS
// through the transport, the library's own calls to WriterProxy::get_thread_id bind
// to the cached definition (the executable's, not the library's), and it answers what
// the kernel would, in every thread and in a forked child. Domain 60.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <string>
#include <thread>
#include <vector>

#include "gs/transport/participant.h"
#include "gs/transport/topics.h"

namespace {

constexpr const char* kSymbol = "_ZNK8eprosima8fastrtps4rtps11WriterProxy13get_thread_idEv";
constexpr const char* kLibrary = "libfastrtps.so.2.9";
using ThreadId = int (*)(const void*);

int kernel_thread_id() { return static_cast<int>(syscall(SYS_gettid)); }

std::string this_executable() {
  char path[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, static_cast<size_t>(n)) : "";
}

std::string real_path(const char* path) {
  char out[PATH_MAX] = {};
  return realpath(path, out) ? out : path;
}

// The library's own definition, or null where its build has none (NDEBUG).
void* library_definition() {
  void* library = dlopen(kLibrary, RTLD_NOW | RTLD_NOLOAD);
  return library ? dlsym(library, kSymbol) : nullptr;
}

ThreadId bound_definition() { return reinterpret_cast<ThreadId>(dlsym(RTLD_DEFAULT, kSymbol)); }

// A reliable stream through a Fast DDS participant: every sample a reader takes runs
// WriterProxy's assertions, which abort the process if the cached id were wrong.
TEST(FastDdsThreadId, AReliableStreamFlowsWithTheAssertionsOn) {
  auto dds = gs::transport::open_participant("fastdds", 60);
  auto writer = dds->writer<gs::wire::ScoutAction>("gs/test/thread_id", gs::topics::data_qos());
  std::atomic<uint32_t> last{0};
  auto reader = dds->subscribe<gs::wire::ScoutAction>("gs/test/thread_id", gs::topics::data_qos(),
                                                      [&](const gs::wire::ScoutAction& a) { last = a.step; });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((writer.matched() < 1 || reader->matched() < 1) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(reader->matched(), 1);
  for (uint32_t step = 1; step <= 200; ++step) writer.write({0, step, 0, 0});
  while (last != 200 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(last, 200u);
}

TEST(FastDdsThreadId, TheLibrarysCallsBindToTheExecutablesCachedDefinition) {
  if (!library_definition()) GTEST_SKIP() << kLibrary << " has no WriterProxy::get_thread_id (built with NDEBUG)";
  const ThreadId bound = bound_definition();
  ASSERT_NE(bound, nullptr);
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(bound), &info), 0);
  EXPECT_EQ(real_path(info.dli_fname), real_path(this_executable().c_str()))
      << "WriterProxy::get_thread_id resolves to " << info.dli_fname << ": the cached definition is not linked in";
  EXPECT_NE(reinterpret_cast<void*>(bound), library_definition());
}

TEST(FastDdsThreadId, AnswersTheCallingThreadsIdInEveryThread) {
  const ThreadId bound = bound_definition();
  ASSERT_NE(bound, nullptr);
  EXPECT_EQ(bound(nullptr), kernel_thread_id());
  EXPECT_EQ(bound(nullptr), kernel_thread_id());  // the cached answer
  std::vector<int> answered(4), kernel(4);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < answered.size(); ++i)
    threads.emplace_back([&, i] {
      answered[i] = bound(nullptr);
      answered[i] = bound(nullptr);
      kernel[i] = kernel_thread_id();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(answered, kernel);
  EXPECT_NE(answered[0], answered[1]);
}

TEST(FastDdsThreadId, AForkedChildGetsItsOwnId) {
  const ThreadId bound = bound_definition();
  ASSERT_NE(bound, nullptr);
  const int parent = bound(nullptr);  // cached in this thread before the fork
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(bound(nullptr) == kernel_thread_id() && bound(nullptr) != parent ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child answered its parent's thread id";
}

}  // namespace
