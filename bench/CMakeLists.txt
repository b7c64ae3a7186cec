# Benchmarks (BENCHMARKS.md has the method and the numbers). Built only with
# -DHERON_BUILD_BENCH=ON; bench/run.sh builds and runs them all.
#   kernel_bench     BM_SourceTimeKernel/<K>/<N>, BM_Heron1Kernel, BM_Heron1Baseline
#   footprint_bench  BM_Footprint/<mode>/<threads> (UseRealTime), Phase I, sweeps
#   memory_probe     peak resident memory of EvaluateFootprint on a large grid
#   thread_ratio     2 threads / 1 thread on the 100 x 100 grid, median of alternating pairs
#   loads_bench      BM_TrimRotor/<inflow> (72 azimuths x 20 elements), BM_TrimRotorHoverSwirl, BM_AxialStations, BM_TrimVehicle
#   broadband_bench  BM_SectionSpectrum, BM_RotorSelfNoise/<E>/<A> (self-noise per observer)
#   flyover_table_probe  a flyover's broadband tables against the direct sum (accuracy, not speed)
# bench_main.cpp picks the kernels' SIMD level from HERON_SIMD (unset: the best).
# heron1_1969_baseline.cpp re-implements the 1969 algorithm in C++ (a check
# and kernel_bench's reference, not library code); the 1969 program itself is
# bench/heron1-1969/, built from the top-level CMakeLists.txt.
find_package(benchmark REQUIRED)

add_library(heron_bench_common STATIC heron1_1969_baseline.cpp)
target_link_libraries(heron_bench_common PUBLIC heron::core PRIVATE heron_warnings)
target_compile_definitions(heron_bench_common PUBLIC HERON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(name kernel_bench footprint_bench loads_bench broadband_bench)
  add_executable(${name} ${name}.cpp bench_main.cpp)
  target_link_libraries(${name} PRIVATE heron_bench_common heron_warnings benchmark::benchmark)
endforeach()

add_executable(memory_probe memory_probe.cpp)
target_link_libraries(memory_probe PRIVATE heron_bench_common heron_warnings)

add_executable(thread_ratio thread_ratio.cpp)
target_link_libraries(thread_ratio PRIVATE heron_bench_common heron_warnings)

# What the far-field tables cost a flyover map's levels against the direct
# sum (docs/BROADBAND.md): flyover_table_probe CASE.toml [harmonics [threads]].
add_executable(flyover_table_probe flyover_table_probe.cpp)
target_link_libraries(flyover_table_probe PRIVATE heron_bench_common heron_warnings)
