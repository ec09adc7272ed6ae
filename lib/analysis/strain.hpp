// The dynamic strain and stress of a driven frequency, in the terms of the
// experiments (nonlinear resonant ultrasound spectroscopy): the amplitude of
// the piston's displacement at the drive frequency over the packing's
// height, and the amplitude of the bottom wall's force there over the
// wall's length (gr-spectrum(1), STRAIN).
#pragma once
#include <string>

#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

struct Strain {
  double height = 0;   // mean piston position over the measured cycles, above the bottom wall
  double epsilon = 0;  // piston displacement amplitude in the drive bin / height
  double stress = 0;   // bottom-wall force amplitude in the drive bin / (right - left)
};

// Of frequency f of record r, from the amplitudes at the drive line of the
// piston's position and of the bottom wall's force (the box-car of the
// force's sample means not yet undone): analysis/spectrum.hpp drive_strain
// takes them from the spectra.
Strain strain_of(const DriveRecord& r, const FrequencyRecord& f, double piston_amplitude, double bottom_amplitude);

// The amplitude of a sine in a bin of power P (power_spectrum's convention,
// a^2 / 2 in its bin): sqrt(2 P).
double bin_amplitude(double power);

// The columns epsilon and stress, defined once: gr-spectrum's table (and the
// linear response's, which has its layout) and gr-fit --peak's, at the peak.
Column epsilon_column();
Column stress_column();

// What gr-fit --peak adds at omega0 where its input has them: the phase,
// epsilon and stress of gr-spectrum's table.
Columns at_peak_columns();

// The value of column name of a branch's table at x = at in column x, by
// linear interpolation between the two rows about it (at a row's x, its
// own), nan outside the rows or where the table has no such column. An
// angle (the phase) is interpolated along the shorter way round and
// wrapped to (-pi, pi].
double value_at(const Table& branch, const std::string& x, const std::string& name, double at, bool angle = false);

}  // namespace gr
