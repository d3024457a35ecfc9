// history.csv: one row per converged step (design §3, output.history).
//
// Columns: step, time, then each named history quantity in the order given,
// then newton_iterations, wall_seconds. Numbers are written in the shortest
// form that reads back to the same double (lossless, like %.17g but without
// trailing noise); NaN and infinities as nan, inf, -inf. A column name holding
// a comma, a quote or a line break is quoted as RFC 4180 says.
//
// Every row is flushed when appended, so a run stopped at any time keeps all
// rows written so far. Only rank 0 writes.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace rhizo {

class History {
public:
  /// Creates (truncates) the file at `path`, creating missing parent
  /// directories, and writes the header. Throws std::runtime_error naming the
  /// path if it cannot.
  History(const std::string& path, std::vector<std::string> column_names);
  /// Restart (issue 14): recreates the file at `path` with `text`, the
  /// header and rows of an earlier run's text(), and appends from there.
  History(const std::string& path, std::vector<std::string> column_names, const std::string& text);
  ~History();
  History(const History&) = delete;
  History& operator=(const History&) = delete;

  /// Writes one row and flushes it. `values` holds one value per column name
  /// (std::invalid_argument otherwise).
  void append(int step, double time, const std::vector<double>& values, int newton_iterations,
              double wall_seconds);

  const std::string& path() const { return path_; }
  /// Everything written so far, header included (for a checkpoint).
  const std::string& text() const { return text_; }
  const std::vector<std::string>& column_names() const { return column_names_; }

private:
  std::string path_;
  std::vector<std::string> column_names_;
  std::FILE* file_ = nullptr;  ///< owned; closed by the destructor
  std::string text_;
  void open_with(const std::string& text);
};

}  // namespace rhizo
