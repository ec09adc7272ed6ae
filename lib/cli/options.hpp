// One table of options per tool: it drives parsing, --help and the man page,
// so that the three cannot drift apart (ripgrep's model: one table of flags
// renders help, man page and completions).
#pragma once
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "table/tsv.hpp"

namespace gr {

enum class OptionKind { real, integer, text, flag };
enum class Bound { none, positive, non_negative };
// What a text option names: an output file (checked before the run: not an
// input, not another output, not a device) or an input file.
enum class FileRole { none, input, output };

// What an option needs when given: every entry met. An entry is "name" (given), "name=value"
// (has that value, given or by default), a comparison of the value, "name!=value", "name>0"
// (>, >=, <, <= on numbers; = and != compare numbers as numbers), or "a|b" (either of them). An
// entry may name the option itself: on --pressure, "pressure>0|gravity=on" is "when P is 0, it
// needs --gravity on". Usage error "needs ..." when one is not met, "REASON: give ..." with a reason.
struct OptionNeeds {
  std::vector<std::string> entries;
  std::string reason = "";  // why, for the message: "pouring needs a positive gravity"
};

struct OptionSpec {
  std::string name;           // long name, without dashes
  char short_name = 0;        // 0: none
  OptionKind kind = OptionKind::real;
  std::string default_value;  // as text; empty: unset unless given
  std::string metavar;        // shown in help, e.g. "P"
  std::string doc;            // one paragraph
  Bound bound = Bound::none;
  FileRole role = FileRole::none;
  double max = HUGE_VAL;      // largest value a number may take
  // The rules of the option, checked by parse_args and printed under it by --help and
  // the man page (ripgrep's model: a flag declares its values and its relations).
  double min = -HUGE_VAL;                  // smallest value a number may take
  double below = HUGE_VAL;                 // a number must be below it
  std::vector<std::string> choices = {};   // the only values a text option takes; its metavar is "a|b|c"
  std::vector<OptionNeeds> needs = {};     // what it needs when given (OptionNeeds)
  std::vector<std::string> excludes = {};  // options that may not be given with it
  bool required = false;                   // must be given

  // Copies with a rule added, for the tables: OptionSpec{...}.with_needs({"trajectory"}).
  OptionSpec with_min(double value) const;
  OptionSpec with_below(double value) const;
  OptionSpec with_choices(std::vector<std::string> values) const;
  OptionSpec with_needs(std::vector<std::string> entries, std::string reason = "") const;  // one more
  OptionSpec with_excludes(std::vector<std::string> names) const;
  OptionSpec as_required() const;
};

// A text option that takes one of the listed values (the first is not implied: give the default).
OptionSpec choice_option(const std::string& name, const std::string& default_value,
                         std::vector<std::string> values, const std::string& doc);

// A rule over several options of a tool: exactly one or at most one of them given.
enum class GroupRule { exactly_one, at_most_one };
struct OptionGroup {
  GroupRule rule;
  std::vector<std::string> names;  // without dashes
};

struct ManSection {
  std::string title;
  std::vector<std::string> paragraphs;
  std::vector<std::pair<std::string, std::string>> items = {};  // tag, text: after the paragraphs
};

// The man page section that lists a table's columns: intro, then one entry
// per column, "name [unit]" and its meaning.
ManSection columns_section(const std::string& title, const std::string& intro, const Columns& layout);

struct ToolSpec {
  std::string name;      // e.g. "gr-load"
  std::string purpose;   // one line, the NAME section
  std::string synopsis;  // after the name, e.g. "[options] [STATE]"
  std::vector<std::string> description;
  std::vector<OptionSpec> options;
  std::vector<OptionGroup> groups = {};  // checked by parse_args, printed under RULES
  int max_inputs = 1;  // positional file arguments allowed (-1: any number)
  std::vector<ManSection> sections;  // extra sections after OPTIONS
  std::vector<std::pair<std::string, std::string>> examples;  // command, what it does
  std::vector<std::string> see_also;
};

// Options every tool shares; defined here once.
OptionSpec output_option(const std::string& what);
OptionSpec quiet_option();
// --compress: deflate the datasets of the HDF5 file named by what (tool.hpp compression_of).
OptionSpec compress_option(const std::string& what);
// --progress auto|always|never, for the long-running tools (tool.hpp progress_mode).
OptionSpec progress_option();

class Args {
 public:
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  bool flag(const std::string& name) const;
  bool given(const std::string& name) const;  // on the command line
  bool has(const std::string& name) const;    // given or defaulted
  const std::string& value_text(const std::string& name) const;  // as given or defaulted, of any kind; has(name)
  const std::vector<std::string>& inputs() const { return inputs_; }
  // The input arguments, or "-" alone when none was given: the tools that
  // read several files read standard input without any (one rule, here).
  std::vector<std::string> inputs_or_stdin() const;
  // The files this run reads and writes, by the roles of the table.
  std::vector<std::string> input_files() const;
  std::vector<std::string> output_files() const;
  // The input argument, "-" for standard input when none was given.
  std::string input() const { return inputs_.empty() ? "-" : inputs_.front(); }
  const std::string& command_line() const { return command_line_; }
  // Every option with a value, "name=value" separated by spaces.
  std::string effective() const;
  bool exit_now() const { return exit_now_; }  // --help, --man, --completion or --version was served

 private:
  friend Args parse_args(const ToolSpec&, int, char**);
  const OptionSpec& spec_of(const std::string& name, OptionKind kind) const;
  const ToolSpec* tool_ = nullptr;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> given_;
  std::vector<std::string> inputs_;
  std::string command_line_;
  bool exit_now_ = false;
};

// Parses argv against the table. Serves --help, --man, --completion and --version on stdout
// (exit_now() is then true). Throws usage_error for anything wrong.
Args parse_args(const ToolSpec& tool, int argc, char** argv);

std::string render_help(const ToolSpec& tool);
std::string render_man(const ToolSpec& tool);
// A bash completion script: options, their listed values, files.
std::string render_completion(const ToolSpec& tool);

}  // namespace gr
