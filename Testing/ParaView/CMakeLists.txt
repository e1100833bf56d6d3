# pvbatch loads the plugin and runs the filters; it needs an X server (SVX_XVFB).
find_program(SVX_PVBATCH pvbatch)
if (SVX_PVBATCH)
  # svx_add_pvbatch_test(NAME SCRIPT FAILURE_REGEX): the script gets the plugin and the svx tool.
  function (svx_add_pvbatch_test name script failure)
    add_test(NAME ${name}
      COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_retrying.sh" "${SVX_PVBATCH}"
        "${CMAKE_CURRENT_SOURCE_DIR}/${script}" "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
    set_tests_properties(${name} PROPERTIES LABELS paraview TIMEOUT 300
      ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib;SVX_DATA_DIR=${SVX_DATA_DIR}"
      FAIL_REGULAR_EXPRESSION "${failure}" RESOURCE_LOCK ${SVX_XSERVER_LOCK} SKIP_RETURN_CODE 125)
  endfunction ()
  svx_add_pvbatch_test(paraview.plugin TestSplitVoxelPlugin.py "Traceback|ERR\\|")
  svx_add_pvbatch_test(paraview.representation TestSplitVoxelRepresentation.py "Traceback|ERR\\|")
  svx_add_pvbatch_test(paraview.frog TestSplitVoxelFrog.py "Traceback|ERR\\|")
  # Errors are what this one expects (VTK prints them as ERR|): it fails on a crash or a
  # failed assertion only.
  svx_add_pvbatch_test(paraview.bad_stores TestSplitVoxelPluginBadStores.py "Traceback|Segmentation fault|Aborted")
  # The client/server session: a pvserver on localhost (one process, and two under MPI) and
  # pvpython as its client.
  find_program(SVX_PVSERVER pvserver)
  find_program(SVX_PVPYTHON pvpython)
  find_program(SVX_MPIRUN mpirun)
  if (SVX_PVSERVER AND SVX_PVPYTHON)
    set(ranks_of_paraview.client_server 1)
    set(ranks_of_paraview.parallel_server 2)
    set(sessions paraview.client_server)
    if (SVX_MPIRUN)
      list(APPEND sessions paraview.parallel_server)
    endif ()
    foreach (session IN LISTS sessions)
      add_test(NAME ${session}
        COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/client_server.sh" ${ranks_of_${session}}
          "${SVX_PVSERVER}" "${SVX_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitVoxelClientServer.py"
          "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
      set_tests_properties(${session} PROPERTIES LABELS paraview TIMEOUT 300
        ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib"
        FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|" RESOURCE_LOCK ${SVX_XSERVER_LOCK})
    endforeach ()
  endif ()
  # pvbatch on two MPI ranks converting into a store, each rank its piece.
  if (SVX_MPIRUN)
    add_test(NAME paraview.parallel_conversion
      COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/pvbatch_retrying.sh" "${SVX_MPIRUN}" --allow-run-as-root
        --oversubscribe -np 2 "${SVX_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitVoxelParallelConversion.py"
        "${SVX_PLUGIN_BUILD_DIR}/SplitVoxel.so" "$<TARGET_FILE:svx>")
    set_tests_properties(paraview.parallel_conversion PROPERTIES LABELS paraview TIMEOUT 300
      ENVIRONMENT "PV_PLUGIN_PATH=;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib" FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|"
      RESOURCE_LOCK ${SVX_XSERVER_LOCK})
  endif ()
  # The GUI, played by ParaView's own test player: File > Open, Apply, the representation and
  # colouring toolbars (the plugin's GUI part, Plugin/Client).
  find_program(SVX_PARAVIEW paraview)
  if (SVX_PARAVIEW AND SVX_HAVE_PARAVIEW_QT)
    add_test(NAME paraview.gui
      COMMAND ${SVX_XVFB} /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/gui.sh" "${SVX_PARAVIEW}" "${SVX_PLUGIN_BUILD_DIR}"
        "$<TARGET_FILE:svx>" "${CMAKE_CURRENT_SOURCE_DIR}/TestSplitVoxelGUI.xml")
    set_tests_properties(paraview.gui PROPERTIES LABELS paraview TIMEOUT 300
      ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib" FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|"
      RESOURCE_LOCK ${SVX_XSERVER_LOCK})
  endif ()
else ()
  message(WARNING "SplitVoxel: pvbatch not found, the plugin test is not registered")
endif ()
