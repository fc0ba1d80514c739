#include "fieldguide/core/io.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "fieldguide/core/error.hpp"

namespace fieldguide {

void append_line(const std::filesystem::path& path, const std::string& line) {
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f)
    throw Error("cannot append to '" + path.string() + "': " + std::strerror(errno),
                "check that the directory exists and is writable");
  const bool ok = std::fwrite(line.data(), 1, line.size(), f) == line.size() &&
                  std::fputc('\n', f) != EOF && std::fflush(f) == 0;
  int err = ok ? 0 : errno;  // the reason of the first failure
  const bool closed = std::fclose(f) == 0;
  if (!closed && err == 0) err = errno;
  if (!ok || !closed)
    throw Error("cannot append to '" + path.string() + "': " + std::strerror(err ? err : EIO),
                "check free disk space");
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw Error(
        "cannot write '" + path.string() + "': directory '" + dir.string() + "' does not exist",
        "create the directory first or choose another output path");
  std::string tmp_name = ".";
  tmp_name += path.filename().string();
  tmp_name += ".tmp.";
  tmp_name += std::to_string(::getpid());
  const fs::path tmp = dir / tmp_name;
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw Error("cannot write '" + path.string() + "': " + std::strerror(errno),
                "check that the directory is writable");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                  std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw Error("cannot write '" + path.string() + "': " + std::strerror(err ? err : EIO),
                "check free disk space and permissions; nothing was written");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot write '" + path.string() + "': " + ec.message());
  }
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r' || s[a] == '"')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r' || s[b - 1] == '"')) --b;
  return std::string(s.substr(a, b - a));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    std::size_t comma = line.find(',', start);
    cells.push_back(trim(std::string_view(line).substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool is_number(const std::string& c, double& v) {
  const char* last = c.data() + c.size();
  auto [ptr, ec] = std::from_chars(c.data(), last, v);
  return !c.empty() && ec == std::errc() && ptr == last;
}

// A data row of `table` (line `lineno` of its source), appended to its rows.
// `widths_from` names the row that set the column count in messages.
void add_row(CsvTable& table, const std::vector<std::string>& cells, int lineno,
             const char* widths_from) {
  const std::string where = table.source + ":" + std::to_string(lineno) + ": ";
  if (cells.size() != table.columns.size())
    throw Error(where + std::to_string(cells.size()) + " cells, the " + widths_from + " has " +
                std::to_string(table.columns.size()));
  std::vector<double> row(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!is_number(cells[i], row[i]))
      throw Error(where + "column '" + table.columns[i] + "': '" + cells[i] + "' is not a number");
  table.rows.push_back(std::move(row));
}

// The header row's names. A row of numbers is data, not names: read as a
// header it would silently lose the first data row and name the columns
// "0.1", "2", ... so it is refused.
std::vector<std::string> header_names(std::vector<std::string> cells, const std::string& source,
                                      int lineno) {
  const std::string where = source + ":" + std::to_string(lineno) + ": ";
  bool numbers = true;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].empty())
      throw Error(where + "header column " + std::to_string(i + 1) + " has no name");
    double v;
    numbers = numbers && is_number(cells[i], v);
  }
  if (numbers)
    throw Error(where + "the first row is all numbers: a data row, not a header naming the columns",
                "add a header row naming the columns (e.g. t,u1); data without one can be read "
                "with CsvHeader::None (columns x1, x2, ...)");
  return cells;
}

}  // namespace

CsvTable parse_csv(const std::string& text, const std::string& source, CsvHeader header) {
  CsvTable table;
  table.source = source;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> cells = split(line);
    const bool named = header == CsvHeader::Required;
    if (!table.columns.empty()) {
      add_row(table, cells, lineno, named ? "header" : "first row");
    } else if (named) {
      table.columns = header_names(std::move(cells), source, lineno);
    } else {
      for (std::size_t i = 0; i < cells.size(); ++i)
        table.columns.push_back("x" + std::to_string(i + 1));
      add_row(table, cells, lineno, "first row");
    }
  }
  if (table.columns.empty())
    throw Error(source + (header == CsvHeader::Required ? ": empty file (no header row)"
                                                        : ": empty file (no data rows)"));
  return table;
}

CsvTable read_csv(const std::filesystem::path& path, CsvHeader header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path.string() + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_csv(ss.str(), path.string(), header);
}

std::string shortest_text(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, p);
}

std::string trajectory_to_csv(const Trajectory& traj) {
  std::string out = "phase,t";
  auto cell = [&out](const std::string& s) {
    out += ',';
    out += s;
  };
  for (const auto& n : traj.state_names()) cell(n);
  for (const auto& n : traj.control_names()) cell(n);
  if (traj.has_costates())
    for (const auto& n : traj.state_names()) {
      out += ",lambda_";
      out += n;
    }
  out += '\n';
  for (std::size_t i = 0; i < traj.size(); ++i) {
    out += std::to_string(traj.phase(i));
    cell(shortest_text(traj.time(i)));
    for (double v : traj.state(i)) cell(shortest_text(v));
    for (double v : traj.control(i)) cell(shortest_text(v));
    for (double v : traj.costate(i)) cell(shortest_text(v));
    out += '\n';
  }
  return out;
}

nlohmann::json trajectory_to_json(const Trajectory& traj) {
  nlohmann::json j;
  j["state_names"] = traj.state_names();
  j["control_names"] = traj.control_names();
  j["t"] = traj.times();
  std::vector<int> phases(traj.size());
  nlohmann::json x = nlohmann::json::array(), u = nlohmann::json::array(),
                 l = nlohmann::json::array();
  for (std::size_t i = 0; i < traj.size(); ++i) {
    phases[i] = traj.phase(i);
    auto xs = traj.state(i);
    auto us = traj.control(i);
    x.push_back(std::vector<double>(xs.begin(), xs.end()));
    u.push_back(std::vector<double>(us.begin(), us.end()));
    if (traj.has_costates()) {
      auto ls = traj.costate(i);
      l.push_back(std::vector<double>(ls.begin(), ls.end()));
    }
  }
  j["phase"] = phases;
  j["states"] = x;
  j["controls"] = u;
  if (traj.has_costates()) j["costates"] = l;
  return j;
}

int json_integer(const nlohmann::json& j, const char* key, int lo, int hi) {
  const auto it = j.is_object() ? j.find(key) : j.end();
  if (it == j.end()) throw Error(std::string("'") + key + "' is missing");
  if (!it->is_number_integer())
    throw Error(std::string("'") + key + "' is not an integer: " + it->dump().substr(0, 40));
  const long long v = it->is_number_unsigned()
                          ? static_cast<long long>(std::min<std::uint64_t>(it->get<std::uint64_t>(),
                                                                           std::uint64_t(1) << 62))
                          : it->get<long long>();
  if (v < lo || v > hi)
    throw Error(std::string("'") + key + "' = " + std::to_string(v) + " is outside [" +
                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

namespace {
// The phase column of data row r (0 without one); a whole number, since it
// indexes the problem's phases.
int phase_of(const CsvTable& table, std::size_t r, int iphase) {
  if (iphase < 0) return 0;
  const double v = table.rows[r][iphase];
  if (!(v >= 0 && v <= 1000) || v != std::floor(v))
    throw Error(table.source + ": data row " + std::to_string(r + 1) + ": phase " +
                std::to_string(v) + " is not a whole number in [0, 1000]");
  return static_cast<int>(v);
}
}  // namespace

Trajectory controls_from_csv(const CsvTable& table, const std::vector<std::string>& control_names) {
  const int it = table.column("t");
  if (it < 0) throw Error(table.source + ": no column 't' (time) in the header");
  const int iphase = table.column("phase");
  std::vector<int> cols;
  std::string missing;
  for (const auto& n : control_names) {
    int c = table.column(n);
    if (c < 0) missing += (missing.empty() ? "" : ", ") + n;
    cols.push_back(c);
  }
  if (!missing.empty()) {
    std::string expected;
    for (const auto& n : control_names) expected += "," + n;
    throw Error(table.source + ": missing control column(s) " + missing,
                "the header must be t" + expected + " (and optionally phase)");
  }
  if (table.rows.empty()) throw Error(table.source + ": no data rows");
  Trajectory traj({}, control_names);
  std::vector<double> u(control_names.size());
  double prev_t = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    for (std::size_t k = 0; k < cols.size(); ++k) u[k] = row[cols[k]];
    const int ph = phase_of(table, r, iphase);
    if (row[it] < prev_t)
      throw Error(table.source + ": data row " + std::to_string(r + 1) +
                  ": t = " + std::to_string(row[it]) + " is before the previous row");
    prev_t = row[it];
    traj.append(ph, row[it], {}, u);
  }
  return traj;
}

Trajectory trajectory_from_csv(const CsvTable& table, const std::vector<std::string>& state_names,
                               const std::vector<std::string>& control_names) {
  const int it = table.column("t");
  if (it < 0) throw Error(table.source + ": no column 't' (time) in the header");
  const int iphase = table.column("phase");
  auto columns = [&](const std::vector<std::string>& names) {
    std::vector<int> cols;
    std::string missing;
    for (const auto& n : names) {
      const int c = table.column(n);
      if (c < 0) missing += (missing.empty() ? "" : ", ") + n;
      cols.push_back(c);
    }
    if (!missing.empty())
      throw Error(table.source + ": missing column(s) " + missing,
                  "a trajectory CSV has t, phase, one column per state and per control");
    return cols;
  };
  const std::vector<int> xc = columns(state_names), uc = columns(control_names);
  if (table.rows.empty()) throw Error(table.source + ": no data rows");
  Trajectory traj(state_names, control_names);
  std::vector<double> x(xc.size()), u(uc.size());
  double prev_t = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    for (std::size_t k = 0; k < xc.size(); ++k) x[k] = row[xc[k]];
    for (std::size_t k = 0; k < uc.size(); ++k) u[k] = row[uc[k]];
    const int ph = phase_of(table, r, iphase);
    if (row[it] < prev_t)
      throw Error(table.source + ": data row " + std::to_string(r + 1) +
                  ": t = " + std::to_string(row[it]) + " is before the previous row");
    prev_t = row[it];
    traj.append(ph, row[it], x, u);
  }
  return traj;
}

}  // namespace fieldguide
