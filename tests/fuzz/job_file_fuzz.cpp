// libFuzzer target: the job-file parser on any bytes. A job file that is not one must come back
// as a DataFileError ("FILE:LINE: key: reason"); anything else escaping, a crash, a hang or a
// sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include <crashsweep/datafile/toml_fields.hpp>
#include <crashsweep/study/job_file.hpp>

// the name libFuzzer calls
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const std::uint8_t* data, std::size_t size) {
  // the names the model data give (the vehicles), as a coordinator checks them
  static const crashsweep::study::KnownNames known{{"vehicle", {"van", "estate", "none"}},
                                                   {"impactor", {"adult", "child"}}};
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)crashsweep::study::parse_job(text, "fuzz.toml", known);
  } catch (const crashsweep::datafile::DataFileError&) {
    // the one way a bad job file is refused
  }
  return 0;
}
