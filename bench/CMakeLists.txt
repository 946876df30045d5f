# Benchmark programs: every bench/<area>/*.cpp with a main() becomes
# build/bin/bench_<area>. Benchmarks are not tests: nothing here runs in
# `make test`; each area's README gives the command that produced the figures
# in BENCHMARKS.md.
file(GLOB PAM_BENCH_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${PAM_BENCH_DIRS})
  get_filename_component(name ${dir} NAME)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(IS_DIRECTORY ${dir} AND bench_sources)
    add_executable(bench_${name} ${bench_sources})
    target_link_libraries(bench_${name} PRIVATE pam)
  endif()
endforeach()
