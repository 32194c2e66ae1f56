#include "experiments/scene_uses.h"

#include <deque>
#include <stdexcept>

#include "problems/registry.h"

namespace solverlab {

#define SOLVERLAB_SCENE_USES(function) SceneUses function();
#include "experiments/scene_uses/scene_use_list.inc"
#undef SOLVERLAB_SCENE_USES

namespace {
// A deque: an entry's address never changes, so the references suite_uses hands out stay valid.
std::deque<SceneUses>& entries() {
  static std::deque<SceneUses> all = {
#define SOLVERLAB_SCENE_USES(function) function(),
#include "experiments/scene_uses/scene_use_list.inc"
#undef SOLVERLAB_SCENE_USES
  };
  return all;
}
}  // namespace

const std::vector<SuiteUse>& suite_uses(const std::string& problem) {
  static const std::vector<SuiteUse> none;
  for (const auto& e : entries())
    if (e.problem == problem) return e.uses;
  return none;
}

void register_suite_uses(SceneUses uses) {
  const std::string refused = "register_suite_uses: cannot declare uses of problem '" + uses.problem + "': ";
  bool registered = false;
  for (const auto& p : problem_registry()) registered = registered || p.name == uses.problem;
  if (!registered) throw std::invalid_argument(refused + "no such problem is registered (register_problem first)");
  for (const auto& e : entries())
    if (e.problem == uses.problem) throw std::invalid_argument(refused + "it has uses already");
  entries().push_back(std::move(uses));
}

}  // namespace solverlab
