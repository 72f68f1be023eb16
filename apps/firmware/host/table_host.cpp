// fw_table_host: the comparison table on the host, and the comparison with a target's table.
//
//   fw_table_host --scalar float|double                 print the host table
//   fw_table_host --scalar float|double --compare FILE  compare FILE (the target's output
//       under QEMU) with the host table; exit 1 naming every value beyond the tolerance,
//       a missing or extra row, a different segment or status, or a missing header.
//   options: --ulps N  the distance in units in the last place each value may differ by
//                      (default 0: bit for bit); the target's committed allowance is in
//                      ../ceilings.cmake (table_max_ulps)
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common/gnc_table.hpp"
#include "common/table_format.hpp"
#include "host/table_compare.hpp"

namespace {

using namespace auvlos::firmware;

template <class T>
std::vector<std::string> hostTable() {
  std::vector<std::string> lines;
  char storage[kTableLineCapacity];
  static GncMission<T> loop;     // static: zero-initialised storage, as on the target
  static MissionPath<T> mission;
  if (makeDemoMission(mission) != auvlos::Status::kOk ||
      loop.setParams(tableParams<T>()) != auvlos::Status::kOk ||
      loop.setPath(mission) != auvlos::Status::kOk) {
    throw std::runtime_error("demo mission rejected");
  }
  LineBuffer header(storage, sizeof storage);
  formatHeader<T>(header, kTableRows);
  lines.emplace_back(header.c_str());
  for (std::size_t i = 0; i < kTableRows; ++i) {
    LineBuffer line(storage, sizeof storage);
    formatRow(line, i, loop.update(toNavState<T>(kTableInputs[i]), kControlPeriodS<T>));
    lines.emplace_back(line.c_str());
  }
  return lines;
}

std::string chomp(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) {
    s.pop_back();
  }
  return s;
}

int compare(const std::vector<std::string>& host, const std::string& path, bool is_float,
            const Tolerance& tol) {
  std::ifstream file(path);
  if (!file) {
    std::cerr << "cannot read the target table " << path << "\n";
    return 1;
  }
  std::vector<ParsedRow> target;
  bool header_ok = false;
  const std::string header = chomp(host.front());
  for (std::string line; std::getline(file, line);) {
    line = chomp(line);
    if (line == header) {
      header_ok = true;
    }
    ParsedRow row;
    if (line.rfind("row ", 0) == 0) {
      if (!parseRow(line, is_float, row)) {
        std::cerr << "malformed target line: " << line << "\n";
        return 1;
      }
      target.push_back(row);
    }
  }
  int failures = 0;
  if (!header_ok) {
    std::cerr << "target table lacks the header '" << header << "'\n";
    ++failures;
  }
  if (target.size() != host.size() - 1) {
    std::cerr << "target table has " << target.size() << " rows, host " << host.size() - 1 << "\n";
    ++failures;
  }
  std::vector<std::int64_t> worst(kTableColumnCount, 0);
  for (std::size_t i = 0; i < target.size() && i + 1 < host.size(); ++i) {
    ParsedRow h;
    parseRow(chomp(host[i + 1]), is_float, h);
    const ParsedRow& t = target[i];
    if (t.index != h.index || t.segment != h.segment || t.status != h.status ||
        t.values.size() != h.values.size()) {
      std::cerr << "row " << i << ": host index/segment/status " << h.index << "/" << h.segment
                << "/" << h.status << ", target " << t.index << "/" << t.segment << "/"
                << t.status << "\n";
      ++failures;
      continue;
    }
    for (std::size_t c = 0; c < h.values.size(); ++c) {
      const std::int64_t ulps = ulpDistance(h.ulp_keys[c], h.values[c], t.ulp_keys[c], t.values[c]);
      worst[c] = ulps > worst[c] ? ulps : worst[c];
      if (!withinTolerance(h.ulp_keys[c], h.values[c], t.ulp_keys[c], t.values[c], tol)) {
        std::fprintf(stderr, "row %zu %s: host %.17g target %.17g (%lld ulp)\n", i,
                     kTableColumns[c], h.values[c], t.values[c], static_cast<long long>(ulps));
        ++failures;
      }
    }
  }
  std::int64_t worst_all = 0;
  for (std::size_t c = 0; c < kTableColumnCount; ++c) {
    worst_all = worst[c] > worst_all ? worst[c] : worst_all;
  }
  std::printf("compared %zu rows x %zu columns (%s): worst %lld ulp, %lld allowed\n", target.size(),
              kTableColumnCount, is_float ? "float" : "double", static_cast<long long>(worst_all),
              static_cast<long long>(tol.max_ulps));
  for (std::size_t c = 0; c < kTableColumnCount; ++c) {
    std::printf("  %-18s max %lld ulp\n", kTableColumns[c], static_cast<long long>(worst[c]));
  }
  if (failures != 0) {
    std::fprintf(stderr, "%d differences beyond tolerance\n", failures);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scalar;
  std::string compare_path;
  Tolerance tol;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool has_value = i + 1 < argc;
      if (arg == "--scalar" && has_value) {
        scalar = argv[++i];
      } else if (arg == "--compare" && has_value) {
        compare_path = argv[++i];
      } else if (arg == "--ulps" && has_value) {
        tol.max_ulps = std::stoll(argv[++i]);
        if (tol.max_ulps < 0) {
          throw std::invalid_argument("--ulps must be >= 0");
        }
      } else {
        throw std::invalid_argument("unknown argument '" + arg + "'");
      }
    }
    if (scalar != "float" && scalar != "double") {
      throw std::invalid_argument("--scalar float|double is required");
    }
    const bool is_float = scalar == "float";
    const std::vector<std::string> host = is_float ? hostTable<float>() : hostTable<double>();
    if (compare_path.empty()) {
      for (const std::string& line : host) {
        std::fputs(line.c_str(), stdout);
      }
      return 0;
    }
    return compare(host, compare_path, is_float, tol);
  } catch (const std::exception& e) {
    std::cerr << "fw_table_host: " << e.what() << "\n"
              << "usage: fw_table_host --scalar float|double [--compare FILE] [--ulps N]\n";
    return 2;
  }
}
