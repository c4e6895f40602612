#pragma once
/// The kinds of option a `tumorvis` command declares on its CLI11 command, each bound to a
/// field of the command's options struct (a plain `T` or `std::optional<T>`, set only when the
/// option is given): numbers through the ranged parsers of Arguments.h (finite, within the
/// range, whole numbers as digits only; the message names the option and the range),
/// enumerations through CLI11's IsMember (a wrong value exits 2 listing the allowed ones).
/// The generated help shows each option's value name, range, choices and default.
/// An option given twice keeps the last value, as the hand-written parser did.
#include "Arguments.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tv::cli {

/// `value` as the help writes a default (shortest decimal).
std::string shortDefault(double value);

namespace detail {
template <class T> struct Plain { using type = T; };
template <class T> struct Plain<std::optional<T>> { using type = T; };
} // namespace detail

/// `name VALUE` parsed by `parse(text)` into `target` (any text to value function that throws
/// UsageError on bad input). `valueName` is the help's placeholder, e.g. "AZ,EL".
template <class Target, class Parse>
CLI::Option* addParsed(CLI::App& command, const std::string& name, const std::string& valueName, Target& target, Parse parse,
                       const std::string& help) {
  return command.add_option_function<std::string>(name, [&target, parse](const std::string& text) { target = parse(text); }, help)
      ->type_name(valueName);
}

/// A finite number within [lo, hi] (parseNumber).
template <class Target>
CLI::Option* addNumber(CLI::App& command, const std::string& name, const std::string& valueName, Target& target, double lo,
                       double hi, const std::string& help) {
  CLI::Option* option = addParsed(
      command, name, valueName, target,
      [name, lo, hi](const std::string& text) { return parseNumber(text, name, lo, hi); }, help + " [" + rangeText(lo, hi) + "]");
  if constexpr (!std::is_same_v<Target, std::optional<double>>) option->default_str(shortDefault(double(target)));
  return option;
}

/// A whole number within [lo, hi] (parseInteger: digits only, no "2.5", "1e3" or "0x10").
template <class Target>
CLI::Option* addInteger(CLI::App& command, const std::string& name, const std::string& valueName, Target& target, long lo,
                        long hi, const std::string& help) {
  using Value = typename detail::Plain<Target>::type;
  CLI::Option* option = addParsed(
      command, name, valueName, target,
      [name, lo, hi](const std::string& text) { return Value(parseInteger(text, name, lo, hi)); },
      help + " [" + std::to_string(lo) + ".." + std::to_string(hi) + "]");
  if constexpr (!std::is_same_v<Target, std::optional<Value>>) option->default_str(std::to_string(target));
  return option;
}

/// Exactly `count` comma-separated finite numbers, each within [lo, hi] (parseNumbers).
CLI::Option* addNumbers(CLI::App& command, const std::string& name, const std::string& valueName,
                        std::optional<std::vector<double>>& target, std::size_t count, double lo, double hi, const std::string& help);
/// "A,B" (parsePair); the help shows the pair's default unless the target is optional.
CLI::Option* addPair(CLI::App& command, const std::string& name, const std::string& valueName, std::pair<double, double>& target,
                     double lo, double hi, const std::string& help);
CLI::Option* addPair(CLI::App& command, const std::string& name, const std::string& valueName,
                     std::optional<std::pair<double, double>>& target, double lo, double hi, const std::string& help);
/// "WxH" (or "N" when `squareAllowed`) with whole numbers within [lo, hi] (parseSize).
CLI::Option* addSize(CLI::App& command, const std::string& name, ImageSize& target, int lo, int hi, bool squareAllowed,
                     const std::string& help);

/// One of `names` (CLI11's IsMember). The help lists them and the default when `target` has one.
CLI::Option* addChoice(CLI::App& command, const std::string& name, const std::string& valueName, std::string& target,
                       const std::vector<std::string>& names, const std::string& help);
CLI::Option* addChoice(CLI::App& command, const std::string& name, const std::string& valueName,
                       std::optional<std::string>& target, const std::vector<std::string>& names, const std::string& help);
/// One of the names of `choices`, stored as its value (the check is CLI11's IsMember).
template <class Target, class Value>
CLI::Option* addChoice(CLI::App& command, const std::string& name, const std::string& valueName, Target& target,
                       const std::vector<std::pair<std::string, Value>>& choices, const std::string& help) {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  CLI::Option* option = addParsed(command, name, valueName, target,
                                  [choices](const std::string& text) {
                                    for (const auto& choice : choices)
                                      if (choice.first == text) return choice.second;
                                    return choices.front().second; // unreachable: IsMember checked the name
                                  },
                                  help);
  option->check(CLI::IsMember(names));
  if constexpr (std::is_same_v<Target, Value>)
    for (const auto& choice : choices)
      if (choice.second == target) option->default_str(choice.first);
  return option;
}

/// "A,B,..." with each one of `names` (CLI11's IsMember), in command-line order; repeating the
/// option adds to the list.
CLI::Option* addChoiceList(CLI::App& command, const std::string& name, const std::string& valueName,
                           std::vector<std::string>& target, const std::vector<std::string>& names, const std::string& help);

/// Free text (a path, a UID) into `target`; an optional target stays empty unless given.
CLI::Option* addText(CLI::App& command, const std::string& name, const std::string& valueName, std::string& target,
                     const std::string& help);
CLI::Option* addText(CLI::App& command, const std::string& name, const std::string& valueName, std::optional<std::string>& target,
                     const std::string& help);
/// A repeatable option: every occurrence's value, in command-line order (one value each).
CLI::Option* addRepeated(CLI::App& command, const std::string& name, const std::string& valueName,
                         std::vector<std::string>& target, const std::string& help);
/// The command's positional argument(s) (required unless `optional`).
CLI::Option* addPositional(CLI::App& command, const std::string& name, std::string& target, const std::string& help,
                           bool optional = false);
CLI::Option* addPositionals(CLI::App& command, const std::string& name, std::vector<std::string>& target, const std::string& help);
/// A flag (no value).
CLI::Option* addFlag(CLI::App& command, const std::string& name, bool& target, const std::string& help);

} // namespace tv::cli
