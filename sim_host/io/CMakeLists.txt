# sim_host/io and sim_host/report: the host's file formats (Cassandra .POMDP,
# prior CSV, beacon JSON layouts), its CPU clock and its SVG plots. No
# command-line parser here: the applications' host parts link these too.
find_package(nlohmann_json 3 REQUIRED)
add_library(sextant_host_io STATIC
  cassandra_lexer.cpp
  cassandra_reader.cpp
  cassandra_rewards.cpp
  cassandra_writer.cpp
  cpu_clock.cpp
  deploy_beacons.cpp
  deploy_prior.cpp
  deploy_session.cpp
  pomdp_file.cpp
  random_pomdp.cpp
  text_file.cpp
  ../report/deploy_heatmap.cpp
  ../report/svg_bounds.cpp
  ../report/svg_common.cpp
  ../report/svg_suite.cpp)
target_include_directories(sextant_host_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sextant_host_io PUBLIC sextant_core sextant_infospace nlohmann_json::nlohmann_json PRIVATE sextant_warnings)
