# Tiger: the smallest model of the interface (docs/adding-a-model.md). The
# model is header-only so the planners can inline its hooks; the one source
# file compiles the header under the embedded flags and checks the concept.
add_library(sextant_app_tiger STATIC src/tiger_model.cpp)
target_include_directories(sextant_app_tiger PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_tiger PUBLIC sextant_core PRIVATE sextant_warnings sextant_embedded_flags)
