// The plain loops of plain_loops.h, instantiated here with -march=native
// (bench/CMakeLists.txt sets it for this file in every build): what the best
// plain loop does on this machine, the reference of the "portable build as
// fast as the native one" goal.
#include "plain_loops.h"

namespace transforms::bench {

template void plain_matrix_loop<kNative>(const Mat3&, std::size_t, const double*, const double*,
                                         const double*, double*, double*, double*);
template void plain_pairs_loop<kNative>(std::size_t, const double*, const double*, const double*,
                                        const double*, const double*, const double*, const double*,
                                        double*, double*, double*);

}  // namespace transforms::bench
