// Reading an OpenSim XML document with pugixml: where each element is (file:line),
// its numbers and flags, and the warnings and errors that name it. Internal to the
// .osim reader (io/OsimReader.h is the interface).
#pragma once

#include <pugixml.hpp>
#include <string>
#include <vector>

#include "reconsim/io/ParseError.h"

namespace reconsim::osim {

class Document {
 public:
  // Reads and parses `path`; ParseError with file:line for a missing file or bad XML.
  explicit Document(const std::string& path);

  const pugi::xml_document& xml() const { return xml_; }
  const std::string& path() const { return path_; }

  // 1-based line of an element (0 when pugixml cannot tell).
  int line_of(const pugi::xml_node& node) const;
  SourceLocation where(const pugi::xml_node& node) const;

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& message) const;
  void warn(const pugi::xml_node& node, const std::string& message);
  void warn(const std::string& message);  // about the whole file
  std::vector<std::string>& warnings() { return warnings_; }

  // The text of a child element ("" when absent), trimmed.
  static std::string text(const pugi::xml_node& node);
  static std::string child_text(const pugi::xml_node& node, const char* name);
  // Whitespace-separated numbers of an element's text; fail()s on anything else.
  std::vector<double> numbers(const pugi::xml_node& node) const;
  // A child's numbers, requiring exactly `count` of them when count > 0.
  std::vector<double> child_numbers(const pugi::xml_node& node, const char* name,
                                    std::size_t count) const;
  double child_number(const pugi::xml_node& node, const char* name, double fallback) const;
  bool child_flag(const pugi::xml_node& node, const char* name, bool fallback) const;
  // Whitespace-separated words of an element's text.
  static std::vector<std::string> words(const pugi::xml_node& node);

  // The last component of a component path ("/jointset/knee_r/knee_angle_r" ->
  // "knee_angle_r", "../pelvis_offset" -> "pelvis_offset").
  static std::string last_component(const std::string& path);

 private:
  std::string path_;
  std::string buffer_;
  std::vector<std::size_t> line_starts_;  // offset of each line's first character
  pugi::xml_document xml_;
  std::vector<std::string> warnings_;
};

}  // namespace reconsim::osim
