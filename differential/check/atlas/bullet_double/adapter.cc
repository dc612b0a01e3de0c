// transforms_check's C ABI written with Bullet 3.24's LinearMath in its
// double-precision build (Debian's libLinearMath-float64, pkg-config
// bullet-float64, which defines BT_USE_DOUBLE_PRECISION): the same glue as
// the default float build, so the two differ in btScalar alone. The notes
// (what is crossed, hand-written, not provided) are at the top of
// ../bullet_float/adapter.cc.
#ifndef BT_USE_DOUBLE_PRECISION
#error "the float64 build of Bullet needs BT_USE_DOUBLE_PRECISION (see CMakeLists.txt)"
#endif
#include "../bullet_float/adapter.cc"
