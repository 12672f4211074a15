#include "sph/expression.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "sph/scene_error.hpp"

namespace sph {
namespace {

struct Function {
  std::string_view name;
  int arity;  // 1, 2, or -2 for "two or more" (folded pairwise)
  double (*unary)(double);
  double (*binary)(double, double);
};

// Lambdas rather than &std::sin: the standard library's functions are not addressable.
const std::array<Function, 13> kFunctions{{
    {"sin", 1, [](double a) { return std::sin(a); }, nullptr},
    {"cos", 1, [](double a) { return std::cos(a); }, nullptr},
    {"tan", 1, [](double a) { return std::tan(a); }, nullptr},
    {"exp", 1, [](double a) { return std::exp(a); }, nullptr},
    {"log", 1, [](double a) { return std::log(a); }, nullptr},
    {"sqrt", 1, [](double a) { return std::sqrt(a); }, nullptr},
    {"abs", 1, [](double a) { return std::abs(a); }, nullptr},
    {"sinh", 1, [](double a) { return std::sinh(a); }, nullptr},
    {"cosh", 1, [](double a) { return std::cosh(a); }, nullptr},
    {"tanh", 1, [](double a) { return std::tanh(a); }, nullptr},
    {"atan2", 2, nullptr, [](double y, double x) { return std::atan2(y, x); }},
    {"min", -2, nullptr, [](double a, double b) { return std::min(a, b); }},
    {"max", -2, nullptr, [](double a, double b) { return std::max(a, b); }},
}};

const Function* find_function(std::string_view name) {
  for (const Function& f : kFunctions) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::optional<double> find_constant(std::string_view name) {
  if (name == "pi") return std::numbers::pi;
  if (name == "e") return std::numbers::e;
  return std::nullopt;
}

bool is_name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

std::string at_column(std::size_t column) {
  return " at column " + std::to_string(column);
}

}  // namespace

// Recursive descent over a one-token lookahead, emitting postfix code as it goes and folding
// operations whose operands are all constants.
class ExpressionParser {
 public:
  ExpressionParser(std::string_view text, const std::vector<std::string>& variables)
      : text_(text), variables_(variables) {
    advance();
  }

  std::vector<Expression::Instruction> run() {
    if (token_.kind == Token::End) throw std::invalid_argument("empty expression");
    additive();
    if (token_.kind != Token::End) unexpected();
    return std::move(program_);
  }

 private:
  using Op = Expression::Op;
  using Instruction = Expression::Instruction;

  struct Token {
    enum Kind { Number, Name, Symbol, End } kind = End;
    std::string_view text;
    double number = 0.0;
    std::size_t column = 0;  // 1-based
  };

  // --- Lexer.
  void advance() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    token_ = Token{};
    token_.column = pos_ + 1;
    if (pos_ == text_.size()) return;
    const std::size_t start = pos_;
    const char c = text_[pos_];
    if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
      lex_number();
    } else if (is_name_start(c)) {
      while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
      token_.kind = Token::Name;
    } else if (std::string_view("+-*/^(),").find(c) != std::string_view::npos) {
      ++pos_;
      // Python's ** is accepted as a spelling of ^, a common habit in formulas.
      if (c == '*' && pos_ < text_.size() && text_[pos_] == '*') ++pos_;
      token_.kind = Token::Symbol;
    } else {
      throw std::invalid_argument("unexpected character '" + std::string(1, c) + "'" +
                                  at_column(start + 1));
    }
    token_.text = text_.substr(start, pos_ - start);
  }

  void lex_number() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    }
    // An exponent only if digits follow, so that "2e" reads as 2 followed by the name e.
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t p = pos_ + 1;
      if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
      if (p < text_.size() && is_digit(text_[p])) {
        pos_ = p;
        while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
      }
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto [end, error] = std::from_chars(first, last, token_.number);
    if (error != std::errc() || end != last || !std::isfinite(token_.number)) {
      throw std::invalid_argument("bad number '" + std::string(first, last) + "'" +
                                  at_column(start + 1));
    }
    token_.kind = Token::Number;
  }

  bool is_symbol(std::string_view symbol) const {
    return token_.kind == Token::Symbol && token_.text == symbol;
  }

  [[noreturn]] void unexpected() const {
    if (token_.kind == Token::End) {
      throw std::invalid_argument("unexpected end of expression" + at_column(token_.column));
    }
    throw std::invalid_argument("unexpected '" + std::string(token_.text) + "'" +
                                at_column(token_.column));
  }

  // --- Grammar, lowest precedence first.
  void additive() {
    multiplicative();
    while (is_symbol("+") || is_symbol("-")) {
      const Op op = token_.text == "+" ? Op::Add : Op::Sub;
      advance();
      multiplicative();
      emit_binary(op);
    }
  }

  void multiplicative() {
    unary();
    while (is_symbol("*") || is_symbol("/")) {
      const Op op = token_.text == "*" ? Op::Mul : Op::Div;
      advance();
      unary();
      emit_binary(op);
    }
  }

  // Unary minus binds looser than ^, so -x^2 is -(x^2) as in mathematics.
  void unary() {
    NestingGuard guard(*this);
    if (is_symbol("-")) {
      advance();
      unary();
      emit_unary(Op::Negate, nullptr);
    } else if (is_symbol("+")) {
      advance();
      unary();
    } else {
      power();
    }
  }

  // Right-associative: 2^3^2 = 2^9. The exponent may carry a sign: 2^-1.
  void power() {
    primary();
    if (is_symbol("^") || is_symbol("**")) {
      advance();
      unary();
      emit_binary(Op::Pow);
    }
  }

  void primary() {
    if (token_.kind == Token::Number) {
      emit_constant(token_.number);
      advance();
    } else if (token_.kind == Token::Name) {
      name();
    } else if (is_symbol("(")) {
      const std::size_t open = token_.column;
      advance();
      additive();
      if (!is_symbol(")")) close_failure(open);
      advance();
    } else {
      unexpected();
    }
  }

  void name() {
    const Token name = token_;
    advance();
    const Function* function = find_function(name.text);
    if (is_symbol("(")) {
      if (function == nullptr) {
        throw std::invalid_argument("'" + std::string(name.text) + "' is not a function" +
                                    at_column(name.column));
      }
      call(*function, name.column);
      return;
    }
    const auto variable = std::find(variables_.begin(), variables_.end(), name.text);
    if (variable != variables_.end()) {
      Instruction instruction{Op::Variable};
      instruction.variable = static_cast<std::size_t>(variable - variables_.begin());
      program_.push_back(instruction);
      return;
    }
    if (const std::optional<double> constant = find_constant(name.text)) {
      emit_constant(*constant);
      return;
    }
    if (function != nullptr) {
      throw std::invalid_argument("function '" + std::string(name.text) +
                                  "' needs arguments in parentheses" + at_column(name.column));
    }
    std::string message = "unknown name '" + std::string(name.text) + "'" + at_column(name.column) +
                          " (variables: " + (variables_.empty() ? "none" : join_names(variables_)) +
                          "; constants: pi, e)";
    std::vector<std::string> candidates = variables_;
    candidates.insert(candidates.end(), {"pi", "e"});
    if (const auto guess = closest_name(name.text, candidates)) {
      message += "; did you mean '" + *guess + "'?";
    }
    throw std::invalid_argument(message);
  }

  void call(const Function& function, std::size_t column) {
    const std::size_t open = token_.column;
    advance();  // '('
    int arguments = 0;
    if (!is_symbol(")")) {
      while (true) {
        additive();
        ++arguments;
        // Variadic min/max fold pairwise as arguments arrive.
        if (function.arity < 0 && arguments >= 2) emit_call2(function.binary);
        if (!is_symbol(",")) break;
        advance();
      }
    }
    if (!is_symbol(")")) close_failure(open);
    const bool ok = function.arity < 0 ? arguments >= -function.arity : arguments == function.arity;
    if (!ok) {
      const std::string wanted = function.arity < 0 ? std::to_string(-function.arity) + " or more"
                                                    : std::to_string(function.arity);
      throw std::invalid_argument(std::string(function.name) + " takes " + wanted +
                                  (function.arity == 1 ? " argument" : " arguments") + ", got " +
                                  std::to_string(arguments) + at_column(column));
    }
    advance();  // ')'
    if (function.arity == 1) emit_unary(Op::Call1, function.unary);
    if (function.arity == 2) emit_call2(function.binary);
  }

  [[noreturn]] void close_failure(std::size_t open) const {
    if (token_.kind == Token::End) {
      throw std::invalid_argument("missing ')' for the '(' at column " + std::to_string(open));
    }
    unexpected();
  }

  // --- Code generation with constant folding.
  void emit_constant(double value) {
    Instruction instruction{Op::Constant};
    instruction.constant = value;
    program_.push_back(instruction);
  }

  bool top_is_constant(std::size_t count) const {
    if (program_.size() < count) return false;
    return std::all_of(program_.end() - static_cast<std::ptrdiff_t>(count), program_.end(),
                       [](const Instruction& i) { return i.op == Op::Constant; });
  }

  void emit_unary(Op op, double (*function)(double)) {
    Instruction instruction{op};
    instruction.unary = function;
    if (top_is_constant(1)) {
      program_.back().constant = Expression::apply_unary(instruction, program_.back().constant);
      return;
    }
    program_.push_back(instruction);
  }

  void emit_binary(Op op) { emit_two(Instruction{op}); }

  void emit_call2(double (*function)(double, double)) {
    Instruction instruction{Op::Call2};
    instruction.binary = function;
    emit_two(instruction);
  }

  void emit_two(const Instruction& instruction) {
    if (top_is_constant(2)) {
      const double b = program_.back().constant;
      program_.pop_back();
      program_.back().constant = Expression::apply_binary(instruction, program_.back().constant, b);
      return;
    }
    program_.push_back(instruction);
  }

  // Bounds the recursion depth so that hostile input like "((((...1" cannot overflow the stack.
  struct NestingGuard {
    explicit NestingGuard(ExpressionParser& parser) : parser_(parser) {
      if (++parser_.nesting_ > kMaxNesting) {
        throw std::invalid_argument("expression nests too deeply" +
                                    at_column(parser_.token_.column));
      }
    }
    ~NestingGuard() { --parser_.nesting_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;
    ExpressionParser& parser_;
  };
  static constexpr int kMaxNesting = 200;

  std::string_view text_;
  const std::vector<std::string>& variables_;
  std::size_t pos_ = 0;
  Token token_;
  int nesting_ = 0;
  std::vector<Instruction> program_;
};

double Expression::apply_unary(const Instruction& instruction, double a) {
  return instruction.op == Op::Negate ? -a : instruction.unary(a);
}

double Expression::apply_binary(const Instruction& instruction, double a, double b) {
  switch (instruction.op) {
    case Op::Add:
      return a + b;
    case Op::Sub:
      return a - b;
    case Op::Mul:
      return a * b;
    case Op::Div:
      return a / b;
    case Op::Pow:
      return std::pow(a, b);
    default:
      return instruction.binary(a, b);
  }
}

Expression Expression::parse(std::string_view text, std::vector<std::string> variables) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const std::string& v = variables[i];
    if (v.empty() || !is_name_start(v[0]) || !std::all_of(v.begin(), v.end(), is_name_char)) {
      throw std::invalid_argument("variable name '" + v + "' is not an identifier");
    }
    if (find_function(v) != nullptr) {
      throw std::invalid_argument("variable name '" + v + "' is a function name");
    }
    if (std::find(variables.begin(), variables.begin() + static_cast<std::ptrdiff_t>(i), v) !=
        variables.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::invalid_argument("variable '" + v + "' is listed twice");
    }
  }
  Expression expression;
  expression.program_ = ExpressionParser(text, variables).run();

  // The stack depth the program needs; evaluate() uses a fixed array of kMaxStackDepth.
  std::size_t depth = 0;
  std::size_t max_depth = 0;
  for (const Instruction& instruction : expression.program_) {
    if (instruction.op == Op::Constant || instruction.op == Op::Variable) {
      max_depth = std::max(max_depth, ++depth);
    } else if (instruction.op != Op::Negate && instruction.op != Op::Call1) {
      --depth;
    }
  }
  if (max_depth > kMaxStackDepth) {
    throw std::invalid_argument("expression is too complex (needs " + std::to_string(max_depth) +
                                " pending values, at most " + std::to_string(kMaxStackDepth) + ")");
  }
  expression.text_ = std::string(text);
  expression.variables_ = std::move(variables);
  return expression;
}

double Expression::evaluate(std::span<const double> values) const {
  if (values.size() != variables_.size()) {
    throw std::invalid_argument("expression '" + text_ + "' takes " +
                                std::to_string(variables_.size()) + " values, got " +
                                std::to_string(values.size()));
  }
  std::array<double, kMaxStackDepth> stack;
  std::size_t top = 0;  // number of values on the stack
  for (const Instruction& instruction : program_) {
    switch (instruction.op) {
      case Op::Constant:
        stack[top++] = instruction.constant;
        break;
      case Op::Variable:
        stack[top++] = values[instruction.variable];
        break;
      case Op::Negate:
      case Op::Call1:
        stack[top - 1] = apply_unary(instruction, stack[top - 1]);
        break;
      default:
        --top;
        stack[top - 1] = apply_binary(instruction, stack[top - 1], stack[top]);
        break;
    }
  }
  return stack[0];
}

bool Expression::is_constant() const {
  return std::none_of(program_.begin(), program_.end(),
                      [](const Instruction& i) { return i.op == Op::Variable; });
}

}  // namespace sph
