// The pty side of the simulator: moves bytes between the master fd and a Device at the line's
// pace, on one thread. The slave side is what the host opens as its serial port.
#include "burin/sim/emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "burin/sim/device.hpp"
#include "burin/sim/move_log.hpp"
#include "burin/sim/raster.hpp"

namespace burin::sim {

namespace {
constexpr int kPollMs = 1;                   // device thread tick
constexpr std::size_t kUnpacedChunk = 4096;  // bytes per tick without --baud
constexpr std::size_t kReadPiece = 64;       // bytes per read() call
constexpr double kHangupDelay = 0.1;         // s between the last answer and a dropped link
constexpr double kBurstSeconds = 0.002;      // line credit may bank this much time, no more
}  // namespace

struct Emulator::Impl {
  MachineProfile profile;
  EmulatorOptions options;
  PaperProfile paper;
  int master = -1, slave = -1;
  std::string path;
  std::unique_ptr<Device> device;
  mutable std::mutex mu;  // guards device, outgoing, master
  std::thread thread;
  std::atomic<bool> quit{false};
  bool stopped = false;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  std::string outgoing;                            // answers not yet on the wire
  double in_credit = 0, out_credit = 0, last = 0;  // bytes of line time available
  double drop_at = -1;  // s: when a dropped link closes (the last answer gets through first)

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // The host's tty honours XON/XOFF (IXON) or RTS/CTS (CRTSCTS) in its driver: after our
  // XOFF, or with CTS low, its UART stops sending, so what it already wrote stays "in its
  // buffer" — we model that by not reading. A pty has no modem lines; the host's CRTSCTS flag
  // is kept on it, which is all the model needs. A host set to another handshake is not
  // stopped: its bytes overflow the device, as on a real miswired link.
  bool host_stopped() const {
    if (!device->holding_off()) return false;
    termios t{};
    if (tcgetattr(master, &t) != 0) return false;
    if (profile.flow_control == machine::Flow::rts_cts) return (t.c_cflag & CRTSCTS) != 0;
    return (t.c_iflag & IXON) != 0;
  }
  void tick();
  void run() {
    while (!quit.load()) {
      pollfd p{master, POLLIN, 0};
      ::poll(&p, master >= 0 ? 1 : 0, kPollMs);
      tick();
    }
  }
};

void Emulator::Impl::tick() {
  std::lock_guard<std::mutex> lock(mu);
  const double now = elapsed();
  const double dt = now - last;
  last = now;
  const double bytes_per_s = static_cast<double>(options.baud) / 10.0;
  if (options.baud > 0) {
    const double cap = std::max(1.0, bytes_per_s * kBurstSeconds);
    in_credit = std::min(in_credit + dt * bytes_per_s, cap);
    out_credit = std::min(out_credit + dt * bytes_per_s, cap);
  }
  // Unpaced, bytes still come in small pieces, so a host that honours XOFF is stopped within
  // one piece of it, as a real UART's host would be within a character or two.
  std::size_t want = options.baud > 0 ? static_cast<std::size_t>(in_credit) : kUnpacedChunk;
  if (device->stops_reading_when_full())
    want = std::min(want, static_cast<std::size_t>(std::max(0, device->rx_free())));
  while (master >= 0 && want > 0 && !host_stopped()) {
    char buf[kReadPiece];
    const ssize_t n = ::read(master, buf, std::min(want, sizeof buf));
    if (n <= 0) break;
    device->receive(std::string_view(buf, static_cast<std::size_t>(n)), now);
    in_credit -= static_cast<double>(n);
    want -= static_cast<std::size_t>(n);
  }
  device->advance(now);
  outgoing += device->take_output(now);
  if (master >= 0 && !outgoing.empty()) {
    std::size_t can = options.baud > 0 ? static_cast<std::size_t>(out_credit) : outgoing.size();
    can = std::min(can, outgoing.size());
    if (can > 0) {
      const ssize_t n = ::write(master, outgoing.data(), can);
      if (n > 0) {
        outgoing.erase(0, static_cast<std::size_t>(n));
        out_credit -= static_cast<double>(n);
      }
    }
  }
  if (device->link_closed() && outgoing.empty() && drop_at < 0) drop_at = now + kHangupDelay;
  if (drop_at >= 0 && now >= drop_at && master >= 0) {
    // The cable is pulled: the host's next read or write on the slave fails (EIO / hang-up).
    ::close(master);
    master = -1;
    ::close(slave);
    slave = -1;
  }
}

Emulator::Emulator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Emulator::~Emulator() {
  try {
    stop();
  } catch (...) {
    // Destructors must not throw; stop() reports file errors to callers who call it directly.
  }
}

std::unique_ptr<Emulator> Emulator::start(const MachineProfile& profile,
                                          const EmulatorOptions& options) {
  return start(profile, options, nullptr);
}

std::unique_ptr<Emulator> Emulator::start(const MachineProfile& profile,
                                          const EmulatorOptions& options,
                                          std::unique_ptr<Device> device) {
  auto impl = std::make_unique<Impl>();
  impl->profile = profile;
  impl->options = options;
  impl->paper = profile.paper(options.paper.empty() ? profile.default_paper : options.paper);
  if (options.speed < 0) throw std::runtime_error("simulator speed must be >= 0");
  if (options.baud < 0) throw std::runtime_error("simulator baud must be >= 0");
  char name[256] = {};
  if (::openpty(&impl->master, &impl->slave, name, nullptr, nullptr) != 0)
    throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
  impl->path = name;
  termios t{};
  if (tcgetattr(impl->slave, &t) == 0) {
    cfmakeraw(&t);  // a serial port passes bytes untouched; the host sets its own mode anyway
    tcsetattr(impl->slave, TCSANOW, &t);
  }
  ::fcntl(impl->master, F_SETFL, ::fcntl(impl->master, F_GETFL) | O_NONBLOCK);
  ::fcntl(impl->master, F_SETFD, FD_CLOEXEC);
  ::fcntl(impl->slave, F_SETFD, FD_CLOEXEC);
  if (!options.link_path.empty()) {
    ::unlink(options.link_path.c_str());  // a stale link from an earlier run
    if (::symlink(impl->path.c_str(), options.link_path.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      ::close(impl->master);
      ::close(impl->slave);
      throw std::runtime_error("cannot create link " + options.link_path + ": " + why);
    }
  }
  impl->device =
      device ? std::move(device)
             : make_device(impl->profile, options.faults, options.speed, options.operator_pens);
  Impl* raw = impl.get();
  impl->thread = std::thread([raw] { raw->run(); });
  return std::unique_ptr<Emulator>(new Emulator(std::move(impl)));
}

const std::string& Emulator::device_path() const {
  return impl_->path;
}

bool Emulator::wait_idle(std::chrono::milliseconds timeout) const {
  // The pty moves bytes asynchronously: idle must hold for a moment before it counts.
  constexpr auto kSettle = std::chrono::milliseconds(20);
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + timeout;
  auto idle_since = std::chrono::steady_clock::time_point::max();
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    bool idle = false;
    {
      std::lock_guard<std::mutex> lock(impl_->mu);
      int unread = 0;
      if (impl_->master >= 0) ::ioctl(impl_->master, FIONREAD, &unread);
      idle = impl_->device->idle() && impl_->outgoing.empty() && unread == 0;
    }
    if (!idle) idle_since = std::chrono::steady_clock::time_point::max();
    if (idle && idle_since == std::chrono::steady_clock::time_point::max()) idle_since = now;
    if (idle && (timeout.count() == 0 || now - idle_since >= kSettle)) return true;
    if (now >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

EmulatorStats Emulator::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->device->stats();
}

void Emulator::stop() {
  Impl& d = *impl_;
  if (d.stopped) return;
  d.stopped = true;
  d.quit.store(true);
  if (d.thread.joinable()) d.thread.join();
  if (d.master >= 0) ::close(d.master);
  if (d.slave >= 0) ::close(d.slave);
  d.master = d.slave = -1;
  if (!d.options.link_path.empty()) ::unlink(d.options.link_path.c_str());
  const std::vector<ExecutedMove>& moves = d.device->executed();
  if (!d.options.png_path.empty()) {
    Raster raster(d.profile, d.paper.name,
                  RasterOptions{d.options.px_per_mm, d.options.show_travel});
    raster.add_moves(moves);
    raster.save(d.options.png_path);
  }
  if (!d.options.log_path.empty()) write_move_log(d.options.log_path, moves, d.profile, d.paper);
}

}  // namespace burin::sim
