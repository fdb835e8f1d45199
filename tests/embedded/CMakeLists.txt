# Compile-only: every planner with every profile under the embedded flags
# (instantiate_planners.cpp says why). An object library, so it is part of
# every build (host and cross) and never linked.
add_library(sextant_embedded_instantiations OBJECT instantiate_planners.cpp)
target_link_libraries(sextant_embedded_instantiations PRIVATE sextant_app_beacon sextant_firmware sextant_warnings sextant_embedded_flags)
