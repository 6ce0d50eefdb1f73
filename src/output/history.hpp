#pragma once
// history.csv: one header line, then one row per history step; each row is written and
// flushed (write(2)) before the next step, so a killed run keeps every finished row.
#include <cstdio>
#include <string>
#include <vector>

namespace grip {

class HistoryWriter {
 public:
  HistoryWriter(const std::string& path, const std::vector<std::string>& columns);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  void write_row(const std::vector<double>& values);
  /// A row as text, written as it is (the rows a restart copies from the interrupted run).
  void write_raw_row(const std::string& line);

 private:
  std::FILE* file_ = nullptr;
  size_t ncol_;
};

/// The base columns of history.csv, in order; a scene adds its per-constraint columns after.
const std::vector<std::string>& history_base_columns();

}  // namespace grip
