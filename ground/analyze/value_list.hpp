// Parsing of the comma-separated numeric options of mvip-analyze
// ("--wrench 0,0,5,0,0,0"), with errors that name the option and the value.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mvip::analyze {

// Bad user input: the CLI prints the message and exits with code 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Exactly `count` finite numbers (count < 0: any non-empty list).
std::vector<double> parse_numbers(const std::string& text, int count, const std::string& option);

// Coil numbers 1..8, no repeats.
std::vector<int> parse_coil_numbers(const std::string& text, const std::string& option);

}  // namespace mvip::analyze
