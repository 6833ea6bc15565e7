#include "reconsim/io/Preprocessor.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

#include "reconsim/io/Expression.h"

namespace reconsim {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Characters and positions

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_ident_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || is_digit(c);
}
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
// Control bytes that never occur in a text file; \t \n \r \f \v do.
bool is_binary(unsigned char c) {
  return (c < 0x20 && !is_space(static_cast<char>(c))) || c == 0x7F;
}

int clamp_to_int(std::size_t value) {
  constexpr auto int_max = static_cast<std::size_t>(std::numeric_limits<int>::max());
  return static_cast<int>(std::min(value, int_max));
}

struct Pos {
  int line = 0;
  int column = 0;
};

// A line of text with the source position of every character, so that tokens keep
// exact positions through line joining, comment removal and macro expansion.
struct MappedText {
  std::string text;
  std::vector<Pos> pos;

  std::size_t size() const { return text.size(); }
  void clear() {
    text.clear();
    pos.clear();
  }
  void push(char c, Pos p) {
    text.push_back(c);
    pos.push_back(p);
  }
  void append(const MappedText& other, std::size_t begin, std::size_t end) {
    text.append(other.text, begin, end - begin);
    pos.insert(pos.end(), other.pos.begin() + begin, other.pos.begin() + end);
  }
  void truncate(std::size_t n) {
    text.resize(n);
    pos.resize(n);
  }
};

std::size_t skip_blanks(const std::string& text, std::size_t i, std::size_t end) {
  while (i < end && is_space(text[i])) ++i;
  return i;
}

std::size_t end_of_identifier(const std::string& text, std::size_t i, std::size_t end) {
  while (i < end && is_ident_char(text[i])) ++i;
  return i;
}

// A C preprocessing number starts with a digit or ".digit" and continues with digits,
// letters, '_', '.' and the exponent signs "e+ e- E+ E-". Macros are never expanded
// inside one, so `1e5`, `2e-3` and `0x1F` survive whatever E or x mean.
bool starts_pp_number(const std::string& text, std::size_t i, std::size_t end) {
  return is_digit(text[i]) || (text[i] == '.' && i + 1 < end && is_digit(text[i + 1]));
}

std::size_t end_of_pp_number(const std::string& text, std::size_t i, std::size_t end) {
  ++i;
  while (i < end) {
    const char c = text[i];
    if ((c == 'e' || c == 'E') && i + 1 < end && (text[i + 1] == '+' || text[i + 1] == '-')) {
      i += 2;
    } else if (is_ident_char(c) || c == '.') {
      ++i;
    } else {
      break;
    }
  }
  return i;
}

// From the opening '"' at i to just after its closing quote (or the end: a string
// does not continue past its line, as in C).
std::size_t end_of_string(const std::string& text, std::size_t i, std::size_t end) {
  ++i;
  while (i < end) {
    if (text[i] == '\\' && i + 1 < end) {
      i += 2;
    } else if (text[i++] == '"') {
      break;
    }
  }
  return i;
}

std::string trimmed(const std::string& text, std::size_t begin, std::size_t end) {
  begin = skip_blanks(text, begin, end);
  while (end > begin && is_space(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

// Shortest text that reads back as the same double; -0 prints as 0.
std::string format_number(double value) {
  if (value == 0) value = 0;
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// ---------------------------------------------------------------------------------------
// Physical lines

// Reads an input in chunks and cuts it into physical lines without their LF or CRLF.
// Lines are checked as they arrive: a binary byte or a line longer than the limit is an
// error before the line is stored whole, so a 100 MB line costs one scan, not 100 MB.
class LineReader {
 public:
  LineReader(std::istream& in, std::string file, std::size_t max_line_length)
      : in_(in), file_(std::move(file)), max_line_length_(max_line_length), buffer_(1 << 16) {}

  // The next line in `line`; false at the end of the input.
  bool next(std::string& line) {
    line.clear();
    if (begin_ == end_ && !fill()) return false;
    if (line_ == std::numeric_limits<int>::max()) {
      throw ParseError({file_, line_, 0}, "too many lines");
    }
    ++line_;
    for (;;) {
      if (begin_ == end_ && !fill()) break;  // a last line without a newline
      const char* chunk = buffer_.data() + begin_;
      const std::size_t available = end_ - begin_;
      const auto* newline = static_cast<const char*>(std::memchr(chunk, '\n', available));
      const std::size_t n = newline ? static_cast<std::size_t>(newline - chunk) : available;
      // One byte of slack: a CRLF line holds a '\r' that is stripped below.
      if (line.size() + n > max_line_length_ + 1) fail_too_long(line);
      check_text(chunk, n, line.size());
      line.append(chunk, n);
      begin_ += n;
      if (newline) {
        ++begin_;
        break;
      }
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > max_line_length_) fail_too_long(line);
    return true;
  }

  int line_number() const { return line_; }

 private:
  bool fill() {
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    const auto count = static_cast<std::size_t>(in_.gcount());
    if (count == 0) {
      if (in_.bad()) throw ParseError({file_, line_, 0}, "read error");
      return false;
    }
    begin_ = 0;
    end_ = count;
    // A UTF-8 byte order mark is not part of the text.
    if (first_fill_ && count >= 3 && std::memcmp(buffer_.data(), "\xEF\xBB\xBF", 3) == 0)
      begin_ = 3;
    first_fill_ = false;
    return begin_ < end_ || fill();
  }

  void check_text(const char* data, std::size_t n, std::size_t column_offset) const {
    for (std::size_t i = 0; i < n; ++i) {
      if (is_binary(static_cast<unsigned char>(data[i]))) {
        throw ParseError({file_, line_, clamp_to_int(column_offset + i + 1)},
                         "binary data in a text file");
      }
    }
  }

  // Measures the whole line (without storing it) so the message gives its length.
  [[noreturn]] void fail_too_long(const std::string& stored) {
    std::size_t length = stored.size();
    char last = stored.empty() ? '\0' : stored.back();
    for (;;) {
      if (begin_ == end_ && !fill()) break;
      const char* chunk = buffer_.data() + begin_;
      const std::size_t available = end_ - begin_;
      const auto* newline = static_cast<const char*>(std::memchr(chunk, '\n', available));
      const std::size_t n = newline ? static_cast<std::size_t>(newline - chunk) : available;
      if (n > 0) last = chunk[n - 1];
      length += n;
      begin_ += n;
      if (newline) break;
    }
    if (last == '\r') --length;
    throw ParseError({file_, line_, 0}, "line too long (" + std::to_string(length) +
                                            " bytes; limit " + std::to_string(max_line_length_) +
                                            ")");
  }

  std::istream& in_;
  std::string file_;
  std::size_t max_line_length_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool first_fill_ = true;
  int line_ = 0;
};

// ---------------------------------------------------------------------------------------
// Logical lines: continued lines joined, comments removed

// Yields lines as C's translation phases 2 and 3 see them: a backslash at the end of a
// line joins the next (before comments, so a `// ...\` comment swallows the next line,
// exactly as in cpp), then every comment becomes one space. A /* */ comment spanning
// lines joins them into one logical line, as in C; positions stay those of the source.
class LogicalLines {
 public:
  LogicalLines(LineReader& reader, std::string file, std::size_t max_line_length)
      : reader_(reader), file_(std::move(file)), max_line_length_(max_line_length) {}

  bool next(MappedText& line) {
    line.clear();
    bool any = false;
    while (next_spliced(spliced_)) {
      any = true;
      strip_comments(spliced_, line);
      if (!in_comment_) return true;
      check_length(line);
    }
    if (in_comment_) {
      throw ParseError({file_, comment_start_.line, comment_start_.column},
                       "unterminated /* comment");
    }
    return any;
  }

 private:
  bool next_spliced(MappedText& out) {
    out.clear();
    if (!reader_.next(physical_)) return false;
    for (;;) {
      const int line = reader_.line_number();
      const std::size_t start = out.size();
      out.text.append(physical_);
      out.pos.resize(start + physical_.size());
      for (std::size_t i = 0; i < physical_.size(); ++i) {
        out.pos[start + i] = {line, clamp_to_int(i + 1)};
      }
      check_length(out);
      // Blanks after the backslash are tolerated, as GNU cpp does (with a warning).
      std::size_t end = out.size();
      while (end > 0 && is_space(out.text[end - 1])) --end;
      if (end == 0 || out.text[end - 1] != '\\') return true;
      out.truncate(end - 1);
      if (!reader_.next(physical_)) return true;
    }
  }

  // Appends `in` to `out` without its comments; a string "..." is not searched for them.
  void strip_comments(const MappedText& in, MappedText& out) {
    const std::string& text = in.text;
    const std::size_t n = text.size();
    std::size_t i = 0;
    while (i < n) {
      if (in_comment_) {
        if (text[i] == '*' && i + 1 < n && text[i + 1] == '/') {
          in_comment_ = false;
          i += 2;
        } else {
          ++i;
        }
      } else if (text[i] == '"') {
        const std::size_t end = end_of_string(text, i, n);
        out.append(in, i, end);
        i = end;
      } else if (text[i] == '/' && i + 1 < n && text[i + 1] == '/') {
        break;  // the rest of the line, with any "/*" in it
      } else if (text[i] == '/' && i + 1 < n && text[i + 1] == '*') {
        in_comment_ = true;
        comment_start_ = in.pos[i];
        out.push(' ', in.pos[i]);
        i += 2;  // past "/*", so "/*/" does not close itself
      } else {
        // A run of ordinary characters is copied at once.
        std::size_t run_end = i + 1;
        while (run_end < n && text[run_end] != '"' && text[run_end] != '/') ++run_end;
        out.append(in, i, run_end);
        i = run_end;
      }
    }
  }

  void check_length(const MappedText& text) const {
    if (text.size() > max_line_length_) {
      throw ParseError({file_, reader_.line_number(), 0},
                       "line too long after joining continued lines (limit " +
                           std::to_string(max_line_length_) + " bytes)");
    }
  }

  LineReader& reader_;
  std::string file_;
  std::size_t max_line_length_;
  std::string physical_;
  MappedText spliced_;
  bool in_comment_ = false;
  Pos comment_start_;
};

// ---------------------------------------------------------------------------------------
// One tokenize_* call

struct Conditional {
  SourceLocation where;   // of the opening #if / #ifdef / #ifndef
  std::string directive;  // "#if", "#ifdef" or "#ifndef", for messages
  bool enclosing_active;  // whether the lines around the whole #if...#endif are read
  bool branch_taken;      // whether some branch so far was (or must count as) chosen
  bool active;            // whether the current branch is read
  bool seen_else;
};

// What is known about the file being read; conditionals cannot span files.
struct FileContext {
  std::string name;
  std::vector<Conditional> conditionals;
  FileName shared_name{name};  // one copy of the name for all of the file's tokens

  bool active() const { return conditionals.empty() || conditionals.back().active; }
  SourceLocation at(Pos p) const { return {shared_name, p.line, p.column}; }
};

class Run {
 public:
  Run(const PreprocessorOptions& options, std::map<std::string, std::string, std::less<>>& macros)
      : options_(options), macros_(macros) {}

  void process_root_file(const std::string& path) {
    push_include(path);
    std::ifstream in;
    open(path, in);
    // Model files hold a token every few bytes; reserving up front saves the
    // copies of a growing vector on large files.
    std::error_code error;
    const auto size = fs::file_size(path, error);
    if (!error) tokens_.reserve(std::min<std::uintmax_t>(size / 6, 64u << 20));
    process(in, path);
  }

  void process_root_string(const std::string& text, const std::string& file_name) {
    push_include(file_name);
    std::istringstream in(text);
    process(in, file_name);
  }

  std::vector<Token> take_tokens() { return std::move(tokens_); }

 private:
  void process(std::istream& in, const std::string& file_name) {
    FileContext file{file_name, {}};
    LineReader reader(in, file_name, options_.max_line_length);
    LogicalLines lines(reader, file_name, options_.max_line_length);
    MappedText line;
    while (lines.next(line)) process_line(file, line);
    if (!file.conditionals.empty()) {
      const Conditional& open = file.conditionals.back();
      throw ParseError(open.where, "unterminated " + open.directive + " (no #endif)");
    }
  }

  void process_line(FileContext& file, const MappedText& line) {
    const std::size_t first = skip_blanks(line.text, 0, line.size());
    if (first < line.size() && line.text[first] == '#') {
      process_directive(file, line, first);
      return;
    }
    if (!file.active()) return;
    // Buffers kept across lines: most lines need no allocation at all.
    expanded_.clear();
    expanding_.clear();
    expand_macros(file, line, 0, line.size(), false, expanding_, expanded_);
    if (expanded_.text.find_first_of("{}") == std::string::npos) {
      split_into_tokens(file, expanded_);
    } else {
      split_into_tokens(file, evaluate_braces(file, expanded_));
    }
  }

  // --- Directives ------------------------------------------------------------------------

  void process_directive(FileContext& file, const MappedText& line, std::size_t hash) {
    const std::string& text = line.text;
    const std::size_t end = line.size();
    const std::size_t name_begin = skip_blanks(text, hash + 1, end);
    const std::size_t name_end = end_of_identifier(text, name_begin, end);
    const std::string name = text.substr(name_begin, name_end - name_begin);
    const SourceLocation where = file.at(line.pos[hash]);
    const std::size_t rest = name_end;

    // The conditionals are followed even in skipped lines, to find the matching #endif.
    if (name == "if" || name == "ifdef" || name == "ifndef") {
      open_conditional(file, line, rest, name, where);
      return;
    }
    if (name == "elif") return process_elif(file, line, rest, where);
    if (name == "else") return process_else(file, where);
    if (name == "endif") return process_endif(file, where);
    if (!file.active()) return;  // anything else in a skipped branch is ignored, as in C

    if (name == "define") return process_define(file, line, rest, where);
    if (name == "undef") return process_undef(file, line, rest, where);
    if (name == "include") return process_include(file, line, rest, where);
    if (name == "error") {
      const std::string message = trimmed(text, rest, end);
      throw ParseError(where, message.empty() ? "#error" : "#error " + message);
    }
    if (name == "pragma") return;
    if (name.empty()) {
      if (name_begin == end) return;  // a lone '#' is C's null directive
      std::size_t word_end = name_begin;
      while (word_end < end && !is_space(text[word_end])) ++word_end;
      throw ParseError(where,
                       "unknown directive #" + text.substr(name_begin, word_end - name_begin));
    }
    throw ParseError(where, "unknown directive #" + name);
  }

  void open_conditional(FileContext& file, const MappedText& line, std::size_t rest,
                        const std::string& name, const SourceLocation& where) {
    Conditional conditional{where, "#" + name, file.active(), false, false, false};
    if (conditional.enclosing_active) {
      bool value = false;
      if (name == "if") {
        value = evaluate_condition(file, line, rest, where, "#if");
      } else {
        const std::string macro = macro_name_operand(file, line, rest, where, "#" + name);
        value = (macros_.count(macro) > 0) == (name == "ifdef");
      }
      conditional.active = value;
      conditional.branch_taken = value;
    } else {
      conditional.branch_taken = true;  // no branch of a skipped #if is ever read
    }
    file.conditionals.push_back(conditional);
  }

  void process_elif(FileContext& file, const MappedText& line, std::size_t rest,
                    const SourceLocation& where) {
    if (file.conditionals.empty()) throw ParseError(where, "#elif without #if");
    Conditional& conditional = file.conditionals.back();
    if (conditional.seen_else) throw ParseError(where, "#elif after #else");
    if (conditional.enclosing_active && !conditional.branch_taken) {
      conditional.active = evaluate_condition(file, line, rest, where, "#elif");
      conditional.branch_taken = conditional.active;
    } else {
      conditional.active = false;  // an earlier branch was read; this one is not evaluated
    }
  }

  void process_else(FileContext& file, const SourceLocation& where) {
    if (file.conditionals.empty()) throw ParseError(where, "#else without #if");
    Conditional& conditional = file.conditionals.back();
    if (conditional.seen_else) {
      throw ParseError(where, "#else after #else (the " + conditional.directive + " is at line " +
                                  std::to_string(conditional.where.line) + ")");
    }
    conditional.seen_else = true;
    conditional.active = conditional.enclosing_active && !conditional.branch_taken;
    conditional.branch_taken = true;
  }

  void process_endif(FileContext& file, const SourceLocation& where) {
    if (file.conditionals.empty()) throw ParseError(where, "#endif without #if");
    file.conditionals.pop_back();
  }

  // The value of an #if / #elif: macros are expanded first (except the operand of
  // `defined`), then identifiers left over are 0, as in C.
  bool evaluate_condition(FileContext& file, const MappedText& line, std::size_t rest,
                          const SourceLocation& where, const std::string& directive) {
    MappedText expanded;
    std::vector<std::string> expanding;
    expand_macros(file, line, rest, line.size(), true, expanding, expanded);
    ExpressionOptions options;
    options.unknown_identifiers_are_zero = true;
    options.is_defined = [this](std::string_view name) {
      return macros_.count(std::string(name)) > 0;
    };
    return evaluate_mapped(file, expanded, 0, expanded.size(), where, options, directive + ": ") !=
           0;
  }

  // The NAME of `#ifdef NAME`, `#undef NAME`; anything after it is ignored, as GNU cpp
  // does (with a warning), since old files write `#endif FOO` and the like.
  std::string macro_name_operand(const FileContext& file, const MappedText& line, std::size_t rest,
                                 const SourceLocation& where, const std::string& directive) {
    const std::size_t begin = skip_blanks(line.text, rest, line.size());
    if (begin == line.size()) throw ParseError(where, directive + " needs a macro name");
    if (!is_ident_start(line.text[begin])) {
      throw ParseError(file.at(line.pos[begin]), "macro names must be identifiers");
    }
    return line.text.substr(begin, end_of_identifier(line.text, begin, line.size()) - begin);
  }

  void process_define(FileContext& file, const MappedText& line, std::size_t rest,
                      const SourceLocation& where) {
    const std::string name = macro_name_operand(file, line, rest, where, "#define");
    const std::size_t name_begin = skip_blanks(line.text, rest, line.size());
    const std::size_t body_begin = name_begin + name.size();
    const SourceLocation name_where = file.at(line.pos[name_begin]);
    if (name == "defined") throw ParseError(name_where, "'defined' cannot be a macro name");
    if (body_begin < line.size() && line.text[body_begin] == '(') {
      throw ParseError(name_where,
                       "function-like macros are not supported (#define " + name + "(...))");
    }
    // Redefinition with another body is allowed: the last one wins, as in cpp.
    macros_[name] = trimmed(line.text, body_begin, line.size());
  }

  void process_undef(FileContext& file, const MappedText& line, std::size_t rest,
                     const SourceLocation& where) {
    macros_.erase(macro_name_operand(file, line, rest, where, "#undef"));
  }

  void process_include(FileContext& file, const MappedText& line, std::size_t rest,
                       const SourceLocation& where) {
    const std::string name = include_operand(line, rest, where);
    const std::optional<fs::path> found = find_include(file.name, name);
    if (!found) {
      std::string searched = fs::path(file.name).parent_path().string();
      if (searched.empty()) searched = ".";
      for (const std::string& dir : options_.include_paths) searched += ", " + dir;
      throw ParseError(where,
                       "cannot find include file \"" + name + "\" (searched " + searched + ")");
    }
    const std::string path = found->string();
    const std::size_t depth = include_stack_.size();  // of the file to read, root = 0
    if (options_.max_include_depth < 0 ||
        depth > static_cast<std::size_t>(options_.max_include_depth)) {
      throw ParseError(where, "#include nested too deeply (limit " +
                                  std::to_string(options_.max_include_depth) + ") at " + path);
    }
    const fs::path identity = file_identity(path);
    if (std::find(include_stack_.begin(), include_stack_.end(), identity) != include_stack_.end()) {
      throw ParseError(where, "recursive #include of " + path);
    }
    include_stack_.push_back(identity);
    std::ifstream in;
    open(path, in);
    process(in, path);
    include_stack_.pop_back();
  }

  // "file" or <file>.
  static std::string include_operand(const MappedText& line, std::size_t rest,
                                     const SourceLocation& where) {
    const std::string& text = line.text;
    const std::size_t begin = skip_blanks(text, rest, line.size());
    const char open = begin < line.size() ? text[begin] : '\0';
    const char close = open == '"' ? '"' : open == '<' ? '>' : '\0';
    const std::size_t end = close ? text.find(close, begin + 1) : std::string::npos;
    if (end == std::string::npos || end == begin + 1) {
      throw ParseError(where, "#include expects \"FILENAME\" or <FILENAME>");
    }
    return text.substr(begin + 1, end - begin - 1);
  }

  // The including file's folder first, then the include paths.
  std::optional<fs::path> find_include(const std::string& including_file,
                                       const std::string& name) const {
    const fs::path relative(name);
    std::vector<fs::path> candidates;
    if (relative.is_absolute()) {
      candidates.push_back(relative);
    } else {
      candidates.push_back(fs::path(including_file).parent_path() / relative);
      for (const std::string& dir : options_.include_paths)
        candidates.push_back(fs::path(dir) / relative);
    }
    for (const fs::path& candidate : candidates) {
      std::error_code error;
      if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal();
    }
    return std::nullopt;
  }

  // The same file reached by two spellings ("a.jnt", "./x/../a.jnt") is one file.
  static fs::path file_identity(const std::string& path) {
    std::error_code error;
    fs::path canonical = fs::weakly_canonical(path, error);
    if (error) return fs::path(path).lexically_normal();
    return canonical;
  }

  void push_include(const std::string& path) { include_stack_.push_back(file_identity(path)); }

  static void open(const std::string& path, std::ifstream& in) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      throw ParseError({path, 0, 0}, std::string("cannot open: ") + std::strerror(EISDIR));
    }
    errno = 0;
    in.open(path, std::ios::binary);
    if (!in) {
      const int code = errno;
      throw ParseError({path, 0, 0}, std::string("cannot open: ") +
                                         (code ? std::strerror(code) : "unknown error"));
    }
  }

  // --- Ordinary lines --------------------------------------------------------------------

  // Appends in[begin, end) to `out` with its macros replaced by their (rescanned)
  // bodies. Every character of a body is placed at the macro name's position.
  // `expanding` holds the macros being expanded: meeting one again is a recursion.
  // With `protect_defined` (#if lines) the operand of `defined` is left alone.
  void expand_macros(const FileContext& file, const MappedText& in, std::size_t begin,
                     std::size_t end, bool protect_defined, std::vector<std::string>& expanding,
                     MappedText& out) {
    const std::string& text = in.text;
    if (macros_.empty() && !protect_defined) {
      out.append(in, begin, end);
      check_expanded_length(file, out, begin < end ? in.pos[begin] : Pos{});
      return;
    }
    std::size_t i = begin;
    while (i < end) {
      std::size_t next = i + 1;
      if (text[i] == '"') {
        next = end_of_string(text, i, end);
      } else if (starts_pp_number(text, i, end)) {
        next = end_of_pp_number(text, i, end);
      } else if (is_ident_start(text[i])) {
        next = end_of_identifier(text, i, end);
        const std::string_view name(text.data() + i, next - i);
        if (protect_defined && name == "defined") {
          next = end_of_defined_operand(text, next, end);
        } else if (const auto macro = macros_.find(name); macro != macros_.end()) {
          expand_macro(file, macro->first, macro->second, in.pos[i], protect_defined, expanding,
                       out);
          i = next;
          continue;
        }
      }
      out.append(in, i, next);
      check_expanded_length(file, out, in.pos[i]);
      i = next;
    }
  }

  void expand_macro(const FileContext& file, const std::string& name, const std::string& body,
                    Pos at, bool protect_defined, std::vector<std::string>& expanding,
                    MappedText& out) {
    if (std::find(expanding.begin(), expanding.end(), name) != expanding.end()) {
      throw ParseError(file.at(at), "recursive macro definition of " + name);
    }
    // Each level costs a few stack frames; a chain this long is surely a mistake.
    constexpr std::size_t max_nesting = 200;
    if (expanding.size() >= max_nesting) {
      throw ParseError(file.at(at), "macro expansion nested too deeply (limit " +
                                        std::to_string(max_nesting) + ") at " + name);
    }
    MappedText replacement;
    for (const char c : body) replacement.push(c, at);
    expanding.push_back(name);
    expand_macros(file, replacement, 0, replacement.size(), protect_defined, expanding, out);
    expanding.pop_back();
  }

  // After `defined` at i: blanks, an optional '(', blanks and the name are not expanded.
  static std::size_t end_of_defined_operand(const std::string& text, std::size_t i,
                                            std::size_t end) {
    i = skip_blanks(text, i, end);
    if (i < end && text[i] == '(') i = skip_blanks(text, i + 1, end);
    return end_of_identifier(text, i, end);
  }

  void check_expanded_length(const FileContext& file, const MappedText& out, Pos at) const {
    if (out.size() > options_.max_line_length) {
      throw ParseError(file.at(at), "line too long after macro expansion (limit " +
                                        std::to_string(options_.max_line_length) + " bytes)");
    }
  }

  // Replaces every `{ expr }` by its value. Braces may nest: each '}' evaluates the text
  // since its '{', in which inner braces already became numbers.
  MappedText evaluate_braces(const FileContext& file, const MappedText& in) {
    if (in.text.find_first_of("{}") == std::string::npos) return in;
    MappedText out;
    std::vector<std::size_t> opens;  // positions of the open '{' in out
    const std::string& text = in.text;
    std::size_t i = 0;
    while (i < in.size()) {
      if (text[i] == '"') {
        const std::size_t end = end_of_string(text, i, in.size());
        out.append(in, i, end);
        i = end;
        continue;
      }
      if (text[i] == '}') {
        if (opens.empty()) throw ParseError(file.at(in.pos[i]), "unmatched '}'");
        const std::size_t open = opens.back();
        opens.pop_back();
        const Pos at = out.pos[open];
        ExpressionOptions options;  // no identifiers: macros are already expanded
        const double value =
            evaluate_mapped(file, out, open + 1, out.size(), file.at(at), options, "");
        out.truncate(open);
        for (const char c : format_number(value)) out.push(c, at);
      } else {
        if (text[i] == '{') opens.push_back(out.size());
        out.push(text[i], in.pos[i]);
      }
      ++i;
    }
    if (!opens.empty()) throw ParseError(file.at(out.pos[opens.front()]), "unmatched '{'");
    return out;
  }

  // Evaluates text[begin, end) and reports an error at the source position of the
  // character the evaluator blames (`fallback` when there is none).
  static double evaluate_mapped(const FileContext& file, const MappedText& text, std::size_t begin,
                                std::size_t end, const SourceLocation& fallback,
                                const ExpressionOptions& options, const std::string& prefix) {
    const std::string_view view = std::string_view(text.text).substr(begin, end - begin);
    try {
      return evaluate_expression(view, {file.name, 1, 1}, options);
    } catch (const ParseError& error) {
      SourceLocation where = fallback;
      const int column = error.where().column;
      if (column > 0 && static_cast<std::size_t>(column - 1) < view.size()) {
        where = file.at(text.pos[begin + static_cast<std::size_t>(column - 1)]);
      }
      throw ParseError(where, prefix + error.message());
    }
  }

  // White space separates tokens; '(', ')' and ',' are tokens of their own.
  void split_into_tokens(const FileContext& file, const MappedText& line) {
    const std::string& text = line.text;
    const auto is_punct = [](char c) { return c == '(' || c == ')' || c == ','; };
    std::size_t i = 0;
    while (i < line.size()) {
      if (is_space(text[i])) {
        ++i;
        continue;
      }
      std::size_t end = i + 1;
      if (!is_punct(text[i])) {
        while (end < line.size() && !is_space(text[end]) && !is_punct(text[end])) ++end;
      }
      tokens_.push_back({text.substr(i, end - i), file.at(line.pos[i])});
      i = end;
    }
  }

  const PreprocessorOptions& options_;
  std::map<std::string, std::string, std::less<>>& macros_;
  std::vector<fs::path> include_stack_;  // identities of the files being read, root first
  std::vector<Token> tokens_;
  MappedText expanded_;
  std::vector<std::string> expanding_;
};

void define_predefined(const PreprocessorOptions& options,
                       std::map<std::string, std::string, std::less<>>& macros) {
  macros.clear();
  for (const auto& [name, body] : options.predefined) {
    const bool valid = !name.empty() && is_ident_start(name[0]) &&
                       end_of_identifier(name, 0, name.size()) == name.size() && name != "defined";
    if (!valid) {
      throw ParseError({"<predefined>", 0, 0}, "predefined macro name '" + name + "' is not valid");
    }
    macros[name] = body;
  }
}

}  // namespace

Preprocessor::Preprocessor(PreprocessorOptions options) : options_(std::move(options)) {}

std::vector<Token> Preprocessor::tokenize_file(const std::string& path) {
  define_predefined(options_, macros_);
  Run run(options_, macros_);
  run.process_root_file(path);
  return run.take_tokens();
}

std::vector<Token> Preprocessor::tokenize_string(const std::string& text,
                                                 const std::string& file_name) {
  define_predefined(options_, macros_);
  Run run(options_, macros_);
  run.process_root_string(text, file_name);
  return run.take_tokens();
}

}  // namespace reconsim
