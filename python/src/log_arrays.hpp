/// @file
/// A run's log as NumPy columns (the Python module's part of the simulator bindings): the
/// columns' dtypes, units and meanings (LOG_COLUMNS), text columns as codes into a table of
/// names, and the observer that fills the columns while the run goes on.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "bindings.hpp"

namespace auvlos::python {

/// Names of a text column, as codes into a small table (the names are the core's static ones).
class NameColumn {
 public:
  void push(const char* name) {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (ptrs_[i] == name || names_[i] == name) {
        codes_.push_back(static_cast<unsigned char>(i));
        return;
      }
    }
    if (names_.size() == 255) {
      throw std::runtime_error("log: more than 255 distinct names in a text column");
    }
    ptrs_.push_back(name);
    names_.emplace_back(name);
    codes_.push_back(static_cast<unsigned char>(names_.size() - 1));
  }
  void reserve(std::size_t n) { codes_.reserve(n); }
  py::array array() const { return namesArray(codes_, names_); }

 private:
  std::vector<const char*> ptrs_;
  std::vector<std::string> names_;
  std::vector<unsigned char> codes_;
};

/// Fills the log column by column while the run goes on (no Python object per row; no GIL),
/// and writes the CSV too when asked.
class ColumnObserver : public sim::Observer {
 public:
  ColumnObserver(bool keep, std::unique_ptr<sim::CsvLog> csv) : keep_(keep), csv_(std::move(csv)) {}

  void onStart(const sim::RunStart& start) override;
  void onSample(const sim::TickSample& s) override;
  void commitCsv();
  /// The columns as a dict {CSV column name: array}; the buffers move into the arrays.
  py::dict columns();

 private:
  bool keep_;
  std::unique_ptr<sim::CsvLog> csv_;
  std::array<std::vector<double>, sim::kCsvColumns.size()> numbers_{};  // by column index (gaps unused)
  std::vector<std::int32_t> segment_;
  std::array<NameColumn, 3> names_{};
  std::array<std::vector<std::int8_t>, 3> flags_{};  // saturation flags, from kFlagColumn
};

/// LOG_COLUMNS: (name, dtype, unit, meaning) of every column, in the CSV's order.
py::list logColumns();

}  // namespace auvlos::python
