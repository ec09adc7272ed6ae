// The version of gr-tools, and of what a build is made of: the git commit
// (baked in by the Makefile, build/commit.h) and the libraries it runs with.
#pragma once
#include <string>

namespace gr {

inline constexpr const char* version = "0.1.0";

// "0.1.0 (commit abc1234; HDF5 1.10.8, FFTW 3.3.10, GSL 2.7.1, Boost 1.74.0)":
// for --version and every history line.
std::string build_version();

}  // namespace gr
