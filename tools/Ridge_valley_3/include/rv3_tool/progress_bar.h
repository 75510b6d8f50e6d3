// A progress bar on stderr fed by the package's `callback` named parameter. On a terminal the bar
// is redrawn in place; in a log file only every tenth is printed, so that logs stay short.

#ifndef RV3_TOOL_PROGRESS_BAR_H
#define RV3_TOOL_PROGRESS_BAR_H

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

namespace rv3_tool {

class Progress_bar
{
public:
  Progress_bar(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now())
  {
    if (!quiet_ && !tty_) std::fprintf(stderr, "%s:", label_.c_str());
    draw(0.);
  }

  /// the callback for the package's functions: never cancels (the tool runs to the end)
  std::function<bool(double)> callback()
  {
    return [this](double advancement) {
      draw(advancement);
      return true;
    };
  }

  /// completes the bar and returns the elapsed seconds
  double finish()
  {
    const double s = seconds();
    draw(1.);
    if (!quiet_) std::fprintf(stderr, tty_ ? " %.2f s\n" : " done, %.2f s\n", s);
    return s;
  }

  double seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  void draw(double a)
  {
    if (quiet_) return;
    a = a < 0. ? 0. : (a > 1. ? 1. : a);
    const int percent = static_cast<int>(a * 100.);
    if (tty_) {
      if (percent == shown_) return;
      const int width = 30, full = static_cast<int>(a * width);
      std::string bar(static_cast<std::size_t>(full), '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\r%-24s [%s] %3d%%", label_.c_str(), bar.c_str(), percent);
    } else {
      if (percent / 10 == shown_ / 10) return;
      std::fprintf(stderr, " %d%%", percent / 10 * 10);
    }
    shown_ = percent;
    std::fflush(stderr);
  }

  std::string label_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_;
  int shown_ = -1;
};

} // namespace rv3_tool

#endif // RV3_TOOL_PROGRESS_BAR_H
