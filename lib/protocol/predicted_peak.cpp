#include "protocol/predicted_peak.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "protocol/drive.hpp"
#include "base/error.hpp"
#include "engine/step_size.hpp"
#include "linear/linearise.hpp"
#include "linear/response.hpp"

namespace gr {

namespace {

std::vector<double> eta_of(const std::vector<ResponsePoint>& points) {
  std::vector<double> eta;
  for (const ResponsePoint& p : points) eta.push_back(std::norm(p.bottom) / std::norm(p.top));
  return eta;
}

}  // namespace

PeakFit predicted_peak(const State& s, bool shear, const std::string& source) {
  const double omega_c = 2 * M_PI / contact_period(s, 0.0);
  if (!(std::isfinite(omega_c) && omega_c > 0))
    throw data_error(source, "has no contact: its linear response has no resonance to sweep around");
  const Linearised L = linearise(s, shear);
  // eta is a ratio: the force's size does not enter.
  const double force = drive_force_per_amplitude;
  const int n = scan_decades * scan_per_decade + 1;
  std::vector<double> scan;
  for (int k = 0; k < n; ++k) scan.push_back(omega_c * std::pow(10.0, -scan_decades + static_cast<double>(k) / scan_per_decade));
  const std::vector<double> eta = eta_of(linear_response(L, force, scan));
  int top = 0;
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(eta[k]))
      throw data_error(source, "its linear response is not finite at omega = " + message_number(scan[k]) +
                                   " (no force reaches the walls): no resonance to sweep around");
    if (eta[k] > eta[top]) top = k;
  }
  if (top < 2 || top > n - 3)
    throw data_error(source, "its linear response has no peak between omega = " + message_number(scan[0]) + " and " +
                                 message_number(scan[n - 1]) + " (the largest eta is at omega = " +
                                 message_number(scan[top]) + "): no resonance to sweep around");
  double lo = scan[top - 2], hi = scan[top + 2];
  for (int zoom = 0;; ++zoom) {
    std::vector<double> fine;
    for (int k = 0; k < refine_points; ++k) fine.push_back(lo + (hi - lo) * k / (refine_points - 1));
    const std::vector<double> fine_eta = eta_of(linear_response(L, force, fine));
    const double spacing = fine[1] - fine[0];
    try {
      const PeakFit f = fit_peak(fine, fine_eta, {}, source + " (its linear response)");
      if (zoom == refine_zooms || std::min(f.half_left, f.half_right) >= spacing) return f;
    } catch (const Error& e) {
      if (e.code() != exit_data || zoom == refine_zooms) throw;
    }
    const size_t at = static_cast<size_t>(std::max_element(fine_eta.begin(), fine_eta.end()) - fine_eta.begin());
    lo = fine[at < 2 ? 0 : at - 2];
    hi = fine[std::min(at + 2, fine.size() - 1)];
  }
}

std::vector<double> auto_frequencies(double omega0, long count) {
  if (count == 1) return {omega0};
  std::vector<double> w;
  for (long k = 0; k < count; ++k)
    w.push_back(omega0 * (auto_low + (auto_high - auto_low) * static_cast<double>(k) / static_cast<double>(count - 1)));
  return w;
}

AutoSweep auto_sweep(const State& s, bool shear, long count, const std::string& source) {
  AutoSweep a;
  a.peak = predicted_peak(s, shear, source);
  a.omegas = auto_frequencies(a.peak.omega0, count);
  a.count = count;
  return a;
}

std::string AutoSweep::history_note() const {
  std::string s = "[omega auto:" + std::to_string(count) + " =";
  char buf[32];
  for (size_t k = 0; k < omegas.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.17g", k ? "," : " ", omegas[k]);
    s += buf;
  }
  return s + "]";
}

std::string AutoSweep::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "--omega auto: the linear response predicts omega_0 = %.6g +- %.2g (Q %.3g); %ld frequencies from %.6g "
                "to %.6g",
                peak.omega0, peak.omega0_err, peak.q, count, omegas.front(), omegas.back());
  return buf;
}

long parse_auto_count(const std::string& text) {
  if (text.rfind("auto", 0) != 0) return 0;
  if (text == "auto") return auto_default_count;
  const std::string n = text.substr(4);
  size_t used = 0;
  long count = 0;
  if (n.size() > 1 && n[0] == ':' && std::isdigit(static_cast<unsigned char>(n[1]))) {
    try {
      count = std::stol(n.substr(1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
  }
  if (used == 0 || used != n.size() - 1 || count < 1 || count > max_frequencies)
    throw std::invalid_argument("expected auto or auto:N, N from 1 to " + std::to_string(max_frequencies) + ", got '" +
                                text + "'");
  return count;
}

}  // namespace gr
