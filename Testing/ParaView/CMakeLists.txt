# pvbatch loads the plugin and runs the filters; it needs an X server (SVX_XVFB).
find_program(SVX_PVBATCH pvbatch)
if (SVX_PVBATCH)
  add_test(NAME paraview.plugin
    COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_retrying.sh" "${SVX_PVBATCH}"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitVoxelPlugin.py"
      "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
  set_tests_properties(paraview.plugin PROPERTIES LABELS paraview TIMEOUT 300
    ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
    FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|" RESOURCE_LOCK ${SVX_XSERVER_LOCK})
  # Errors are what this one expects (VTK prints them as ERR|): it fails on a crash or a
  # failed assertion only.
  add_test(NAME paraview.bad_stores
    COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_retrying.sh" "${SVX_PVBATCH}"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitVoxelPluginBadStores.py"
      "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
  set_tests_properties(paraview.bad_stores PROPERTIES LABELS paraview TIMEOUT 300
    ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
    FAIL_REGULAR_EXPRESSION "Traceback|Segmentation fault|Aborted" RESOURCE_LOCK ${SVX_XSERVER_LOCK})
else ()
  message(WARNING "SplitVoxel: pvbatch not found, the plugin test is not registered")
endif ()
