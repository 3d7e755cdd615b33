# Benchmark programs (not tests): they print times and peak memory of the stages on real cases.
add_executable(crossvol_boundary_benchmark BoundaryBenchmark.cxx)
target_link_libraries(crossvol_boundary_benchmark PRIVATE CrossVol::Core)
