# apps/: one folder per application. Each has a model library that links
# sextant_core (and sextant_firmware for its mission adapter) only and
# compiles under the embedded flags, so it can be planned and flown on every
# target (docs/adding-a-model.md); host-only parts (scenario files, simulated
# worlds, plots) sit in the application's host/ folder.
add_subdirectory(tiger)
add_subdirectory(rocksample)
add_subdirectory(beacon)
add_subdirectory(lightdark)
add_subdirectory(lightdark2d)
add_subdirectory(precise_beacon)
add_subdirectory(laser_tag)
