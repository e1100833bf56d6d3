# pvbatch loads the plugin and runs the filters; it needs an X server, hence xvfb-run. Its
# server runs with -ac: on a loaded machine the client's X authority check fails now and then
# ("bad X server connection"), and the server only listens on a local socket anyway.
find_program(SVX_PVBATCH pvbatch)
find_program(SVX_XVFB_RUN xvfb-run)
if (SVX_PVBATCH AND SVX_XVFB_RUN)
  add_test(NAME paraview.plugin
    COMMAND "${SVX_XVFB_RUN}" -a -s "-ac -screen 0 1280x1024x24" "${SVX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitVoxelPlugin.py"
      "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
  set_tests_properties(paraview.plugin PROPERTIES LABELS paraview TIMEOUT 300
    ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
    FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|")
else ()
  message(WARNING "SplitVoxel: pvbatch or xvfb-run not found, the plugin test is not registered")
endif ()
