#pragma once
// Chosen cells as the beacon set of a navigation scenario, so that a deployment
// feeds the beacon mission. The scenario format is JSON; the mission's reader
// overlays the keys a file gives on its default scenario, so a file holding only
// "beacons" is a valid scenario.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sextant/infospace/types.hpp"

namespace sextant::io {

// Where cells sit in the world: cell c = row * N + col has its centre at
// (origin_x + (col + 0.5) * cell_size, origin_y + (row + 0.5) * cell_size).
struct GridPlacement {
  int grid = 1;
  double cell_size = 1.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
};

// [[x, y], ...] in the order the cells were chosen.
nlohmann::json beacon_positions(const std::vector<infospace::Index>& cells, const GridPlacement& placement);

// The scenario to write: a copy of `base` (a JSON object; its other top-level
// keys are kept as they are) with "beacons" replaced.
nlohmann::json scenario_with_beacons(const nlohmann::json& base, const nlohmann::json& beacons);

// Reads a JSON object from `path`. Throws cli::InputError "FILE:LINE: ..." when
// the file is missing, is not JSON, or is not an object.
nlohmann::json read_json_object(const std::string& path);

// Writes `content` to `path` through a temporary file and a rename, so that a
// failure never leaves a half-written file. Throws std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace sextant::io
