// The energy balance of an explicit run, read from its "energy" history (simulation.h):
// W_ext = K + U + E_interface at every recorded step when nothing is dissipated. The tests check the
// largest imbalance of runs whose interfaces stay elastic (nothing dissipated).
#pragma once
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/simulation.h"

namespace femdem::test {

inline const History& history(const RunResult& r, const std::string& name) {
  for (const History& h : r.histories)
    if (h.name == name) return h;
  throw std::runtime_error("no history " + name);
}

inline int column(const History& h, const std::string& name) {
  const auto it = std::find(h.columns.begin(), h.columns.end(), name);
  if (it == h.columns.end()) throw std::runtime_error("no column " + name);
  return static_cast<int>(it - h.columns.begin());
}

struct ElasticEnergyBalance {
  double max_work = 0.0;        // largest |W_ext| over the rows [J]
  double max_error = 0.0;       // largest |W_ext - K - U - E_interface| [J]
  double max_dissipated = 0.0;  // largest interface dissipation (0 if the joints stay elastic) [J]
};

inline ElasticEnergyBalance elastic_energy_balance(const RunResult& r) {
  const History& e = history(r, "energy");
  const int ext = column(e, "external_work"), kin = column(e, "kinetic"), str = column(e, "strain"),
            itf = column(e, "interface"), dis = column(e, "interface_dissipated");
  ElasticEnergyBalance b;
  for (const auto& row : e.rows) {
    b.max_work = std::max(b.max_work, std::abs(row[ext]));
    b.max_error = std::max(b.max_error, std::abs(row[ext] - row[kin] - row[str] - row[itf]));
    b.max_dissipated = std::max(b.max_dissipated, row[dis]);
  }
  return b;
}

}  // namespace femdem::test
