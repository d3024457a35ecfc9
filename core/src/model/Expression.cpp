#include "rhizo/model/Expression.h"

#include <muParser.h>

#include <sstream>
#include <stdexcept>

namespace rhizo {

struct Expression::Parser {
  mu::Parser parser;
  double x = 0, y = 0, z = 0, t = 0;

  explicit Parser(const std::string& text) {
    parser.DefineVar("x", &x);
    parser.DefineVar("y", &y);
    parser.DefineVar("z", &z);
    parser.DefineVar("t", &t);
    parser.DefineConst("pi", 3.14159265358979323846);
    parser.SetExpr(text);
    parser.Eval();  // compiles, and reports unknown variables now rather than mid-run
  }
};

Expression::Expression() = default;

Expression::Expression(double constant) : constant_(constant) {
  std::ostringstream os;
  os.precision(17);
  os << constant;
  text_ = os.str();
}

Expression::Expression(const std::string& text) : text_(text) {
  try {
    parser_ = std::make_unique<Parser>(text);
    uses_time_ = parser_->parser.GetUsedVar().count("t") != 0;
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("invalid expression '" + text + "': " + e.GetMsg());
  }
}

Expression::Expression(const Expression& other)
    : constant_(other.constant_), uses_time_(other.uses_time_), text_(other.text_) {
  if (other.parser_) parser_ = std::make_unique<Parser>(other.text_);
}

Expression& Expression::operator=(const Expression& other) {
  if (this != &other) {
    constant_ = other.constant_;
    uses_time_ = other.uses_time_;
    text_ = other.text_;
    parser_ = other.parser_ ? std::make_unique<Parser>(other.text_) : nullptr;
  }
  return *this;
}

Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

double Expression::operator()(double x, double y, double z, double t) const {
  if (!parser_) return constant_;
  parser_->x = x;
  parser_->y = y;
  parser_->z = z;
  parser_->t = t;
  return parser_->parser.Eval();
}

}  // namespace rhizo
