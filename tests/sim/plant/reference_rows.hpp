// Reading the published reference rows of tests/sim/plant/data (CSV with a header row).
#pragma once

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace auvlos::sim::test {

/// One row of a reference sample, by column name.
using Row = std::map<std::string, double>;

/// The rows of tests/sim/plant/data/<file> (CRLF tolerated); REQUIREs the file to be readable.
inline std::vector<Row> readReferenceRows(const std::string& file) {
  const char* root = std::getenv("AUVLOS_SOURCE_DIR");
  REQUIRE(root != nullptr);
  const std::string path = std::string(root) + "/tests/sim/plant/data/" + file;
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string line;
  const auto next_line = [&in, &line]() {
    if (!std::getline(in, line)) {
      return false;
    }
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();  // tolerate CRLF line ends
    }
    return true;
  };
  REQUIRE(next_line());
  std::vector<std::string> names;
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) {
      names.push_back(name);
    }
  }
  std::vector<Row> rows;
  while (next_line()) {
    if (line.empty()) {
      continue;
    }
    std::stringstream cells(line);
    std::string cell;
    Row row;
    for (const std::string& name : names) {
      REQUIRE(std::getline(cells, cell, ','));
      row[name] = std::stod(cell);
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace auvlos::sim::test
