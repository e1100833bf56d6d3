# svx-gpu-bench: the core and the CUDA library only (no VTK), for GPU machines without either.
add_executable(svx-gpu-bench main.cpp)
target_link_libraries(svx-gpu-bench PRIVATE svxcuda svxcore CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(svx-gpu-bench PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
