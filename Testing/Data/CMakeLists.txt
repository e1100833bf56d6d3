# Tests on the real volumes of ../shared/data: each skips (exit 125) when its data is absent.
svx_add_python_test(data.labels_frog "${CMAKE_CURRENT_SOURCE_DIR}/test_frog.py" LABELS data SCRIPT)
svx_add_python_test(data.readers "${CMAKE_CURRENT_SOURCE_DIR}/test_readers.py" LABELS data SCRIPT)
