stride_add_bench(sim_bench SOURCES sim_bench.cpp LIBS stride_simulation stride_render
                 stride_sim_marathon)
target_compile_definitions(sim_bench PRIVATE STRIDE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
