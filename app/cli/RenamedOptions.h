// Options that this version renamed (docs/glossary.md, "Renamed"): the old name
// still works for one version, hidden from --help, with a warning naming the new
// one; or, where the old name now means something else, it is an error that says
// the new name.
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace reconsim {

inline void warn_renamed(const std::string& old_name, const std::string& new_name) {
  std::cerr << "reconsim: warning: " << old_name << " is now " << new_name
            << "; the old name goes in the next version\n";
}

// `old_name` sets `variable` as the option `new_name` does.
template <class T>
CLI::Option* add_renamed_option(CLI::App* command, const std::string& old_name,
                                const std::string& new_name, T& variable) {
  return command->add_option(old_name, variable, "renamed " + new_name)
      ->group("")
      ->each([old_name, new_name](const std::string&) { warn_renamed(old_name, new_name); });
}

// A renamed option given together with its new name: one value named twice. (A
// CLI11 `excludes` would print the hidden name in --help.)
inline void reject_both(const CLI::Option* option, const CLI::Option* renamed) {
  if (option->count() > 0 && renamed->count() > 0) {
    // get_name() is empty for a hidden option.
    const std::string old_name = "--" + renamed->get_lnames().front();
    const std::string new_name = "--" + option->get_lnames().front();
    throw std::invalid_argument(old_name + " is the old name of " + new_name + ": give " +
                                new_name + " once");
  }
}

// The flag `old_name` sets `variable` to `value` (--no-points: show_points = false).
inline CLI::Option* add_renamed_flag(CLI::App* command, const std::string& old_name,
                                     const std::string& new_name, bool& variable, bool value) {
  return command
      ->add_flag_callback(
          old_name,
          [&variable, value, old_name, new_name] {
            warn_renamed(old_name, new_name);
            variable = value;
          },
          "renamed " + new_name)
      ->group("");
}

// `old_name` is refused with a message that names the new option.
inline CLI::Option* add_removed_option(CLI::App* command, const std::string& old_name,
                                       const std::string& message) {
  auto ignored = std::make_shared<std::string>();
  return command->add_option(old_name, *ignored, message)
      ->group("")
      ->check([message, ignored](const std::string&) { return message; });
}

// The renamed --size WIDTHxHEIGHT into width and height.
inline void parse_size(const std::string& size, int& width, int& height) {
  const auto x = size.find('x');
  std::size_t used_w = 0, used_h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    width = std::stoi(size.substr(0, x), &used_w);
    height = std::stoi(size.substr(x + 1), &used_h);
  } catch (const std::exception&) {
    used_w = 0;
  }
  if (x == std::string::npos || used_w != x || used_h != size.size() - x - 1) {
    throw std::invalid_argument("--size '" + size + "' is not WIDTHxHEIGHT, e.g. 1600x1200");
  }
}

}  // namespace reconsim
