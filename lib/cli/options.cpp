#include "cli/options.hpp"

#include <boost/program_options.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "base/error.hpp"
#include "base/version.hpp"

namespace po = boost::program_options;

namespace gr {

namespace {

// Shown by every tool, in --help and in the man page.
const std::vector<OptionSpec>& common_options() {
  static const std::vector<OptionSpec> common = {
      {"help", 'h', OptionKind::flag, "", "", "Print this help and exit.", Bound::none},
      {"man", 0, OptionKind::flag, "", "", "Print the man page (roff) and exit.", Bound::none},
      choice_option("completion", "", {"bash"},
                    "Print the bash completion of this tool (from its option table) and exit; make completion "
                    "writes them to completions/."),
      {"version", 0, OptionKind::flag, "", "", "Print the version, the git commit it was built from and the versions of HDF5, FFTW, GSL and Boost, and exit.", Bound::none},
  };
  return common;
}

const char* units_text =
    "Lengths are in units of a0, the diameter of the small grain. Masses are in "
    "units of the small grain's mass: the areal density is 4/pi, so a grain of "
    "diameter D has mass D^2 and moment of inertia D^4/8. The Hertz constant g "
    "(default 10) is a number in these units and so fixes the unit of force and "
    "of time; frequencies omega are angular, in radians per time unit.";

const char* exit_text =
    "0 on success; 1 when an input cannot be read or is not what it should be "
    "(damaged, not finite, out of range), or the output cannot be written; 2 for a "
    "usage error (unknown, repeated or malformed option, value out of range, an "
    "output that is a device other than /dev/null, a directory, an input or another output); 3 when the "
    "simulation itself fails (no convergence, an unstable run); 130 or 143 when "
    "SIGINT or SIGTERM ended the run (gr-drive keeps the frequencies it finished "
    "in its checkpoint). On any error a single line naming the tool, the input and "
    "the fault is printed on standard error, and no output file is left behind: "
    "an existing one stays as it was.";

std::string joined(const std::vector<std::string>& words, const std::string& sep, const std::string& last) {
  std::string s;
  for (size_t i = 0; i < words.size(); ++i) s += (i == 0 ? "" : i + 1 == words.size() ? last : sep) + words[i];
  return s;
}

std::string metavar_of(const OptionSpec& o) {
  if (!o.choices.empty()) return joined(o.choices, "|", "|");
  return o.metavar.empty() ? std::string("X") : o.metavar;
}

std::string dashed(const OptionSpec& o) {
  std::string s;
  if (o.short_name) s += std::string("-") + o.short_name + ", ";
  s += "--" + o.name;
  if (o.kind != OptionKind::flag) s += " " + metavar_of(o);
  return s;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

std::vector<const OptionSpec*> all_options(const ToolSpec& tool);

const OptionSpec* find_option(const ToolSpec& tool, const std::string& name) {
  for (const OptionSpec* o : all_options(tool))
    if (o->name == name) return o;
  return nullptr;
}

// The comparisons of the rules, bounds and needs alike, with the words that print them
// (longest operators first, for parse_ref).
struct Comparison {
  const char* op;
  const char* words;  // "at least": "must be at least 2", "At least 2.", "--count K above 0"
};
const Comparison comparisons[] = {{"!=", "other than"}, {">=", "at least"}, {"<=", "at most"},
                                  {"=", ""},            {">", "above"},     {"<", "below"}};

// "at least 2", "other than -", or the value alone for "=".
std::string compared(const std::string& op, const std::string& value) {
  for (const Comparison& c : comparisons)
    if (op == c.op) return *c.words ? std::string(c.words) + " " + value : value;
  throw std::logic_error("no comparison " + op);
}

bool holds(const std::string& op, double x, double v) {
  return op == "=" ? x == v : op == "!=" ? x != v : op == ">=" ? x >= v : op == "<=" ? x <= v : op == ">" ? x > v : x < v;
}

// One alternative of a needs entry: "name", or name, comparison and value ("count>0", "format=lammps").
struct Ref {
  std::string name, op, value;
  const OptionSpec* option;
};

bool is_number_kind(const OptionSpec& o) { return o.kind == OptionKind::real || o.kind == OptionKind::integer; }

// The one parser of the alternatives, checking them against the table: the option exists, and
// its kind takes the comparison (none on a flag, only = and != on text, a number on a number).
Ref parse_ref(const ToolSpec& tool, const std::string& ref) {
  Ref r{ref, "", "", nullptr};
  const size_t at = ref.find_first_of("!=<>");
  if (at != std::string::npos) {
    for (const Comparison& c : comparisons)
      if (ref.compare(at, std::string(c.op).size(), c.op) == 0) {
        r = {ref.substr(0, at), c.op, ref.substr(at + std::string(c.op).size()), nullptr};
        break;
      }
  }
  r.option = find_option(tool, r.name);
  const std::string rule = "a rule of " + tool.name + ", '" + ref + "',";
  if (!r.option) throw std::logic_error(rule + " names --" + r.name + ", which it does not have");
  double v = 0;
  if (!r.op.empty() && (r.option->kind == OptionKind::flag ||
                        (is_number_kind(*r.option) ? !parse_number(r.value, v)
                                                   : r.op != "=" && r.op != "!=")))
    throw std::logic_error(rule + " compares a value --" + r.name + " cannot have");
  return r;
}

// One option a rule names, as messages and help print it: "--friction MU", "--format lammps",
// "--count K above 0", "-o FILE other than -" (its short name, as typed), "--peak" (with_value),
// or "--friction"; owner's own value by its metavar alone, "P above 0".
std::string named(const ToolSpec& tool, const std::string& ref, bool with_value = true, const std::string& owner = "") {
  const Ref r = parse_ref(tool, ref);
  if (!with_value || r.option->kind == OptionKind::flag) return "--" + r.name;
  const std::string value = r.op == "=" ? r.value : r.op.empty() ? metavar_of(*r.option)
                                                                  : metavar_of(*r.option) + " " + compared(r.op, r.value);
  if (r.name == owner) return value;
  return (r.option->short_name ? std::string("-") + r.option->short_name : "--" + r.name) + " " + value;
}

// An entry of needs, "a|b": its alternatives, any one of which meets it.
std::vector<std::string> alternatives(const std::string& entry) {
  std::vector<std::string> alt;
  std::istringstream in(entry);
  for (std::string a; std::getline(in, a, '|');) alt.push_back(a);
  return alt;
}

// The entries of one OptionNeeds of o, or of all: "--x NAME and --y NAME".
std::string needs_text(const ToolSpec& tool, const OptionSpec& o, const OptionNeeds* only = nullptr) {
  std::vector<std::string> entries;
  for (const OptionNeeds& n : o.needs)
    if (!only || &n == only) entries.insert(entries.end(), n.entries.begin(), n.entries.end());
  std::vector<std::string> all;
  for (const auto& entry : entries) {
    std::vector<std::string> alt;
    for (const auto& a : alternatives(entry)) alt.push_back(named(tool, a, true, o.name));
    all.push_back(joined(alt, ", ", " or "));
  }
  return joined(all, ", ", " and ");
}

std::string group_text(const ToolSpec& tool, const OptionGroup& g) {
  std::vector<std::string> names;
  for (const auto& n : g.names) names.push_back(named(tool, n, false));
  return std::string(g.rule == GroupRule::exactly_one ? "give exactly one of " : "give at most one of ") +
         joined(names, ", ", " and ");
}

// A group's rule as a sentence of --help and the man page.
std::string group_sentence(const ToolSpec& tool, const OptionGroup& g) {
  std::string line = group_text(tool, g) + ".";
  line[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(line[0])));
  return line;
}

// The bounds of a number: comparison and limit, those the table sets.
std::vector<std::pair<std::string, double>> limits(const OptionSpec& o) {
  std::vector<std::pair<std::string, double>> all;
  if (o.min > -HUGE_VAL) all.push_back({">=", o.min});
  if (o.max < HUGE_VAL) all.push_back({"<=", o.max});
  if (o.below < HUGE_VAL) all.push_back({"<", o.below});
  return all;
}

std::string with_default(const ToolSpec& tool, const OptionSpec& o) {
  std::string s = o.doc;
  for (const auto& [op, limit] : limits(o)) {
    std::string bound = compared(op, number_text(limit));
    bound[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(bound[0])));
    s += " " + bound + ".";
  }
  if (!o.default_value.empty() && o.kind != OptionKind::flag) s += " Default: " + o.default_value + ".";
  if (o.required) s += " Required.";
  if (!o.needs.empty()) s += " Needs " + needs_text(tool, o) + ".";
  if (!o.excludes.empty()) {
    std::vector<std::string> names;
    for (const auto& n : o.excludes) names.push_back(named(tool, n, false));
    s += " Not with " + joined(names, ", ", " or ") + ".";
  }
  return s;
}

std::string wrap(const std::string& text, size_t indent, size_t width) {
  std::istringstream words(text);
  std::string word, out, line;
  while (words >> word) {
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += std::string(indent, ' ') + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += std::string(indent, ' ') + line + "\n";
  return out;
}

std::string roff(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<const OptionSpec*> all_options(const ToolSpec& tool) {
  std::vector<const OptionSpec*> all;
  for (const auto& o : tool.options) all.push_back(&o);
  for (const auto& o : common_options()) all.push_back(&o);
  return all;
}

void check_value(const std::string& tool, const OptionSpec& o, const std::string& v) {
  const std::string subject = "--" + o.name;
  if (o.kind == OptionKind::real || o.kind == OptionKind::integer) {
    double x = 0;
    if (o.kind == OptionKind::real) {
      // parse_number's rules (a subnormal is a number), finite only.
      if (!parse_number(v, x)) throw usage_error(subject, number_refusal(v));
      if (!std::isfinite(x)) throw usage_error(subject, "'" + v + "' is not a number");
    } else {
      errno = 0;
      char* end = nullptr;
      x = static_cast<double>(std::strtol(v.c_str(), &end, 10));
      if (v.empty() || *end != '\0' || errno == ERANGE) throw usage_error(subject, "'" + v + "' is not an integer");
    }
    if (o.bound == Bound::positive && !(x > 0))
      throw usage_error(subject, "must be positive, got " + v);
    if (o.bound == Bound::non_negative && !(x >= 0))
      throw usage_error(subject, "must not be negative, got " + v);
    for (const auto& [op, limit] : limits(o))
      if (!holds(op, x, limit)) throw usage_error(subject, "must be " + compared(op, number_text(limit)) + ", got " + v);
  }
  if (!o.choices.empty() && std::find(o.choices.begin(), o.choices.end(), v) == o.choices.end())
    throw usage_error(subject, "must be " + joined(o.choices, ", ", " or ") + ", got '" + v + "'");
  (void)tool;
}

// Edits (insertions, deletions, substitutions, swaps of neighbours) that
// take a to b: how far a mistyped option is from a real one.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The tool's options an unknown one was probably meant to be: those it
// begins (an abbreviation, which the parser does not guess), or else the
// nearest by edits, within a third of the name's length (at least one).
std::vector<std::string> near_options(const ToolSpec& tool, std::string given) {
  given = given.substr(0, given.find('='));
  while (!given.empty() && given[0] == '-') given.erase(0, 1);
  std::vector<std::string> found;
  if (given.empty()) return found;
  for (const OptionSpec* o : all_options(tool))
    if (o->name.compare(0, given.size(), given) == 0) found.push_back("--" + o->name);
  if (!found.empty()) return found;
  size_t best = std::max<size_t>(1, given.size() / 3);
  for (const OptionSpec* o : all_options(tool)) {
    const size_t d = edit_distance(given, o->name);
    if (d < best) found.clear(), best = d;
    if (d == best) found.push_back("--" + o->name);
  }
  return found;
}

// "; did you mean --omega?" (or "--a or --b"), or "" when nothing is near.
std::string did_you_mean(const ToolSpec& tool, const std::string& given) {
  const std::vector<std::string> near = near_options(tool, given);
  if (near.empty() || near.size() > 3) return "";
  std::string s = "; did you mean ";
  for (size_t i = 0; i < near.size(); ++i) s += (i == 0 ? "" : i + 1 == near.size() ? " or " : ", ") + near[i];
  return s + "?";
}

}  // namespace

OptionSpec OptionSpec::with_choices(std::vector<std::string> values) const {
  OptionSpec o = *this;
  o.choices = std::move(values);
  return o;
}

OptionSpec OptionSpec::with_min(double value) const {
  OptionSpec o = *this;
  o.min = value;
  return o;
}

OptionSpec OptionSpec::with_below(double value) const {
  OptionSpec o = *this;
  o.below = value;
  return o;
}

OptionSpec OptionSpec::with_needs(std::vector<std::string> entries, std::string reason) const {
  OptionSpec o = *this;
  o.needs.push_back({std::move(entries), std::move(reason)});
  return o;
}

OptionSpec OptionSpec::with_excludes(std::vector<std::string> names) const {
  OptionSpec o = *this;
  o.excludes = std::move(names);
  return o;
}

OptionSpec OptionSpec::as_required() const {
  OptionSpec o = *this;
  o.required = true;
  return o;
}

OptionSpec choice_option(const std::string& name, const std::string& default_value, std::vector<std::string> values,
                         const std::string& doc) {
  return OptionSpec{name, 0, OptionKind::text, default_value, "", doc, Bound::none}.with_choices(std::move(values));
}

OptionSpec output_option(const std::string& what) {
  return {"output", 'o', OptionKind::text, "-", "FILE",
          "Write " + what + " to FILE; - is standard output. The file appears only when "
          "complete (written under a temporary name, then renamed); an existing FILE must be a regular file "
          "(or a symlink to one, written through) and may not be an input. /dev/null discards it (a run timed, "
          "its output not kept).",
          Bound::none, FileRole::output};
}

OptionSpec compress_option(const std::string& what) {
  return {"compress", 0, OptionKind::flag, "", "",
          "Compress every dataset of " + what + " (bytes shuffled, then deflated by zlib at level 6), each "
          "still under its Fletcher32 checksum. The same run writes the same bytes, compressed or not, and "
          "every reader (HDF5 1.10 or later, h5py, h5dump) decompresses as it reads.",
          Bound::none};
}

OptionSpec quiet_option() {
  return {"quiet", 'q', OptionKind::flag, "", "",
          "No progress and no summary on standard error; errors are still printed.", Bound::none};
}

OptionSpec progress_option() {
  return choice_option("progress", "auto", {"auto", "always", "never"},
                       "Progress on standard error. auto: when it is a terminal, one line rewritten in place; "
                       "always: also to a file or pipe (a batch log), one line per stage or frequency with the "
                       "elapsed and the estimated remaining time, and the total at the end; never: none, as with --quiet."
                       "")
      .with_excludes({"quiet"});
}

const OptionSpec& Args::spec_of(const std::string& name, OptionKind kind) const {
  for (const OptionSpec* o : all_options(*tool_))
    if (o->name == name) {
      if (o->kind != kind) throw std::logic_error("option --" + name + " read as another kind");
      return *o;
    }
  throw std::logic_error("no option --" + name + " in the table of " + tool_->name);
}

double Args::real(const std::string& name) const {
  spec_of(name, OptionKind::real);
  return std::strtod(values_.at(name).c_str(), nullptr);
}

long Args::integer(const std::string& name) const {
  spec_of(name, OptionKind::integer);
  return std::strtol(values_.at(name).c_str(), nullptr, 10);
}

const std::string& Args::text(const std::string& name) const {
  spec_of(name, OptionKind::text);
  return values_.at(name);
}

bool Args::flag(const std::string& name) const {
  spec_of(name, OptionKind::flag);
  return given_.count(name) > 0 && given_.at(name);
}

bool Args::given(const std::string& name) const {
  auto it = given_.find(name);
  return it != given_.end() && it->second;
}

bool Args::has(const std::string& name) const { return values_.count(name) > 0; }

const std::string& Args::value_text(const std::string& name) const { return values_.at(name); }

std::vector<std::string> Args::inputs_or_stdin() const {
  return inputs_.empty() ? std::vector<std::string>{"-"} : inputs_;
}

std::vector<std::string> Args::input_files() const {
  std::vector<std::string> files = inputs_or_stdin();
  for (const auto& o : tool_->options)
    if (o.role == FileRole::input && has(o.name)) files.push_back(values_.at(o.name));
  return files;
}

std::vector<std::string> Args::output_files() const {
  std::vector<std::string> files;
  for (const auto& o : tool_->options)
    if (o.role == FileRole::output && has(o.name)) files.push_back(values_.at(o.name));
  return files;
}

std::string Args::effective() const {
  std::string s;
  for (const auto& o : tool_->options) {
    if (o.kind == OptionKind::flag) {
      s += (s.empty() ? "" : " ") + o.name + "=" + (flag(o.name) ? "yes" : "no");
    } else if (has(o.name)) {
      s += (s.empty() ? "" : " ") + o.name + "=" + values_.at(o.name);
    }
  }
  return s;
}

namespace {

// One alternative of a needs entry met by the command line: the option given, or its value
// (given or by default) comparing as the entry says.
bool met(const ToolSpec& tool, const Args& args, const std::string& ref) {
  const Ref r = parse_ref(tool, ref);
  if (r.op.empty()) return args.given(r.name);
  if (!args.has(r.name)) return false;
  const std::string& value = args.value_text(r.name);
  if (is_number_kind(*r.option)) return holds(r.op, std::strtod(value.c_str(), nullptr), std::strtod(r.value.c_str(), nullptr));
  return (value == r.value) == (r.op == "=");
}

// The table's rules, in its order: each option's, then the groups'.
void check_rules(const ToolSpec& tool, const Args& args) {
  for (const OptionSpec* o : all_options(tool)) {  // every name a rule gives is in the table
    needs_text(tool, *o);
    for (const auto& other : o->excludes) named(tool, other);
  }
  for (const OptionSpec* o : all_options(tool)) {
    const std::string subject = "--" + o->name;
    if (o->required && !args.given(o->name)) throw usage_error(subject, "is required");
    if (!args.given(o->name)) continue;
    for (const OptionNeeds& n : o->needs)
      for (const auto& entry : n.entries) {
        const std::vector<std::string> alt = alternatives(entry);
        if (std::none_of(alt.begin(), alt.end(), [&](const std::string& a) { return met(tool, args, a); }))
          throw usage_error(subject, n.reason.empty() ? "needs " + needs_text(tool, *o, &n)
                                                      : n.reason + ": give " + needs_text(tool, *o, &n));
      }
    for (const auto& other : o->excludes)
      if (args.given(other)) throw usage_error(subject, "does not combine with --" + other);
  }
  for (const OptionGroup& g : tool.groups) {
    group_text(tool, g);  // every name in the table
    const long n = std::count_if(g.names.begin(), g.names.end(), [&](const std::string& name) { return args.given(name); });
    if (n > 1 || (n == 0 && g.rule == GroupRule::exactly_one)) throw usage_error("", group_text(tool, g));
  }
}

}  // namespace

Args parse_args(const ToolSpec& tool, int argc, char** argv) {
  Args args;
  args.tool_ = &tool;
  for (int i = 0; i < argc; ++i) args.command_line_ += (i ? " " : "") + std::string(argv[i]);

  po::options_description desc;
  for (const OptionSpec* o : all_options(tool)) {
    std::string key = o->name + (o->short_name ? std::string(",") + o->short_name : "");
    if (o->kind == OptionKind::flag)
      desc.add_options()(key.c_str(), po::bool_switch(), "");
    else
      desc.add_options()(key.c_str(), po::value<std::string>(), "");
  }
  desc.add_options()("input", po::value<std::vector<std::string>>(), "");
  po::positional_options_description positional;
  positional.add("input", -1);

  po::variables_map vm;
  try {
    auto style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(argc, argv).options(desc).positional(positional).style(style).run(),
              vm);
  } catch (const po::unknown_option& e) {
    throw usage_error("", std::string(e.what()) + did_you_mean(tool, e.get_option_name()) + " (see --help)");
  } catch (const po::error& e) {
    throw usage_error("", std::string(e.what()) + " (see --help)");
  }

  for (const OptionSpec* o : all_options(tool)) {
    if (o->kind == OptionKind::flag) {
      args.given_[o->name] = vm.count(o->name) && vm[o->name].as<bool>();
    } else if (vm.count(o->name)) {
      std::string v = vm[o->name].as<std::string>();
      check_value(tool.name, *o, v);
      args.values_[o->name] = v;
      args.given_[o->name] = true;
    } else if (!o->default_value.empty()) {
      args.values_[o->name] = o->default_value;
    }
  }
  if (vm.count("input")) args.inputs_ = vm["input"].as<std::vector<std::string>>();

  if (args.flag("help")) {
    std::cout << render_help(tool);
    args.exit_now_ = true;
  } else if (args.flag("man")) {
    std::cout << render_man(tool);
    args.exit_now_ = true;
  } else if (args.has("completion")) {
    std::cout << render_completion(tool);
    args.exit_now_ = true;
  } else if (args.flag("version")) {
    std::cout << tool.name << " " << build_version() << "\n";
    args.exit_now_ = true;
  } else if (tool.max_inputs >= 0 && static_cast<int>(args.inputs_.size()) > tool.max_inputs) {
    throw usage_error("", tool.max_inputs == 0 ? "takes no file arguments"
                                               : "takes at most " + std::to_string(tool.max_inputs) +
                                                     " input file" + (tool.max_inputs > 1 ? "s" : ""));
  } else {
    check_rules(tool, args);
  }
  return args;
}

std::string render_help(const ToolSpec& tool) {
  std::string s = tool.name + " - " + tool.purpose + "\n\nUsage: " + tool.name + " " + tool.synopsis + "\n\n";
  for (const auto& p : tool.description) s += wrap(p, 0, 79) + "\n";
  s += "Options:\n";
  for (const OptionSpec* o : all_options(tool)) s += "  " + dashed(*o) + "\n" + wrap(with_default(tool, *o), 6, 79);
  if (!tool.groups.empty()) {
    s += "\nRules:\n";
    for (const OptionGroup& g : tool.groups) s += wrap(group_sentence(tool, g), 2, 79);
  }
  s += "\nUnits:\n" + wrap(units_text, 2, 79);
  s += "\nExit status:\n" + wrap(exit_text, 2, 79);
  s += "\nSee " + tool.name + "(1) for more.\n";
  return s;
}

std::string render_man(const ToolSpec& tool) {
  std::string s;
  s += ".\\\" Generated by " + tool.name + " --man from its option table; do not edit.\n";
  s += ".TH " + upper(tool.name) + " 1 \"\" \"gr-tools " + version + "\" \"gr-tools manual\"\n";
  s += ".SH NAME\n" + roff(tool.name) + " \\- " + roff(tool.purpose) + "\n";
  s += ".SH SYNOPSIS\n.B " + roff(tool.name) + "\n" + roff(tool.synopsis) + "\n";
  s += ".SH DESCRIPTION\n";
  for (size_t i = 0; i < tool.description.size(); ++i) s += (i ? ".PP\n" : "") + roff(tool.description[i]) + "\n";
  s += ".SH OPTIONS\n";
  for (const OptionSpec* o : all_options(tool)) s += ".TP\n.B " + roff(dashed(*o)) + "\n" + roff(with_default(tool, *o)) + "\n";
  if (!tool.groups.empty()) {
    s += ".SH RULES\n";
    for (size_t i = 0; i < tool.groups.size(); ++i) s += (i ? ".PP\n" : "") + roff(group_sentence(tool, tool.groups[i])) + "\n";
  }
  for (const auto& sec : tool.sections) {
    s += ".SH " + upper(sec.title) + "\n";
    for (size_t i = 0; i < sec.paragraphs.size(); ++i) s += (i ? ".PP\n" : "") + roff(sec.paragraphs[i]) + "\n";
    for (const auto& [tag, text] : sec.items) s += ".TP\n.B " + roff(tag) + "\n" + roff(text) + "\n";
  }
  s += ".SH UNITS\n" + roff(units_text) + "\n";
  s += ".SH EXIT STATUS\n" + roff(exit_text) + "\n";
  if (!tool.examples.empty()) {
    s += ".SH EXAMPLES\n";
    for (const auto& [cmd, what] : tool.examples) s += ".TP\n.B " + roff(cmd) + "\n" + roff(what) + "\n";
  }
  if (!tool.see_also.empty()) {
    s += ".SH SEE ALSO\n";
    for (size_t i = 0; i < tool.see_also.size(); ++i) s += (i ? ", " : "") + roff(tool.see_also[i]);
    s += "\n";
  }
  return s;
}

namespace {

std::string spellings(const OptionSpec& o) {
  return (o.short_name ? std::string("-") + o.short_name + "|" : "") + "--" + o.name;
}

}  // namespace

std::string render_completion(const ToolSpec& tool) {
  std::string fn = "_" + tool.name;
  for (char& c : fn)
    if (c == '-') c = '_';
  std::string words, choice_cases, file_cases, value_cases;
  for (const OptionSpec* o : all_options(tool)) {
    if (o->short_name) words += std::string(words.empty() ? "" : " ") + "-" + o->short_name;
    words += (words.empty() ? "--" : " --") + o->name;
    if (o->kind == OptionKind::flag) continue;
    const std::vector<std::string>& c = o->choices;
    if (!c.empty()) {
      std::string list;
      for (const auto& w : c) list += (list.empty() ? "" : " ") + w;
      choice_cases += "    " + spellings(*o) + ") COMPREPLY=($(compgen -W \"" + list + "\" -- \"$cur\")); return ;;\n";
    } else if (o->metavar.find("FILE") != std::string::npos) {
      file_cases += (file_cases.empty() ? "" : "|") + spellings(*o);
    } else {
      value_cases += (value_cases.empty() ? "" : "|") + spellings(*o);
    }
  }
  std::string s = "# bash completion for " + tool.name + ", generated by " + tool.name +
                  " --completion bash from its option table; do not edit.\n";
  s += fn + "() {\n  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n  case $prev in\n";
  s += choice_cases;
  if (!file_cases.empty()) s += "    " + file_cases + ") COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n";
  if (!value_cases.empty()) s += "    " + value_cases + ") COMPREPLY=(); return ;;\n";
  s += "  esac\n";
  s += "  if [[ $cur == -* ]]; then\n    COMPREPLY=($(compgen -W \"" + words + "\" -- \"$cur\"))\n";
  s += tool.max_inputs == 0 ? "  else\n    COMPREPLY=()\n" : "  else\n    COMPREPLY=($(compgen -f -- \"$cur\"))\n";
  s += "  fi\n}\ncomplete -o filenames -F " + fn + " " + tool.name + "\n";
  return s;
}

ManSection columns_section(const std::string& title, const std::string& intro, const Columns& layout) {
  ManSection s;
  s.title = title;
  s.paragraphs = {intro};
  for (const auto& c : layout) s.items.push_back({c.name + " [" + c.unit + "]", c.meaning});
  return s;
}

}  // namespace gr
