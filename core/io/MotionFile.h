// OpenSim motions and storages (.mot, .sto; SIMM's older .mot): a header up to `endheader`,
// a row of column labels with a time column, then one row of numbers per frame (the
// animation sequences of section 7.3). A Motion is the file's table, nothing more: which
// column drives which model coordinate, with what sign, is io/CoordinateMapping.h's job.
#pragma once

#include <string>
#include <vector>

namespace reconsim {

struct Motion {
  // The header's free lines in file order (the name line, `version=1`, comments, blank
  // lines), without the ones the writer makes from the table itself: nRows/datarows,
  // nColumns/datacolumns, inDegrees and endheader.
  std::vector<std::string> header;
  std::string time_label = "time";  // as the file spells it ("time", "Time")
  std::vector<std::string> names;   // the data columns' labels, time excluded, file order
  std::vector<double> time;         // seconds, strictly increasing
  // rows[frame][column]: the values exactly as the file gives them. Angles stay in the
  // file's units (degrees when in_degrees) because only the model knows which columns
  // are angles (an OpenSim walk mixes pelvis_tx in metres with hip angles in degrees);
  // the coordinate mapping converts the columns it maps onto rotational coordinates.
  std::vector<std::vector<double>> rows;
  bool in_degrees = false;  // `inDegrees=yes`; absent means radians (OpenSim's rule)

  std::size_t frame_count() const { return time.size(); }
  int find_column(const std::string& name) const;  // index into names, -1 when absent
};

// Reads a motion. Accepted: `nRows=N`/`nColumns=M` or the older `datarows N`/`datacolumns M`
// (with `=` or a space; nColumns counts the time column), `inDegrees=yes|no`, labels
// separated by tabs (a label may then hold spaces) or by spaces, rows separated by any
// blanks, "\n", "\r\n" or "\r" line ends. The time column is the one labelled `time`
// (any case), wherever it is. Throws ParseError (file:line:col) for a missing
// `endheader`, a missing or repeated label, no time column, a row with more or fewer
// values than labels, a value that is not a finite number (NaN, inf, text), time that
// does not increase, counts that disagree with the table, and an unreadable file.
Motion read_motion(const std::string& path);
// The same from text; `file_name` is used in the errors only.
Motion parse_motion(const std::string& text, const std::string& file_name);

// The file text: the header lines (a name line and `version=1` first when the motion has
// none), nRows, nColumns and inDegrees after the name and version lines, endheader, the
// tab-separated labels with time first, and every value in the shortest form that reads
// back bit-for-bit. read_motion(write) gives back an equal Motion.
std::string format_sto(const Motion& motion);
// Writes format_sto(motion) through a temporary file and a rename, so a failed write never
// destroys an existing file. Throws std::invalid_argument for a motion whose rows do not
// match its labels or whose time does not increase (what read_motion would refuse), and
// std::runtime_error when the file cannot be written.
void write_sto(const Motion& motion, const std::string& path);

}  // namespace reconsim
