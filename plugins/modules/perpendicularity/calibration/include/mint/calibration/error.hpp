#pragma once
// Bad calibration input: the message names the file and line where it can. (CSV reading errors
// are sdk::CsvError, from the SDK's reader.)
#include <stdexcept>

namespace mint::calibration {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mint::calibration
