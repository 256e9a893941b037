// String behaviour of long platoons (docs/outputs.md "string.png"): whether
// a spacing error grows or shrinks from vehicle to vehicle.

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/errors.h"
#include "render/chart.h"
#include "render/plots.h"

namespace tandem::render {
namespace {

constexpr std::size_t kFewestFollowers = 3;
// A share of the largest peak below which errors count as died out.
constexpr double kShownShare = 0.01;
// As many lines as the palette has colours; a platoon whose errors never
// reach kShownShare of the largest (one that only cruised) is left out.
constexpr std::size_t kMostSeries = 8;
// Short platoons get a dot at each follower as well.
constexpr std::size_t kDotsUpTo = 30;

double Largest(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) largest = std::isfinite(v) ? std::max(largest, v) : largest;
  return largest;
}

struct StringSeries {
  std::string label;
  std::vector<double> position, peak, amplification;
};

// One series per platoon of each run; a follower's position counts from
// its platoon's leader (1).
std::vector<StringSeries> SeriesOf(const std::vector<RunData>& runs) {
  std::vector<StringSeries> all;
  for (const RunData& run : runs) {
    std::vector<std::string> platoons;
    for (const VehicleTrace& t : run.vehicles) {
      if (std::find(platoons.begin(), platoons.end(), t.platoon) == platoons.end()) platoons.push_back(t.platoon);
    }
    for (const std::string& platoon : platoons) {
      StringSeries s{platoons.size() > 1 ? run.method + ", " + platoon : run.method, {}, {}, {}};
      int position = 0;
      for (std::size_t v = 0; v < run.vehicles.size() && v < run.costs.size(); ++v) {
        if (run.vehicles[v].platoon != platoon) continue;
        ++position;
        if (run.vehicles[v].leader) continue;
        s.position.push_back(position);
        s.peak.push_back(run.costs[v].peak_spacing_error_m);
        s.amplification.push_back(run.costs[v].amplification);
      }
      // A ratio of errors that have all but died out is noise: shown only
      // where the peak ahead is at least kShownShare of the largest.
      const double largest = Largest(s.peak);
      for (std::size_t f = 1; f < s.peak.size(); ++f) {
        if (!(s.peak[f - 1] >= kShownShare * largest)) s.amplification[f] = std::nan("");
      }
      if (s.position.size() >= kFewestFollowers) all.push_back(std::move(s));
    }
  }
  return all;
}

// The series worth drawing, in their order: those that moved, and of them
// the kMostSeries with the largest peaks. Returns how many were left out.
std::size_t KeepTheLargest(std::vector<StringSeries>& all) {
  double overall = 0.0;
  for (const StringSeries& s : all) overall = std::max(overall, Largest(s.peak));
  std::vector<double> peaks;
  for (const StringSeries& s : all) peaks.push_back(Largest(s.peak));
  std::vector<double> sorted = peaks;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  const double cut = std::max(kShownShare * overall, sorted.size() > kMostSeries ? sorted[kMostSeries - 1] : 0.0);
  std::vector<StringSeries> kept;
  for (std::size_t i = 0; i < all.size() && kept.size() < kMostSeries; ++i) {
    if (peaks[i] >= cut && peaks[i] > 0.0) kept.push_back(std::move(all[i]));
  }
  const std::size_t left_out = all.size() - kept.size();
  all = std::move(kept);
  return left_out;
}

}  // namespace

std::optional<Canvas> PlotString(const std::vector<RunData>& runs) {
  std::vector<StringSeries> all = SeriesOf(runs);
  if (all.empty()) return std::nullopt;
  const std::size_t left_out = KeepTheLargest(all);
  Canvas canvas = NewCanvas();
  const std::string omitted = left_out == 0 ? "" : "; " + std::to_string(left_out) + " smaller lines left out";
  DrawHeading(canvas, "String behaviour: spacing errors down the platoon (" + runs.front().scenario + omitted + ")");
  const auto areas = GridBelowLegend(canvas, 1, 2);
  Panel peak{
      areas[0],    "peak |spacing error| of each follower", "position in the platoon (leader 1)", "error [m]", {},
      std::nullopt};
  Panel ratio{areas[1],
              "peak / peak ahead (< 1: shrinking; ahead >= 1 % of max)",
              "position in the platoon",
              "amplification",
              {},
              std::nullopt};
  double last_position = 2.0;
  peak.integer_x = true;
  ratio.integer_x = true;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const StringSeries& s = all[i];
    peak.series.push_back({s.label, PaletteColor(i), s.position, s.peak});
    ratio.series.push_back({s.label, PaletteColor(i), s.position, s.amplification});
    if (s.position.size() <= kDotsUpTo) {
      peak.series.push_back({"", PaletteColor(i), s.position, s.peak, true});
      ratio.series.push_back({"", PaletteColor(i), s.position, s.amplification, true});
    }
    last_position = std::max(last_position, s.position.back());
  }
  ratio.series.push_back({"1: neither", cv::Scalar(150, 150, 150), {2.0, last_position}, {1.0, 1.0}, false, false, 1});
  peak.legend = ratio.legend = false;
  DrawFigureLegend(canvas, ratio.series);
  DrawPanel(canvas, peak);
  DrawPanel(canvas, ratio);
  return canvas;
}

}  // namespace tandem::render
