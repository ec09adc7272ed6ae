// libFuzzer harnesses over the readers of what a user hands the tools: a
// state, a drive record, a table. Built once per reader (make fuzz), with
// GR_FUZZ_STATE, GR_FUZZ_RECORD or GR_FUZZ_TABLE defined. A reader may
// refuse its input with gr::Error (exit 1 in a tool); anything else, a
// crash or a sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/error.hpp"
#include "io/h5file.hpp"
#include "io/record.hpp"
#include "io/state_io.hpp"
#include "table/tsv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
#if defined(GR_FUZZ_STATE)
    gr::state_of(gr::H5File::open_image(bytes, "fuzz"));
#elif defined(GR_FUZZ_RECORD)
    gr::record_of(gr::H5File::open_image(bytes, "fuzz"), true);
#elif defined(GR_FUZZ_TABLE)
    gr::parse_tsv(bytes, "fuzz");
#else
#error "define GR_FUZZ_STATE, GR_FUZZ_RECORD or GR_FUZZ_TABLE"
#endif
  } catch (const gr::Error&) {
  }
  return 0;
}
