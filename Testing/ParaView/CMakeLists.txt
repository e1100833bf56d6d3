# pvbatch loads the plugin and runs the filters; it needs an X server (SVX_XVFB).
find_program(SVX_PVBATCH pvbatch)
if (SVX_PVBATCH)
  # svx_add_pvbatch_test(NAME SCRIPT FAILURE_REGEX): the script gets the plugin and the svx tool.
  function (svx_add_pvbatch_test name script failure)
    add_test(NAME ${name}
      COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_retrying.sh" "${SVX_PVBATCH}"
        "${CMAKE_CURRENT_SOURCE_DIR}/${script}" "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
    set_tests_properties(${name} PROPERTIES LABELS paraview TIMEOUT 300
      ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
      FAIL_REGULAR_EXPRESSION "${failure}" RESOURCE_LOCK ${SVX_XSERVER_LOCK})
  endfunction ()
  svx_add_pvbatch_test(paraview.plugin TestSplitVoxelPlugin.py "Traceback|ERR\\|")
  svx_add_pvbatch_test(paraview.representation TestSplitVoxelRepresentation.py "Traceback|ERR\\|")
  # Errors are what this one expects (VTK prints them as ERR|): it fails on a crash or a
  # failed assertion only.
  svx_add_pvbatch_test(paraview.bad_stores TestSplitVoxelPluginBadStores.py "Traceback|Segmentation fault|Aborted")
else ()
  message(WARNING "SplitVoxel: pvbatch not found, the plugin test is not registered")
endif ()
