# grip_physics: elements, materials, amplitudes (constraints and loads live with the app's
# assembly until they need a library of their own).
add_library(grip_physics element_block.cpp membrane.cpp)
target_include_directories(grip_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grip_physics PUBLIC grip_core)
target_compile_options(grip_physics PRIVATE ${GRIP_WARNINGS})
# The batched element loops (docs/performance.md): sqrt without errno so that it vectorises
# (the element code never reads errno), and the instruction set of GRIP_ARCH.
target_compile_options(grip_physics PRIVATE -fno-math-errno)
if(GRIP_ARCH)
  target_compile_options(grip_physics PRIVATE -march=${GRIP_ARCH})
endif()
message(STATUS "grip: element kernels built with -march=${GRIP_ARCH}")
