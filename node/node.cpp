#include "node.h"

#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <ctime>
#include <thread>

namespace gs::node {

namespace {

std::string g_name = "gs";

}  // namespace

const char* const kCommonUsage =
    "options every process takes:\n"
    "  --config FILE   the run's config (required)\n"
    "  --mode M        norm, noised, crc, checksum, random, belief, coded (default crc)\n"
    "  --p P           the channel's flip probability (default the config's channel.p)\n"
    "  --seed N        the run's evaluation seed: worlds and policies (default the config's seeds.eval)\n"
    "  --domain D      the DDS domain, 0..232 (default 0)\n"
    "  --dds V         fastdds or cyclonedds (default $GS_DDS, else cyclonedds)\n"
    "  --help, --version\n";

std::set<std::string> option_names(std::set<std::string> own) {
  for (const char* name : {"config", "mode", "p", "seed", "domain", "dds"}) own.insert(name);
  return own;
}

Options parse_options(const cli::Args& args) {
  Options o;
  o.config = load_config(args.required("config"));
  const std::string mode = args.value_or("mode", "crc");
  if (!parse_mode(mode, o.mode))
    throw cli::UsageError("--mode: '" + mode + "' is not a mode (" + mode_names() + ")");
  o.p = args.real("p", o.config.channel.p, 0.0, 0.5);
  o.seed = static_cast<uint64_t>(args.integer("seed", static_cast<long>(o.config.seeds.eval), 0, INT64_MAX));
  o.domain = static_cast<int>(args.integer("domain", 0, 0, 232));
  try {
    o.vendor = transport::choose_vendor(args.value("dds"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  return o;
}

void init_log(const std::string& name) {
  g_name = name;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
}

void log(const char* format, ...) {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  tm local{};
  localtime_r(&now.tv_sec, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &local);
  char message[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(message, sizeof message, format, args);
  va_end(args);
  std::printf("%s.%03ld [%s] %s\n", stamp, now.tv_nsec / 1000000, g_name.c_str(), message);
}

void handle_termination(std::function<void()> on_signal) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set, f = std::move(on_signal)] {
    int signal = 0;
    sigwait(&set, &signal);
    log("%s: stopping", signal == SIGINT ? "SIGINT" : "SIGTERM");
    f();
  }).detach();
}

std::unique_ptr<transport::Subscription> Inbox::subscribe_control(transport::Participant& p) {
  auto gate = std::make_shared<ControlGate>();  // one per subscription: its samples arrive one at a time
  return p.subscribe_with_origin<wire::EpisodeControl>(
      topics::kEpisodeControl, topics::control_qos(),
      [this, gate](const wire::EpisodeControl& c, const transport::SampleOrigin& from) {
        std::string why = gate->admit(c, from);
        if (why.empty()) push(c);
        else push(RefusedControl{std::move(why)});
      });
}

void Inbox::push(Event e) {
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (closed_) return;
    if (handler_) {
      handler_(e);
      return;
    }
    events_.push_back(std::move(e));
  }
  ready_.notify_one();
}

bool Inbox::pop(Event& out, std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::recursive_mutex> lock(mutex_);
  if (!ready_.wait_until(lock, deadline, [&] { return closed_ || !events_.empty(); })) return false;
  if (closed_) return false;
  out = std::move(events_.front());
  events_.pop_front();
  return true;
}

void Inbox::dispatch(std::function<void(Event&)> handler) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  handler_ = std::move(handler);
  while (!events_.empty() && !closed_) {
    Event e = std::move(events_.front());
    events_.pop_front();
    handler_(e);
  }
}

void Inbox::locked(const std::function<void()>& f) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  f();
}

void Inbox::close() {
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

bool Inbox::closed() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return closed_;
}

void Inbox::wait_closed(std::chrono::milliseconds tick, const std::function<void()>& on_tick) {
  while (!closed()) {
    std::unique_lock<std::recursive_mutex> lock(mutex_);
    ready_.wait_for(lock, tick, [&] { return closed_; });
    if (closed_) return;
    on_tick();
  }
}

bool wait_until(const std::function<bool()>& matched, const std::function<std::string()>& waiting_for,
                std::chrono::milliseconds timeout, const Inbox& stop) {
  const auto start = std::chrono::steady_clock::now();
  auto last_log = start;
  while (!matched()) {
    const auto now = std::chrono::steady_clock::now();
    if (stop.closed() || now - start > timeout) return false;
    if (now - last_log > std::chrono::seconds(1)) {
      log("waiting for %s", waiting_for().c_str());
      last_log = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

wire::EpisodeControl ready(uint16_t role) {
  wire::EpisodeControl c;
  c.kind = static_cast<uint8_t>(wire::ControlKind::Ready);
  c.sender = role;
  return c;
}

}  // namespace gs::node
