#include "burin/plotter/control.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <csignal>

namespace burin::plotter {

namespace {
volatile std::sig_atomic_t g_abort = 0, g_pause = 0, g_resume = 0;

extern "C" void on_signal(int sig) {
  if (sig == SIGTSTP || sig == SIGUSR1)
    g_pause = 1;
  else if (sig == SIGCONT || sig == SIGUSR2)
    g_resume = 1;
  else
    g_abort = 1;
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGTSTP, SIGUSR1, SIGCONT, SIGUSR2};
constexpr int kSignalCount = sizeof kSignals / sizeof kSignals[0];
}  // namespace

struct JobControl::Saved {
  struct sigaction old[kSignalCount];
  termios tty{};
  bool tty_saved = false;
};

JobControl::JobControl(bool use_keyboard) : saved_(std::make_unique<Saved>()) {
  g_abort = 0;
  g_pause = 0;
  g_resume = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking poll returns at once and the flags are seen
  for (int i = 0; i < kSignalCount; ++i) sigaction(kSignals[i], &sa, &saved_->old[i]);
  if (use_keyboard && ::isatty(STDIN_FILENO) && ::tcgetattr(STDIN_FILENO, &saved_->tty) == 0) {
    termios raw = saved_->tty;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG);  // Ctrl-C arrives as a key
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    if (::tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0) {
      saved_->tty_saved = true;
      keyboard_ = true;
    }
  }
}

JobControl::~JobControl() {
  if (saved_->tty_saved) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved_->tty);
  for (int i = 0; i < kSignalCount; ++i) sigaction(kSignals[i], &saved_->old[i], nullptr);
}

ControlRequest JobControl::poll() {
  if (g_abort) return ControlRequest::abort;  // stays set: every later poll aborts too
  if (keyboard_) {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    char key = 0;
    if (::poll(&p, 1, 0) > 0 && ::read(STDIN_FILENO, &key, 1) == 1) {
      if (key == 'q' || key == 'Q' || key == 0x03 || key == 0x1b) {
        g_abort = 1;
        return ControlRequest::abort;
      }
      if (key == ' ') return ControlRequest::toggle;
    }
  }
  if (g_pause) {
    g_pause = 0;
    return ControlRequest::pause;
  }
  if (g_resume) {
    g_resume = 0;
    return ControlRequest::resume;
  }
  return ControlRequest::none;
}

}  // namespace burin::plotter
