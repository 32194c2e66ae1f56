#include "experiments/suite_use.h"

#include "problems/problem.h"
#include "support/format.h"

namespace solverlab {

const char* scene_class_name(SceneClass c) {
  switch (c) {
    case SceneClass::test_equation: return "test equation";
    case SceneClass::smooth: return "smooth and short";
    case SceneClass::conservative: return "long-horizon conservative";
    case SceneClass::stiff: return "stiff";
    case SceneClass::contacts: return "contacts";
    case SceneClass::extreme: return "extreme setting";
  }
  return "?";
}

namespace {
// A count of periods needs a period: a declaration that says periods on a scene without
// one is a programming error, caught by tests/scene_declarations_test.cpp.
double period_of(const Problem& p) {
  const auto period = p.period();
  if (!period) throw std::logic_error(p.name() + " declares a span in periods but has no period");
  return period->value;
}
}  // namespace

double Span::in_time(const Problem& p) const { return periods > 0 ? periods * period_of(p) : time; }

std::string Span::text(const Problem& p) const {
  if (periods > 0) return format_significant(periods, 4) + (periods == 1 ? " period" : " periods");
  return format_significant(time, 4) + (p.time_unit() == "s" ? " s" : " time units");
}

double Step::in_time(const Problem& p) const { return per_period > 0 ? period_of(p) / per_period : time; }

std::string Step::text(const Problem& p) const {
  if (per_period > 0) return "period/" + format_significant(per_period, 4);
  return format_significant(time, 4) + (p.time_unit() == "s" ? " s" : "");
}

std::vector<std::string> missing_declarations(const SuiteUse& use) {
  std::vector<std::string> missing;
  const auto need = [&](bool present, const char* what) {
    if (!present) missing.push_back(what);
  };
  need(!use.purpose.empty(), "purpose");
  switch (use.scene_class) {
    case SceneClass::test_equation:
      need(use.stability.has_value(), "stability");
      break;
    case SceneClass::conservative:
      need(use.energy.has_value(), "energy");
      [[fallthrough]];
    case SceneClass::smooth:
      need(use.convergence.has_value(), "convergence");
      need(use.work_precision.has_value(), "work_precision");
      need(use.portrait.has_value() || use.snapshots.has_value(), "portrait or snapshots");
      break;
    case SceneClass::stiff:
      need(use.convergence.has_value(), "convergence");
      need(use.work_precision.has_value(), "work_precision");
      need(use.stability.has_value(), "stability");
      break;
    case SceneClass::contacts:
      need(use.bounces.has_value(), "bounces");
      break;
    case SceneClass::extreme:
      need(use.work_precision.has_value(), "work_precision");
      break;
  }
  return missing;
}

}  // namespace solverlab
