#include "analysis/response_table.hpp"

#include <cmath>

#include "analysis/spectrum.hpp"

namespace gr {

Table transmission_table(const std::vector<ResponsePoint>& points, double amplitude, double static_load,
                         double height, double width) {
  // gr-spectrum's table: gr-fit --peak reads the prediction as a sweep.
  Table t(transmission_columns());
  for (const ResponsePoint& p : points) {
    const double st = 0.5 * std::norm(p.top), sb = 0.5 * std::norm(p.bottom);
    t.add({{"omega", p.omega}, {"nu", p.omega / (2 * M_PI)}, {"eta", sb / st}, {"S_t", st}, {"S_b", sb},
           {"phase", std::arg(p.bottom / p.top)}, {"amplitude", amplitude}, {"p", static_load},
           {"eta_sem", std::nan("")},  // no measured cycles
           {"branch", static_cast<double>(branch_up)},  // a steady state has no history: one branch
           {"epsilon", std::abs(p.piston) / height}, {"stress", std::abs(p.bottom) / width}});
  }
  t.sort_by(0);
  return t;
}

}  // namespace gr
