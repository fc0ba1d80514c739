// File input and output shared by every command: atomic writes, CSV tables,
// trajectory CSV/JSON.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fieldguide/core/trajectory.hpp"

namespace fieldguide {

/// The shortest decimal text that reads back to the same double ("0.1",
/// "1e-07"): what files and printed command lines write, so that a value read
/// back is the value written.
std::string shortest_text(double v);

/// Writes the whole content or nothing: a temporary file next to `path` is
/// written, flushed and renamed over it. Throws Error (naming the path and the
/// OS reason) when the directory is missing or unwritable or the disk is full.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// Appends `line` and a '\n' to the file (created if missing) and flushes
/// them before returning, so that a kill loses at most the line being
/// written. Throws Error naming the path and the OS reason.
void append_line(const std::filesystem::path& path, const std::string& line);

/// A numeric CSV table: one header row of column names, then rows of numbers.
struct CsvTable {
  std::string source;  ///< file name, for messages
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Index of a column by name, or -1.
  int column(const std::string& name) const;
};

/// Whether a CSV's first row names its columns.
enum class CsvHeader {
  /// The first row names the columns. A first row of numbers is refused
  /// (an Error naming the file and line): read as names, it would silently
  /// drop a data row.
  Required,
  /// Every row is data; the columns are named x1, x2, ... after the first row's width.
  None,
};

/// Parses CSV text. Errors name the source, line and column of the first bad
/// cell ("controls.csv:7: column 'u1': 'abc' is not a number"). Blank lines
/// and lines starting with '#' are skipped.
CsvTable parse_csv(const std::string& text, const std::string& source,
                   CsvHeader header = CsvHeader::Required);
/// The same for a file; a file that cannot be read is an Error naming it.
CsvTable read_csv(const std::filesystem::path& path, CsvHeader header = CsvHeader::Required);

/// j[key] as an integer in [lo, hi]. Throws Error naming the key when it is
/// missing, not an integer (1.5, 1e300, "3") or out of range: file loaders
/// use it so that damaged numbers never reach an int conversion.
int json_integer(const nlohmann::json& j, const char* key, int lo, int hi);

/// A trajectory as CSV (phase, t, states, controls, costates; 17 digits) and
/// as JSON (the same columns as arrays).
std::string trajectory_to_csv(const Trajectory& traj);
nlohmann::json trajectory_to_json(const Trajectory& traj);

/// A control history read from a CSV with columns t, optional phase, and one
/// column per control name. States are not read (zero width).
Trajectory controls_from_csv(const CsvTable& table, const std::vector<std::string>& control_names);
/// A full trajectory (t, optional phase, every state and control column by
/// name; other columns such as costates are ignored), e.g. a solve's --csv.
/// Throws Error naming the file, row and missing column.
Trajectory trajectory_from_csv(const CsvTable& table, const std::vector<std::string>& state_names,
                               const std::vector<std::string>& control_names);

}  // namespace fieldguide
