// Registers a generator as RapidCheck's Arbitrary for its type, so that a
// property can take the type as an argument. Used once, at the bottom of the
// type's generator file, at global scope:
//   TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Yaw, yaws);
// (the generator is named without its namespace, transforms::properties).
#pragma once

#include <rapidcheck.h>

#define TRANSFORMS_PROPERTIES_ARBITRARY(Type, generator)                           \
  namespace rc {                                                                   \
  template <>                                                                      \
  struct Arbitrary<Type> {                                                         \
    static Gen<Type> arbitrary() { return ::transforms::properties::generator(); } \
  };                                                                               \
  }                                                                                \
  static_assert(true, "")
