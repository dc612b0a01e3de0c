# libFuzzer targets, one per public function family (TRANSFORMS_FUZZ, clang).
# Each reads raw bytes as doubles (every bit pattern is an input) and checks
# what the headers promise; ci/fuzz.sh runs each for a bounded time over its
# checked-in corpus in corpus/<family>/ (made by make_corpus.py, the issue's
# inputs among them).
#   fuzz_quaternion  quaternion.h, vector.h, random.h
#   fuzz_rotation    rotation.h
#   fuzz_lie         lie.h
#   fuzz_kinematics  kinematics.h
#   fuzz_frame       frame.h (tagged_frame.h adds only compile-time names)
#   fuzz_batch       batch.h
#   fuzz_euler       euler.h
#   fuzz_se3         se3.h, Frame::between
#   fuzz_average     average.h
#   fuzz_nearest_rotation  nearest_rotation.h
foreach(family IN ITEMS quaternion rotation lie kinematics frame batch euler se3 average
                        nearest_rotation)
  add_executable(fuzz_${family} fuzz_${family}.cc)
  target_link_libraries(fuzz_${family} PRIVATE transforms::transforms)
  target_link_options(fuzz_${family} PRIVATE -fsanitize=fuzzer)
endforeach()
