# Project-wide build options: warnings, sanitizers, ccache.

option(FLOORCUE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(FLOORCUE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLOORCUE_FUZZ "Build the core and the libFuzzer targets in tests/fuzz (clang only, docs/fuzzing.md)" OFF)

find_program(FLOORCUE_CCACHE ccache)
if(FLOORCUE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FLOORCUE_CCACHE}")
endif()

if(FLOORCUE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer: the core gets coverage instrumentation and both sanitizers; only the fuzz targets
# link libFuzzer's main (-fsanitize=fuzzer, tests/fuzz/CMakeLists.txt).
if(FLOORCUE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOORCUE_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(FLOORCUE_SANITIZE)
    message(FATAL_ERROR "FLOORCUE_FUZZ already builds with ASan + UBSan; leave FLOORCUE_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The one place that decides the warnings of every floorcue target.
function(floorcue_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           -Wdouble-promotion -Wformat=2
                                           -Wimplicit-fallthrough
                                           # {file} for a SourceLocation is idiomatic C++20.
                                           -Wno-missing-field-initializers)
  # Sanitizer instrumentation makes GCC's flow-based warnings (maybe-uninitialized,
  # array-bounds) fire inside libstdc++; the plain build is the one that enforces warnings.
  if(FLOORCUE_WARNINGS_AS_ERRORS AND NOT FLOORCUE_SANITIZE AND NOT FLOORCUE_FUZZ)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
