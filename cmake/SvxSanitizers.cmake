# Sanitizer and fuzzing builds (issue 9), both for a build of the core alone (SVX_ENABLE_VTK=OFF):
# VTK's Python modules would need the ASan runtime preloaded into the interpreter.
#  - SVX_ENABLE_SANITIZERS: every target of this project with ASan and UBSan, any report fatal;
#  - SVX_ENABLE_FUZZING: the libFuzzer targets in Testing/Fuzz (clang only). The core they link
#    is instrumented for libFuzzer's coverage and carries ASan and UBSan, so this implies the
#    sanitizers for every target too.
option(SVX_ENABLE_SANITIZERS "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SVX_ENABLE_FUZZING "Build the libFuzzer targets in Testing/Fuzz (needs clang; implies the sanitizers)" OFF)

if (SVX_ENABLE_FUZZING AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SVX_ENABLE_FUZZING needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif ()

if (SVX_ENABLE_SANITIZERS OR SVX_ENABLE_FUZZING)
  if (SVX_HAVE_VTK)
    message(WARNING "SplitVoxel: sanitizers with VTK on; the Python tests will not load the ASan runtime")
  endif ()
  set(_svx_sanitize -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # nvcc knows none of these flags.
  add_compile_options("$<$<COMPILE_LANGUAGE:C,CXX>:${_svx_sanitize}>")
  add_link_options(${_svx_sanitize})
  unset(_svx_sanitize)
endif ()

# svx_instrument_for_fuzzing(TARGET): a library that fuzz targets link gets libFuzzer's coverage
# instrumentation (its callbacks come from the sanitizer runtime in programs that are not fuzzers).
function (svx_instrument_for_fuzzing target)
  if (SVX_ENABLE_FUZZING)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif ()
endfunction ()

# svx_exempt_from_alignment_checks(TARGET): oneTBB's concurrent_hash_map, which OpenVDB's trees
# use to register their accessors, marks buckets with small tagged pointers that UBSan's
# alignment check reports when a tree walks its (even empty) registry. A target whose sources
# instantiate it keeps every other check.
function (svx_exempt_from_alignment_checks target)
  if (SVX_ENABLE_SANITIZERS OR SVX_ENABLE_FUZZING)
    target_compile_options(${target} PRIVATE -fno-sanitize=alignment)
  endif ()
endfunction ()
