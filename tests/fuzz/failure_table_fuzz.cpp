// SPDX-License-Identifier: MIT
// libFuzzer target: the failure table loader (sim/failure/failure_table_file.hpp). A table it
// accepts must be one the failure chain can run: it passes the table's own structural check (an
// unreachable state only when allowed, with a warning) and every row's weights sum to exactly 2^32.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sim::LoadedFailureTable t = sim::parse_failure_table(text, "fuzz.json");
    // Unreachable states pass only when allowed, and then with a warning.
    const fc::FailureTableCheck c = t.table.validate();
    fuzz::check(c.ok() || (c.error == fc::FailureTableError::Unreachable && !t.warnings.empty()),
                "accepted table fails its own check");
    for (std::size_t i = 0; i < t.table.size(); ++i) {
      std::uint64_t sum = 0;
      for (std::size_t j = 0; j < t.table.size(); ++j) sum += t.table.weight(i, j);
      fuzz::check(sum == fc::kProbabilityOne, "accepted row does not sum to 2^32");
    }
  } catch (const sim::FailureInputError& e) {
    fuzz::check_error_names_input(e.what(), "fuzz.json");
  }
  return 0;
}
