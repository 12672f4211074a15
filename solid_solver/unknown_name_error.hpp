// A scene word that names no registered unit: the message lists the words that do exist.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace solid {

class UnknownNameError : public std::invalid_argument {
 public:
  UnknownNameError(const std::string& what_kind, const std::string& name,
                   const std::vector<std::string>& known)
      : std::invalid_argument(compose(what_kind, name, known)) {}

 private:
  static std::string compose(const std::string& what_kind, const std::string& name,
                             const std::vector<std::string>& known) {
    std::string message = "unknown " + what_kind + " '" + name + "'; known: ";
    for (std::size_t k = 0; k < known.size(); ++k) message += (k ? ", " : "") + known[k];
    return message;
  }
};

}  // namespace solid
