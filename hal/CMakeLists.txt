# hal/: interfaces only, plus the empty implementation for tests.
add_library(sextant_hal INTERFACE)
target_include_directories(sextant_hal INTERFACE include)
target_link_libraries(sextant_hal INTERFACE sextant_core)
