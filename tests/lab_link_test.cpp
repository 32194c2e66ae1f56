// reports/lab_link.h: the lab's query string for a figure's settings, in the form
// lab/page/lab.js reads (scene, p.NAME, solvers, dt, t_end), values percent-encoded.
#include <gtest/gtest.h>

#include "reports/lab_link.h"

namespace solverlab {
namespace {

TEST(LabLink, QueryNamesSceneParametersSolversStepAndHorizon) {
  const LabLink link{"kepler", {{"e", "0.5"}}, {"euler", "velocity-verlet"}, 0.01, 10};
  EXPECT_EQ(lab_query(link), "scene=kepler&p.e=0.5&solvers=euler,velocity-verlet&dt=0.01&t_end=10");
  EXPECT_EQ(lab_href(link), "lab.html?" + lab_query(link));
}

TEST(LabLink, ReservedCharactersArePercentEncoded) {
  // '&', '=', ' ' and ':' would split or end a query value; RFC 3986 keeps only A-Z a-z 0-9 - . _ ~.
  const LabLink link{"my scene", {{"mode", "a&b=c"}}, {"backwind-euler:iterations=3"}, 1e-3, 2.5};
  EXPECT_EQ(lab_query(link),
            "scene=my%20scene&p.mode=a%26b%3Dc&solvers=backwind-euler%3Aiterations%3D3&dt=0.001&t_end=2.5");
}

}  // namespace
}  // namespace solverlab
