#include "model/contact_law.hpp"

namespace gr {

namespace {

// Calls f with a default-constructed law of each registered type, in order.
template <size_t k = 0, class F> void each_law(F&& f) {
  if constexpr (k < std::variant_size_v<ContactLaw>) {
    f(std::variant_alternative_t<k, ContactLaw>{});
    each_law<k + 1>(f);
  }
}

}  // namespace

std::string law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(l.name); }, law);
}

std::vector<std::string> law_names() {
  std::vector<std::string> names;
  each_law([&](const auto& l) { names.push_back(l.name); });
  return names;
}

ContactLaw law_named(const std::string& name) {
  ContactLaw found;
  bool known = false;
  each_law([&](const auto& l) {
    if (!known && name == l.name) {
      found = l;
      known = true;
    }
  });
  if (!known) {
    std::string list;
    for (const std::string& n : law_names()) list += (list.empty() ? "'" : ", '") + n + "'";
    throw std::invalid_argument("contact law '" + name + "' is none of the laws the tools know (" + list + ")");
  }
  return found;
}

int history_width(const ContactLaw& law) {
  return std::visit([](const auto& l) { return static_cast<int>(l.history); }, law);
}

void fit_history(ContactHistory& h, const ContactLaw& law) {
  const int width = history_width(law);
  if (h.width == width) return;
  h = ContactHistory();
  h.width = width;
}

void check_law(const ContactLaw& law, const std::string& source) {
  std::visit([&](const auto& l) { l.check(source); }, law);
}

ContactLaw conservative(const ContactLaw& law) {
  return std::visit([](const auto& l) { return ContactLaw(l.conservative()); }, law);
}

ContactLaw chosen_law(const FrictionChoice& c, const ContactLaw& law) {
  if (!c.given) return law;  // a ratio needs friction given (the tools' option tables)
  // The normal law and damping the state has, whatever its law.
  const HertzLaw paper = std::visit([](const auto& l) -> HertzLaw { return l; }, law);
  if (c.mu == 0) {
    if (c.ratio_given)
      throw LawChoiceError(LawChoiceError::Fault::ratio_without_friction,
                           "a tangential stiffness ratio has no meaning without friction (mu = 0)");
    return paper;
  }
  if (paper.tangential != TangentialVelocity::surface)
    throw LawChoiceError(LawChoiceError::Fault::friction_over_centres,
                         "friction acts on the slip of the contact point: it needs the damping of the surface's "
                         "tangential velocity");
  FrictionLaw f;
  static_cast<HertzLaw&>(f) = paper;
  f.mu = c.mu;
  f.stiffness_ratio = c.stiffness_ratio;
  return f;
}

}  // namespace gr
