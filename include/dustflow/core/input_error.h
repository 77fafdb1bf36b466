#pragma once
// The one exception type for bad input, shared by every module.
#include <stdexcept>

namespace dustflow {

/// Thrown for any bad input (file, key, type or value). The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dustflow
