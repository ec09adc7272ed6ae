// Making an unloaded packing: the pouring protocol of doc/design.md 2 step 1, or
// an import of given positions.
#pragma once
#include <string>

#include "engine/minimise.hpp"
#include "base/progress.hpp"
#include "model/state.hpp"
#include "table/tsv.hpp"

namespace gr {

struct PackSettings {
  long n = 700;
  double size_ratio = 1.4;
  double large_fraction = 0.5;
  unsigned long seed = 1;
  double aspect = 1.0;     // height / width of the packed box
  double gravity = 1e-4;   // g_g during preparation
  double gas_speed = 0.01; // initial grain speed in the gas
  double piston_mass = 0;  // <= 0: one layer of grains across the width
  Model model;             // contact parameters (gravity is set by the protocol)
  RelaxSettings relax;
};

// The pouring protocol: a gas settles under gravity +x against the right wall
// (left wall open, piston held), the left wall closes at the packing's edge,
// gravity turns to -y, and the packing comes to rest.
State pour(const PackSettings& settings, Progress& progress);

// Terminal speed of the pour: the background drag is gravity / this.
inline constexpr double pour_terminal_speed = 0.02;

struct ImportBox {
  bool given = false;
  double left = 0, right = 0, bottom = 0, top = 0;
  // What the file says of the piston besides its height (the point particle
  // of a LAMMPS run of gr-export's input): its mass (0: not said), its x and
  // its velocity.
  double piston_mass = 0, piston_x = 0, piston_vx = 0, piston_vy = 0;
};

// A state from a table with columns x, y, diameter and optionally vx, vy,
// spin; the box defaults to the tightest one around the grains; the piston
// mass is piston_mass, else the box's, else one layer's.
State import_packing(const Table& grains, const std::string& source, const ImportBox& box, const Model& model,
                     double piston_mass);

// The default piston mass: one layer of grains across the box.
double layer_mass(const State& s);

}  // namespace gr
