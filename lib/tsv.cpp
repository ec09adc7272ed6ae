#include "tsv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "error.hpp"

namespace gr {

size_t Table::column(const std::string& name, const std::string& source) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c;
  throw data_error(source, "no column '" + name + "' (columns: " + have + ")");
}

bool Table::has_column(const std::string& name) const {
  for (const auto& c : columns)
    if (c == name) return true;
  return false;
}

void Table::sort_by(size_t c) {
  std::stable_sort(rows.begin(), rows.end(),
                   [c](const std::vector<double>& a, const std::vector<double>& b) { return a[c] < b[c]; });
}

std::string format_tsv(const Table& t) {
  std::string s = "#";
  for (const auto& c : t.columns) s += " " + c;
  s += "\n";
  char buf[32];
  for (const auto& row : t.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.12g", row[i]);
      s += (i ? "\t" : "") + std::string(buf);
    }
    s += "\n";
  }
  return s;
}

Table parse_tsv(const std::string& text, const std::string& source) {
  Table t;
  std::istringstream in(text);
  std::string line;
  long number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line[0] == '#') {
      // The first comment line names the columns; later ones are comments.
      if (!header) {
        std::istringstream names(line.substr(1));
        for (std::string w; names >> w;) t.columns.push_back(w);
        header = true;
      }
      continue;
    }
    if (!header) throw data_error(source, "line " + std::to_string(number) + ": data before the '# names' header");
    std::istringstream fields(line);
    std::vector<double> row;
    for (std::string w; fields >> w;) {
      errno = 0;
      char* end = nullptr;
      double v = std::strtod(w.c_str(), &end);
      if (*end != '\0' || errno == ERANGE)
        throw data_error(source, "line " + std::to_string(number) + ": '" + w + "' is not a number");
      row.push_back(v);
    }
    if (row.size() != t.columns.size())
      throw data_error(source, "line " + std::to_string(number) + ": " + std::to_string(row.size()) +
                                   " fields where the header names " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(row));
  }
  if (!header) throw data_error(source, "no '# names' header line: not a gr-tools table");
  return t;
}

}  // namespace gr
