cmake_minimum_required(VERSION 3.16)
# ParaView's CMake config compiles C (its HDF5 and MPI find modules), so C is enabled too.
project(SplitVoxel VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# The VTK modules, their Python package and the plugin are shared libraries.
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

option(SVX_ENABLE_VTK "Build the VTK modules, their Python wrapping and the svx tool" ON)
option(SVX_ENABLE_PARAVIEW "Build the ParaView plugin (needs ParaView)" ON)
option(SVX_ENABLE_CUDA "Build the CUDA sources when nvcc is found" ON)
option(SVX_ENABLE_TESTING "Build the tests" ON)

include(cmake/SvxCuda.cmake)
include(cmake/SvxDependencies.cmake)
include(cmake/SvxSanitizers.cmake)

if (SVX_ENABLE_TESTING)
  enable_testing()
endif ()

add_subdirectory(Module)
svx_instrument_for_fuzzing(svxcore)
if (SVX_HAVE_CUDA)
  add_subdirectory(Tools/svx-gpu-bench)
endif ()
if (SVX_HAVE_VTK)
  include(cmake/SvxVTKModules.cmake)
  add_subdirectory(Tools/svx)
endif ()
set(SVX_PLUGIN_BUILD_DIR "")
if (SVX_HAVE_PARAVIEW)
  include(cmake/SvxParaViewPlugin.cmake)
endif ()
if (SVX_ENABLE_TESTING)
  add_subdirectory(Testing)
endif ()

configure_file(cmake/env.sh.in "${CMAKE_BINARY_DIR}/env.sh" @ONLY)
