# transforms_set_warnings(<target>): the project's own code builds with these
# warnings, as errors. Third-party headers come in through imported targets,
# which CMake marks SYSTEM, so their warnings do not count against us.
function(transforms_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough -Werror)
endfunction()
