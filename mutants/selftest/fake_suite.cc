// mutation_fake_suite: a GoogleTest program that misbehaves on request, so the
// driver's self-test can prove that it tells a failing check, a crash and a
// hang apart (and that a wrong signature or a red baseline makes it fail).
// The driver runs executables without arguments, so the behaviour is chosen
// by the name it is run under (copies made at build time):
//
//   ..._pass   every test passes          ..._crash  Fake.Beta aborts
//   ..._fail   Fake.Alpha fails           ..._hang   Fake.Gamma never ends
//   ..._flood  Fake.Epsilon fails without end, flooding its output
//   ..._scene  prints a stand-in scene: {"figure": 0.25, "quat_convention": 0}
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

namespace {

std::string mode = "pass";

TEST(Fake, Alpha) { EXPECT_NE(mode, "fail") << "asked to fail"; }

TEST(Fake, Beta) {
  if (mode == "crash") std::abort();
  SUCCEED();
}

TEST(Fake, Gamma) {
  while (mode == "hang") std::this_thread::sleep_for(std::chrono::seconds(1));
  SUCCEED();
}

TEST(Fake, Delta) { SUCCEED(); }

TEST(Fake, Epsilon) {
  while (mode == "flood") ADD_FAILURE() << "a failing check in a loop that never stops";
  SUCCEED();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argv[0];
  mode = name.substr(name.rfind('_') + 1);
  if (mode == "scene") {
    std::cout << "{\"figure\": 0.25, \"quat_convention\": 0.0}\n";
    return 0;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
