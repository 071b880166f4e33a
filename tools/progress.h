// SPDX-License-Identifier: GPL-3.0-or-later
// A one-line progress bar on stderr for the tool's long commands. Drawn only
// when stderr is a terminal (a log file or a pipe gets no control characters)
// and the user did not ask for --quiet.
#ifndef SW_TOOLS_PROGRESS_H
#define SW_TOOLS_PROGRESS_H

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#if defined(_WIN32)
#include <io.h>
#elif defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace sw_tool {

/// Whether the standard stream `fd` (0, 1, 2) is a terminal (false where unknown).
inline bool is_terminal(int fd) {
#if defined(_WIN32)
  return _isatty(fd) != 0;
#elif defined(__unix__) || defined(__APPLE__)
  return ::isatty(fd) == 1;
#else
  (void)fd;
  return false;
#endif
}

class Progress_bar {
public:
  /// `enabled`: draw at all (false for --quiet); a non-terminal stderr disables it too.
  explicit Progress_bar(bool enabled) : on_(enabled && is_terminal(2)) {}
  ~Progress_bar() { clear(); }
  Progress_bar(const Progress_bar&) = delete;
  Progress_bar& operator=(const Progress_bar&) = delete;

  bool enabled() const { return on_; }

  /// Shows `fraction` (0..1) and a short status; redraws at most ~10 times a
  /// second so that a fast loop does not spend its time on the terminal.
  void update(double fraction, const std::string& status, bool force = false) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    drawn_ = true;
    fraction = std::min(1.0, std::max(0.0, fraction));
    constexpr int width = 28;
    const int full = int(fraction * width + 0.5);
    std::string bar(std::size_t(full), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r\033[K[%s] %3d%%  %s", bar.c_str(), int(fraction * 100 + 0.5), status.c_str());
    std::fflush(stderr);
  }

  /// Erases the bar (before printing results, and at the end).
  void clear() {
    if (on_ && drawn_) {
      std::fprintf(stderr, "\r\033[K");
      std::fflush(stderr);
      drawn_ = false;
    }
  }

private:
  bool on_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

} // namespace sw_tool

#endif
