// An EulerSequence from a string literal is checked at compile time
// (transforms/euler.h): one case per outcome, compiled with -DCASE_<NAME> by
// check_compile.cmake. A bad literal must be a compile error, not a run-time one.
#include <transforms/euler.h>

#if defined(CASE_GOOD_LITERAL)
constexpr transforms::EulerSequence kSequence = "ZYX";
#elif defined(CASE_NEIGHBOURS_EQUAL)
constexpr transforms::EulerSequence kSequence = "ZZX";
#elif defined(CASE_MIXED_CASE)
constexpr transforms::EulerSequence kSequence = "xyZ";
#endif
