# Benchmarks (not tests): run them by hand and put the numbers in the issue notes.
#   build/release/bench/btv_bench_convolve [--benchmark_filter=...]
#   build/release/bench/btv_bench_fit
#   build/release/bench/btv_bench_import
#   build/release/bench/btv_bench_drag   (a drag on the CPU backend, paced as in the window)
#   build/release/bench/btv_bench_explore (the chest CT: cursor, slice scroll, clip-plane drag)
#   build/release/bench/btv_bench_pacs   (the chest CT retrieved from a local Orthanc)
#   xvfb-run -a -s "-screen 0 1280x1024x24" build/release/bench/btv_bench_window
#                                        (the running window on the chest CT: event to frame on screen)
add_executable(btv_bench_convolve ConvolveBench.cpp)
target_link_libraries(btv_bench_convolve PRIVATE btv_filters benchmark::benchmark)
target_compile_definitions(btv_bench_convolve PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(btv_bench_fit FitBench.cpp)
target_link_libraries(btv_bench_fit PRIVATE btv_filters benchmark::benchmark)
add_executable(btv_bench_import ImportBench.cpp)
target_link_libraries(btv_bench_import PRIVATE btv_io benchmark::benchmark)
target_compile_definitions(btv_bench_import PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(btv_bench_drag DragBench.cpp)
target_link_libraries(btv_bench_drag PRIVATE btv_workstation benchmark::benchmark)
target_compile_definitions(btv_bench_drag PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(btv_bench_explore ExploreBench.cpp)
target_link_libraries(btv_bench_explore PRIVATE btv_workstation benchmark::benchmark)
target_compile_definitions(btv_bench_explore PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(btv_bench_pacs PacsBench.cpp)
target_link_libraries(btv_bench_pacs PRIVATE btv_net btv_io benchmark::benchmark)
target_compile_definitions(btv_bench_pacs PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(btv_bench_window WindowBench.cpp)
target_link_libraries(btv_bench_window PRIVATE btview_lib benchmark::benchmark)
target_compile_definitions(btv_bench_window PRIVATE BTV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
