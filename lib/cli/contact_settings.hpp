// gr-contacts' options read into its settings, in one place, so that the
// tool's main only calls contact_table and writes.
#pragma once
#include "cli/options.hpp"
#include "io/contact_run.hpp"

namespace gr {

// The settings of gr-contacts' option table (tools/gr-contacts.cpp).
ContactSettings contact_settings(const Args& args);

}  // namespace gr
