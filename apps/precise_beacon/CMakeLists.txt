# Precise beacon navigation: a beacon mission in which localisation decides
# the outcome (docs/precise-beacon.md). The model's hooks are inline in its
# header so the planners can inline them; the source file holds the frontier
# value and compiles the header under the embedded flags.
add_library(sextant_app_precise_beacon STATIC src/precise_beacon_model.cpp)
target_include_directories(sextant_app_precise_beacon
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sextant_app_precise_beacon PUBLIC sextant_core PRIVATE sextant_warnings sextant_embedded_flags)
