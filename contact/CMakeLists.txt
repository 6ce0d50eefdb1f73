# grip_contact: rigid surfaces, penalty contact with elastic-stick friction, the friction law
# of the PCAM paper's eq. 1 and the nodal areas nodal / pcam.
add_library(grip_contact contact_pair.cpp friction_law.cpp)
target_include_directories(grip_contact PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grip_contact PUBLIC grip_core)
target_compile_options(grip_contact PRIVATE ${GRIP_WARNINGS})
