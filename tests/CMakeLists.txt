# Three tiers of tests as CTest labels (unit, verification, regression) plus mpi (2 ranks, and
# one comparison on 3).
# Each test is one GoogleTest executable: grip_test(<name> <label> <source>...), with the
# main() of test_main.cpp (MPI and Tpetra initialised).
function(grip_test name label)
  add_executable(${name} ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
  target_link_libraries(${name} PRIVATE grip_app GTest::gtest)
  target_compile_definitions(${name} PRIVATE GRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GRIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 300)
endfunction()

# An MPI test: the same kind of executable run by mpiexec on 2 ranks.
function(grip_mpi_test name)
  add_executable(${name} ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
  target_link_libraries(${name} PRIVATE grip_app GTest::gtest)
  target_compile_definitions(${name} PRIVATE GRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             GRIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2
                                ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
  set_tests_properties(${name} PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()

file(GLOB unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${unit_tests})
  get_filename_component(n ${src} NAME_WE)
  grip_test(unit_${n} unit ${src})
endforeach()
file(GLOB verification_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verification/test_*.cpp)
foreach(src ${verification_tests})
  get_filename_component(n ${src} NAME_WE)
  grip_test(verification_${n} verification ${src})
endforeach()
file(GLOB regression_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_*.cpp)
foreach(src ${regression_tests})
  get_filename_component(n ${src} NAME_WE)
  grip_test(regression_${n} regression ${src})
endforeach()
# scripts/install-deps against stand-in dpkg-query/apt-get/sudo (installs nothing).
add_test(NAME regression_install_deps
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_install_deps.sh)
set_tests_properties(regression_install_deps PROPERTIES LABELS regression TIMEOUT 60)
# ParaView (pvpython) reads fields.xdmf and finds every stress and vector component by name.
add_test(NAME regression_paraview_labels
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_paraview_labels.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/paraview_labels)
set_tests_properties(regression_paraview_labels PROPERTIES LABELS regression TIMEOUT 300)
# ParaView (pvpython) opens the frames of a scene with output.fields and finds only those fields.
add_test(NAME regression_paraview_fields
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_paraview_fields.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/paraview_fields)
set_tests_properties(regression_paraview_fields PROPERTIES LABELS regression TIMEOUT 300)
# The user plot scripts of scripts/ on tiny real runs (1 and 2 ranks), run from another
# directory: their PNGs, -o, the clipped scales, and the refusals (exit 2).
add_test(NAME regression_plot_scripts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_plot_scripts.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/plot_scripts
                 ${MPIEXEC_EXECUTABLE})
set_tests_properties(regression_plot_scripts PROPERTIES LABELS regression TIMEOUT 300 PROCESSORS 2)
# scripts/plot_tire_pattern on small tire runs (1 and 2 ranks) from another directory: the
# PNG, -o, the void ratio it reads from the mesh, the refusals (exit 2).
add_test(NAME regression_tire_plot
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_tire_plot.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/tire_plot
                 ${MPIEXEC_EXECUTABLE})
set_tests_properties(regression_tire_plot PROPERTIES LABELS regression TIMEOUT 300 PROCESSORS 2)
# scripts/linear_hex_elements from another directory: the equivalence of the enhanced-strain
# elements and asqbi on boxes, the block's errors, grip's assumed_strain and fbar against it,
# the cantilever with the beam's clamp, the refusals (exit 2).
add_test(NAME regression_linear_hex_elements
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_linear_hex_elements.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/linear_hex_elements)
set_tests_properties(regression_linear_hex_elements PROPERTIES LABELS regression TIMEOUT 120)
# scripts/probe_spectrum on a synthetic tone (its frequency to an FFT bin) and on real probe
# histories (1 and 2 ranks) from another directory; the refusals (exit 2).
add_test(NAME regression_probe_spectrum
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_probe_spectrum.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/probe_spectrum
                 ${MPIEXEC_EXECUTABLE})
set_tests_properties(regression_probe_spectrum PROPERTIES LABELS regression TIMEOUT 300 PROCESSORS 2)
# scripts/tire_footprint and scripts/tire_rolling_report on coarse static and rolling tire runs,
# from another directory: figures, PNG, --json, refusals (exit 2).
add_test(NAME regression_tire_scripts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_tire_scripts.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/tire_scripts)
set_tests_properties(regression_tire_scripts PROPERTIES LABELS regression TIMEOUT 300)
# SIGTERM / SIGINT sent to a running grip (1 process; mpiexec -np 2): exit code, summary status,
# last history row and frame, checkpoint, and a --restart from it.
add_test(NAME regression_signals
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_signals.py
                 $<TARGET_FILE:grip> ${MPIEXEC_EXECUTABLE} ${PROJECT_BINARY_DIR}/test_tmp/signals serial)
set_tests_properties(regression_signals PROPERTIES LABELS regression TIMEOUT 300)
add_test(NAME mpi_signals
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_signals.py
                 $<TARGET_FILE:grip> ${MPIEXEC_EXECUTABLE} ${PROJECT_BINARY_DIR}/test_tmp/signals mpi)
set_tests_properties(mpi_signals PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
# The resolved scene of `grip check` is a scene: it resolves to itself from another directory
# for every scene of inputs/, and runs of a few short ones give the same history.csv on 1 and 2
# ranks.
add_test(NAME regression_resolved_scene
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_resolved_scene.py
                 $<TARGET_FILE:grip> ${PROJECT_BINARY_DIR}/test_tmp/resolved_scene)
set_tests_properties(regression_resolved_scene PROPERTIES LABELS regression TIMEOUT 600
                     PROCESSORS 2)
file(GLOB mpi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/test_*.cpp)
foreach(src ${mpi_tests})
  get_filename_component(n ${src} NAME_WE)
  grip_mpi_test(mpi_${n} ${src})
endforeach()
# The 1-rank/N-rank comparison on 3 ranks too: the middle rank of 3 owns shared nodes and has
# ghosts (on 2 ranks rank 0 owns every shared node and rank 1 has only ghosts).
add_test(NAME mpi_test_ranks_match_3
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:mpi_test_ranks_match> ${MPIEXEC_POSTFLAGS})
set_tests_properties(mpi_test_ranks_match_3 PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
