#include "OptionDeclarations.h"

#include "Core/NumberText.h"

namespace tv::cli {

std::string shortDefault(double value) { return shortNumber(value); }

CLI::Option* addNumbers(CLI::App& command, const std::string& name, const std::string& valueName,
                        std::optional<std::vector<double>>& target, std::size_t count, double lo, double hi, const std::string& help) {
  return addParsed(
      command, name, valueName, target,
      [name, count, lo, hi](const std::string& text) { return parseNumbers(text, count, name, lo, hi); },
      help + " [each in " + rangeText(lo, hi) + "]");
}

namespace {

template <class Target>
CLI::Option* pairOption(CLI::App& command, const std::string& name, const std::string& valueName, Target& target, double lo,
                        double hi, const std::string& help) {
  return addParsed(
      command, name, valueName, target, [name, lo, hi](const std::string& text) { return parsePair(text, name, lo, hi); },
      help + " [each in " + rangeText(lo, hi) + "]");
}

} // namespace

CLI::Option* addPair(CLI::App& command, const std::string& name, const std::string& valueName, std::pair<double, double>& target,
                     double lo, double hi, const std::string& help) {
  return pairOption(command, name, valueName, target, lo, hi, help)
      ->default_str(shortNumber(target.first) + "," + shortNumber(target.second));
}

CLI::Option* addPair(CLI::App& command, const std::string& name, const std::string& valueName,
                     std::optional<std::pair<double, double>>& target, double lo, double hi, const std::string& help) {
  return pairOption(command, name, valueName, target, lo, hi, help);
}

CLI::Option* addSize(CLI::App& command, const std::string& name, ImageSize& target, int lo, int hi, bool squareAllowed,
                     const std::string& help) {
  CLI::Option* option = addParsed(
      command, name, squareAllowed ? "N|WxH" : "WxH", target,
      [name, lo, hi, squareAllowed](const std::string& text) { return parseSize(text, name, lo, hi, squareAllowed); },
      help + " [whole numbers in " + std::to_string(lo) + ".." + std::to_string(hi) + "]");
  return option->default_str(target.width == target.height && squareAllowed
                                 ? std::to_string(target.width)
                                 : std::to_string(target.width) + "x" + std::to_string(target.height));
}

CLI::Option* addChoice(CLI::App& command, const std::string& name, const std::string& valueName, std::string& target,
                       const std::vector<std::string>& names, const std::string& help) {
  CLI::Option* option = command.add_option(name, target, help)->type_name(valueName)->check(CLI::IsMember(names));
  if (!target.empty()) option->capture_default_str();
  return option;
}

CLI::Option* addChoice(CLI::App& command, const std::string& name, const std::string& valueName,
                       std::optional<std::string>& target, const std::vector<std::string>& names, const std::string& help) {
  return addParsed(command, name, valueName, target, [](const std::string& text) { return text; }, help)
      ->check(CLI::IsMember(names));
}

CLI::Option* addChoiceList(CLI::App& command, const std::string& name, const std::string& valueName,
                           std::vector<std::string>& target, const std::vector<std::string>& names, const std::string& help) {
  return command.add_option(name, target, help)
      ->type_name(valueName)
      ->delimiter(',')
      ->check(CLI::IsMember(names))
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* addText(CLI::App& command, const std::string& name, const std::string& valueName, std::string& target,
                     const std::string& help) {
  CLI::Option* option = command.add_option(name, target, help)->type_name(valueName);
  if (!target.empty()) option->capture_default_str();
  return option;
}

CLI::Option* addText(CLI::App& command, const std::string& name, const std::string& valueName, std::optional<std::string>& target,
                     const std::string& help) {
  return addParsed(command, name, valueName, target, [](const std::string& text) { return text; }, help);
}

CLI::Option* addRepeated(CLI::App& command, const std::string& name, const std::string& valueName,
                         std::vector<std::string>& target, const std::string& help) {
  // One value per occurrence (CLI11 lets a vector option swallow the words that follow).
  return command.add_option(name, target, help)
      ->type_name(valueName)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* addPositional(CLI::App& command, const std::string& name, std::string& target, const std::string& help,
                           bool optional) {
  CLI::Option* option = command.add_option(name, target, help)->type_name("");
  return optional ? option : option->required();
}

CLI::Option* addPositionals(CLI::App& command, const std::string& name, std::vector<std::string>& target, const std::string& help) {
  return command.add_option(name, target, help)->type_name("")->required()->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* addFlag(CLI::App& command, const std::string& name, bool& target, const std::string& help) {
  return command.add_flag(name, target, help);
}

} // namespace tv::cli
