// The demo's --break against the mutant catalog (mutants/catalog/mutation.json):
// every chapter entry of the catalog is a --break mode and nothing else is,
// and the error the demo measures for it is the magnitude its entry states
// (the figure the mutation suite's scene program measures for the mutant).
// The demo takes its names and figures from the catalog when it is built;
// this reads the catalog as it is now, so an edit the demo was not rebuilt
// for, or a demo that measures something else, fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace transforms::mutants {
namespace {
namespace fs = std::filesystem;
using demo::testing::Completed;
using demo::testing::read_file;
using demo::testing::run_command;
using demo::testing::ScratchDirectory;
using nlohmann::json;

const fs::path kDemo = TRANSFORMS_DEMO_EXE;
const fs::path kCatalog = TRANSFORMS_MUTATION_CATALOG;

// The catalog's entries of kind "chapter".
std::vector<json> chapter_entries() {
  const json catalog = json::parse(read_file(kCatalog));
  std::vector<json> entries;
  for (const json& entry : catalog.at("mutants")) {
    if (entry.at("kind") == "chapter") entries.push_back(entry);
  }
  return entries;
}

TEST(DemoBreak, ModesAreTheCatalogsChapterEntries) {
  const ScratchDirectory scratch;
  // An unknown mode makes the demo list the ones it knows.
  const Completed done = run_command(kDemo, {"--break", "no-such-bug"}, scratch.path());
  ASSERT_NE(done.status, 0);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(done.err, match, std::regex(R"(allowed: ([^\n]+))"))) << done.err;
  std::string expected = "none";
  for (const json& entry : chapter_entries()) expected += ", " + entry.at("id").get<std::string>();
  EXPECT_EQ(match[1].str(), expected);
}

TEST(DemoBreak, ErrorIsTheCatalogsMagnitude) {
  const std::vector<json> entries = chapter_entries();
  ASSERT_FALSE(entries.empty()) << kCatalog << " has no chapter entry";
  for (const json& entry : entries) {
    const std::string id = entry.at("id").get<std::string>();
    const json& magnitude = entry.at("magnitude");
    // The catalog states each figure to four decimals, and its tolerance with it.
    const double value = magnitude.at("value").get<double>();
    const double tolerance = magnitude.at("tolerance").get<double>();
    const ScratchDirectory scratch;
    const fs::path out = scratch.path() / "out";
    const Completed done =
        run_command(kDemo, {"--break", id, "--no-svg", "--out", out.string()}, scratch.path());
    ASSERT_EQ(done.status, 0) << id << ": " << done.err;
    const json metrics = json::parse(read_file(out / "metrics.json"));
    EXPECT_NEAR(metrics.at("break_max_err").get<double>(), value, tolerance) << id;
    std::smatch match;
    ASSERT_TRUE(std::regex_search(
        done.out, match, std::regex(R"(mutant of that name: ([0-9.]+) on the same scene)")))
        << done.out;
    EXPECT_NEAR(std::stod(match[1].str()), value, tolerance) << id;
  }
}

}  // namespace
}  // namespace transforms::mutants
