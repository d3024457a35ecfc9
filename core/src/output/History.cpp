// history.csv writer; the format is described in History.h.
#include "rhizo/output/History.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace rhizo {

namespace {

void append_number(std::string& line, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip
  line.append(buf, res.ptr);
}

void append_csv_field(std::string& line, const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) {
    line += field;
    return;
  }
  line += '"';
  for (char c : field) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

}  // namespace

History::History(const std::string& path, std::vector<std::string> column_names)
    : path_(path), column_names_(std::move(column_names)) {
  std::string header = "step,time";
  for (const auto& name : column_names_) {
    header += ',';
    append_csv_field(header, name);
  }
  header += ",newton_iterations,wall_seconds\n";
  open_with(header);
}

History::History(const std::string& path, std::vector<std::string> column_names, const std::string& text)
    : path_(path), column_names_(std::move(column_names)) {
  open_with(text);
}

void History::open_with(const std::string& text) {
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      throw std::runtime_error("cannot create directory '" + parent.string() + "' for history file: " +
                               ec.message());
    }
  }
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot open history file '" + path_ + "': " + std::strerror(errno));

  if (std::fputs(text.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error("cannot write history file '" + path_ + "'");
  }
  text_ = text;
}

History::~History() {
  if (file_) std::fclose(file_);
}

void History::append(int step, double time, const std::vector<double>& values, int newton_iterations,
                     double wall_seconds) {
  if (values.size() != column_names_.size()) {
    throw std::invalid_argument("history file '" + path_ + "': " + std::to_string(values.size()) +
                                " values given for " + std::to_string(column_names_.size()) + " columns");
  }
  std::string line = std::to_string(step);
  line += ',';
  append_number(line, time);
  for (double v : values) {
    line += ',';
    append_number(line, v);
  }
  line += ',';
  line += std::to_string(newton_iterations);
  line += ',';
  append_number(line, wall_seconds);
  line += '\n';
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    throw std::runtime_error("cannot write history file '" + path_ + "': " + std::strerror(errno));
  }
  text_ += line;
}

}  // namespace rhizo
