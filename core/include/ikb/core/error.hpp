#pragma once
// Errors raised at set-up (loading, parsing, validation). The control loop never throws: it
// reports a Status instead (see ikb/core/types.hpp).
#include <stdexcept>
#include <string>

namespace ikb {

// Bad input: a file, a field or a value the user supplied. The message names all three and
// what is allowed, e.g. "scenarios/x.yaml: dt: must be a finite number > 0, got -1".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output file or folder that cannot be written (disk full, permissions): the command stops;
// a sweep does not record it as its case's failure.
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace ikb
