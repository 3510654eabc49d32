# Project-wide build options: warnings, sanitizers, ccache.

option(FLOORCUE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(FLOORCUE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLOORCUE_FUZZ "Sanitizer build with clang whose fuzz targets are libFuzzer programs (docs/fuzzing.md)" OFF)

# Unity builds (docs/build-times.md): each target's files are compiled in batches of eight, one
# compiler run a batch. What costs in a floorcue file is not parsing its headers but
# instantiating and optimising the same nlohmann-json, CLI11, Eigen and GoogleTest templates
# again; a batch does that once. A name defined in an anonymous namespace must therefore be
# unique among the files of its target (the build says which one is not).
option(FLOORCUE_UNITY_BUILD "Compile each target's files in batches (faster cold builds)" ON)
set(CMAKE_UNITY_BUILD ${FLOORCUE_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

# lld links when it is installed (Debian lld, .ci/debian-packages.txt): test_cli, 117 MB with
# debug information, links in 1.25 s with lld, 3.3 s with gold and 5.0 s with GNU ld, and the
# tree links 70 programs.
option(FLOORCUE_USE_LLD "Link with lld when it is installed" ON)
find_program(FLOORCUE_LLD ld.lld)
if(FLOORCUE_USE_LLD AND FLOORCUE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# ccache when installed, unless a launcher was chosen (-DCMAKE_CXX_COMPILER_LAUNCHER=...).
find_program(FLOORCUE_CCACHE ccache)
if(FLOORCUE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FLOORCUE_CCACHE}")
endif()

# FLOORCUE_FUZZ (clang only) is a sanitizer build too: one build serves both the whole test suite
# under ASan + UBSan and the libFuzzer targets (tests/fuzz/CMakeLists.txt links those with
# -fsanitize=fuzzer). Everything gets libFuzzer's coverage instrumentation (fuzzer-no-link); in
# the programs that do not link libFuzzer the sanitizer runtime's empty callbacks take it.
if(FLOORCUE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOORCUE_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(FLOORCUE_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FLOORCUE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # A sanitizer report needs file and line, not variables: line tables are enough, and cheaper
  # to compile and link than RelWithDebInfo's full -g (clang; GCC's -g1 is the same idea).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options($<$<CONFIG:RelWithDebInfo>:-gline-tables-only>)
  else()
    add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
  endif()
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
  if(FLOORCUE_WARNINGS_AS_ERRORS AND NOT FLOORCUE_SANITIZE)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
