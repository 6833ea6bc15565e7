#include "reconsim/io/BoneFile.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/io/ParseError.h"

namespace reconsim {

namespace {

constexpr std::string_view kNormAsciiLabel = "NORM_ASCII";

// The shortest possible records, "0 0 0\n", "0 0 0 0 0 0\n" and "3 0 0 0\n": a file cannot hold
// more records than its size allows, however large its counts.
constexpr std::uint64_t kMinAsciiVertexBytes = 6;
constexpr std::uint64_t kMinNormVertexBytes = 12;
constexpr std::uint64_t kMinPolygonBytes = 8;

// ---------------------------------------------------------------------------------------------
// Reading: text split into records (lines with content) of tokens.

struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;
};

// A token as shown in a message: quoted and cut short, so a megabyte of junk on one line does not
// become a megabyte of message.
std::string shown(std::string_view token) {
  constexpr std::size_t kMaxShown = 32;
  if (token.size() <= kMaxShown) return "'" + std::string(token) + "'";
  std::size_t cut = kMaxShown;
  while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
  return "'" + std::string(token.substr(0, cut)) + "...'";
}

// Line and column numbers are ints in SourceLocation; a file of over 2^31 lines (or one line that
// long) saturates rather than overflowing.
int as_position(std::size_t n) {
  return n > static_cast<std::size_t>(INT_MAX) ? INT_MAX : static_cast<int>(n);
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

// Walks the text line by line ("\n", "\r\n" and a lone "\r" all end a line) and hands out the
// tokens of each line that has any once remarks are removed.
class RecordReader {
 public:
  RecordReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  // The next record's tokens, or false at the end of the text.
  bool next(std::vector<Token>& tokens) {
    tokens.clear();
    while (tokens.empty() && pos_ < text_.size()) tokenize_line(read_line(), tokens);
    return !tokens.empty();
  }

  // The last line read; at the end of the text, the last line of the file.
  int line() const { return as_position(line_); }
  std::uint64_t bytes_left() const { return text_.size() - pos_; }

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ParseError(SourceLocation{file_, line, column}, message);
  }
  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    fail(at.line, at.column, message);
  }

 private:
  std::string_view read_line() {
    const std::size_t end = std::min(text_.find_first_of("\r\n", pos_), text_.size());
    const std::string_view content = text_.substr(pos_, end - pos_);
    const bool crlf = end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n';
    pos_ = std::min(end + (crlf ? 2 : 1), text_.size());
    ++line_;
    return content;
  }

  void tokenize_line(std::string_view content, std::vector<Token>& tokens) const {
    std::size_t i = 0;
    while (i < content.size()) {
      if (is_blank(content[i])) {
        ++i;
      } else if (content[i] == '(') {
        // A remark runs to the next ')' on the same line; one spanning lines is more likely a
        // stray '(' that would silently swallow data.
        const std::size_t close = content.find(')', i);
        if (close == std::string_view::npos) {
          fail(line(), as_position(i + 1),
               "remark '(' is not closed on the same line (bone files allow only one-line "
               "remarks in parentheses)");
        }
        i = close + 1;
      } else {
        const std::size_t start = i;
        while (i < content.size() && !is_blank(content[i]) && content[i] != '(') ++i;
        tokens.push_back(Token{content.substr(start, i - start), line(), as_position(start + 1)});
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

// Bone files are plain text; control characters other than whitespace mean a binary file (SIMM
// also had a binary bone format) or corruption, which is best reported as such up front.
void check_is_text(std::string_view text, const std::string& file) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n' || (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
      ++line;
      column = 1;
      continue;
    }
    const bool whitespace = c == '\t' || c == '\r' || c == '\v' || c == '\f';
    if ((c < 0x20 && !whitespace) || c == 0x7F) {
      char code[8];
      std::snprintf(code, sizeof(code), "0x%02X", c);
      throw ParseError(SourceLocation{file, as_position(line), as_position(column)},
                       std::string("not a text bone file: it contains binary data (byte ") + code +
                           "); only the ASCII and NORM_ASCII formats can be read");
    }
    ++column;
  }
}

// from_chars rejects a leading '+', which hand-written files may have.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  return token;
}

double parse_number(const RecordReader& reader, const Token& token, const std::string& what) {
  const std::string_view text = without_plus(token.text);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    reader.fail(token, what + ": " + shown(token.text) + " is out of the range of numbers");
  }
  if (ec != std::errc() || end != text.data() + text.size()) {
    reader.fail(token, what + ": expected a number, found " + shown(token.text));
  }
  if (!std::isfinite(value)) {
    reader.fail(token, what + ": " + shown(token.text) + " is not a finite number");
  }
  return value;
}

long long parse_integer(const RecordReader& reader, const Token& token, const std::string& what) {
  const std::string_view text = without_plus(token.text);
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    reader.fail(token, what + ": " + shown(token.text) + " is too large");
  }
  if (ec != std::errc() || end != text.data() + text.size()) {
    reader.fail(token, what + ": expected a whole number, found " + shown(token.text));
  }
  return value;
}

// "1 vertex", "2 vertices": counts in messages.
std::string plural(std::uint64_t count, const char* noun) {
  const std::string word = noun;
  if (count == 1) return "1 " + word;
  return std::to_string(count) + " " + (word == "vertex" ? std::string("vertices") : word + "s");
}

struct Header {
  BoneFileFormat format = BoneFileFormat::Ascii1990;
  std::uint64_t vertex_count = 0;
  std::uint64_t polygon_count = 0;
  int counts_line = 0;

  std::string declared() const {
    return "line " + std::to_string(counts_line) + " declares " + plural(vertex_count, "vertex") +
           " and " + plural(polygon_count, "polygon");
  }
};

std::uint64_t parse_count(const RecordReader& reader, const Token& token, const char* what) {
  const long long value = parse_integer(reader, token, what);
  if (value < 0) {
    reader.fail(token, std::string(what) + " must not be negative, found " + shown(token.text));
  }
  return static_cast<std::uint64_t>(value);
}

Header read_header(RecordReader& reader, std::vector<Token>& tokens) {
  Header header;
  if (!reader.next(tokens)) reader.fail(std::max(reader.line(), 1), 0, "the bone file is empty");
  if (tokens[0].text == kNormAsciiLabel) {
    header.format = BoneFileFormat::NormAscii;
    if (tokens.size() > 1) {
      reader.fail(tokens[1], "unexpected " + shown(tokens[1].text) +
                                 " after NORM_ASCII (the counts go on the next line)");
    }
    if (!reader.next(tokens)) {
      reader.fail(reader.line(), 0, "the file ends before the vertex and polygon counts");
    }
  }
  const bool looks_like_counts =
      !tokens[0].text.empty() &&
      (std::isdigit(static_cast<unsigned char>(tokens[0].text[0])) ||
       std::string_view("+-.").find(tokens[0].text[0]) != std::string_view::npos);
  if (header.format == BoneFileFormat::Ascii1990 && !looks_like_counts) {
    reader.fail(tokens[0],
                "not a SIMM bone file: expected NORM_ASCII or the number of vertices "
                "and polygons, found " +
                    shown(tokens[0].text));
  }
  if (tokens.size() != 2) {
    reader.fail(tokens.size() > 2 ? tokens[2] : tokens[0],
                "expected 2 numbers (number of vertices, number of polygons), found " +
                    std::to_string(tokens.size()));
  }
  header.counts_line = tokens[0].line;
  header.vertex_count = parse_count(reader, tokens[0], "the number of vertices");
  header.polygon_count = parse_count(reader, tokens[1], "the number of polygons");
  if (header.vertex_count > static_cast<std::uint64_t>(INT_MAX)) {
    reader.fail(tokens[0], "too many vertices (" + std::to_string(header.vertex_count) +
                               "); at most " + std::to_string(INT_MAX) + " are supported");
  }
  return header;
}

// Rejects counts that are absurd for the size of the file (more records than bytes left), such as
// a corrupt 10^12, at the line that declares them. Counts that are merely too large for the data
// that follows are reported where the data runs out, which points closer to the problem.
void check_counts_plausible(const RecordReader& reader, const Header& header) {
  const std::uint64_t left = reader.bytes_left();
  const bool plausible =
      header.vertex_count <= left && header.polygon_count <= left - header.vertex_count;
  if (!plausible) {
    reader.fail(header.counts_line, 0,
                "the header declares " + plural(header.vertex_count, "vertex") + " and " +
                    plural(header.polygon_count, "polygon") + ", more than the rest of the file (" +
                    plural(left, "byte") +
                    ") could hold: the counts are wrong or the file is truncated");
  }
}

// How many records to reserve room for: the count, but never more than the rest of the text could
// hold with the shortest possible records, so memory stays proportional to the file's size.
std::size_t reservable(std::uint64_t count, const RecordReader& reader,
                       std::uint64_t min_record_bytes) {
  return static_cast<std::size_t>(std::min(count, reader.bytes_left() / min_record_bytes + 1));
}

void read_bounding_box(RecordReader& reader, std::vector<Token>& tokens, const Header& header) {
  if (!reader.next(tokens)) {
    reader.fail(reader.line(), 0,
                "the file ends before the bounding box (" + header.declared() + ")");
  }
  if (tokens.size() != 6) {
    reader.fail(tokens.size() > 6 ? tokens[6] : tokens[0],
                "expected the bounding box as 6 numbers (xmin xmax ymin ymax zmin zmax), found " +
                    std::to_string(tokens.size()));
  }
  // SIMM recomputes the box, and so does our writer; it is only checked to be numbers.
  for (const Token& token : tokens) parse_number(reader, token, "bounding box");
}

// "n i1 ... in": a vertex count that matches the number of indices after it. Used to explain a bad
// vertex line that is really the first polygon (a vertex count larger than the data).
bool looks_like_polygon(const std::vector<Token>& tokens) {
  std::size_t n = 0;
  const std::string_view first = tokens[0].text;
  const auto [end, ec] = std::from_chars(first.data(), first.data() + first.size(), n);
  return ec == std::errc() && end == first.data() + first.size() && n >= 3 &&
         n == tokens.size() - 1;
}

void read_vertices(RecordReader& reader, std::vector<Token>& tokens, const Header& header,
                   BoneMesh& mesh) {
  const bool with_normals = header.format == BoneFileFormat::NormAscii;
  const std::size_t numbers = with_normals ? 6 : 3;
  const char* layout = with_normals ? "(x y z nx ny nz)" : "(x y z)";
  const std::size_t room = reservable(header.vertex_count, reader,
                                      with_normals ? kMinNormVertexBytes : kMinAsciiVertexBytes);
  mesh.vertices.reserve(room);
  if (with_normals) mesh.normals.reserve(room);
  for (std::uint64_t v = 0; v < header.vertex_count; ++v) {
    const std::string what = "vertex " + std::to_string(v + 1);
    if (!reader.next(tokens)) {
      reader.fail(reader.line(), 0,
                  "the file ends after " + std::to_string(v) + " of " +
                      plural(header.vertex_count, "vertex") + " (" + header.declared() + ")");
    }
    if (tokens.size() != numbers) {
      const std::string hint =
          looks_like_polygon(tokens)
              ? "; it looks like a polygon: does the file have fewer than the " +
                    plural(header.vertex_count, "vertex") + " declared on line " +
                    std::to_string(header.counts_line) + "?"
              : std::string();
      reader.fail(tokens.size() > numbers ? tokens[numbers] : tokens[0],
                  what + ": expected " + std::to_string(numbers) + " numbers " + layout +
                      ", found " + std::to_string(tokens.size()) + hint);
    }
    double value[6] = {};
    for (std::size_t k = 0; k < numbers; ++k) value[k] = parse_number(reader, tokens[k], what);
    mesh.vertices.emplace_back(value[0], value[1], value[2]);
    if (with_normals) mesh.normals.emplace_back(value[3], value[4], value[5]);
  }
}

void read_polygons(RecordReader& reader, std::vector<Token>& tokens, const Header& header,
                   BoneMesh& mesh) {
  // Ascii1990 counts vertices from 1, NORM_ASCII from 0.
  const long long first = header.format == BoneFileFormat::NormAscii ? 0 : 1;
  const long long last = first + static_cast<long long>(header.vertex_count) - 1;
  mesh.polygons.reserve(reservable(header.polygon_count, reader, kMinPolygonBytes));
  for (std::uint64_t p = 0; p < header.polygon_count; ++p) {
    const std::string what = "polygon " + std::to_string(p + 1);
    if (!reader.next(tokens)) {
      reader.fail(reader.line(), 0,
                  "the file ends after " + std::to_string(p) + " of " +
                      plural(header.polygon_count, "polygon") + " (" + header.declared() + ")");
    }
    const long long n = parse_integer(reader, tokens[0], what + " vertex count");
    if (n < 3) {
      reader.fail(tokens[0],
                  what + " has " + std::to_string(n) + " vertices; a polygon needs at least 3");
    }
    // Compare before any allocation: n comes from the file.
    if (static_cast<std::uint64_t>(n) != tokens.size() - 1) {
      reader.fail(tokens.size() - 1 > static_cast<std::uint64_t>(n)
                      ? tokens[static_cast<std::size_t>(n) + 1]
                      : tokens[0],
                  what + " declares " + std::to_string(n) + " vertices but lists " +
                      std::to_string(tokens.size() - 1));
    }
    std::vector<int> polygon;
    polygon.reserve(static_cast<std::size_t>(n));
    for (std::size_t k = 1; k < tokens.size(); ++k) {
      const long long index = parse_integer(reader, tokens[k], what + " vertex index");
      if (index < first || index > last) {
        reader.fail(
            tokens[k],
            what + ": vertex index " + std::to_string(index) + " is out of range (" +
                (header.vertex_count == 0 ? std::string("the file has no vertices")
                                          : std::to_string(first) + " to " + std::to_string(last)) +
                ")");
      }
      polygon.push_back(static_cast<int>(index - first));
    }
    mesh.polygons.push_back(std::move(polygon));
  }
}

void check_nothing_follows(RecordReader& reader, std::vector<Token>& tokens, const Header& header) {
  if (reader.next(tokens)) {
    reader.fail(tokens[0], "unexpected " + shown(tokens[0].text) + " after the last polygon (" +
                               header.declared() + ")");
  }
}

// ---------------------------------------------------------------------------------------------
// Writing

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void append_number(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void check_writable(const BoneMesh& mesh) {
  if (mesh.vertices.size() > static_cast<std::size_t>(INT_MAX)) {
    throw std::invalid_argument("the mesh has too many vertices for a bone file");
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size()) {
    throw std::invalid_argument("the mesh has " + std::to_string(mesh.normals.size()) +
                                " normals for " + std::to_string(mesh.vertices.size()) +
                                " vertices (need none or one per vertex)");
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw std::invalid_argument("vertex " + std::to_string(v) + " is not finite");
    }
    if (!mesh.normals.empty() && !mesh.normals[v].allFinite()) {
      throw std::invalid_argument("the normal of vertex " + std::to_string(v) + " is not finite");
    }
  }
  const long long vertex_count = static_cast<long long>(mesh.vertices.size());
  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    if (mesh.polygons[p].size() < 3) {
      throw std::invalid_argument("polygon " + std::to_string(p) + " has fewer than 3 vertices");
    }
    for (int index : mesh.polygons[p]) {
      if (index < 0 || index >= vertex_count) {
        throw std::invalid_argument("polygon " + std::to_string(p) + " uses vertex " +
                                    std::to_string(index) + ", which does not exist");
      }
    }
  }
}

// Area-weighted vertex normals: each polygon adds its Newell normal (length = twice its area,
// robust for non-planar polygons) to its vertices. Vertices on no polygon get a zero normal.
std::vector<Eigen::Vector3d> polygon_vertex_normals(const BoneMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const std::vector<int>& polygon : mesh.polygons) {
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Eigen::Vector3d& a = mesh.vertices[polygon[k]];
      const Eigen::Vector3d& b = mesh.vertices[polygon[(k + 1) % polygon.size()]];
      newell += a.cross(b);
    }
    for (int index : polygon) normals[index] += newell;
  }
  for (Eigen::Vector3d& n : normals) {
    const double length = n.norm();
    n = length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(n / length)
                                              : Eigen::Vector3d::Zero();
  }
  return normals;
}

void append_vector(std::string& out, const Eigen::Vector3d& v) {
  append_number(out, v.x());
  out += ' ';
  append_number(out, v.y());
  out += ' ';
  append_number(out, v.z());
}

std::string format_bone_file(const BoneMesh& mesh, BoneFileFormat format) {
  check_writable(mesh);
  const bool norm = format == BoneFileFormat::NormAscii;
  std::string out;
  out.reserve(64 + mesh.vertices.size() * (norm ? 120 : 60) + mesh.polygons.size() * 24);
  if (norm) out += "NORM_ASCII\n";
  append_number(out, static_cast<long long>(mesh.vertices.size()));
  out += ' ';
  append_number(out, static_cast<long long>(mesh.polygons.size()));
  out += '\n';
  if (norm) {
    Eigen::Vector3d low = Eigen::Vector3d::Zero();
    Eigen::Vector3d high = Eigen::Vector3d::Zero();
    if (!mesh.vertices.empty()) low = high = mesh.vertices[0];
    for (const Eigen::Vector3d& v : mesh.vertices) {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (axis > 0) out += ' ';
      append_number(out, low[axis]);
      out += ' ';
      append_number(out, high[axis]);
    }
    out += '\n';
  }
  const std::vector<Eigen::Vector3d> computed =
      norm && mesh.normals.empty() ? polygon_vertex_normals(mesh) : std::vector<Eigen::Vector3d>{};
  const std::vector<Eigen::Vector3d>& normals = mesh.normals.empty() ? computed : mesh.normals;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    append_vector(out, mesh.vertices[v]);
    if (norm) {
      out += ' ';
      append_vector(out, normals[v]);
    }
    out += '\n';
  }
  const long long first = norm ? 0 : 1;
  for (const std::vector<int>& polygon : mesh.polygons) {
    append_number(out, static_cast<long long>(polygon.size()));
    for (int index : polygon) {
      out += ' ';
      append_number(out, index + first);
    }
    out += '\n';
  }
  return out;
}

std::string system_message(int error_number) {
  return std::generic_category().message(error_number);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

BoneMesh parse_bone_file(const std::string& text, const std::string& file_name) {
  std::string_view content = text;
  // A UTF-8 byte order mark, as some Windows editors write, is not content.
  if (content.substr(0, 3) == "\xEF\xBB\xBF") content.remove_prefix(3);
  check_is_text(content, file_name);

  RecordReader reader(content, file_name);
  std::vector<Token> tokens;
  const Header header = read_header(reader, tokens);
  if (header.format == BoneFileFormat::NormAscii) read_bounding_box(reader, tokens, header);
  check_counts_plausible(reader, header);

  BoneMesh mesh;
  read_vertices(reader, tokens, header, mesh);
  read_polygons(reader, tokens, header, mesh);
  check_nothing_follows(reader, tokens, header);
  return mesh;
}

BoneMesh read_bone_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ParseError(SourceLocation{path, 0, 0}, "is a directory, not a bone file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ParseError(SourceLocation{path, 0, 0}, "cannot open the file: " + system_message(errno));
  }
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    throw ParseError(SourceLocation{path, 0, 0}, "cannot read the file: " + system_message(errno));
  }
  return parse_bone_file(text, path);
}

void write_bone_file(const BoneMesh& mesh, BoneFileFormat format, std::ostream& out) {
  const std::string text = format_bone_file(mesh, format);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("writing the bone file failed");
}

void write_bone_file(const BoneMesh& mesh, BoneFileFormat format, const std::string& path) {
  // Format (and validate) first, so an unwritable mesh never touches the disk.
  const std::string text = format_bone_file(mesh, format);
  write_file_atomically(path, text);
}

}  // namespace reconsim
