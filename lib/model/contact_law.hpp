// The contact laws (doc/design.md 1). Each is a type in its own file with
// the members of HertzLaw (model/hertz_law.hpp): its name and parameters
// with their checks, force and energy from one function, the stiffness for
// the time step, the impact depth of the pour, the linearisation's
// coefficients and LAMMPS' coefficients. ContactLaw holds one of them; the
// engine, the linearisation and the file formats ask it. A new law is its
// own file, its entry in the list below, and its tests.
#pragma once
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "model/contact_history.hpp"
#include "model/friction_law.hpp"
#include "model/hertz_law.hpp"

namespace gr {

// The registered laws; the first is the default, the paper's.
using ContactLaw = std::variant<HertzLaw, FrictionLaw>;

// The name a state stores (the law's name), and the law of a name with its
// default parameters (std::invalid_argument naming the laws, for another).
std::string law_name(const ContactLaw& law);
ContactLaw law_named(const std::string& name);
std::vector<std::string> law_names();

// Numbers a law keeps per contact between steps (model/contact_history.hpp), 0 for none.
int history_width(const ContactLaw& law);

// Makes h a history of law: as it is if it is one (its width the law's),
// else empty with the law's width (another law's history means nothing).
void fit_history(ContactHistory& h, const ContactLaw& law);

// Throws data_error naming source unless the law's parameters make one.
void check_law(const ContactLaw& law, const std::string& source);

// The law without its velocity-dependent forces.
ContactLaw conservative(const ContactLaw& law);

// A law chosen over another by --friction and --stiffness-ratio (gr-pack,
// gr-load), typed so that the tools' settings carry it to where the law is
// known (gr-load's is the state's, read after the options).
struct FrictionChoice {
  bool given = false;        // --friction given: the law is chosen, else kept
  double mu = 0;             // 0: the paper's frictionless law
  double stiffness_ratio = FrictionLaw().stiffness_ratio;
  bool ratio_given = false;  // --stiffness-ratio given: refused with mu = 0
};

// What chosen_law refuses, by the parameters (the tools' layer names the
// options that made them: cli/state_tool.hpp law_choice_usage).
class LawChoiceError : public std::invalid_argument {
 public:
  enum class Fault {
    ratio_without_friction,  // a stiffness ratio with mu = 0
    friction_over_centres,   // friction over damping of the centres' velocity
  };
  LawChoiceError(Fault fault, const std::string& message) : std::invalid_argument(message), fault_(fault) {}
  Fault fault() const { return fault_; }

 private:
  Fault fault_;
};

// law itself unless c.given, else the law c chooses with law's normal law
// and damping; LawChoiceError for a ratio without friction, and for friction
// over damping of the centres' velocity (friction acts on the contact
// point's slip).
ContactLaw chosen_law(const FrictionChoice& c, const ContactLaw& law);

}  // namespace gr
