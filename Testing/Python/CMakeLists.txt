# Python tests of the splitvoxel package, with Debian's /usr/bin/python3 (it sees python3-paraview).
svx_add_python_test(python.splitvoxel "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_python.py" LABELS python)
svx_add_python_test(python.mapper "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_mapper.py" LABELS "python;opengl" WINDOW)
svx_add_python_test(python.conformance "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_conformance.py" LABELS "python;opengl" WINDOW)
svx_add_python_test(python.bad_inputs "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_bad_inputs.py" LABELS python)
svx_add_python_test(python.pieces "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_pieces.py" LABELS python)
svx_add_python_test(python.concurrency "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_concurrency.py" LABELS python)
svx_add_python_test(python.voxelizer "${CMAKE_CURRENT_SOURCE_DIR}/test_splitvoxel_voxelizer.py" LABELS "python;data")
