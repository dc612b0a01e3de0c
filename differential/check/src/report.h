// The checker's two outputs from one Run: the human summary and the JSON
// report (schema transforms.check/2, documented in differential/check/README.md).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "accuracy.h"
#include "checks.h"
#include "diagnosis.h"
#include "probes.h"

namespace transforms::check {

struct Run {
  std::string implementation;  ///< what was checked, as given
  std::string via;             ///< "C ABI (transforms_check_runner)" or "batch protocol"
  std::string replay;          ///< the command that repeats this run
  RunOptions options;
  std::vector<std::string> provided, not_provided;
  std::vector<CheckResult> checks;
  std::map<std::string, double> scene;
  std::vector<AccuracyResult> accuracy;  ///< the accuracy column (accuracy.h)
  std::map<std::string, std::string> probe;
  Conventions conventions;
  Diagnosis diagnosis;
  int calls = 0;
  long samples_sent = 0;
  double seconds = 0.0;
  int exit_status = 0;
};

void print_summary(std::ostream& out, const Run& run, bool verbose);
std::string report_json(const Run& run);

}  // namespace transforms::check
