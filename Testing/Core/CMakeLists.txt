# GoogleTest on the VTK-free core: no VTK, no OpenGL.
include(GoogleTest)

add_executable(svxCoreTests
  TestBrickCache.cpp
  TestBrickPool.cpp
  TestBrickSlot.cpp
  TestDevicePool.cpp
  TestConversion.cpp
  TestDirectLabelFit.cpp
  TestImageComparison.cpp
  TestImageSampling.cpp
  TestImageStack.cpp
  TestInputLevel.cpp
  TestIntensityFit.cpp
  TestLabelFit.cpp
  TestMeshVoxelizer.cpp
  TestVdbFile.cpp
  TestPhantoms.cpp
  TestPieces.cpp
  TestPlaneCode.cpp
  TestPlanePlacement.cpp
  TestRayCaster.cpp
  TestRayClip.cpp
  TestSplitField.cpp
  TestSurfacePlanes.cpp
  TestOctree.cpp
  TestStore.cpp
  TestStoreIntegrity.cpp
  TestStorePieces.cpp
  TestValueCodec.cpp
  TestVolumeHeader.cpp
  TestVoxelSplitCode.cpp)
target_link_libraries(svxCoreTests PRIVATE svxcore svxvdb svximageio svx_openvdb svx_openimageio GTest::gtest_main SQLite::SQLite3)
svx_exempt_from_alignment_checks(svxCoreTests) # it makes OpenVDB grids itself
gtest_discover_tests(svxCoreTests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)

if (SVX_HAVE_CUDA)
  # One CTest test: it exits 77 (skipped) where no CUDA device is usable.
  add_executable(svxCudaTests CudaTestMain.cpp TestCudaRenderer.cpp TestResampleCuda.cpp)
  target_link_libraries(svxCudaTests PRIVATE svxcuda GTest::gtest)
  add_test(NAME cuda.tests COMMAND svxCudaTests)
  set_tests_properties(cuda.tests PROPERTIES LABELS "core;cuda" SKIP_RETURN_CODE 77)
endif ()
