# firmware/: the mission application (sense -> filter -> plan -> act -> report)
# written against hal/ and core/, and one folder per board.
add_library(sextant_firmware INTERFACE)
target_include_directories(sextant_firmware INTERFACE include)
target_link_libraries(sextant_firmware INTERFACE sextant_hal sextant_core)
