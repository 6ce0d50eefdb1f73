# grip_physics: elements, materials, amplitudes (constraints and loads live with the app's
# assembly until they need a library of their own).
add_library(grip_physics element_block.cpp membrane.cpp)
target_include_directories(grip_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grip_physics PUBLIC grip_core)
target_compile_options(grip_physics PRIVATE ${GRIP_WARNINGS})
