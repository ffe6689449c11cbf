#pragma once
// A kernel failure (a plugin that rejects its parameters, an image that
// cannot be written): a message and, where it is about the scene, the
// place in the text (DESIGN-NOTES 8).

#include <vermeer/source_location.hpp>

#include <stdexcept>
#include <string>

namespace vermeer {

class KernelError : public std::runtime_error {
 public:
  explicit KernelError(const std::string& message, SourceLocation where = {})
      : std::runtime_error(message), where_(std::move(where)) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

}  // namespace vermeer
