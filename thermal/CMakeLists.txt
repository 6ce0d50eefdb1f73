# grip_thermal: surface heat equation (columns, layer) integrated with SUNDIALS CVODE.
# SUNDIALS 6.4 and KLU from Debian (libsundials-dev, libsuitesparse-dev), found by path: the
# Debian SUNDIALS config drags in its PETSc and hypre dependencies, which grip does not use.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
set(grip_sundials_libs)
foreach(lib sundials_cvode sundials_nvecserial sundials_nvecparallel sundials_sunlinsolklu
            sundials_sunlinsolband sundials_sunlinsolspgmr sundials_sunmatrixsparse
            sundials_sunmatrixband klu)
  find_library(GRIP_LIB_${lib} ${lib} REQUIRED)
  list(APPEND grip_sundials_libs ${GRIP_LIB_${lib}})
endforeach()

add_library(grip_thermal
  cvode_integrator.cpp
  heat_partition.cpp
  surface_heat.cpp
  surface_laplacian.cpp
)
target_include_directories(grip_thermal PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(grip_thermal SYSTEM PRIVATE ${SUNDIALS_INCLUDE_DIR} ${KLU_INCLUDE_DIR})
target_link_libraries(grip_thermal PUBLIC grip_core MPI::MPI_CXX PRIVATE ${grip_sundials_libs})
target_compile_options(grip_thermal PRIVATE ${GRIP_WARNINGS})
