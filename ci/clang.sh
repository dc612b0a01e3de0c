# Sourced by ci/sanitize.sh and ci/fuzz.sh, the two clang-14 builds with
# AddressSanitizer and UndefinedBehaviorSanitizer: the compiler, the
# sanitizers and their run-time options, stated once.

# The repository's root (this file is in ci/).
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# The CMake arguments both configure with (besides their build type): Debian's
# clang-14 with libstdc++, ASan + UBSan, no mutants (the mutation label tests
# the tests, not the code, and rebuilds the library a dozen times over).
clang_cmake_args=(-DCMAKE_CXX_COMPILER=clang++-14 -DTRANSFORMS_SANITIZE=address,undefined
  -DTRANSFORMS_BUILD_MUTANTS=OFF)

# clang_prepare [extra ASan options]: installs the package list, then makes
# every sanitizer report abort its process (a test or a fuzz target then fails).
clang_prepare() {
  bash "$root/ci/install-deps.sh"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${1:+:$1}"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
}
