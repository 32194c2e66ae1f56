#include "experiments/figure.h"

namespace solverlab {

Look solver_look(const std::string& spec) { return {.kind = LookKind::solver, .solver = spec}; }
Look slot_look(int slot) { return {.kind = LookKind::slot, .slot = slot}; }
Look reference_look() { return {.kind = LookKind::reference, .width = 2.0}; }
Look highlight_look() { return {.kind = LookKind::highlight, .point_size = 2.0}; }

}  // namespace solverlab
