# GoogleTest suite, run by ctest.  Every tests/<area>/*.cpp file joins the
# one test program, and so does every plugins/<kind>/<name>/test/*.cpp, the
# tests about that plugin alone; test-only plugin libraries live in tests/plugins/ and
# are built into build/lib/pdsim/test-plugins/, which only tests load.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PDSIM_TEST_PLUGIN_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*)
foreach(dir ${PDSIM_TEST_PLUGIN_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The out-of-tree example material, built here as a test-only plugin for
# tests/physics/pmb_conical_test.cpp.
add_subdirectory(${PROJECT_SOURCE_DIR}/examples/plugins/pmb_conical ${CMAKE_CURRENT_BINARY_DIR}/plugins/pmb_conical)

file(GLOB_RECURSE PDSIM_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/framework/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/robustness/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp
     ${PROJECT_SOURCE_DIR}/plugins/*/*/test/*.cpp)
add_executable(pdsim_tests ${PDSIM_TEST_SOURCES})
target_include_directories(pdsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdsim_tests PRIVATE pdsim_study GTest::gtest_main nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
target_compile_definitions(pdsim_tests PRIVATE
  PDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDSIM_PLUGIN_DIR="${PDSIM_PLUGIN_OUTPUT_DIR}"
  PDSIM_TEST_PLUGIN_DIR="${PDSIM_TEST_PLUGIN_OUTPUT_DIR}"
  PDSIM_BINARY="$<TARGET_FILE:pdsim>")
set_target_properties(pdsim_tests PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
add_dependencies(pdsim_tests pdsim)
get_property(test_plugin_targets GLOBAL PROPERTY PDSIM_TEST_PLUGIN_TARGETS)
if(test_plugin_targets)
  add_dependencies(pdsim_tests ${test_plugin_targets})
endif()
# NO_PRETTY_VALUES: a parameterised test is named by its name generator
# (S41/FemVsCalculix.FieldWithinPointThreePercent/gamma30), not followed by
# "# GetParam() = ..." as CMake 3.25 does for generated names.
gtest_discover_tests(pdsim_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 900)

# Repository checks (tests/repository/): the tree stands alone, plugins
# build on the core alone, and every test has a readable name.
add_test(NAME Repository.SelfContained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/self_contained_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Repository.PluginsBuildOnTheCoreAlone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/plugin_layers_test.sh ${PROJECT_SOURCE_DIR}
                 ${PDSIM_PLUGIN_OUTPUT_DIR})
add_test(NAME Repository.PluginAbiHashFollowsHeadersAndFlags
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/abi_hash_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME Repository.ReadableTestNames
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/test_names_test.sh ${PROJECT_BINARY_DIR})
# The CalculiX data can be remade (scripts/calculix_reference.sh) where ccx
# is installed; without it the test is not registered.
find_program(PDSIM_CCX ccx)
find_program(PDSIM_PYTHON3 python3)
if(PDSIM_CCX AND PDSIM_PYTHON3)
  add_test(NAME Repository.CalculixReferenceRemakesTheData
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/repository/calculix_reference_test.sh $<TARGET_FILE:pdsim>
                   ${PROJECT_SOURCE_DIR})
endif()

# Tests of the Python scripts (tests/scripts/, pytest): Debian's python3
# first, since a python3 earlier on PATH (pyenv, a virtualenv) may lack
# pytest.  Not registered where no python3 with pytest is found.
find_program(PDSIM_PYTEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PDSIM_PYTEST_PYTHON)
  find_program(PDSIM_PYTEST_PYTHON python3)
endif()
if(PDSIM_PYTEST_PYTHON)
  execute_process(COMMAND ${PDSIM_PYTEST_PYTHON} -c "import pytest" RESULT_VARIABLE pdsim_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(pdsim_no_pytest EQUAL 0)
    # From PDSIM_SOURCE_DIR when set (scripts/test.sh: a bare copy of the
    # tracked files), as the GoogleTest suite reads its data.
    add_test(NAME Scripts.EnsembleStats
             COMMAND bash -c "exec '${PDSIM_PYTEST_PYTHON}' -m pytest -q -p no:cacheprovider \"\${PDSIM_SOURCE_DIR:-${PROJECT_SOURCE_DIR}}/tests/scripts/test_ensemble_stats.py\"")
  endif()
endif()

# Tests of the Python module (tests/python/, pytest; docs/python.md), with
# the interpreter the module was built for.  Not registered where the
# module is not built, or that python3 lacks pytest or numpy.
if(PDSIM_PYTHON AND TARGET pdsim_python)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE pdsim_no_pytest_numpy
                  OUTPUT_QUIET ERROR_QUIET)
  if(pdsim_no_pytest_numpy EQUAL 0)
    set(pdsim_python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "PDSIM_BINARY=$<TARGET_FILE:pdsim>"
                         "PYTHONDONTWRITEBYTECODE=1")
    if(PDSIM_SANITIZE)
      # The module is built with the sanitizers, the interpreter is not: the
      # runtime must be loaded first, and with it the C++ library, whose
      # __cxa_throw the runtime wraps when it starts (loaded later, by the
      # module, every C++ throw stops the process in a CHECK).  Leaks of the
      # interpreter itself are not ours to report.
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE pdsim_libasan
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE pdsim_libstdcxx
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      list(APPEND pdsim_python_env "LD_PRELOAD=${pdsim_libasan} ${pdsim_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
    endif()
    # From PDSIM_SOURCE_DIR when set (scripts/test.sh: a bare copy of the
    # tracked files), as the GoogleTest suite reads its data.
    add_test(NAME Python.Module
             COMMAND bash -c "cd \"\${PDSIM_SOURCE_DIR:-${PROJECT_SOURCE_DIR}}\" && exec '${Python3_EXECUTABLE}' -m pytest -q -p no:cacheprovider tests/python")
    set_tests_properties(Python.Module PROPERTIES ENVIRONMENT "${pdsim_python_env}" TIMEOUT 900)
  endif()
endif()

# MPI (docs/mpi.md, tests/mpi/): input errors on several ranks are reported
# once, a study spread over 2, 3 and 4 ranks gives the results of one
# process (compared by a python3 script), and one whose working rank is
# killed ends without a hang and resumes to those results.  Through mpirun,
# as a user runs it; CI runs as root, which OpenMPI refuses unless told.  Not
# registered in a build without MPI.
if(PDSIM_MPI AND PDSIM_MPIEXEC)
  set(pdsim_mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
  set(pdsim_mpi_tests)
  # An MPI test: bash runs tests/mpi/SCRIPT with the pdsim program, mpirun
  # and the further arguments (PDSIM_SOURCE_DIR, as scripts/test.sh sets it
  # for its bare copy, says where the scripts are read from).
  set(pdsim_mpi_source "\"\${PDSIM_SOURCE_DIR:-${PROJECT_SOURCE_DIR}}\"")
  set(pdsim_mpi_python "\"${Python3_EXECUTABLE}\"")
  function(pdsim_mpi_test name script)
    set(args "")
    foreach(a ${ARGN})
      string(APPEND args " ${a}")
    endforeach()
    add_test(NAME ${name}
             COMMAND bash -c "exec bash \"\${PDSIM_SOURCE_DIR:-${PROJECT_SOURCE_DIR}}/tests/mpi/${script}\" \"$<TARGET_FILE:pdsim>\" \"${PDSIM_MPIEXEC}\"${args}")
    set(pdsim_mpi_tests ${pdsim_mpi_tests} ${name} PARENT_SCOPE)
  endfunction()
  foreach(np 2 3)
    pdsim_mpi_test(Mpi.InputErrorsOn${np}RanksAreReportedOnce errors_test.sh ${np})
  endforeach()
  if(PDSIM_PYTHON3)
    foreach(np 2 3 4)
      pdsim_mpi_test(Mpi.StudyOn${np}RanksGivesTheSerialResults study_test.sh ${np})
    endforeach()
    pdsim_mpi_test(Mpi.KilledRankEndsTheStudyAndResumeCompletesIt kill_test.sh)
  endif()
  # One scene split over the ranks, compared with one process bit for bit;
  # same_run.py reads the frames through VTK's Python module.
  if(Python3_EXECUTABLE)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import vtk, numpy" RESULT_VARIABLE pdsim_no_vtk_python
                    OUTPUT_QUIET ERROR_QUIET)
    if(pdsim_no_vtk_python EQUAL 0)
      foreach(np 2 3 4)
        pdsim_mpi_test(Mpi.SceneSplitOver${np}RanksGivesTheBitsOfOneProcess split_test.sh ${np} ${pdsim_mpi_python}
                       ${pdsim_mpi_source})
        pdsim_mpi_test(Mpi.DamageSplitOver${np}RanksGivesTheBitsOfOneProcess split_damage_test.sh ${np}
                       ${pdsim_mpi_python} ${pdsim_mpi_source})
      endforeach()
      foreach(np 2 3)
        pdsim_mpi_test(Mpi.CompareOver${np}RanksGivesTheComparisonOfOneProcess compare_test.sh ${np}
                       ${pdsim_mpi_python} ${pdsim_mpi_source})
      endforeach()
      pdsim_mpi_test(Mpi.KilledRankOfASplitRunResumesToTheUninterruptedResults split_kill_test.sh ${pdsim_mpi_python})
    else()
      message(STATUS "No vtk and numpy for ${Python3_EXECUTABLE}: the split-scene MPI tests are not registered")
    endif()
  endif()
  pdsim_mpi_test(Mpi.NumericalFailureOnSplitRanksEndsThemAllWithExit3 split_failure_test.sh 3)
  foreach(np 2 3)
    pdsim_mpi_test(Mpi.SigtermStopsSplitRanksTogetherWithWholeOutputs${np} split_signal_test.sh ${np})
  endforeach()
  set_tests_properties(${pdsim_mpi_tests} PROPERTIES ENVIRONMENT "${pdsim_mpi_env}" TIMEOUT 120 LABELS mpi)
endif()
