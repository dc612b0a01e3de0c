// An EulerSequence from a string literal is checked at compile time
// (transforms/euler.h): one case per outcome, compiled with -DCASE_<NAME> by
// check_compile.cmake. A bad literal must be a compile error, not a run-time one.
#include <transforms/euler.h>

#if defined(CASE_GOOD_LITERAL)
#define LITERAL "ZYX"
#elif defined(CASE_NEIGHBOURS_EQUAL)
#define LITERAL "ZZX"
#elif defined(CASE_MIXED_CASE)
#define LITERAL "xyZ"
#endif

transforms::EulerSequence literal_sequence() { return LITERAL; }
