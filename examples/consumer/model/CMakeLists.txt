# The corridor door model: header-only, like the models inside Sextant, so
# the planners can inline its hooks. It needs Sextant's core only.
add_library(corridor_model INTERFACE)
target_include_directories(corridor_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(corridor_model INTERFACE Sextant::core)
