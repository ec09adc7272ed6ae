// Power spectra of sampled wall forces (FFTW), and the transmission at the
// drive frequency (doc/design.md 2 step 4).
#pragma once
#include <complex>
#include <vector>

#include "analysis/strain.hpp"
#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

struct Spectrum {
  std::vector<double> nu;     // cyclic frequency of each bin, k / (n dt_sample)
  std::vector<double> power;  // 2 |X_k|^2 / n^2: a sine of amplitude a gives a^2 / 2 in its bin
  std::vector<std::complex<double>> coefficient;  // X_k
};

// One-sided spectrum of n real samples spaced by interval.
Spectrum power_spectrum(const std::vector<double>& samples, double interval);

struct Transmission {
  double omega, nu;
  double eta;      // S_b / S_t at the drive bin
  double s_top, s_bottom;
  double phase;    // arg(X_b / X_t) at the drive bin, radians
};

// The drive bin is bin CYCLES of the measured window (whole cycles).
// component: 0 for x, 1 for y.
Transmission transmission(const DriveRecord& r, const FrequencyRecord& f, int component);

// The standard error of eta from the spread of the measured cycles: they are
// split into `blocks` contiguous blocks of whole cycles (floor(j C / B) to
// floor((j + 1) C / B)), so that the drive line is bin (cycles of the block)
// of each block's spectrum; eta is found in each block as in the whole, and
// the standard error is that of the mean of the block values. To first order
// in the noise the eta of the whole is that mean. nan unless
// blocks_resolved (at least 2 blocks of at least 2 cycles each: a block of
// one cycle puts the drive line next to the DC bin), or if a block's eta is
// not finite.
bool blocks_resolved(const DriveRecord& r, long blocks);
double eta_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks);
// The same for the phase of f_b relative to f_t at the drive line: each
// block's phase taken as its offset from the whole window's, in (-pi, pi].
double phase_standard_error(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks);
// Blocks of eta_sem unless told otherwise: 50 cycles (gr-drive's default)
// give blocks of 5, long against the ring-down of a resonance with Q of a
// few (Q / pi cycles), and the standard error itself to about 1 / sqrt(2 (B
// - 1)), 24%.
inline constexpr long default_blocks = 10;

// The harmonics of the drive in a wall force (nonlinear acoustics, NRUS):
// S(k nu_d) / S(nu_d) for k = 2 and 3, the power of the force's k-th
// harmonic over that of its drive line (bins k CYCLES and CYCLES), each
// corrected for the box-car of the samples (a sample is the mean over its
// interval T / SAMPLES, which scales a harmonic k of the force by
// sinc(pi k / SAMPLES)): the ratio of the force itself. nan where the
// harmonic lies at or above the Nyquist frequency (k >= SAMPLES / 2) or the
// drive line holds no power.
struct Harmonics {
  double h2_top, h3_top, h2_bottom, h3_bottom;
  double h2_top_sem, h3_top_sem, h2_bottom_sem, h3_bottom_sem;  // over blocks, as eta_sem
};
Harmonics harmonics(const DriveRecord& r, const FrequencyRecord& f, int component, long blocks);

// The dynamic strain and stress of f (analysis/strain.hpp) along component:
// the amplitudes of the drive lines of the piston's position and of the
// bottom wall's force, over the whole measured window.
Strain drive_strain(const DriveRecord& r, const FrequencyRecord& f, int component);

// gr-spectrum's table, one row per frequency of a record.
const Columns& transmission_columns();
void add_transmission_row(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component, long blocks);
// With --harmonics, beside those: the columns of Harmonics, one row per frequency.
const Columns& harmonic_columns();
void add_harmonic_row(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component, long blocks);
// With --full, the whole spectra: one row per bin and frequency.
const Columns& spectrum_columns();
void add_spectrum_rows(Table& t, const DriveRecord& r, const FrequencyRecord& f, int component);

}  // namespace gr
