# A project of its own that uses an installed SplitVoxel:
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
cmake_minimum_required(VERSION 3.16)
project(SplitVoxelExample LANGUAGES C CXX)

# SplitVoxel brings the VTK it was built against (ParaView's, on Debian).
find_package(SplitVoxel REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOImage IOXML RenderingOpenGL2 RenderingVolumeOpenGL2 InteractionStyle)

add_executable(RenderVolume RenderVolume.cxx)
set_target_properties(RenderVolume PROPERTIES CXX_STANDARD 17)
target_link_libraries(RenderVolume PRIVATE SplitVoxel::Filters SplitVoxel::Rendering
  VTK::IOImage VTK::IOXML VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
# VTK's object factories (OpenGL rendering, the interactor style) for this program.
vtk_module_autoinit(TARGETS RenderVolume MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle)
