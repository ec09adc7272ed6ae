// SIGINT and SIGTERM as a request to stop: a long run that has something
// worth keeping (a sweep's finished frequencies) asks after each piece of
// work and ends cleanly, exit 128 + the signal (130, 143).
#pragma once
#include <string>

#include "base/error.hpp"

namespace gr {

// From now on SIGINT and SIGTERM set a flag instead of ending the process.
void catch_interrupts();
// SIGINT and SIGTERM end the process again, as before catch_interrupts:
// for the part of a run after its last piece of work (writing its outputs,
// which are whole or absent), where a flag would not be looked at again.
void release_interrupts();
// The signal caught since catch_interrupts, or 0.
int interrupt_signal();
// The error a run ends with once interrupted: its exit code is 128 + signal.
Error interrupted_error(const std::string& message);

}  // namespace gr
