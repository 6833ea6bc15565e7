#include "reconsim/io/MotionFile.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/io/ParseError.h"

namespace reconsim {

namespace {

struct Line {
  std::string_view text;  // without its line end
  int number = 0;         // 1-based
};

// "\n", "\r\n" and a lone "\r" all end a line: motions come from Windows and old Macs too.
std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t begin = 0;
  int number = 1;
  while (begin < text.size()) {
    std::size_t end = begin;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    lines.push_back({text.substr(begin, end - begin), number++});
    if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') {
      ++end;
    }
    begin = end + 1;
  }
  return lines;
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A token as shown in a message: quoted and cut short, so a line of junk stays readable.
std::string shown(std::string_view token) {
  constexpr std::size_t kMaxShown = 32;
  if (token.size() <= kMaxShown) return "'" + std::string(token) + "'";
  return "'" + std::string(token.substr(0, kMaxShown)) + "...'";
}

struct Field {
  std::string_view text;
  int column = 0;  // 1-based
};

// Blank-separated fields (spaces and tabs alike).
std::vector<Field> split_blanks(std::string_view line) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t begin = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    fields.push_back({line.substr(begin, i - begin), static_cast<int>(begin) + 1});
  }
  return fields;
}

// Labels: split on tabs when the line has any (OpenSim writes tabs, and a label may then
// hold a space), else on blanks. Trailing empty fields (a tab at the end) are dropped.
std::vector<Field> split_labels(std::string_view line, const std::string& file, int number) {
  if (line.find('\t') == std::string_view::npos) return split_blanks(line);
  std::vector<Field> fields;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', begin);
    const std::size_t end = tab == std::string_view::npos ? line.size() : tab;
    std::string_view raw = line.substr(begin, end - begin);
    std::size_t lead = 0;
    while (lead < raw.size() && is_blank(raw[lead])) ++lead;
    fields.push_back({trim(raw), static_cast<int>(begin + lead) + 1});
    if (tab == std::string_view::npos) break;
    begin = tab + 1;
  }
  while (!fields.empty() && fields.back().text.empty()) fields.pop_back();
  // A line starting with a tab (blank-padded labels) is not an empty first label.
  while (!fields.empty() && fields.front().text.empty()) fields.erase(fields.begin());
  for (const Field& f : fields) {
    if (f.text.empty()) {
      throw ParseError({file, number, f.column}, "empty column label (two tabs in a row)");
    }
  }
  return fields;
}

// A value: the whole field must be a finite decimal number.
double parse_value(const Field& field, const std::string& file, int number) {
  std::string_view text = field.text;
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    throw ParseError({file, number, field.column},
                     "value " + shown(field.text) + " is out of the range of a double");
  }
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw ParseError({file, number, field.column}, "expected a number, found " + shown(field.text));
  }
  if (!std::isfinite(value)) {
    throw ParseError({file, number, field.column},
                     "value " + shown(field.text) + " is not a finite number");
  }
  return value;
}

// A header line that the table itself determines, by its lowercase key.
enum class HeaderKey { None, Rows, Columns, InDegrees };

struct HeaderEntry {
  HeaderKey key = HeaderKey::None;
  std::string_view value;
  int value_column = 0;
};

HeaderEntry header_entry(std::string_view line) {
  const std::string_view t = trim(line);
  std::size_t split = t.find('=');
  std::string_view key, value;
  if (split != std::string_view::npos) {
    key = trim(t.substr(0, split));
    value = trim(t.substr(split + 1));
  } else {
    // SIMM's older form: "datarows 211".
    split = 0;
    while (split < t.size() && !is_blank(t[split])) ++split;
    key = t.substr(0, split);
    value = trim(t.substr(split));
  }
  const std::string k = lower(key);
  HeaderEntry entry;
  if (k == "nrows" || k == "datarows") entry.key = HeaderKey::Rows;
  if (k == "ncolumns" || k == "datacolumns") entry.key = HeaderKey::Columns;
  if (k == "indegrees") entry.key = HeaderKey::InDegrees;
  entry.value = value;
  entry.value_column = value.empty() ? static_cast<int>(line.size()) + 1
                                     : static_cast<int>(value.data() - line.data()) + 1;
  return entry;
}

struct Count {
  long long value = -1;  // -1: not given
  int line = 0;
  int column = 0;
};

Count parse_count(const HeaderEntry& entry, const std::string& file, int number, const char* what) {
  Count count;
  count.line = number;
  count.column = entry.value_column;
  const std::string_view v = entry.value;
  const auto result = std::from_chars(v.data(), v.data() + v.size(), count.value);
  if (v.empty() || result.ec != std::errc() || result.ptr != v.data() + v.size() ||
      count.value < 0) {
    throw ParseError({file, number, entry.value_column},
                     std::string("expected the number of ") + what +
                         " (a whole number of 0 or more), found " + shown(v));
  }
  return count;
}

}  // namespace

int Motion::find_column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Motion parse_motion(const std::string& text, const std::string& file_name) {
  const FileName file(file_name);
  const std::vector<Line> lines = split_lines(text);
  Motion motion;
  Count rows_count, columns_count;

  // The header, up to `endheader`.
  std::size_t i = 0;
  bool ended = false;
  for (; i < lines.size(); ++i) {
    const Line& line = lines[i];
    if (lower(trim(line.text)) == "endheader") {
      ended = true;
      ++i;
      break;
    }
    const HeaderEntry entry = header_entry(line.text);
    switch (entry.key) {
      case HeaderKey::Rows:
        rows_count = parse_count(entry, file, line.number, "rows");
        break;
      case HeaderKey::Columns:
        columns_count = parse_count(entry, file, line.number, "columns");
        break;
      case HeaderKey::InDegrees: {
        const std::string v = lower(entry.value);
        if (v != "yes" && v != "no") {
          throw ParseError({file, line.number, entry.value_column},
                           "inDegrees must be yes or no, found " + shown(entry.value));
        }
        motion.in_degrees = v == "yes";
        break;
      }
      case HeaderKey::None:
        motion.header.emplace_back(line.text);
        break;
    }
  }
  if (!ended) {
    const int last = lines.empty() ? 0 : lines.back().number;
    throw ParseError({file, last, 0},
                     "the file ends before the line 'endheader' that closes a motion's header");
  }

  // The labels: the first line with any after endheader.
  while (i < lines.size() && trim(lines[i].text).empty()) ++i;
  if (i == lines.size()) {
    throw ParseError({file, lines.back().number, 0},
                     "no column labels after 'endheader' (expected a row such as 'time ...')");
  }
  const Line& label_line = lines[i++];
  const std::vector<Field> labels = split_labels(label_line.text, file, label_line.number);
  int time_index = -1;
  std::set<std::string_view> seen;
  for (std::size_t c = 0; c < labels.size(); ++c) {
    if (!seen.insert(labels[c].text).second) {
      throw ParseError({file, label_line.number, labels[c].column},
                       "column " + shown(labels[c].text) + " is labelled twice");
    }
    if (time_index < 0 && lower(labels[c].text) == "time") time_index = static_cast<int>(c);
  }
  if (time_index < 0) {
    throw ParseError({file, label_line.number, 1},
                     "no time column: one column of the labels must be 'time'");
  }
  motion.time_label = std::string(labels[time_index].text);
  for (std::size_t c = 0; c < labels.size(); ++c) {
    if (static_cast<int>(c) != time_index) motion.names.emplace_back(labels[c].text);
  }
  if (columns_count.value >= 0 && columns_count.value != static_cast<long long>(labels.size())) {
    throw ParseError({file, columns_count.line, columns_count.column},
                     "the header says " + std::to_string(columns_count.value) +
                         " columns but the labels on line " + std::to_string(label_line.number) +
                         " name " + std::to_string(labels.size()) + " (time included)");
  }

  // The rows.
  for (; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::vector<Field> fields = split_blanks(line.text);
    if (fields.empty()) continue;
    if (fields.size() != labels.size()) {
      const int column = fields.size() > labels.size() ? fields[labels.size()].column
                                                       : static_cast<int>(line.text.size()) + 1;
      throw ParseError({file, line.number, column},
                       "this row has " + std::to_string(fields.size()) + " values but there are " +
                           std::to_string(labels.size()) + " column labels (line " +
                           std::to_string(label_line.number) + ")");
    }
    std::vector<double> row;
    row.reserve(labels.size() - 1);
    double t = 0.0;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const double value = parse_value(fields[c], file, line.number);
      if (static_cast<int>(c) == time_index) {
        t = value;
      } else {
        row.push_back(value);
      }
    }
    if (!motion.time.empty() && !(t > motion.time.back())) {
      std::ostringstream message;
      message << "time " << shown(fields[time_index].text)
              << " does not increase (the row before is at time " << motion.time.back() << ")";
      throw ParseError({file, line.number, fields[time_index].column}, message.str());
    }
    motion.time.push_back(t);
    motion.rows.push_back(std::move(row));
  }
  if (rows_count.value >= 0 && rows_count.value != static_cast<long long>(motion.rows.size())) {
    throw ParseError({file, rows_count.line, rows_count.column},
                     "the header says " + std::to_string(rows_count.value) +
                         " rows but the file has " + std::to_string(motion.rows.size()));
  }
  return motion;
}

Motion read_motion(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError({path, 0, 0}, "cannot open the motion file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError({path, 0, 0}, "cannot read the motion file");
  return parse_motion(text.str(), path);
}

namespace {

// The shortest text that reads back bit-for-bit; unlike format_number, -0 stays "-0" so
// that a round trip is exact to the bit.
std::string exact_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void check_writable(const Motion& motion) {
  auto bad_label = [](const std::string& label) {
    return label.empty() || label.find_first_of("\t\r\n") != std::string::npos ||
           trim(label) != label;
  };
  std::vector<std::string> all = motion.names;
  all.push_back(motion.time_label);
  std::set<std::string> seen;
  for (const std::string& label : all) {
    if (bad_label(label)) {
      throw std::invalid_argument("motion column label '" + label +
                                  "' is empty, padded or holds a tab or line end");
    }
    if (!seen.insert(label).second) {
      throw std::invalid_argument("motion column '" + label + "' is labelled twice");
    }
  }
  if (lower(motion.time_label) != "time") {
    throw std::invalid_argument("the motion's time label must be 'time' (any case)");
  }
  for (const std::string& label : motion.names) {
    if (lower(label) == "time") {
      throw std::invalid_argument("the motion has a second time column '" + label + "'");
    }
  }
  if (motion.rows.size() != motion.time.size()) {
    throw std::invalid_argument("the motion has " + std::to_string(motion.time.size()) +
                                " times but " + std::to_string(motion.rows.size()) + " rows");
  }
  for (std::size_t f = 0; f < motion.rows.size(); ++f) {
    if (motion.rows[f].size() != motion.names.size()) {
      throw std::invalid_argument("motion row " + std::to_string(f) + " has " +
                                  std::to_string(motion.rows[f].size()) + " values for " +
                                  std::to_string(motion.names.size()) + " columns");
    }
    if (!std::isfinite(motion.time[f]) || (f > 0 && !(motion.time[f] > motion.time[f - 1]))) {
      throw std::invalid_argument("motion time at row " + std::to_string(f) +
                                  " is not finite or does not increase");
    }
    for (double v : motion.rows[f]) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("motion row " + std::to_string(f) +
                                    " holds a value that is not finite");
      }
    }
  }
  for (const std::string& line : motion.header) {
    const std::string t(trim(line));
    if (line.find_first_of("\r\n") != std::string::npos || lower(t) == "endheader" ||
        header_entry(line).key != HeaderKey::None) {
      throw std::invalid_argument("motion header line '" + line +
                                  "' would not read back as a free header line");
    }
  }
}

}  // namespace

std::string format_sto(const Motion& motion) {
  check_writable(motion);
  std::vector<std::string> header = motion.header;
  if (header.empty()) header = {"motion", "version=1"};
  // The counts go after the name line and its version line, where OpenSim writes them.
  std::size_t counts_at = 1;
  if (header.size() > 1 && lower(trim(header[1])).rfind("version", 0) == 0) counts_at = 2;
  std::string out;
  for (std::size_t i = 0; i <= header.size(); ++i) {
    if (i == counts_at) {
      out += "nRows=" + std::to_string(motion.rows.size()) + "\n";
      out += "nColumns=" + std::to_string(motion.names.size() + 1) + "\n";
      out += std::string("inDegrees=") + (motion.in_degrees ? "yes" : "no") + "\n";
    }
    if (i < header.size()) out += header[i] + "\n";
  }
  out += "endheader\n";
  out += motion.time_label;
  for (const std::string& name : motion.names) out += "\t" + name;
  out += "\n";
  for (std::size_t f = 0; f < motion.rows.size(); ++f) {
    out += exact_number(motion.time[f]);
    for (double v : motion.rows[f]) out += "\t" + exact_number(v);
    out += "\n";
  }
  return out;
}

void write_sto(const Motion& motion, const std::string& path) {
  write_file_atomically(path, format_sto(motion));
}

}  // namespace reconsim
