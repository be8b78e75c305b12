#pragma once
/// \file
/// Numbers as users write them in scenario files and on the command line: decimal, with an
/// optional sign, fraction and exponent. Hexadecimal ("0x10"), "inf" and "nan", which
/// strtod would take, are refused: they are almost always a mistake.

#include <optional>
#include <string>

namespace lc3sim {

/// The value of `text` when it is a finite decimal number, else nothing.
std::optional<double> ParseDecimal(const std::string& text);

/// Appends the shortest text that reads back as the same double (traces, so that a replay
/// or a Python load holds exactly the values the run used; and times in messages, where
/// two different values must show different digits).
void AppendShortestDecimal(std::string& out, double value);

/// The same text as a string: -1, 1e-09, 1.0000001 (std::to_string writes -1.000000,
/// -0.000000 and 1.000000, the last two hiding why a value was refused).
std::string ShortestDecimal(double value);

}  // namespace lc3sim
