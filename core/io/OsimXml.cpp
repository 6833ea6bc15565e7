#include "reconsim/io/OsimXml.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace reconsim::osim {

Document::Document(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError({path, 0, 0}, "cannot open the file");
  std::ostringstream content;
  content << in.rdbuf();
  buffer_ = content.str();
  // pugixml reports byte offsets; a table of line starts turns them into lines.
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < buffer_.size(); ++i) {
    if (buffer_[i] == '\n') line_starts_.push_back(i + 1);
  }
  const pugi::xml_parse_result result =
      xml_.load_buffer(buffer_.data(), buffer_.size(), pugi::parse_default, pugi::encoding_auto);
  if (!result) {
    const std::size_t offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, result.offset));
    const auto line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const int line_number = static_cast<int>(line - line_starts_.begin());
    const int column = static_cast<int>(offset - line_starts_[line_number - 1]) + 1;
    throw ParseError({path, line_number, column},
                     std::string("malformed XML: ") + result.description());
  }
}

int Document::line_of(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  const auto line =
      std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(line - line_starts_.begin());
}

SourceLocation Document::where(const pugi::xml_node& node) const {
  return {path_, line_of(node), 0};
}

void Document::fail(const pugi::xml_node& node, const std::string& message) const {
  throw ParseError(where(node), message);
}

void Document::warn(const pugi::xml_node& node, const std::string& message) {
  warnings_.push_back(where(node).to_string() + ": warning: " + message);
}

void Document::warn(const std::string& message) {
  warnings_.push_back(path_ + ": warning: " + message);
}

std::string Document::text(const pugi::xml_node& node) {
  std::string s = node.child_value();
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string Document::child_text(const pugi::xml_node& node, const char* name) {
  return text(node.child(name));
}

std::vector<double> Document::numbers(const pugi::xml_node& node) const {
  std::vector<double> values;
  std::istringstream in(node.child_value());
  std::string word;
  while (in >> word) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      fail(node, std::string("<") + node.name() + ">: expected numbers, found '" + word + "'");
    }
    values.push_back(value);
  }
  return values;
}

std::vector<double> Document::child_numbers(const pugi::xml_node& node, const char* name,
                                            std::size_t count) const {
  const pugi::xml_node child = node.child(name);
  if (!child) {
    if (count == 0) return {};
    fail(node, std::string("<") + node.name() + "> has no <" + name + ">");
  }
  std::vector<double> values = numbers(child);
  if (count > 0 && values.size() != count) {
    fail(child, std::string("<") + name + "> needs " + std::to_string(count) + " numbers; found " +
                    std::to_string(values.size()));
  }
  return values;
}

double Document::child_number(const pugi::xml_node& node, const char* name, double fallback) const {
  const pugi::xml_node child = node.child(name);
  if (!child || text(child).empty()) return fallback;
  const std::vector<double> values = numbers(child);
  if (values.size() != 1) {
    fail(child,
         std::string("<") + name + "> needs one number; found " + std::to_string(values.size()));
  }
  return values[0];
}

bool Document::child_flag(const pugi::xml_node& node, const char* name, bool fallback) const {
  const pugi::xml_node child = node.child(name);
  if (!child) return fallback;
  const std::string value = text(child);
  if (value == "true" || value == "1") return true;
  if (value == "false" || value == "0") return false;
  if (value.empty()) return fallback;
  fail(child, std::string("<") + name + "> must be true or false; found '" + value + "'");
}

std::vector<std::string> Document::words(const pugi::xml_node& node) {
  std::vector<std::string> out;
  std::istringstream in(node.child_value());
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

std::string Document::last_component(const std::string& path) {
  std::string p = path;
  while (!p.empty() && p.back() == '/') p.pop_back();
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

}  // namespace reconsim::osim
