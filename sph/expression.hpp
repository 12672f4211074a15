// Safe arithmetic formulas for scene initial conditions, e.g. a Taylor-Green velocity
// `-cos(2*pi*x)*sin(2*pi*y)`. Parsed once into a postfix program, then evaluated per particle at
// setup; no code from the scene is ever executed.
//
// Grammar: numbers (1, 0.5, .5, 1e-3), variables, constants pi and e, + - * /, ^ (power,
// right-associative, binds tighter than unary minus: -x^2 = -(x^2)), unary minus and plus,
// parentheses, and the functions sin cos tan exp log sqrt abs sinh cosh tanh (one argument),
// atan2(y, x) (two), min and max (two or more).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

class Expression {
 public:
  // `variables` are the names the formula may use, in the order evaluate() receives values;
  // a variable shadows a constant of the same name. Throws std::invalid_argument with a 1-based
  // column on a syntax error ("unexpected ')' at column 7"), and on variable names that are not
  // identifiers, repeat, or name a function.
  static Expression parse(std::string_view text, std::vector<std::string> variables);

  // values[i] is the value of variables[i]; throws std::invalid_argument on a count mismatch.
  double evaluate(std::span<const double> values) const;
  double evaluate(std::initializer_list<double> values) const {
    return evaluate(std::span<const double>(values.begin(), values.size()));
  }

  const std::string& text() const { return text_; }
  const std::vector<std::string>& variables() const { return variables_; }
  // True if the value depends on no variable (it is folded to one number).
  bool is_constant() const;

  // Evaluation uses a fixed-size stack; formulas needing more are rejected by parse().
  static constexpr std::size_t kMaxStackDepth = 64;

 private:
  friend class ExpressionParser;
  enum class Op : std::uint8_t {
    Constant,
    Variable,
    Negate,
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Call1,
    Call2
  };
  struct Instruction {
    Op op;
    std::size_t variable = 0;                    // Op::Variable
    double constant = 0.0;                       // Op::Constant
    double (*unary)(double) = nullptr;           // Op::Call1
    double (*binary)(double, double) = nullptr;  // Op::Call2
  };

  Expression() = default;
  static double apply_unary(const Instruction& instruction, double a);
  static double apply_binary(const Instruction& instruction, double a, double b);

  std::string text_;
  std::vector<std::string> variables_;
  std::vector<Instruction> program_;  // postfix
};

}  // namespace sph
