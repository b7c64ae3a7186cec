# Benchmarks (STYLE.md): kernel_bench.cpp (BM_ObserverKernel/<sources>) and
# footprint_bench.cpp (BM_Footprint/<threads>, UseRealTime() because TBB runs
# on other threads). Built only with -DHERON_BUILD_BENCH=ON; add each program
# here when its source lands, e.g.
#   add_executable(kernel_bench kernel_bench.cpp)
#   target_link_libraries(kernel_bench PRIVATE heron::core heron_warnings benchmark::benchmark_main)
find_package(benchmark REQUIRED)
