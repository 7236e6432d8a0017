// The trim table as JSON: one shape for one speed or many.
#pragma once

#include <string>

#include "core/trim_table.h"

namespace simauv {

/// `{"conditions": {...}, "rows": [{...}, ...]}`: the conditions (vehicle, depth_m,
/// water_density_kgpm3, control_mode 1..3, ...) and one object per speed, in order.
std::string TrimTableJson(const TrimTable& table);

}  // namespace simauv
