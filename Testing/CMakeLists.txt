set(SVX_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The shared real volumes (tests skip what is absent)")

add_subdirectory(Core)
if (SVX_ENABLE_FUZZING)
  add_subdirectory(Fuzz)
endif ()

if (SVX_HAVE_VTK)
  # Debian's /usr/bin/python3 sees python3-paraview's VTK; the first python3 on PATH may not.
  find_program(SVX_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if (NOT SVX_PYTHON)
    set(SVX_PYTHON "${Python3_EXECUTABLE}")
  endif ()

  # Tests that open an OpenGL window run under a real X server. It runs with -ac: on a loaded
  # machine the client's X authority check fails now and then ("bad X server connection"), and
  # the server only listens on a local socket anyway.
  # Such tests take the resource lock SVX_XSERVER_LOCK: xvfb-run -a picks the first display
  # number without a lock file, and two of them starting at once can pick the same one.
  find_program(SVX_XVFB_RUN xvfb-run REQUIRED)
  set(SVX_XVFB "${SVX_XVFB_RUN}" -a -s "-ac -screen 0 1280x1024x24")
  set(SVX_XSERVER_LOCK xserver)

  # svx_add_python_test(NAME FILE LABELS ... [SCRIPT] [WINDOW]): a pytest file, or with SCRIPT a
  # plain script that exits 125 to be reported as skipped; WINDOW runs it under xvfb-run.
  function (svx_add_python_test name file)
    cmake_parse_arguments(arg "SCRIPT;WINDOW" "" "LABELS" ${ARGN})
    set(launcher)
    if (arg_WINDOW)
      set(launcher ${SVX_XVFB})
    endif ()
    if (arg_SCRIPT)
      add_test(NAME "${name}" COMMAND ${launcher} "${SVX_PYTHON}" "${file}")
      set_tests_properties("${name}" PROPERTIES SKIP_RETURN_CODE 125)
    else ()
      add_test(NAME "${name}" COMMAND ${launcher} "${SVX_PYTHON}" -m pytest -q -p no:cacheprovider "${file}")
    endif ()
    if (arg_WINDOW)
      set_tests_properties("${name}" PROPERTIES RESOURCE_LOCK ${SVX_XSERVER_LOCK})
    endif ()
    set_tests_properties("${name}" PROPERTIES LABELS "${arg_LABELS}" TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${SVX_PYTHON_BUILD_DIR};LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/lib;SVX_BIN=$<TARGET_FILE:svx>;SVX_DATA_DIR=${SVX_DATA_DIR}")
  endfunction ()

  add_subdirectory(Filters)
  add_subdirectory(Python)
  add_subdirectory(Tools)
  add_subdirectory(Data)
  add_subdirectory(Docs)
endif ()
if (SVX_HAVE_PARAVIEW)
  add_subdirectory(ParaView)
  add_subdirectory(Install)
endif ()
