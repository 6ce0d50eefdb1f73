# grip_core: the data structures every part shares (mesh, nodal fields), the input schema and
# its validation, the parallel maps and exchange, and the output writers.
add_library(grip_core
  input/json_tree.cpp
  input/schema.cpp
  input/scene_schema.cpp
  input/ignored_keys.cpp
  input/yaml_reader.cpp
  mesh/mesh.cpp
  mesh/gmsh_reader.cpp
  mesh/tire.cpp
  parallel/partition.cpp
  parallel/exchange.cpp
  output/history.cpp
  output/output_table.cpp
  output/fields_writer.cpp
  output/checkpoint_file.cpp
  output/summary.cpp
  output/run_log.cpp
)
target_include_directories(grip_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_include_directories(grip_core PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(grip_core PUBLIC nlohmann_json::nlohmann_json fmt::fmt grip_trilinos
                                PRIVATE ${HDF5_C_LIBRARIES} grip_yaml)
target_compile_options(grip_core PRIVATE ${GRIP_WARNINGS})
target_compile_definitions(grip_core PUBLIC GRIP_VERSION="${PROJECT_VERSION}")
