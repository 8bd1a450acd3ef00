// Fuzz harness: runs.csv as a resumed sweep reads it (experiment/RunsCsv.hpp parseRunsCsv).
// Every row that is read must format and parse back to the same row.
#include "FuzzInput.hpp"
#include "swarmplan/experiment/RunsCsv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  using namespace swarmplan::experiment;
  const std::string text = fuzz::text(data, size);
  RunsCsvContents contents;
  // The header is the file's first line; the fuzzer finds it in the seed corpus.
  if (!fuzz::readsOrRefuses([&] { contents = parseRunsCsv(text, "runs.csv"); })) return 0;
  for (const RunRecord& r : contents.records) {
    const std::string row = formatRow(r);
    RunRecord back;
    fuzz::require(fuzz::readsOrRefuses([&] { back = parseRow(row, "rewritten"); }),
                  "a row that was read parses again once formatted");
    fuzz::require(formatRow(back) == row, "a reformatted row is the same text");
  }
  return 0;
}
