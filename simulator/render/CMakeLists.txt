# picket_render: the deterministic column ray-casting RGB-D renderer (standard library only)
add_library(picket_render STATIC src/renderer.cpp)
target_include_directories(picket_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(picket_render PUBLIC cxx_std_20)
# header-only: the thesis's numbers (the Kinect's range)
target_link_libraries(picket_render PUBLIC picket_thesis)
# no fused multiply-add contraction: the same inputs give the same bits on every machine
target_compile_options(picket_render PRIVATE -ffp-contract=off)
picket_add_flags(picket_render)

# bench_render: one-thread timing of the renderer on a thesis-like world (scripts/bench_render)
add_executable(bench_render bench/bench_render.cpp)
target_link_libraries(bench_render PRIVATE picket_render)
picket_add_flags(bench_render)
