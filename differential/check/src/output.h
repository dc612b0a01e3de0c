// Where the checker's results go: the summary on stdout and, with --json,
// the report file. Both are checked before the run (a path that cannot be
// written is refused at the start, exit 2, naming it, not found out after a
// run of minutes), and both are written as the demo writes its files
// (differential/demo/src/output_files.h): the report in full to a temporary
// file beside it, flushed, then renamed over it, so a reader never sees half
// a report; a failed write of either is exit 2, saying which and why.
//
// The report path: a symlink is followed (the file it points at is
// replaced, the link stays); an existing target that is not a regular file
// (a directory, device, FIFO or socket) is refused, since replacing it by a
// regular file would not be what the user meant and writing into it could
// not be atomic; a dangling symlink is refused.
#pragma once

#include <optional>
#include <string>

#include "report.h"

namespace transforms::check {

/// Why the run's outputs cannot be written: stdout closed, or `json_path`
/// (if not empty) not writable as the header says. Nothing if they can.
std::optional<std::string> check_outputs(const std::string& json_path);

/// Prints the summary on stdout and writes the JSON report (if `json_path`
/// is not empty), the report only after the summary got out. Returns the
/// run's exit status, or 2 (with a line on stderr) if either failed.
int write_outputs(const Run& run, bool verbose, const std::string& json_path);

}  // namespace transforms::check
