// LAMMPS' formats for a state (gr-export(1), gr-pack(1) --import): a data
// file of atom_style sphere, and an input fragment with the pair and wall
// coefficients that make LAMMPS' granular model ours.
#pragma once
#include <string>
#include <vector>

#include "protocol/packing.hpp"
#include "model/state.hpp"
#include "table/tsv.hpp"

namespace gr {

// The atom types: one per distinct diameter, 1, 2, ... in ascending order
// (LAMMPS' Hertz constant depends on the pair's radii, so each size is a
// type). sizes gets the diameters.
std::vector<int> size_types(const std::vector<double>& diameter, std::vector<double>& sizes);

// The data file: the grains as spheres in a box one largest diameter wider
// than the walls on every side, their velocities and spins, and the walls
// in the title line. Throws data_error (naming source) for a state LAMMPS'
// model cannot reproduce.
std::string lammps_data(const State& s, const std::string& source);

// The input that sets up the model, reads data_path and defines the walls:
// a complete setup, to which a run or a dump is appended.
std::string lammps_input(const State& s, const std::string& data_path);

// Whether text is a LAMMPS data file rather than a table: a header line
// "N atoms" before any section.
bool is_lammps_data(const std::string& text);

// The grains of a LAMMPS data file (atom_style sphere) as a table of
// columns x, y, diameter, vx, vy, spin in the order of the atom IDs; box
// gets the walls of a gr-export title line unless already given.
Table parse_lammps_data(const std::string& text, const std::string& source, ImportBox& box);

// The grains gr-pack --import reads from path: a LAMMPS data file, or else
// a table (lib/table/tsv).
Table read_import(const std::string& path, const std::string& tool, ImportBox& box);

}  // namespace gr
