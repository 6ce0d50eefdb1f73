# grip_app: scene assembly and the time loop (uses every library); grip: the command line.
add_library(grip_app simulation.cpp checkpoint.cpp parts.cpp constraints.cpp rigid_body.cpp loads.cpp
                     contact_setup.cpp energy_ledger.cpp frame_output.cpp watchdogs.cpp
                     stop_signal.cpp thermal_coupling.cpp study.cpp convergence.cpp
                     probes.cpp exact_times.cpp membranes.cpp)
target_include_directories(grip_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grip_app PUBLIC grip_core grip_physics grip_contact grip_thermal)
target_compile_options(grip_app PRIVATE ${GRIP_WARNINGS})
# grip study calls scripts/plot_study of the source tree for its PNG
target_compile_definitions(grip_app PRIVATE GRIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(grip main.cpp)
target_link_libraries(grip PRIVATE grip_app)
if(TARGET CLI11::CLI11)
  target_link_libraries(grip PRIVATE CLI11::CLI11)
endif()
set_target_properties(grip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
