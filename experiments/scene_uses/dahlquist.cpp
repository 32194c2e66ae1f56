// How the suite runs dahlquist (problems/dahlquist.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses dahlquist_uses() {
  return {"dahlquist",
          {{.scene_class = SceneClass::test_equation,
            .purpose = "The test equation: stability intervals along the negative real axis "
                       "(lambda = -1) and the imaginary axis (lambda = i).",
            .stability = StabilitySweep{.full = {{"lambda_re=-1", "lambda_im=0"}, {"lambda_re=0", "lambda_im=1"}}}}}};
}

}  // namespace solverlab
