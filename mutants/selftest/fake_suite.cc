// mutation_fake_suite: a GoogleTest program that misbehaves on request, so the
// driver's self-test can prove that it tells a failing check, a crash and a
// hang apart (and that a wrong signature or a red baseline makes it fail).
// The driver runs executables without arguments, so the behaviour is chosen
// by the name it is run under (copies made at build time):
//
//   ..._pass   every test passes          ..._crash  Fake.Beta aborts
//   ..._fail   Fake.Alpha fails           ..._hang   Fake.Gamma never ends
//   ..._flood  Fake.Epsilon fails without end, flooding its output
//   ..._slow   Fake.Alpha fails; every test takes 0.4 s (slow together, fine alone)
//   ..._interact  Fake.Delta aborts only if Fake.Alpha ran before it in the process
//   ..._scene  prints a stand-in scene: {"figure": 0.25, "quat_convention": 0}
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

namespace {

std::string mode = "pass";
bool alpha_ran = false;

void maybe_slow() {
  if (mode == "slow") std::this_thread::sleep_for(std::chrono::milliseconds(400));
}

TEST(Fake, Alpha) {
  maybe_slow();
  alpha_ran = true;
  EXPECT_TRUE(mode != "fail" && mode != "slow") << "asked to fail";
}

TEST(Fake, Beta) {
  maybe_slow();
  if (mode == "crash") std::abort();
  SUCCEED();
}

TEST(Fake, Gamma) {
  maybe_slow();
  while (mode == "hang") std::this_thread::sleep_for(std::chrono::seconds(1));
  SUCCEED();
}

TEST(Fake, Delta) {
  maybe_slow();
  if (mode == "interact" && alpha_ran) std::abort();
  SUCCEED();
}

TEST(Fake, Epsilon) {
  maybe_slow();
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
