// gr-pack's options read into its settings, in one place (the law chosen,
// --box parsed, the usage errors among them), so that the tool's main only
// calls make_packing and writes the state.
#pragma once
#include "cli/options.hpp"
#include "io/pack_run.hpp"

namespace gr {

// The settings of gr-pack's option table (tools/gr-pack.cpp); usage_error
// for a --box that does not parse, a pour without gravity, and the
// friction options' (model/contact_law.hpp chosen_law).
PackRunSettings pack_settings(const Args& args);

}  // namespace gr
