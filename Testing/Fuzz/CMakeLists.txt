# libFuzzer targets on the core's readers of untrusted bytes (SVX_ENABLE_FUZZING, clang only);
# run_fuzzers.sh makes their seeds and runs them all.

# svx_add_fuzzer(NAME SOURCES...): a libFuzzer program bin/NAME linking the core; NAME starts
# with svxFuzz, which is how run_fuzzers.sh finds it. Link more with target_link_libraries(NAME ...).
function (svx_add_fuzzer name)
  if (NOT name MATCHES "^svxFuzz")
    message(FATAL_ERROR "svx_add_fuzzer: ${name} does not start with svxFuzz (run_fuzzers.sh would miss it)")
  endif ()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE svxcore)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction ()

svx_add_fuzzer(svxFuzzBrickDecoder FuzzBrickDecoder.cpp)
svx_add_fuzzer(svxFuzzStoreReader FuzzStoreReader.cpp)
svx_add_fuzzer(svxFuzzVolumeHeader FuzzVolumeHeader.cpp)
# The transfer-function parser is the command-line tool's, VTK-free on purpose.
svx_add_fuzzer(svxFuzzTransferFunction FuzzTransferFunction.cpp "${PROJECT_SOURCE_DIR}/Tools/svx/TransferFunctionSpec.cpp")
target_include_directories(svxFuzzTransferFunction PRIVATE "${PROJECT_SOURCE_DIR}/Tools/svx")
target_link_libraries(svxFuzzTransferFunction PRIVATE nlohmann_json::nlohmann_json)

add_executable(svxMakeFuzzSeeds MakeFuzzSeeds.cpp)
target_link_libraries(svxMakeFuzzSeeds PRIVATE svxcore)
