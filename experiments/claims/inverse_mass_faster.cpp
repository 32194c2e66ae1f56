// inverse-mass-faster — storing inverse mass instead of mass is faster. A timing claim:
// decided only from a Google Benchmark CSV (`solverlab_bench --benchmark_out=FILE
// --benchmark_out_format=csv`, passed as `claims --bench-results FILE`), never timed here.
// Pairing: benchmark names containing "InverseMass" are the inverse-mass arm; each is
// paired with the row whose name is the same with "InverseMass" replaced by "Mass" (so
// BM_RopeChainF_InverseMass/64 with BM_RopeChainF_Mass/64, whatever the prefix). Rows
// with an error or an aggregate suffix (_mean, _median, _stddev, _cv) are skipped; of
// repeated rows the fastest real_time is used.
// Threshold on the ratios r = time(InverseMass)/time(Mass): CONFIRMED when every r < 1
// and the median r < 0.98; REFUTED when the median r >= 1; DEPENDS otherwise. No file or
// no pair: NOT DECIDED (not a failure).
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/claims/claim_helpers.h"
#include "support/errors.h"

namespace solverlab {

Claim inverse_mass_faster_claim() {
  Claim c;
  c.id = "inverse-mass-faster";
  c.slide = "Whoa! Wait! Hold on there! –";
  c.quote = "It's faster! Save $1/m$ in particle, not m, to replace divide (slow!) with multiply (faster):";
  c.statement = "in the benchmark results (--bench-results), every InverseMass/Mass real_time ratio "
                "of a paired benchmark is < 1 and their median < 0.98.";
  c.experiment = "solverlab_bench (rope-chain force loops with mass and inverse mass)";
  c.expected = Verdict::confirmed;
  c.timing = true;
  c.reasoning = "Compilers may not turn F/m into F*(1/m) without -ffast-math (the results differ "
                "in the last bit), so the division stays; a double divide has 13-20 cycles latency "
                "and 4-8 cycles reciprocal throughput against 4 and 0.5 for a multiply (Agner Fog, "
                "Instruction tables, Skylake/Zen). With one divide per particle per force "
                "evaluation next to a few multiplies, the saving should be visible (a few %).";
  c.plot = {"benchmark argument N (particles)", "time ratio InverseMass / Mass", true, false,
            "Time of the inverse-mass force loop over the mass one, per benchmark size, from "
            "the benchmark results file; below 1 the inverse mass is faster."};
  c.decide = [](const ClaimContext& context) {
    Observation o;
    if (!context.bench_results) {
      o.detail = "no --bench-results file: timing claims are decided by the benchmark binary only";
      return o;
    }
    const CsvTable t = read_csv(*context.bench_results);
    const int name = t.column("name"), real = t.column("real_time"), unit = t.column("time_unit");
    const int error = t.column("error_occurred");
    if (name < 0 || real < 0) throw UsageError(*context.bench_results + ": not a Google Benchmark CSV "
                                               "(needs columns name and real_time)");
    auto seconds = [&](const CsvRow& r) {
      const std::string u = unit >= 0 ? r[unit] : "ns";
      const double scale = u == "s" ? 1 : u == "ms" ? 1e-3 : u == "us" ? 1e-6 : 1e-9;
      return std::stod(r[real]) * scale;
    };
    std::map<std::string, double> best;
    for (const auto& r : t.rows) {
      const std::string& n = r[name];
      if (error >= 0 && r[error] == "true") continue;
      bool aggregate = false;
      for (const char* s : {"_mean", "_median", "_stddev", "_cv"})
        aggregate = aggregate || n.find(s) != std::string::npos;
      if (aggregate || r[real].empty()) continue;
      const double s = seconds(r);
      auto [it, fresh] = best.emplace(n, s);
      if (!fresh) it->second = std::min(it->second, s);
    }
    std::vector<double> ratios;
    for (const auto& [n, inverse] : best) {
      const auto at = n.find("InverseMass");
      if (at == std::string::npos) continue;
      const std::string mass_name = n.substr(0, at) + "Mass" + n.substr(at + 11);
      const auto m = best.find(mass_name);
      if (m == best.end()) continue;
      const double r = inverse / m->second;
      ratios.push_back(r);
      o.evidence.push_back({n + " / " + mass_name, r});
      const auto slash = n.rfind('/');
      const double arg = slash == std::string::npos ? NAN : std::atof(n.c_str() + slash + 1);
      o.points.push_back({"InverseMass / Mass", arg, r});
    }
    if (ratios.empty()) {
      o.detail = "no InverseMass/Mass benchmark pair in " + *context.bench_results;
      return o;
    }
    std::vector<double> sorted = ratios;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    o.evidence.push_back({"median ratio", median});
    const bool all_faster = sorted.back() < 1;
    o.verdict = all_faster && median < 0.98 ? Verdict::confirmed
                : median >= 1               ? Verdict::refuted
                                            : Verdict::depends;
    o.detail = std::to_string(ratios.size()) + " benchmark pairs";
    return o;
  };
  return c;
}

}  // namespace solverlab
