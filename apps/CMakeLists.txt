# apps/: one folder per application model, each a library that links
# sextant_core only and compiles under the embedded flags, so it can be
# planned on every target (docs/adding-a-model.md).
add_subdirectory(tiger)
