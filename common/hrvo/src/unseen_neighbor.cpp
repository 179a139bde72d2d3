#include "hrvo/hrvo/unseen_neighbor.h"

#include <algorithm>
#include <cmath>

namespace hrvo {

DiscState widenUnseen(DiscState state, double unseen_for, double max_speed) {
  if (!(unseen_for > 0.0) || !std::isfinite(unseen_for)) return state;
  state.radius += (std::max(max_speed, 0.0) + state.v_W.norm()) * unseen_for;
  return state;
}

}  // namespace hrvo
