// A downstream project: builds against the installed package only.
#include <cstdio>

#include "pedi/model/trb_model.hpp"

int main() {
  pedi::TrbModel model(pedi::TrbParams::tron1());
  const auto x = pedi::trbStandingState(model.params());
  pedi::TrbModel::Input u = pedi::TrbModel::Input::Zero();
  const auto x_next = model.step(x, u, 0.01);
  std::printf("consumer: torso height %.4f m -> %.4f m after one free-fall step\n", x(2),
              x_next(2));
  return x_next(2) < x(2) ? 0 : 1;
}
