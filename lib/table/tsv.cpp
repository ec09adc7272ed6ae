#include "table/tsv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "base/byte_stream.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

const char* units_prefix = "units:";

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

bool is_number(const std::string& w) {
  double v;
  return parse_number(w, v);
}

// "# units: omega [rad/t0] nu [1/t0] ..." -> unit of each named column.
void read_units(const std::vector<std::string>& w, Table& t) {
  for (size_t k = 1; k + 1 < w.size(); k += 2) {
    const std::string& u = w[k + 1];
    if (u.size() < 2 || u.front() != '[' || u.back() != ']') continue;
    for (size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c] == w[k]) t.units[c] = u.substr(1, u.size() - 2);
  }
}

// Columns are read by name: a name given twice would make the first of
// them the one read, whatever the other holds.
void no_repeated_names(const std::vector<std::string>& columns, const std::string& source) {
  for (size_t a = 0; a < columns.size(); ++a)
    for (size_t b = a + 1; b < columns.size(); ++b)
      if (columns[a] == columns[b])
        throw data_error(source, "column '" + columns[a] + "' is named twice (columns " + std::to_string(a + 1) + " and " +
                                     std::to_string(b + 1) + "): which one is meant cannot be told");
}

}  // namespace

Table::Table(const Columns& layout) {
  for (const auto& c : layout) {
    columns.push_back(c.name);
    units.push_back(c.unit);
  }
}

void Table::add(std::initializer_list<Cell> cells) {
  if (cells.size() != columns.size())
    throw std::logic_error("a row of " + std::to_string(cells.size()) + " values for " +
                           std::to_string(columns.size()) + " columns");
  std::vector<double> row(columns.size());
  std::vector<bool> set(columns.size(), false);
  for (const Cell& cell : cells) {
    const auto it = std::find(columns.begin(), columns.end(), cell.first);
    if (it == columns.end()) throw std::logic_error(std::string("a value for no column: ") + cell.first);
    const size_t c = static_cast<size_t>(it - columns.begin());
    if (set[c]) throw std::logic_error(std::string("two values for column ") + cell.first);
    set[c] = true;
    row[c] = cell.second;
  }
  rows.push_back(std::move(row));
}

void Table::add_column(const std::string& name, const std::string& unit, double value) {
  columns.push_back(name);
  units.resize(columns.size() - 1);
  units.push_back(unit);
  for (auto& row : rows) row.push_back(value);
}

void Table::add_columns(const Table& other) {
  if (other.rows.size() != rows.size()) throw std::logic_error("columns added to a table of another number of rows");
  units.resize(columns.size());
  for (size_t c = 0; c < other.columns.size(); ++c) {
    columns.push_back(other.columns[c]);
    units.push_back(other.unit_of(c));
  }
  for (size_t k = 0; k < rows.size(); ++k) rows[k].insert(rows[k].end(), other.rows[k].begin(), other.rows[k].end());
}

void Table::add_history(const std::vector<std::string>& lines) {
  for (const auto& line : lines)
    if (std::find(history.begin(), history.end(), line) == history.end()) history.push_back(line);
}

size_t Table::column(const std::string& name, const std::string& source) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c;
  throw data_error(source, "no column '" + name + "' (columns: " + have + ")");
}

bool Table::has_column(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::string Table::unit_of(size_t c) const { return c < units.size() ? units[c] : ""; }

void Table::sort_by(size_t c) {
  std::stable_sort(rows.begin(), rows.end(),
                   [c](const std::vector<double>& a, const std::vector<double>& b) { return a[c] < b[c]; });
}

namespace {

enum class NumberWord { number, not_number, too_large, too_small };

NumberWord read_number(const std::string& w, double& v) {
  errno = 0;
  char* end = nullptr;
  v = std::strtod(w.c_str(), &end);
  if (end == w.c_str() || *end != '\0') return NumberWord::not_number;
  // strtod says ERANGE on overflow (+-HUGE_VAL), on underflow to 0, and on a
  // subnormal result too, which is a number like any other.
  if (errno == ERANGE && std::isinf(v)) return NumberWord::too_large;
  if (errno == ERANGE && v == 0) return NumberWord::too_small;
  return NumberWord::number;
}

}  // namespace

bool parse_number(const std::string& w, double& v) { return read_number(w, v) == NumberWord::number; }

std::string number_refusal(const std::string& w) {
  double v = 0;
  switch (read_number(w, v)) {
    case NumberWord::too_large: return "'" + w + "' is too large for a double (beyond 1.8e308)";
    case NumberWord::too_small: return "'" + w + "' is too small for a double (it would be 0; the smallest is 4.9e-324)";
    default: return "'" + w + "' is not a number";
  }
}

std::string format_tsv(const Table& t) {
  std::string s;
  for (std::string line : t.history) {
    std::replace(line.begin(), line.end(), '\n', ' ');
    s += "# " + line + "\n";
  }
  std::string units;
  for (size_t c = 0; c < t.columns.size(); ++c)
    if (!t.unit_of(c).empty()) units += " " + t.columns[c] + " [" + t.unit_of(c) + "]";
  if (!units.empty()) s += std::string("# ") + units_prefix + units + "\n";
  for (size_t c = 0; c < t.columns.size(); ++c) s += (c ? "\t" : "") + t.columns[c];
  s += "\n";
  char buf[32];
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.12g", row[i]);
      s += (i ? "\t" : "") + std::string(buf);
    }
    s += "\n";
    if (t.block_rows && (r + 1) % t.block_rows == 0) s += "\n";
  }
  return s;
}

Table parse_tsv(const std::string& text, const std::string& source) {
  Table t;
  // A UTF-8 byte order mark (spreadsheets and pandas' "utf-8-sig" write
  // one) is not part of the first name.
  static const std::string bom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  std::vector<std::string> comments;
  std::vector<std::string> units;  // the words of a units line
  std::string line;
  long number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line[0] == '#') {
      if (header) continue;  // a comment among the rows
      std::string body = line.substr(1);
      if (!body.empty() && body[0] == ' ') body.erase(0, 1);
      const std::vector<std::string> w = words(body);
      if (!w.empty() && w[0] == units_prefix) units = w;
      else comments.push_back(body);
      continue;
    }
    std::vector<std::string> fields = words(line);
    if (!header) {
      header = true;
      // A line with numbers before any line of names: the first layout, whose
      // first comment line names the columns.
      if (std::any_of(fields.begin(), fields.end(), is_number)) {
        if (comments.empty())
          throw data_error(source, "line " + std::to_string(number) + ": data before the header line of names");
        t.columns = words(comments.front());
        comments.erase(comments.begin());
        t.old_layout = true;
      } else {
        t.columns = fields;
        continue;
      }
    }
    std::vector<double> row;
    for (const std::string& w : fields) {
      double v = 0;
      if (!parse_number(w, v)) throw data_error(source, "line " + std::to_string(number) + ": " + number_refusal(w));
      row.push_back(v);
    }
    if (row.size() != t.columns.size())
      throw data_error(source, "line " + std::to_string(number) + ": " + std::to_string(row.size()) +
                                   " fields where the header names " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(row));
  }
  if (!header) {
    // No line but comments: a table of the first layout with no rows.
    if (comments.empty()) throw data_error(source, "no header line of column names: not a table");
    t.columns = words(comments.front());
    comments.erase(comments.begin());
    t.old_layout = true;
  }
  if (t.columns.empty()) throw data_error(source, "no header line of column names: not a table");
  no_repeated_names(t.columns, source);
  t.units.assign(t.columns.size(), "");
  read_units(units, t);
  t.history = comments;
  return t;
}

Table read_table(const std::string& path, const std::string& tool) {
  const std::string source = path == "-" ? "standard input" : path;
  return table_of_text(read_all(path, text_check(source)), source, tool);
}

Table table_of_text(const std::string& text, const std::string& source, const std::string& tool) {
  Table t = parse_tsv(text, source);
  if (t.old_layout)
    std::cerr << tool << ": " << source
              << ": warning: old table layout ('# name ...' header), read for this version only; "
                 "write the names as a plain first line instead\n";
  return t;
}

const char* const table_format =
    "Tables are tab-separated text: first '#' comment lines, the history of the inputs (one line per tool "
    "that made them, with its version and command line) and of this command, then '# units: name [unit] "
    "...'; then one line of column names (see COLUMNS), then one line of numbers per row. pandas "
    "(read_csv(f, sep=\"\\t\", comment=\"#\")), R (read.delim(f, comment.char=\"#\")), gnuplot (set "
    "datafile columnheaders; using \"omega\":\"eta\") and awk read the columns by name. Units: a0 length, t0 "
    "time, m0 mass, f0 = m0 a0 / t0^2 force (see UNITS), rad, and 1 for a pure number or a count. A table "
    "read as input may not name a column twice (which one is meant could not be told) nor hold a NUL byte "
    "(binary data, refused at once); a UTF-8 byte order mark before its first line is skipped. Its numbers are "
    "read as C's strtod reads them, nan and inf included: a subnormal (1e-320) is a number, one beyond the "
    "range of a double (1e400, or 1e-400, which would be 0) an error. Options read numbers the same way, finite ones only.";

}  // namespace gr
