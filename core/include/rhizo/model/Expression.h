// A scalar value given in the input as a number or as an expression in the
// reference coordinates x, y, z and the time t (muparser syntax, e.g.
// "2.0e-3 * (t - 1)", "1e4 * (0.1 - y)"). Constants are evaluated without the
// parser. Thread-compatible: evaluate() on one object is not re-entrant.
#pragma once

#include <memory>
#include <string>

namespace rhizo {

class Expression {
public:
  Expression();
  explicit Expression(double constant);
  /// Parses `text`. Throws std::invalid_argument with muparser's message on a
  /// syntax error or an unknown variable.
  explicit Expression(const std::string& text);
  Expression(const Expression& other);
  Expression& operator=(const Expression& other);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  ~Expression();

  double operator()(double x, double y, double z, double t) const;
  bool is_constant() const { return parser_ == nullptr; }
  /// True if the expression uses the time t (a number never does).
  bool depends_on_time() const { return uses_time_; }
  const std::string& text() const { return text_; }

private:
  struct Parser;
  double constant_ = 0.0;
  bool uses_time_ = false;
  std::string text_;
  std::unique_ptr<Parser> parser_;
};

}  // namespace rhizo
