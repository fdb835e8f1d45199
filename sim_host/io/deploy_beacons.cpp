#include "io/deploy_beacons.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/text_file.hpp"

namespace sextant::io {

nlohmann::json beacon_positions(const std::vector<infospace::Index>& cells, const GridPlacement& placement) {
  nlohmann::json beacons = nlohmann::json::array();
  for (const infospace::Index cell : cells) {
    const infospace::Index row_index = cell / placement.grid;  // integer division: the cell's row
    const auto row = static_cast<double>(row_index);
    const auto col = static_cast<double>(cell % placement.grid);
    beacons.push_back({placement.origin_x + (col + 0.5) * placement.cell_size,
                       placement.origin_y + (row + 0.5) * placement.cell_size});
  }
  return beacons;
}

nlohmann::json scenario_with_beacons(const nlohmann::json& base, const nlohmann::json& beacons) {
  nlohmann::json scenario = base.is_object() ? base : nlohmann::json::object();
  scenario["beacons"] = beacons;
  return scenario;
}

nlohmann::json read_json_object(const std::string& path) {
  const std::string text = read_text_file(path);
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based; count the lines up to it.
    int line = 1;
    const std::size_t limit = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < limit; ++i) line += text[i] == '\n' ? 1 : 0;
    throw cli::InputError(path + ":" + std::to_string(line) + ": json: expected valid JSON (" + e.what() + ")");
  }
  if (!value.is_object()) {
    throw cli::InputError(path + ":1: top level: expected a JSON object (the scenario's keys), got " +
                          std::string(value.type_name()));
  }
  return value;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary);
    out << content;
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write " + temporary);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + path);
  }
}

}  // namespace sextant::io
