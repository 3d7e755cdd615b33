# Examples: the `crossvol` command-line application (C++), a Python pipeline and a pvbatch script.
add_subdirectory(Cli)
add_subdirectory(Benchmark)
