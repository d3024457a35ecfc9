// A binary archive for checkpoints (output.checkpoint, issue 14): the state
// of a run as plain bytes, written and read back by the object that owns it
// (Problem, ContactInterface, Solver, RunOutput, FieldWriter).
//
// Each value is preceded by a tag naming it, so that a checkpoint that does
// not match the reader (another case, another version, a truncated file)
// fails with the name of the value where it went wrong, never with a crash
// or silently wrong state. Values are stored in the machine's byte order: a
// checkpoint is for restarting on the same machine type, not for exchange.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rhizo {

/// A checkpoint that cannot be read back: truncated, corrupt or from
/// another case. An input error (exit 2), not an internal one.
class CheckpointError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class ArchiveWriter {
public:
  template <class T>
  void put(const std::string& tag, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_tag(tag, sizeof(T));
    append(&v, sizeof(T));
  }
  template <class T>
  void put(const std::string& tag, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_tag(tag, v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void put(const std::string& tag, const std::string& s) {
    put_tag(tag, s.size());
    append(s.data(), s.size());
  }
  const std::string& bytes() const { return bytes_; }

private:
  void put_tag(const std::string& tag, std::uint64_t n) {
    const std::uint32_t len = static_cast<std::uint32_t>(tag.size());
    append(&len, sizeof len);
    append(tag.data(), tag.size());
    append(&n, sizeof n);
  }
  void append(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class ArchiveReader {
public:
  /// `where` names the source in messages (the checkpoint file).
  ArchiveReader(std::string bytes, std::string where) : bytes_(std::move(bytes)), where_(std::move(where)) {}

  template <class T>
  T get(const std::string& tag) {
    static_assert(std::is_trivially_copyable_v<T>);
    expect_tag(tag, sizeof(T), true);
    T v;
    take(&v, sizeof(T), tag);
    return v;
  }
  template <class T>
  std::vector<T> get_vector(const std::string& tag) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = expect_tag(tag, 0, false);
    if (n > (bytes_.size() - pos_) / sizeof(T)) fail("'" + tag + "' is truncated");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T), tag);
    return v;
  }
  /// A vector that must have `n` elements (the case's size of it).
  template <class T>
  std::vector<T> get_vector(const std::string& tag, std::size_t n) {
    std::vector<T> v = get_vector<T>(tag);
    if (v.size() != n)
      fail("'" + tag + "' has " + std::to_string(v.size()) + " values, the case has " + std::to_string(n) +
           " (a checkpoint of another case or mesh)");
    return v;
  }
  std::string get_string(const std::string& tag) {
    const std::vector<char> c = get_vector<char>(tag);
    return std::string(c.begin(), c.end());
  }
  bool at_end() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(where_ + ": " + what);
  }

private:
  std::uint64_t expect_tag(const std::string& tag, std::uint64_t n, bool exact) {
    std::uint32_t len = 0;
    take(&len, sizeof len, tag);
    if (len > bytes_.size() - pos_) fail("truncated or corrupt where '" + tag + "' was expected" + at());
    const std::string found = bytes_.substr(pos_, len);
    pos_ += len;
    if (found != tag) fail("found '" + found + "' where '" + tag + "' was expected" + at() + " (a checkpoint of another version)");
    std::uint64_t size = 0;
    take(&size, sizeof size, tag);
    if (exact && size != n) fail("'" + tag + "' has the wrong size");
    return size;
  }
  void take(void* p, std::size_t n, const std::string& tag) {
    if (n > bytes_.size() - pos_) fail("truncated while reading '" + tag + "'" + at());
    if (n) std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::string at() const { return " (at byte " + std::to_string(pos_) + ")"; }
  std::string bytes_;
  std::string where_;
  std::size_t pos_ = 0;
};

}  // namespace rhizo
