// libFuzzer target: the channel CSV reader on any bytes (what `crashsweep criteria FILE.csv`
// reads). A file that is not a channel file must come back as a ChannelFileError naming its
// line; anything else escaping, a crash, a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>

#include <crashsweep/channels/channel_csv.hpp>

#include "memory_file.hpp"

// the name libFuzzer calls
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const std::uint8_t* data, std::size_t size) {
  const crashsweep::fuzz::MemoryFile file(data, size, "channels.csv");
  crashsweep::channels::ChannelFileRules rules;  // any data columns, as criteria reads them
  try {
    (void)crashsweep::channels::read_channel_csv(file.path(), rules);
  } catch (const crashsweep::channels::ChannelFileError&) {
    // the one way a bad channel file is refused
  }
  return 0;
}
