#include <libsumo/libsumo.h>

#include <algorithm>
#include <optional>
#include <utility>

#include "core/number_format.h"
#include "sim/sumo/sumo_backend.h"
#include "sim/sumo/sumo_backend_impl.inc"

namespace tandem::sim {

std::unique_ptr<SumoBackend> MakeLibsumoBackend(const std::vector<std::string>& arguments) {
  libsumo::Simulation::load(arguments);
  return std::make_unique<ApiBackend>();
}

}  // namespace tandem::sim
