// The resonance a state's linear response predicts (gr-modes(1) --response,
// lib/linear/response), and the sweep gr-drive --omega auto makes around it.
#pragma once
#include <string>
#include <vector>

#include "analysis/fit.hpp"
#include "model/state.hpp"

namespace gr {

// gr-fit --peak of the linear response of s (compress, or shear): a scan of
// scan_per_decade log-spaced frequencies over scan_decades below the
// contact frequency 2 pi / T of the state's stiffest contact, then
// refine_points evenly spaced over the two scan steps either side of the
// scan's highest eta, fitted. A peak that this does not resolve (the fit
// fails, or a half width is below the spacing: a Q above about 90, as stuck
// frictional contacts give) is scanned again the same way over the two
// steps of the last scan either side of its highest eta, up to
// refine_zooms times. Throws data_error naming source when the
// response has no peak inside the scan (its highest eta at or next to an end, or a
// value not finite: no contact, a piston touching nothing), or none resolved.
inline constexpr int scan_decades = 4, scan_per_decade = 20, refine_points = 41, refine_zooms = 4;
PeakFit predicted_peak(const State& s, bool shear, const std::string& source);

// The window of --omega auto: count frequencies evenly spaced from
// auto_low to auto_high times omega0 (count 1: omega0 alone).
inline constexpr double auto_low = 0.4, auto_high = 1.6;
inline constexpr long auto_default_count = 31;
std::vector<double> auto_frequencies(double omega0, long count);

// What --omega auto:N sweeps for a state: its predicted peak and the grid.
struct AutoSweep {
  PeakFit peak;
  std::vector<double> omegas;
  long count = 0;
  // "[omega auto:N = w1,w2,...]", every omega to 17 digits: the grid as
  // swept, for the record's history.
  std::string history_note() const;
  // One line for standard error.
  std::string summary() const;
};
AutoSweep auto_sweep(const State& s, bool shear, long count, const std::string& source);

// "auto" -> auto_default_count, "auto:N" -> N; 0 for any text not starting
// with "auto". Throws std::invalid_argument for auto:0, auto:x and the like.
long parse_auto_count(const std::string& text);

}  // namespace gr
