#pragma once
// How a campaign's report is to be rendered (reports/markdown.hpp): recorded in its shard parts, so that
// `report --from` renders the merged campaign as the unsharded run would have.
#include <cstddef>
#include <string>

namespace afsmc::campaign {

struct RenderOptions {
  std::string header_note;     // Markdown paragraph shown under the title (e.g. for the committed copy)
  std::string command;         // the command that produced the report, shown in the header
  std::size_t csv_every = 10;  // CSV rows: every n-th sample (10 = 100 Hz at the default 1 kHz)
  bool link_timings = true;    // link timings.md from the contents (false where it is not kept beside it)
};

}  // namespace afsmc::campaign
