#include "sim/process/progress.h"

#include <unistd.h>

#include <cstdio>

namespace tandem::sim {

ProgressBar::ProgressBar(std::string label, long total, bool enabled)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      enabled_(enabled && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputs("\n", stderr);
}

void ProgressBar::PrintAbove(const std::string& line) {
  // "\r\033[K" returns to the line's start and clears it: the text takes the bar's place.
  std::fprintf(stderr, "%s%s\n", drawn_ ? "\r\033[K" : "", line.c_str());
  if (drawn_) Draw(done_);
  std::fflush(stderr);
}

void ProgressBar::Update(long done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // Short runs finish before the first draw and leave the terminal clean.
  if (now - start_ < std::chrono::seconds(1)) return;
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  Draw(done);
}

void ProgressBar::Draw(long done) {
  constexpr int kWidth = 30;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta_s = fraction > 0.0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %3d%%  %ld/%ld  eta %.0f s ", label_.c_str(), bar.c_str(),
               static_cast<int>(fraction * 100.0), done, total_, eta_s);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace tandem::sim
