// Reporting a run: the worst-case table on a terminal, and the same numbers as
// JSON for tools (the schema is in differential/README.md; its version is
// kReportSchema and changes whenever a key changes meaning).
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "transforms_diff/comparison.h"

namespace transforms::diff {

inline constexpr const char* kReportSchema = "transforms.differential.v1";

/// Facts about the run as a whole.
struct RunInfo {
  std::string suite;    ///< the executable, e.g. "differential_rotation_test"
  std::string command;  ///< how to reproduce it
  std::uint64_t seed = 0;
  std::uint64_t samples = 0;  ///< random samples per comparison
  std::uint64_t first_sample = 0;
};

/// The worst-case table: one row per comparison.
void print_table(std::ostream& os, const std::vector<Summary>& summaries);

/// The same table in Markdown: one row per comparison, the worst-absolute-
/// error case named by family and sample number (its full input is in the
/// JSON).
void print_markdown_table(std::ostream& os, const std::vector<Summary>& summaries);

/// A results page (differential/results/worst-cases.md): a title, how it was
/// produced (`info.command`, `build`), the Markdown table, what its columns
/// mean, and `footer` (e.g. the run's timing) as its last paragraph.
void print_markdown_results(std::ostream& os, const RunInfo& info, std::string_view build,
                            const std::vector<Summary>& summaries, std::string_view footer);

/// The whole report as JSON.
nlohmann::json report_json(const RunInfo& info, const std::vector<Summary>& summaries);

/// Writes `json` to `path` atomically: into a temporary file in the same
/// directory, then renamed over `path`, so a reader never sees half a report.
/// Creates missing parent directories. Returns an error message on failure.
std::optional<std::string> write_json_atomically(const std::filesystem::path& path,
                                                 const nlohmann::json& json);

}  // namespace transforms::diff
