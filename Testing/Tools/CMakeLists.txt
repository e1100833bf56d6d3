svx_add_python_test(tools.svx_cli "${CMAKE_CURRENT_SOURCE_DIR}/test_svx_cli.py" LABELS tools)
svx_add_python_test(tools.store_resume "${CMAKE_CURRENT_SOURCE_DIR}/test_store_resume.py" LABELS tools)
svx_add_python_test(tools.svx_render "${CMAKE_CURRENT_SOURCE_DIR}/test_svx_render.py" LABELS tools)
svx_add_python_test(tools.bad_inputs "${CMAKE_CURRENT_SOURCE_DIR}/test_bad_inputs.py" LABELS tools)
