# GoogleTest on the VTK-free core: no VTK, no OpenGL.
include(GoogleTest)

add_executable(svxCoreTests
  TestBrickCache.cpp
  TestBrickPool.cpp
  TestDevicePool.cpp
  TestConversion.cpp
  TestDirectLabelFit.cpp
  TestIntensityFit.cpp
  TestLabelFit.cpp
  TestPhantoms.cpp
  TestPlaneCode.cpp
  TestRayCaster.cpp
  TestSplitField.cpp
  TestOctree.cpp
  TestStore.cpp
  TestStoreIntegrity.cpp
  TestValueCodec.cpp
  TestVolumeHeader.cpp)
target_link_libraries(svxCoreTests PRIVATE svxcore GTest::gtest_main SQLite::SQLite3)
gtest_discover_tests(svxCoreTests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS core)

if (SVX_HAVE_CUDA)
  add_executable(svxCudaTests TestResampleCuda.cpp)
  target_link_libraries(svxCudaTests PRIVATE svxcuda GTest::gtest_main)
  # GTEST_SKIP prints "[  SKIPPED ]": CTest reports such a test as skipped, not passed.
  gtest_discover_tests(svxCudaTests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "core;cuda" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif ()
