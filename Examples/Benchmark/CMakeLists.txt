# Benchmark programs (not tests): they print times and peak memory of the stages on real cases.
add_executable(crossvol_decomposition_benchmark DecompositionBenchmark.cxx)
target_link_libraries(crossvol_decomposition_benchmark PRIVATE CrossVol::Core)
