// transforms_check_runner <library.so>: the child process that puts a C ABI
// implementation (include/transforms_check/abi.h) behind the batch protocol
// (PROTOCOL.md). transforms_check starts it, so a library that crashes or
// hangs takes down this process, never the checker. Exit 3: the library
// could not be loaded (the message on stderr says why).
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "functions.h"
#include "protocol.h"

namespace {

using transforms::check::FunctionSpec;

using Q4 = double[4];
using Fn1 = void (*)(double*, const double*);
using Fn2 = void (*)(double*, const double*, const double*);
using Fn2s = void (*)(double*, const double*, double);
using Fn3 = void (*)(double*, const double*, const double*, const double*);
using Pose2 = void (*)(double*, double*, const double*, const double*);
using Pose4 = void (*)(double*, double*, const double*, const double*, const double*,
                       const double*);
using Checked = int (*)(double*, const double*);

// Calls `symbol` (the library's tc_<name>) on one sample: `in` holds the
// inputs concatenated, `out` receives the outputs concatenated, in the order
// of functions.cc.
void call(const FunctionSpec& f, void* symbol, const double* in, double* out) {
  const std::string_view n = f.name;
  if (n == "frame_compose") {
    reinterpret_cast<Pose4>(symbol)(out, out + 3, in, in + 3, in + 7, in + 10);
  } else if (n == "frame_inverse") {
    reinterpret_cast<Pose2>(symbol)(out, out + 3, in, in + 3);
  } else if (n == "normalize3_checked") {
    out[0] = reinterpret_cast<Checked>(symbol)(out + 1, in);
  } else if (n == "axis_angle_to_quat" || n == "quat_to_vel") {
    const int first = transforms::check::size_of(f.inputs[0].shape);
    reinterpret_cast<Fn2s>(symbol)(out, in, in[first]);
  } else if (f.input_count == 1) {
    reinterpret_cast<Fn1>(symbol)(out, in);
  } else if (f.input_count == 2) {
    const int first = transforms::check::size_of(f.inputs[0].shape);
    reinterpret_cast<Fn2>(symbol)(out, in, in + first);
  } else {
    const int first = transforms::check::size_of(f.inputs[0].shape);
    const int second = first + transforms::check::size_of(f.inputs[1].shape);
    reinterpret_cast<Fn3>(symbol)(out, in, in + first, in + second);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: transforms_check_runner <library.so> (started by transforms_check)\n";
    return 3;
  }
  void* library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    std::cerr << "transforms_check_runner: cannot load " << argv[1] << ": " << dlerror() << "\n";
    return 3;
  }
  std::map<std::string_view, void*> symbols;
  for (const FunctionSpec& f : transforms::check::all_functions()) {
    const std::string symbol = "tc_" + std::string(f.name);
    if (void* address = dlsym(library, symbol.c_str())) symbols[f.name] = address;
  }
  std::vector<std::string> provided;
  for (const auto& [name, address] : symbols) provided.emplace_back(name);
  return transforms::check::serve(std::cin, std::cout, provided,
                                  [&](const FunctionSpec& f, const double* in, double* out) {
                                    call(f, symbols.at(f.name), in, out);
                                  });
}
