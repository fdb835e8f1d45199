# RockSample(n, k) (Smith & Simmons 2004), the classic discrete benchmark with a
# long horizon (docs/rocksample.md). Header-only like Tiger, so the planners
# inline its hooks; the source file compiles the headers under the embedded
# flags and checks the concept for both standard maps.
add_library(sextant_app_rocksample STATIC src/rocksample_model.cpp)
target_include_directories(sextant_app_rocksample PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_rocksample PUBLIC sextant_core PRIVATE sextant_warnings sextant_embedded_flags)
