#include "ops_common.h"

namespace transforms::accuracy {

const std::vector<Op>& all_ops() {
  static const std::vector<Op> ops = [] {
    std::vector<Op> list;
    ops::add_algebra(list);
    ops::add_rotation(list);
    ops::add_lie(list);
    ops::add_kinematics(list);
    ops::add_frame(list);
    ops::add_euler(list);
    ops::add_nearest_mean(list);
    ops::add_se3(list);
    ops::add_batch(list);
#ifndef TRANSFORMS_ACCURACY_REFERENCE_ONLY
    ops::add_twins(list);
#endif
    return list;
  }();
  return ops;
}

const Op* find_op(const std::string& name) {
  for (const Op& op : all_ops())
    if (op.name == name) return &op;
  return nullptr;
}

}  // namespace transforms::accuracy
