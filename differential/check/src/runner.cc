// transforms_check_runner <library.so>: the child process that puts a C ABI
// implementation (include/transforms_check/abi.h) behind the batch protocol
// (PROTOCOL.md). transforms_check starts it, so a library that crashes or
// hangs takes down this process, never the checker. Exit 3: the library
// could not be loaded (the message on stderr says why).
//
// The protocol has a stream of its own: before the library is loaded, the
// runner's stdout is moved to a private descriptor and descriptor 1 is
// pointed at stderr, so whatever the library prints (at load time, from a
// constructor, or during a call) lands in the stderr the checker keeps and
// cannot be read as an answer.
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <ostream>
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

// An output stream buffer writing to a file descriptor.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  ~DescriptorBuffer() override { sync(); }

 protected:
  int_type overflow(int_type c) override {
    if (sync() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return -1;
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return 0;
  }

 private:
  int fd_;
  char buffer_[65536];
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: transforms_check_runner <library.so> (started by transforms_check)\n";
    return 3;
  }
  std::cout.flush();
  const int protocol_fd = fcntl(1, F_DUPFD_CLOEXEC, 3);
  if (protocol_fd < 0 || dup2(2, 1) < 0) {
    std::cerr << "transforms_check_runner: cannot set up the protocol stream\n";
    return 3;
  }
  DescriptorBuffer protocol_buffer(protocol_fd);
  std::ostream protocol(&protocol_buffer);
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
  return transforms::check::serve(std::cin, protocol, provided,
                                  [&](const FunctionSpec& f, const double* in, double* out) {
                                    call(f, symbols.at(f.name), in, out);
                                  });
}
