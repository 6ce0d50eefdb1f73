# Benchmarks (Google Benchmark): element kernels and whole-scene timings. Not run by CI.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(n ${src} NAME_WE)
  add_executable(${n} ${src})
  target_link_libraries(${n} PRIVATE grip_app benchmark::benchmark)
endforeach()
# bench_host measures the host's vector units: the kernels' instruction set
if(GRIP_ARCH)
  target_compile_options(bench_host PRIVATE -march=${GRIP_ARCH})
endif()
